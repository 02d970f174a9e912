"""Whole drive node: watchdog, E2E rejection, ESTOP, setpoint timing, safe actions."""
import pytest

from drive_test_bus import (DD_SENSORS, LA_SENSORS, SYNC_PERIOD, PROTOCOL, Sender, enabled_drive, feed, make_dd,
                            make_la)
from heavylift.dbc.enums import Command, DriveState, StateRequest
from heavylift.drives.diagnostics import RejectReason
from heavylift.drives.io import LinearActuatorSensors
from heavylift.drives.safe_action import SafeAction
from heavylift.drives.state_machine import Event
from heavylift.drives.watchdog import WatchdogConfig


def fb_values(frames):
    (frame_id, data), = frames
    return PROTOCOL.decode_frame(frame_id, data).values


@pytest.mark.parametrize("cycles", [1, 5, 8])
def test_watchdog_trips_after_exactly_n_missed_cycles_and_latches(cycles):
    drive, tx, now = enabled_drive(watchdog=WatchdogConfig(cycles=cycles))
    assert drive.state is DriveState.ENABLED
    for missed in range(1, cycles + 1):
        now += SYNC_PERIOD
        fb = fb_values(feed(drive, now, tx.sync(), LA_SENSORS))
        drive.control_step(now, LA_SENSORS)
        if missed < cycles:
            assert drive.state is DriveState.ENABLED, f"tripped after {missed} of {cycles}"
            assert fb["FaultWatchdog"] == 0
    assert drive.state is DriveState.TIMEOUT and fb["FaultWatchdog"] == 1
    assert fb["DriveState"] == DriveState.TIMEOUT
    assert drive.diagnostics.watchdog_trips == 1
    assert drive.command.brake_engaged and drive.command.motor_torque == 0.0
    # latched: valid setpoints again do not bring it back, nor does ENABLE
    for _ in range(3):
        feed(drive, now + 0.0002, tx.sp(60_000.0))
        now += SYNC_PERIOD
        feed(drive, now, tx.sync())
    feed(drive, now, tx.cmd(Command.ENABLE))
    assert drive.state is DriveState.TIMEOUT
    assert drive.diagnostics.refused[Event.CMD_ENABLE] == 1
    feed(drive, now, tx.cmd(Command.RESET_FAULT))
    assert drive.state is DriveState.DISABLED
    assert fb_values(feed(drive, now + SYNC_PERIOD, tx.sync()))["FaultWatchdog"] == 0


def test_watchdog_fed_every_cycle_does_not_trip():
    drive, tx, now = enabled_drive()
    for _ in range(50):
        feed(drive, now + 0.0004, tx.sp(60_000.0))
        now += SYNC_PERIOD
        feed(drive, now, tx.sync())
        drive.control_step(now, LA_SENSORS)
    assert drive.state is DriveState.ENABLED and drive.diagnostics.watchdog_trips == 0


def test_watchdog_backstop_when_sync_stops():
    drive, tx, now = enabled_drive(watchdog=WatchdogConfig(cycles=5))
    last_setpoint = 0.0003  # enabled_drive's setpoint arrival; backstop = 2 x 5 x 1 ms
    t = now
    while t + 0.0005 < last_setpoint + 0.0099:
        t += 0.0005
        drive.control_step(t, LA_SENSORS)
        assert drive.state is DriveState.ENABLED
    drive.control_step(last_setpoint + 0.0101, LA_SENSORS)
    assert drive.state is DriveState.TIMEOUT


def _corrupt_crc(frame):
    frame_id, data = frame
    return frame_id, data[:-1] + bytes([data[-1] ^ 0x01])


def _flip_payload_bit(frame):
    frame_id, data = frame
    return frame_id, bytes([data[0] ^ 0x80]) + data[1:]


