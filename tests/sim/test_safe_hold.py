"""Closed loop over the bus: a lost heartbeat, stale feedback and an emergency stop each end in a safe hold.

The arm runs the light task's first maneuver; the fault strikes mid-motion. The
gateway must notice within its stated time, request HOLD (drives brake), then
disable; the payload must not move beyond the 2.5 cm specification meanwhile.
"""

import numpy as np
import pytest

from heavylift.dbc.enums import DriveState
from heavylift.gateway.supervision import Phase
from heavylift.virtual_bus.fault_injection import FaultInjector, parse_fault
from heavylift.virtual_bus.plant.host import OperatorInput
from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

FAULT_AT_S = 1.5


class EStopAt:
    """The task's operator, who hits the e-stop button at `at`."""

    def __init__(self, task, at):
        self.task, self.at = task, at

    def __call__(self, now, plant):
        op = self.task(now, plant)
        if now >= self.at:
            return OperatorInput(axes=np.zeros(6), mode_request=op.mode_request, estop=True)
        return op


def start(operator_wrapper=None):
    sim = Simulation(SimSetup(payload="light", friction="compensated", seed=1), None)
    task = RepresentativeTask(TASKS["light"](), sim.plant)
    sim.attach_operator(operator_wrapper(task) if operator_wrapper else task)
    sim.run(FAULT_AT_S)
    assert sim.cycle.supervisor.phase is Phase.RUNNING
    return sim


def run_until_phase(sim, phase, limit_s):
    for _ in range(int(limit_s * 1000)):
        sim.step_cycle()
        if sim.cycle.supervisor.phase is phase:
            return sim.k / 1000.0
    pytest.fail(f"no {phase.value} within {limit_s} s; events {sim.cycle.stats.events[-5:]}")


def assert_arm_stays(sim, seconds=0.8):
    before = sim.plant.payload_pose()[0].copy()
    sim.run(seconds)
    moved = np.linalg.norm(sim.plant.payload_pose()[0] - before)
    assert moved < 0.025, f"payload moved {moved * 1000:.1f} mm after the safe hold"


def test_stale_feedback_stream_ends_in_safe_hold_then_disabled():
    sim = start()
    sim.network.medium("base").faults = FaultInjector([parse_fault("drop:ids=0x193:p=1")])  # FB_LA_J3 gone
    t = run_until_phase(sim, Phase.SAFE_HOLD, 0.05)
    assert t - FAULT_AT_S <= 0.008  # 5 stale cycles + 1 ms of transport and one cycle of delay
    assert "stale_feedback" in sim.cycle.stats.events[-1][1]
    run_until_phase(sim, Phase.DISABLED, 1.0)
    assert_arm_stays(sim)


def test_lost_drive_heartbeat_ends_in_safe_hold():
    sim = start()
    sim.network.medium("end").faults = FaultInjector([parse_fault("drop:ids=0x715:p=1")])  # HB_DD_J5 gone
    t = run_until_phase(sim, Phase.SAFE_HOLD, 0.6)
    assert t - FAULT_AT_S <= 0.35 + 0.1 + 0.002  # heartbeat timeout + one heartbeat period
    assert "heartbeat" in sim.cycle.stats.events[-1][1]
    assert_arm_stays(sim)


def test_emergency_stop_holds_the_arm_and_latches_the_drives():
    sim = start(lambda task: EStopAt(task, FAULT_AT_S))
    t = run_until_phase(sim, Phase.SAFE_HOLD, 0.1)
    assert t - FAULT_AT_S <= 0.02  # the joystick frame comes every 10 ms
    sim.run(0.1)
    # the gateway relayed the button as ESTOP frames on every bus: each drive latched FAULT
    states = {name: int(drive.state) for name, drive in sim.host.drives.items()}
    assert set(states.values()) == {DriveState.FAULT}, states
    assert all(d.machine.estop_active for d in sim.host.drives.values())
    assert_arm_stays(sim)


def test_after_a_drive_fault_the_system_recovers_without_a_jerk():
    from heavylift.drives.state_machine import Event

    sim = start()
    sim.host.drives["LA_B"]._event(FAULT_AT_S, Event.SENSOR_FAULT)  # an internal fault latches FAULT
    run_until_phase(sim, Phase.SAFE_HOLD, 0.01)
    held_at = sim.plant.payload_pose()[0].copy()
    run_until_phase(sim, Phase.ENABLING, 2.0)  # the supervisor resets the drive and enables again
    assert np.linalg.norm(sim.plant.payload_pose()[0] - held_at) < 0.001  # braked: nothing moved
    t_back = run_until_phase(sim, Phase.RUNNING, 0.2)
    sim.run(0.8)
    trace = sim.trace.arrays()
    after = trace["t"] >= t_back
    # the operator's maneuver goes on; the arm takes it up from standstill within the spec
    assert trace["tracking_error"][after].max() < 0.025
    assert {int(d.state) for d in sim.host.drives.values()} == {1}  # all ENABLED again


def test_after_a_safe_hold_mid_maneuver_the_heavy_arm_waits_for_the_lever_at_neutral():
    """Re-enabled while the operator still holds the lever over (0.14 m/s on the heavy task's
    first leg), the arm holds until the lever has been at neutral: resumed at full demand from
    rest, the 1350 kg payload lagged its desired pose by 33 mm (the zero-position interlock)."""
    sim = Simulation(SimSetup(payload="heavy", friction="compensated", seed=0), None)
    task = RepresentativeTask(TASKS["heavy"](), sim.plant)
    sim.attach_operator(task)
    sim.run(4.0)  # mid-leg: the first leg runs 0.5-8.5 s and peaks at 4.5 s
    sim.network.medium("end").faults = FaultInjector([parse_fault("drop:ids=0x194-0x196:p=1")])
    run_until_phase(sim, Phase.SAFE_HOLD, 0.05)
    sim.run(0.3)
    sim.network.medium("end").faults = None
    t_back = run_until_phase(sim, Phase.RUNNING, 2.0)
    assert np.abs(task.twist(t_back)[:3]).max() > 0.1  # the lever is well over when motion is permitted again
    sim.run(9.0 - t_back)
    events = [(t, e) for t, e in sim.cycle.stats.events if e.startswith("joystick interlock")]
    assert [e for _, e in events] == ["joystick interlock: lever off neutral, holding",
                                      "joystick interlock: lever at neutral, released"], events
    t_released = events[1][0]
    assert 7.5 < t_released < 8.5  # where the leg's profile comes back inside the neutral band
    trace = sim.trace.arrays()
    # (a trace row is stamped with the plant step the command was computed in, a cycle before the event)
    waiting = (trace["t"] > t_back + 0.002) & (trace["t"] < t_released - 0.002)
    assert np.ptp(trace["q_des"][waiting], axis=0).max() == 0.0  # held: the desired pose did not move
    after = trace["t"] >= t_back
    assert trace["tracking_error"][after].max() < 0.010
    resumed = trace["t"] > t_released + 0.002
    assert np.ptp(trace["q_des"][resumed], axis=0).max() > 0.0  # released: the operator's lever is obeyed again
