"""The supervisor's start-up, fault reaction and recovery, cycle by cycle."""

import pytest

from heavylift.dbc.enums import Command, DriveState, ModeRequest, StateRequest
from heavylift.dbc.machine import load_machine
from heavylift.gateway.supervision import ControlMode, Phase, Supervisor, SupervisorInputs

DRIVE_BUSES = {d.name: d.bus for d in load_machine().drives}
DRIVES = tuple(DRIVE_BUSES)

NODES = ("LA_A", "IMU")


def inputs(now, *, alive=True, state=DriveState.ENABLED, fresh=True, estop=False, mode=ModeRequest.NONE, states=None):
    return SupervisorInputs(now=now, nodes_alive={n: alive for n in NODES},
                            drive_states=states or {d: state for d in DRIVES},
                            feedback_fresh={d: fresh for d in DRIVES}, estop=estop, mode_request=mode)


def run_to_running(sup):
    assert sup.step(inputs(0.0, alive=False, state=DriveState.DISABLED)).phase is Phase.WAIT_NODES
    out = sup.step(inputs(0.001, state=DriveState.DISABLED))
    assert out.phase is Phase.ENABLING
    out = sup.step(inputs(0.002, state=DriveState.DISABLED))
    assert out.state_request == StateRequest.OPERATE
    out = sup.step(inputs(0.003))
    assert out.phase is Phase.RUNNING and out.mode is ControlMode.HOLD
    return 0.003


def test_waits_for_every_node_then_enables_one_drive_per_bus_per_cycle():
    sup = Supervisor(DRIVE_BUSES)
    out = sup.step(inputs(0.0, alive=False, state=DriveState.DISABLED))
    assert out.phase is Phase.WAIT_NODES and out.state_request == StateRequest.DISABLE and not out.drive_commands
    sup.step(inputs(0.001, state=DriveState.DISABLED))
    out = sup.step(inputs(0.002, state=DriveState.DISABLED))
    assert sorted(out.drive_commands) == [("DD_J4", Command.ENABLE), ("LA_A", Command.ENABLE)]
    out = sup.step(inputs(0.003, state=DriveState.DISABLED))
    assert sorted(out.drive_commands) == [("DD_J5", Command.ENABLE), ("LA_B", Command.ENABLE)]


def test_latched_drives_are_reset_before_enable():
    sup = Supervisor(DRIVE_BUSES)
    sup.step(inputs(0.0, state=DriveState.TIMEOUT))
    out = sup.step(inputs(0.001, state=DriveState.TIMEOUT))
    assert ("LA_A", Command.RESET_FAULT) in out.drive_commands


def test_operator_modes_follow_the_joystick():
    sup = Supervisor(DRIVE_BUSES)
    t = run_to_running(sup)
    assert sup.step(inputs(t + 0.001, mode=ModeRequest.POSITION)).mode is ControlMode.POSITION
    assert sup.step(inputs(t + 0.002)).mode is ControlMode.POSITION  # NONE keeps the mode
    out = sup.step(inputs(t + 0.003, mode=ModeRequest.INSERTION))
    assert out.mode is ControlMode.INSERTION and "mode position -> insertion" in out.events


def test_stale_feedback_holds_then_disables_then_recovers():
    sup = Supervisor(DRIVE_BUSES, hold_before_disable_s=0.5, recovery_s=0.1)
    t = run_to_running(sup)
    out = sup.step(inputs(t + 0.001, fresh=False))
    assert out.phase is Phase.SAFE_HOLD and out.state_request == StateRequest.HOLD and "stale_feedback" in out.faults
    out = sup.step(inputs(t + 0.6, fresh=False))
    assert out.phase is Phase.DISABLED and out.state_request == StateRequest.DISABLE
    out = sup.step(inputs(t + 0.601, fresh=False))
    assert [c for _, c in out.drive_commands] == [Command.DISABLE, Command.DISABLE]
    sup.step(inputs(t + 0.7, state=DriveState.DISABLED))
    out = sup.step(inputs(t + 0.85, state=DriveState.DISABLED))
    assert out.phase is Phase.ENABLING


def test_lost_heartbeat_is_a_fault():
    sup = Supervisor(DRIVE_BUSES)
    t = run_to_running(sup)
    out = sup.step(inputs(t + 0.001, alive=False))
    assert out.phase is Phase.SAFE_HOLD and "heartbeat" in out.faults