@pytest.mark.parametrize("spoil,reason", [
    (_corrupt_crc, RejectReason.CRC),
    (_flip_payload_bit, RejectReason.CRC),
    (lambda f: (f[0], f[1][:-1]), RejectReason.WRONG_LENGTH),
])
def test_corrupted_setpoint_rejected_counted_not_applied(spoil, reason):
    drive, tx, now = enabled_drive(setpoint=60_000.0)
    feed(drive, now + 0.0002, spoil(tx.sp(-90_000.0)))
    now += SYNC_PERIOD
    fb = fb_values(feed(drive, now, tx.sync(), LA_SENSORS))
    assert drive.setpoint == pytest.approx(60_000.0)
    assert drive.diagnostics.rejected[reason] == 1
    assert fb["FaultE2E"] == 1
    assert drive.watchdog.missed == 1  # a rejected frame does not feed the watchdog
    # the flag reports this interval only
    feed(drive, now + 0.0002, tx.sp(70_000.0))
    now += SYNC_PERIOD
    fb = fb_values(feed(drive, now, tx.sync(), LA_SENSORS))
    assert fb["FaultE2E"] == 0 and drive.setpoint == pytest.approx(70_000.0)


def test_repeated_counter_is_stale_and_rejected():
    drive, tx, now = enabled_drive(setpoint=60_000.0)
    frame = tx.sp(65_000.0)
    feed(drive, now + 0.0001, frame)
    feed(drive, now + 0.0002, frame)  # replay of the same frame
    now += SYNC_PERIOD
    feed(drive, now, tx.sync())
    assert drive.diagnostics.rejected[RejectReason.REPEATED] == 1
    assert drive.setpoint == pytest.approx(65_000.0)
    # replaying an older, valid-CRC frame later is rejected too (stale)
    feed(drive, now + 0.0002, frame)
    now += SYNC_PERIOD
    feed(drive, now, tx.sync())
    assert drive.diagnostics.rejected[RejectReason.REPEATED] == 2
    assert drive.watchdog.missed == 1


def test_wrong_sequence_rejected_not_applied():
    drive, tx, now = enabled_drive(setpoint=60_000.0)
    tx.counters["SP_LA_A"] = (tx.counters["SP_LA_A"] + 10) & 0xFF  # jump far ahead
    feed(drive, now + 0.0002, tx.sp(-10_000.0))
    now += SYNC_PERIOD
    feed(drive, now, tx.sync())
    assert drive.diagnostics.rejected[RejectReason.WRONG_SEQUENCE] == 1
    assert drive.setpoint == pytest.approx(60_000.0)


def test_one_lost_setpoint_is_still_fresh():
    drive, tx, now = enabled_drive(setpoint=60_000.0)
    tx.sp(1.0)  # lost on the bus
    feed(drive, now + 0.0002, tx.sp(61_000.0))
    now += SYNC_PERIOD
    feed(drive, now, tx.sync())
    assert drive.setpoint == pytest.approx(61_000.0) and drive.diagnostics.rejected_total == 0


def test_unknown_and_foreign_ids():
    drive = make_la()
    feed(drive, 0.0, (0x7FF, b"\x00" * 8))
    feed(drive, 0.0, Sender("LA_B").sp(1000.0))  # addressed to another drive
    assert drive.diagnostics.rejected[RejectReason.UNKNOWN_ID] == 1
    assert drive.diagnostics.ignored == 1


def test_setpoint_applied_at_sync_not_on_arrival():
    drive, tx, now = enabled_drive(setpoint=60_000.0)
    feed(drive, now + 0.0002, tx.sp(80_000.0))
    assert drive.setpoint == pytest.approx(60_000.0) and drive.pending_setpoint == pytest.approx(80_000.0)
    feed(drive, now + SYNC_PERIOD, tx.sync())
    assert drive.setpoint == pytest.approx(80_000.0)


