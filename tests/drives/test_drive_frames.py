"""Frames a drive produces, cross-checked with cantools on the DBC directly."""
from pathlib import Path

import cantools
import pytest

from drive_test_bus import DD_SENSORS, LA_SENSORS, SYNC_PERIOD, Sender, enabled_drive, feed, make_la
from heavylift.dbc.enums import Command, DriveState, NodeState
from heavylift.drives.io import LinearActuatorSensors

DB = cantools.database.load_file(str(Path(__file__).parents[2] / "dbc" / "heavylift.dbc"))


def crc16_ccitt_false(data: bytes) -> int:
    """Bitwise reference, independent of the codec's binascii.crc_hqx."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


@pytest.mark.parametrize("kind", ["LA", "DD"])
def test_feedback_decodes_per_dbc_with_valid_e2e(kind):
    drive, tx, now = enabled_drive(kind, setpoint=60_000.0 if kind == "LA" else 3_000.0)
    sensors = LA_SENSORS if kind == "LA" else DD_SENSORS
    counters = []
    for _ in range(3):
        now += SYNC_PERIOD
        feed(drive, now - 0.0006, tx.sp(60_000.0 if kind == "LA" else 3_000.0))
        (frame_id, data), = feed(drive, now, tx.sync(), sensors)
        effort_at_sync = drive.measured_effort()
        drive.control_step(now, sensors)
        msg = DB.get_message_by_frame_id(frame_id)
        assert msg.name == f"FB_{drive.name}"
        values = msg.decode(data, decode_choices=False)
        assert values["Position"] == pytest.approx(sensors.position, abs=1e-6)
        assert values["DriveState"] == DriveState.ENABLED
        id_le = frame_id.to_bytes(2, "little")
        assert values["CRC"] == crc16_ccitt_false(id_le + data[: len(data) - 2])
        counters.append(values["Counter"])
    assert counters == [(counters[0] + k) & 0xFF for k in range(3)]
    if kind == "LA":
        assert values["LoadCellForce"] == pytest.approx(LA_SENSORS.load_cell_force, abs=0.01)
    else:
        assert values["MotorTorque"] == pytest.approx(effort_at_sync, abs=1e-3)
        assert values["MotorTorque"] > 0.94 * 3_000.0  # three 1 ms current-loop time constants in


def test_golden_feedback_frame():
    drive, tx = make_la(), Sender("LA_A")
    sensors = LinearActuatorSensors(position=0.123456, velocity=-0.5, load_cell_force=-12345.67)
    drive.control_step(0.0, sensors)
    feed(drive, 0.0, tx.cmd(Command.ENABLE))
    (frame_id, data), = feed(drive, 0.001, tx.sync(), sensors)  # no setpoint in this cycle yet
    assert frame_id == 0x191
    # Position 123456 (i32 LE), Velocity -500000 (i24), LoadCellForce -1234567 (i32),
    # DriveState 1 (ENABLED), fault bits 0, Counter 0, CRC-16/CCITT-FALSE (LE)
    assert data.hex() == GOLDEN
    body = ((123456).to_bytes(4, "little", signed=True) + (-500000).to_bytes(3, "little", signed=True)
            + (-1234567).to_bytes(4, "little", signed=True) + bytes([1, 0, 0]))
    assert data[:14] == body
    assert int.from_bytes(data[14:], "little") == crc16_ccitt_false((0x191).to_bytes(2, "little") + body)
    assert DB.decode_message(frame_id, data)["LoadCellForce"] == pytest.approx(-12345.67)


GOLDEN = "40e20100e05ef87929edff0100003b10"


def test_heartbeat_bootup_then_every_100ms_with_node_state():
    drive, tx = make_la(), Sender("LA_A")
    (frame_id, data), = drive.start(0.0)
    hb = DB.get_message_by_frame_id(frame_id)
    assert hb.name == "HB_LA_A"
    assert hb.decode(data, decode_choices=False) == {"NodeState": NodeState.BOOTUP, "HeartbeatCounter": 0}
    assert drive.poll(0.05) == []
    (_, data), = drive.poll(0.1)
    assert hb.decode(data, decode_choices=False) == {"NodeState": NodeState.PRE_OPERATIONAL, "HeartbeatCounter": 1}
    feed(drive, 0.15, tx.cmd(Command.ENABLE))
    assert drive.poll(0.199) == []
    (_, data), = drive.poll(0.2)
    assert hb.decode(data, decode_choices=False)["NodeState"] == NodeState.OPERATIONAL
    feed(drive, 0.25, tx.estop(True))
    (_, data), = drive.poll(0.3)
    assert hb.decode(data, decode_choices=False) == {"NodeState": NodeState.STOPPED, "HeartbeatCounter": 3}
