"""The endless maneuver of the soaks (`heavylift plant --task patrol`), heavy payload, in-process.

The patrol runs the heavy task's waypoints there and back. Around the third
waypoint J4 barely moves while the others do; a false contact there (the
1350 kg payload's inertial reaction at the F/T sensor) used to switch J4's
compensation to sgn(qd), which chattered at 12 Hz and kept itself in contact:
16 % of the patrol in contact and 16-39 mm of tracking error, in the real-time
soak 42 mm. The run covers the way to the third waypoint and the start back.
"""

import numpy as np
import pytest

from heavylift.virtual_bus.plant.tasks import TASKS, Patrol
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation


@pytest.fixture(scope="module")
def patrol_run():
    sim = Simulation(SimSetup(payload="heavy", friction="compensated", seed=0), None)
    patrol = Patrol(TASKS["heavy"](), sim.plant)
    sim.attach_operator(patrol)
    sim.run(36.0)
    sim.close()
    return patrol, sim.trace.arrays()


def test_heavy_patrol_tracks_within_a_centimetre_through_the_third_waypoint(patrol_run):
    patrol, trace = patrol_run
    assert patrol.legs == 4  # start -> 1 -> 2 -> 3, and on the way back to 2
    running = trace["mode"] == "position"
    assert running[trace["t"] > 2.1].all()
    err = trace["tracking_error"][running]
    assert err.max() < 0.010, f"max tracking error {err.max() * 1e3:.1f} mm"


# A known defect, kept visible: from zero (no friction file) the heavy J4 stick-slips at ~10 Hz while
# it creeps at 15-20 mrad/s peaks, below the observer's 20 mrad/s cut-off, between the second and
# third waypoints (5.1 mrad/s of wobble; 0.6 elsewhere). With Table I's row as its prior it did not.
# strict: the day it passes, this marker must go.
@pytest.mark.xfail(strict=True, reason="from zero the heavy J4 stick-slips while creeping below the "
                                       "observer's cut-off (issue 20, open)")
def test_heavy_patrol_j4_has_no_limit_cycle_while_it_barely_moves(patrol_run):
    _, trace = patrol_run
    # J4's velocity about its 0.1 s mean, while it barely moves (24-36 s)
    qd4 = trace["qd"][:, 3]
    wobble = qd4 - np.convolve(qd4, np.ones(101) / 101, mode="same")
    late = (trace["t"] > 24.0) & (trace["t"] < 35.9)
    assert wobble[late].std() < 0.003, f"J4 wobbles {wobble[late].std() * 1e3:.2f} mrad/s"