def test_the_stroke_velocity_reference_is_applied_with_its_setpoint():
    drive, tx, now = enabled_drive(setpoint=60_000.0)
    feed(drive, now + 0.0002, tx.sp(80_000.0, reference=-0.0125))
    assert drive.reference == 0.0 and drive.pending_reference == pytest.approx(-0.0125)
    feed(drive, now + SYNC_PERIOD, tx.sync())
    assert drive.setpoint == pytest.approx(80_000.0) and drive.reference == pytest.approx(-0.0125)


def test_enable_keeps_brake_until_first_setpoint_then_releases_bumplessly():
    drive, tx = make_la(), Sender("LA_A")
    drive.control_step(0.0, LA_SENSORS)
    feed(drive, 0.0001, tx.cmd(Command.ENABLE))
    assert drive.state is DriveState.ENABLED
    assert drive.control_step(0.0005, LA_SENSORS).brake_engaged
    feed(drive, 0.0006, tx.sp(50_000.0))
    feed(drive, 0.001, tx.sync())
    cmd = drive.control_step(0.0015, LA_SENSORS)
    assert not cmd.brake_engaged
    # brake was carrying 50 kN: the motor starts at the torque that holds it
    holding = 50_000.0 * 0.02 / (2 * 3.141592653589793 * 5.0)
    assert cmd.motor_torque == pytest.approx(holding, rel=0.02)


def test_state_request_lowers_but_never_enables():
    drive, tx = make_la(), Sender("LA_A")
    feed(drive, 0.0, tx.sp(1000.0, StateRequest.OPERATE))
    assert drive.state is DriveState.DISABLED
    feed(drive, 0.0, tx.cmd(Command.ENABLE))
    feed(drive, 0.0002, tx.sp(1000.0, StateRequest.HOLD))
    assert drive.state is DriveState.HOLD
    assert drive.control_step(0.0005, LA_SENSORS).brake_engaged
    feed(drive, 0.0007, tx.sp(1000.0, StateRequest.OPERATE))
    assert drive.state is DriveState.ENABLED
    feed(drive, 0.0009, tx.sp(1000.0, StateRequest.DISABLE))
    assert drive.state is DriveState.DISABLED
    feed(drive, 0.0011, tx.sp(1000.0, StateRequest.OPERATE))
    assert drive.state is DriveState.DISABLED
    assert [(t.source, t.target) for t in drive.diagnostics.transitions] == [
        (DriveState.DISABLED, DriveState.ENABLED), (DriveState.ENABLED, DriveState.HOLD),
        (DriveState.HOLD, DriveState.ENABLED), (DriveState.ENABLED, DriveState.DISABLED)]
    assert drive.diagnostics.transitions[1].time == pytest.approx(0.0002)


@pytest.mark.parametrize("kind", ["LA", "DD"])
def test_estop_latches_fault_and_brakes(kind):
    drive, tx, now = enabled_drive(kind, setpoint=60_000.0 if kind == "LA" else 5_000.0)
    sensors = LA_SENSORS if kind == "LA" else DD_SENSORS
    feed(drive, now + 0.0001, tx.estop(True))
    assert drive.state is DriveState.FAULT
    cmd = drive.control_step(now + 0.0005, sensors)
    assert cmd.brake_engaged
    if kind == "LA":
        assert cmd.motor_torque == 0.0
    fb = fb_values(feed(drive, now + SYNC_PERIOD, tx.sync(), sensors))
    assert fb["FaultEStop"] == 1 and fb["DriveState"] == DriveState.FAULT
    feed(drive, now + 0.0012, tx.cmd(Command.RESET_FAULT))  # refused: stop still active
    assert drive.state is DriveState.FAULT
    feed(drive, now + 0.0013, tx.estop(False))  # released: still latched
    assert drive.state is DriveState.FAULT
    feed(drive, now + 0.0014, tx.cmd(Command.ENABLE))
    assert drive.state is DriveState.FAULT
    feed(drive, now + 0.0015, tx.cmd(Command.RESET_FAULT))
    assert drive.state is DriveState.DISABLED
    fb = fb_values(feed(drive, now + 2 * SYNC_PERIOD, tx.sync(), sensors))
    assert fb["FaultEStop"] == 0
    assert drive.diagnostics.refused[Event.CMD_RESET] == 1 and drive.diagnostics.refused[Event.CMD_ENABLE] == 1


