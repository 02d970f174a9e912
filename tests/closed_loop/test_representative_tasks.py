"""Reduced representative tasks in closed loop, sensor noise on, seed 0.

Each is one shortened maneuver segment (Cartesian min-jerk, position mode) and
the insertion into the slot (1 cm clearance heavy, 2 mm light). The spec: payload
tracking error < 2.5 cm while maneuvering (true payload vs rigid FK of q_des), and
the payload inside the slot to its target depth, laterally within the clearance.
"""
from __future__ import annotations

import math

import pytest

from heavylift.virtual_bus.plant.tasks import Segment, TaskSpec, heavy_task, light_task
from heavylift.virtual_bus.rig.experiments.paper import TRACKING_SPEC_M


def reduced_light() -> TaskSpec:
    base = light_task()
    # the wrist starts level (j4 = -j2, j5 = -j1, j6 = 0): the reduced maneuver is a
    # translation; the full task (virtual_bus/plant/tasks.py) also reorients the payload
    return TaskSpec(name="light-reduced", start_q=(0.05, 0.04, 0.30, -0.04, -0.05, 0.0),
                    segments=(Segment((4.65, 0.0, 1.50), (0.0, 0.0, 0.0), 3.0),),  # 5 cm before the mouth
                    start_delay_s=0.3, settle_s=1.0, insertion_depth_m=base.insertion_depth_m,
                    insertion_s=12.0, push_force_n=base.push_force_n, human=base.human)


def reduced_heavy(duration_s: float = 3.0) -> TaskSpec:
    base = heavy_task()
    return TaskSpec(name="heavy-reduced", start_q=(0.04, 0.05, 0.30, -0.05, -0.04, 0.03),
                    segments=(Segment((5.0, 0.0, 1.50), (0.0, 0.0, 0.0), duration_s),),
                    start_delay_s=0.3, settle_s=0.5, insertion_depth_m=0.25, insertion_s=8.0,
                    push_force_n=base.push_force_n, human=base.human)


@pytest.mark.parametrize("payload, reduced", [("light", reduced_light), ("heavy", reduced_heavy)])
def test_maneuver_within_spec_and_inserts(closed_loop, payload, reduced):
    result = closed_loop(reduced(), payload, "none")
    print(f"{payload} reduced: max {result.max_error * 1e3:.1f} mm, rms {result.rms_error * 1e3:.1f} mm, "
          f"{result.insertion}, wall {result.wall_s:.1f} s")
    assert result.max_error < TRACKING_SPEC_M
    ins = result.insertion
    assert ins["inserted"], ins
    assert ins["lateral_m"] <= ins["clearance_m"] / 2, ins


def test_light_friction_compensation_beats_uncompensated(closed_loop):
    spec = reduced_light()
    maneuver_only = spec.maneuver_end_s
    compensated = closed_loop(spec, "light", "compensated", maneuver_only)
    uncompensated = closed_loop(spec, "light", "uncompensated", maneuver_only)
    print(f"light reduced: compensated max {compensated.max_error * 1e3:.1f} mm, "
          f"uncompensated {uncompensated.max_error * 1e3:.1f} mm")
    assert not math.isnan(compensated.max_error)
    assert compensated.max_error < TRACKING_SPEC_M
    assert compensated.max_error < 0.5 * uncompensated.max_error