def test_estop_needs_release_and_an_operator_request():
    sup = Supervisor(DRIVE_BUSES, recovery_s=0.0)
    t = run_to_running(sup)
    assert sup.step(inputs(t + 0.001, estop=True)).phase is Phase.SAFE_HOLD
    for k in range(2, 10):
        assert sup.step(inputs(t + 0.1 * k, state=DriveState.DISABLED)).phase in (Phase.SAFE_HOLD, Phase.DISABLED)
    out = sup.step(inputs(t + 2.0, state=DriveState.DISABLED, mode=ModeRequest.POSITION))
    assert out.phase is Phase.ENABLING


def test_shutdown_never_recovers():
    sup = Supervisor(DRIVE_BUSES, hold_before_disable_s=0.1, recovery_s=0.0)
    t = run_to_running(sup)
    sup.force_safe_hold(t)
    assert sup.step(inputs(t + 0.001)).phase is Phase.SAFE_HOLD
    assert sup.step(inputs(t + 0.2)).phase is Phase.DISABLED
    assert sup.step(inputs(t + 5.0, state=DriveState.DISABLED, mode=ModeRequest.POSITION)).phase is Phase.DISABLED


def test_the_shutdown_hold_is_reported_once_by_the_next_step():
    sup = Supervisor(DRIVE_BUSES, hold_before_disable_s=0.1)
    t = run_to_running(sup)
    sup.force_safe_hold(t)
    sup.force_safe_hold(t + 0.001)  # asked again on every cycle of the stop: one transition
    out = sup.step(inputs(t + 0.001))
    assert out.phase is Phase.SAFE_HOLD and out.events == ("running -> safe_hold (shutdown)",)
    assert sup.step(inputs(t + 0.002)).events == ()
    assert sup.step(inputs(t + 0.2)).events == ("safe_hold -> disabled",)


def test_a_fault_that_keeps_returning_waits_longer_each_time():
    sup = Supervisor(DRIVE_BUSES, hold_before_disable_s=5.0, recovery_s=0.1)
    t = run_to_running(sup)

    def cycle_fault(t0):
        assert sup.step(inputs(t0, fresh=False)).phase is Phase.SAFE_HOLD
        t1 = t0 + 0.001
        while sup.step(inputs(t1, state=DriveState.DISABLED)).phase is not Phase.ENABLING:
            t1 += 0.001
        sup.step(inputs(t1 + 0.001))  # drives enabled again: running
        return t1 - t0

    waits = [cycle_fault(t + 1.0), cycle_fault(t + 2.0), cycle_fault(t + 3.0)]
    assert waits[0] == pytest.approx(0.1, abs=0.003)
    assert waits[1] == pytest.approx(0.2, abs=0.003) and waits[2] == pytest.approx(0.4, abs=0.003)


def test_stale_sensor_and_id_collision_are_faults():
    for extra in ({"sensors_fresh": {"IMU_ACCEL": False}}, {"id_collision": True}):
        sup = Supervisor(DRIVE_BUSES)
        t = run_to_running(sup)
        base = inputs(t + 0.001)
        out = sup.step(SupervisorInputs(**{**base.__dict__, **extra}))
        assert out.phase is Phase.SAFE_HOLD and out.faults & {"stale_sensor", "id_collision"}


def test_a_start_up_that_does_not_finish_says_what_it_waits_for_and_keeps_waiting():
    sup = Supervisor(DRIVE_BUSES, startup_timeout_s=2.0)
    quiet = {"LA_A": True, "IMU": False}
    out = None
    warnings = []
    for k in range(0, 4501):
        t = k * 0.001
        out = sup.step(SupervisorInputs(now=t, nodes_alive=quiet, drive_states={d: DriveState.DISABLED for d in DRIVES},
                                        feedback_fresh={d: d != "DD_J5" for d in DRIVES}, estop=False))
        warnings += [(t, w) for w in out.warnings]
    assert out.phase is Phase.WAIT_NODES
    assert [t for t, _ in warnings] == [pytest.approx(2.0), pytest.approx(4.0)]
    assert warnings[0][1] == "start-up (wait_nodes) not finished after 2.0 s, waiting for IMU, DD_J5 feedback"


def test_enabling_that_does_not_finish_names_the_drives_not_enabled():
    sup = Supervisor(DRIVE_BUSES, startup_timeout_s=1.0)
    states = {d: DriveState.ENABLED for d in DRIVES} | {"LA_J3": DriveState.FAULT}
    seen = []
    for k in range(1200):
        out = sup.step(inputs(k * 0.001, states=states))
        seen += out.warnings
    assert sup.phase is Phase.ENABLING
    assert seen == ["start-up (enabling) not finished after 1.0 s, waiting for LA_J3 enabled"]