def test_estop_active_with_stale_counter_still_stops_but_stale_release_does_not_release():
    drive, tx, now = enabled_drive()
    active = tx.estop(True)
    feed(drive, now, active)
    feed(drive, now, tx.cmd(Command.RESET_FAULT))
    assert drive.state is DriveState.FAULT  # still active
    release = tx.estop(False)
    feed(drive, now, release)
    feed(drive, now, release)  # replayed RELEASE: rejected as repeated
    feed(drive, now, active)  # replayed old ACTIVE: counted, but still a stop
    assert drive.machine.estop_active
    assert drive.diagnostics.rejected[RejectReason.REPEATED] == 1
    assert drive.diagnostics.rejected[RejectReason.WRONG_SEQUENCE] == 1


def test_estop_with_bad_crc_is_ignored_and_counted():
    drive, tx, now = enabled_drive()
    feed(drive, now, _corrupt_crc(tx.estop(True)))
    assert drive.state is DriveState.ENABLED and drive.diagnostics.rejected[RejectReason.CRC] == 1


def test_sensor_fault_latches():
    drive, tx, now = enabled_drive()
    drive.control_step(now + 0.0005, LinearActuatorSensors(0.1, 0.0, float("nan")))
    assert drive.state is DriveState.FAULT and drive.machine.sensor_latched
    fb = fb_values(feed(drive, now + SYNC_PERIOD, tx.sync()))
    assert fb["FaultSensor"] == 1 and fb["LoadCellForce"] == 0.0


def test_hold_position_safe_action_holds_the_stroke():
    drive, tx, now = enabled_drive(safe_action=SafeAction.HOLD_POSITION)
    feed(drive, now + 0.0001, tx.sp(60_000.0, StateRequest.HOLD))
    at = LinearActuatorSensors(position=0.1, velocity=0.0, load_cell_force=50_000.0, stroke=0.300, stroke_velocity=0.0)
    first = drive.control_step(now + 0.0005, at)
    assert not first.brake_engaged
    torque_per_n = 0.02 / (2 * 3.141592653589793 * 5.0)
    assert first.motor_torque == pytest.approx(50_000.0 * torque_per_n)  # bias: what it carried
    sagged = drive.control_step(now + 0.001, LinearActuatorSensors(0.1, 0.0, 50_000.0, stroke=0.299, stroke_velocity=0.0))
    assert sagged.motor_torque > first.motor_torque  # pushes back up
    stiffness = drive._hold.config.stiffness
    assert sagged.motor_torque == pytest.approx((50_000.0 + stiffness * 0.001) * torque_per_n)


def test_dd_hold_position_without_brake():
    drive, tx, now = enabled_drive("DD", setpoint=2_000.0, safe_action=SafeAction.HOLD_POSITION)
    for k in range(20):
        drive.control_step(now + 0.0005 * (k + 1), DD_SENSORS)
    feed(drive, now + 0.011, tx.cmd(Command.DISABLE))
    from heavylift.drives.io import DirectDriveSensors
    cmd = drive.control_step(now + 0.0115, DirectDriveSensors(0.2, 0.0))
    assert not cmd.brake_engaged and cmd.motor_torque == pytest.approx(2_000.0, rel=0.01)
    for k in range(20):
        cmd = drive.control_step(now + 0.012 + 0.0005 * k, DirectDriveSensors(0.21, 0.0))
    assert cmd.motor_torque < 2_000.0 - 0.5 * drive._hold.config.stiffness * 0.01
