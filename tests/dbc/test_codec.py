"""The generated codec against cantools, golden bytes, and its errors."""

import random

import pytest

from heavylift.dbc import DecodeStatus, EncodeError, load_protocol


@pytest.fixture(scope="module")
def proto():
    return load_protocol()


def crc16_ccitt_false(data: bytes) -> int:
    """Bitwise reference CRC (poly 0x1021, init 0xFFFF), independent of binascii."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def random_values(codec, rng):
    values = {}
    for s in codec.signals:
        if s.is_integer_valued:
            values[s.name] = rng.randint(int(s.minimum), int(s.maximum))
        else:
            raw = rng.randint(round((s.minimum - s.offset) / s.scale), round((s.maximum - s.offset) / s.scale))
            values[s.name] = raw * s.scale + s.offset
    return values


def test_reference_crc_check_value():
    assert crc16_ccitt_false(b"123456789") == 0x29B1


def test_every_message_encodes_like_cantools_on_random_values(proto):
    rng = random.Random(7)
    for codec in proto.messages:
        cantools_message = proto.db.get_message_by_name(codec.name)
        for _ in range(200):
            values = random_values(codec, rng)
            ours = codec.encode(values)
            assert ours == cantools_message.encode(values, strict=True), codec.name


def test_every_message_decodes_like_cantools_on_random_bytes(proto):
    rng = random.Random(11)
    for codec in proto.messages:
        cantools_message = proto.db.get_message_by_name(codec.name)
        for _ in range(200):
            data = bytes(rng.getrandbits(8) for _ in range(codec.length))
            ours = codec.decode(data)
            theirs = cantools_message.decode(data, decode_choices=False)
            assert ours == theirs, codec.name
            assert [type(v) for v in ours.values()] == [type(theirs[k]) for k in ours], codec.name


def test_round_trip_through_bytes(proto):
    rng = random.Random(3)
    for codec in proto.messages:
        for _ in range(50):
            data = codec.encode(random_values(codec, rng))
            assert codec.encode(codec.decode(data)) == data, codec.name


def test_golden_setpoint_frame(proto):
    # 1234.56 N -> raw 123456 = 0x0001E240; StateRequest OPERATE; -12.345 mm/s -> raw -12345
    # (24 bits, two's complement); byte 8 padding; counter 5; CRC over the ID and bytes 0..9
    body = (123456).to_bytes(4, "little", signed=True) + bytes([1]) + (-12345).to_bytes(3, "little", signed=True)
    body += bytes([0, 5])
    crc = crc16_ccitt_false((0x111).to_bytes(2, "little") + body)
    expected = body + crc.to_bytes(2, "little")
    assert expected.hex() == "40e2010001c7cfff0005ec35"
    values = {"ForceSetpoint": 1234.56, "StateRequest": 1, "StrokeVelocityRef": -0.012345}
    assert proto.by_name("SP_LA_A").encode_e2e(values, 5) == expected
    assert proto.by_name("SP_LA_A").decode(expected)["StrokeVelocityRef"] == pytest.approx(-0.012345)


def test_golden_torque_setpoint_frame(proto):
    # the direct drives' setpoint has no motion reference: 8 bytes. -350.125 N m -> raw -350125
    body = (-350125).to_bytes(4, "little", signed=True) + bytes([1, 7])
    crc = crc16_ccitt_false((0x116).to_bytes(2, "little") + body)
    expected = body + crc.to_bytes(2, "little")
    assert proto.by_name("SP_DD_J6").encode_e2e({"TorqueSetpoint": -350.125, "StateRequest": 1}, 7) == expected


def test_golden_feedback_frame_with_24_bit_velocity_and_fault_bits(proto):
    codec = proto.by_name("FB_DD_J6")
    values = {s.name: 0 for s in codec.signals if s.name not in ("Counter", "CRC")}
    values.update(Position=-1.5, Velocity=0.25, MotorTorque=-350.125, DriveState=1, FaultE2E=1, FaultEStop=1)
    body = ((-1500000).to_bytes(4, "little", signed=True) + (250000).to_bytes(3, "little", signed=True)
            + (-350125).to_bytes(4, "little", signed=True) + bytes([1, 0b0010_0010, 255]))
    crc = crc16_ccitt_false((0x196).to_bytes(2, "little") + body)
    assert codec.encode_e2e(values, 255) == body + crc.to_bytes(2, "little")
    assert (body + crc.to_bytes(2, "little")).hex() == "a01ce9ff90d00353a8faff0122ff71eb"


def test_golden_sync_and_ft_frames(proto):
    assert proto.by_name("SYNC").encode({"SyncCycle": 0x01020304}) == bytes.fromhex("04030201")
    ft = proto.by_name("FT_WRENCH")
    values = {s.name: 0 for s in ft.signals if s.name not in ("Counter", "CRC")}
    values.update(ForceZ=-13243.5, TorqueX=12.34)
    data = ft.encode_e2e(values, 0)
    assert data.hex() == "00000000000061e5f5d20400000000000000000000008412"
    assert ft.decode(data)["ForceZ"] == pytest.approx(-13243.5)


def test_out_of_range_names_message_signal_and_range(proto):
    codec = proto.by_name("SP_DD_J4")
    with pytest.raises(EncodeError) as err:
        codec.encode_e2e({"TorqueSetpoint": 60000.0, "StateRequest": 1}, 0)
    text = str(err.value)
    assert "SP_DD_J4.TorqueSetpoint" in text and "[-50000, 50000]" in text and "Nm" in text


def test_missing_and_unknown_signals_are_named(proto):
    codec = proto.by_name("SP_LA_B")
    with pytest.raises(EncodeError, match=r"SP_LA_B\.StateRequest: missing"):
        codec.encode_e2e({"ForceSetpoint": 1.0}, 0)
    with pytest.raises(EncodeError, match=r"unknown signal\(s\) \['Torque'\]"):
        codec.encode_e2e({"ForceSetpoint": 1.0, "StateRequest": 0, "StrokeVelocityRef": 0.0, "Torque": 2}, 0)


def test_decode_frame_never_raises_and_says_why(proto):
    good = proto.by_name("SP_LA_A").encode_e2e({"ForceSetpoint": 10.0, "StateRequest": 1, "StrokeVelocityRef": 0.0}, 1)
    assert proto.decode_frame(0x111, good).ok
    assert proto.decode_frame(0x5FF, good).status is DecodeStatus.UNKNOWN_ID
    short = proto.decode_frame(0x111, good[:-1])
    assert short.status is DecodeStatus.WRONG_LENGTH and "12 bytes, got 11" in short.error
    corrupted = bytearray(good)
    corrupted[0] ^= 0x01
    assert proto.decode_frame(0x111, bytes(corrupted)).status is DecodeStatus.CRC_ERROR
    assert proto.decode_frame(0x111, good, is_fd=False).status is DecodeStatus.WRONG_FORMAT
    assert proto.decode_frame(0x111, good, extended=True).status is DecodeStatus.UNKNOWN_ID


def test_unknown_message_name_lists_the_valid_ones(proto):
    with pytest.raises(KeyError, match="SP_LA_A"):
        proto.by_name("SP_LA_Z")


def test_every_signal_has_a_unit_and_every_message_a_bus(proto):
    for codec in proto.messages:
        assert codec.buses, codec.name
        assert codec.is_fd and codec.brs, codec.name
        for s in codec.signals:
            assert s.unit, f"{codec.name}.{s.name} has no unit"


def test_id_scheme_is_function_and_node(proto):
    for codec in proto.messages:
        sender = codec.senders[0]
        if codec.name.startswith(("SP_", "DRIVE_CMD_")):
            node = codec.name.removeprefix("SP_").removeprefix("DRIVE_CMD_")
            assert codec.frame_id & 0x7F == proto.nodes[node], codec.name
        elif codec.name.startswith(("FB_", "HB_")):
            assert codec.frame_id & 0x7F == proto.nodes[sender], codec.name
    assert proto.by_name("ESTOP").frame_id < proto.by_name("SYNC").frame_id < min(
        c.frame_id for c in proto.messages if c.name not in ("ESTOP", "SYNC"))


def test_ranges_fit_the_machine(proto):
    # forces of order 1e5 N, torques of order 1e4 N*m, positions to micro-units
    assert proto.by_name("SP_LA_A").signal("ForceSetpoint").maximum >= 2e5
    assert proto.by_name("SP_DD_J4").signal("TorqueSetpoint").maximum >= 2e4
    assert proto.by_name("FB_LA_J3").signal("Position").scale == pytest.approx(1e-6)
    assert proto.by_name("FT_WRENCH").signal("ForceZ").maximum > 1350 * 9.81 * 5
