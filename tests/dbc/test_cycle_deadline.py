"""The gateway's compute deadline from the DBC: the latest moment after SYNC at which the
setpoints still reach the drives before the next SYNC (CAN response-time analysis)."""

import dataclasses

import pytest

from heavylift.dbc import load_protocol
from heavylift.dbc.cycle_deadline import bus_deadlines, compute_deadline_s, format_deadlines
from heavylift.dbc.frame_time import frame_seconds


def fd(length):  # the DBC's frames: CAN FD with bit-rate switching, 1 / 5 Mbit/s
    return frame_seconds(length, bitrate=1e6, data_bitrate=5e6, fd=True, brs=True)


def test_the_deadline_at_one_kilohertz_from_the_frames_on_the_drive_buses():
    buses = {b.bus: b for b in bus_deadlines(load_protocol(), 1000.0)}
    assert set(buses) == {"base", "end"}  # the tool bus carries no setpoints
    # the actuators' 12-byte setpoints (force and stroke velocity reference) on base, the
    # direct drives' 8-byte ones on end
    setpoint_length = {"base": 12, "end": 8}
    for b in buses.values():
        n = setpoint_length[b.bus]
        assert b.sync_s == pytest.approx(fd(4))
        assert b.setpoints_s == pytest.approx(3 * fd(n))
        assert b.blocking_s == pytest.approx(fd(16))  # a 16-byte feedback frame already on the wire
        assert b.interference_s == 0.0  # nothing periodic outranks SP_* but SYNC, sent once a cycle
        assert b.event_s == pytest.approx(fd(5))  # the emergency stop, ID 0
        assert b.deadline_s == pytest.approx(1e-3 - fd(4) - fd(16) - 3 * fd(n) - fd(5))
    assert compute_deadline_s(load_protocol(), 1000.0) == pytest.approx(634.4e-6, abs=0.1e-6)  # base's


def test_the_deadline_shrinks_with_the_period_and_vanishes_when_the_bus_time_fills_it():
    proto = load_protocol()
    at_1k, at_2k = compute_deadline_s(proto, 1000.0), compute_deadline_s(proto, 2000.0)
    assert at_1k - at_2k == pytest.approx(0.5e-3)  # the bus terms do not depend on the rate
    assert compute_deadline_s(proto, 3000.0) < 0  # 333 us cannot carry SYNC and the setpoints' worst case


def test_a_higher_priority_periodic_frame_of_another_node_delays_the_setpoints():
    proto = load_protocol()
    fb = proto.by_name("FB_LA_A")
    base = next(b for b in bus_deadlines(proto, 1000.0) if b.bus == "base")
    try:
        object.__setattr__(fb, "frame_id", 0x100)  # the feedback outranking the setpoints
        moved = next(b for b in bus_deadlines(proto, 1000.0) if b.bus == "base")
    finally:
        object.__setattr__(fb, "frame_id", 0x191)
    assert moved.interference_s == pytest.approx(fd(16))
    assert moved.deadline_s == pytest.approx(base.deadline_s - fd(16))
    assert dataclasses.replace(base, period_s=2e-3).deadline_s == pytest.approx(base.deadline_s + 1e-3)


def test_errors_name_the_problem():
    with pytest.raises(ValueError, match="control rate must be positive, got 0"):
        bus_deadlines(load_protocol(), 0.0)
    with pytest.raises(ValueError, match="NOBODY sends no Sync-triggered frames; buses are"):
        compute_deadline_s(load_protocol(), 1000.0, sender="NOBODY")


def test_the_table_shows_each_term():
    text = format_deadlines(bus_deadlines(load_protocol(), 1000.0))
    assert "base  1000 - SYNC 48.6 - (blocking 72.6 + setpoints 193.8 + higher priority 0.0 + event 50.6) = 634.4 us" in text
    assert "end   1000 - SYNC 48.6 - (blocking 72.6 + setpoints 169.8 + higher priority 0.0 + event 50.6) = 658.4 us" in text


def test_busload_prints_the_deadline_and_fails_a_rate_that_leaves_no_time(capsys):
    from heavylift.gateway.cli import main

    assert main(["busload"]) == 0
    assert "= 634.4 us" in capsys.readouterr().out
    assert main(["busload", "--rate", "3000"]) == 1
    assert "-8.3 us: NO TIME LEFT to compute" in capsys.readouterr().out
