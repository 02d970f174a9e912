"""The gateway's input filter and its pure frame builders, checked on bytes."""

import pytest

from heavylift.dbc import load_protocol
from heavylift.dbc.machine import load_machine
from heavylift.gateway.frames import FrameBuilder
from heavylift.gateway.inputs import InputStore


@pytest.fixture(scope="module")
def proto():
    return load_protocol()


def feedback(proto, counter, position=0.5, name="FB_DD_J5"):
    codec = proto.by_name(name)
    values = {s.name: 0 for s in codec.signals if s.name not in ("Counter", "CRC")}
    values["Position"] = position
    return codec.frame_id, codec.encode_e2e(values, counter)


def test_valid_frames_are_stored_with_their_cycle(proto):
    store = InputStore(proto)
    fid, data = feedback(proto, 7)
    assert store.accept("end", fid, data, cycle=3, timestamp=1.0) == "FB_DD_J5"
    assert store.get("FB_DD_J5").values["Position"] == 0.5 and store.age_cycles("FB_DD_J5", 5) == 2


def test_bad_frames_are_counted_by_reason_and_dropped(proto):
    store = InputStore(proto)
    fid, data = feedback(proto, 1)
    store.accept("end", fid, data, cycle=0, timestamp=0)
    assert store.accept("end", fid, data, cycle=1, timestamp=0) is None  # same counter again
    corrupted = bytearray(feedback(proto, 2)[1])
    corrupted[3] ^= 0x40
    assert store.accept("end", fid, bytes(corrupted), cycle=1, timestamp=0) is None
    assert store.accept("end", 0x5AB, b"\x00" * 8, cycle=1, timestamp=0) is None
    assert store.accept("end", fid, data[:8], cycle=1, timestamp=0) is None
    assert store.accept("base", *feedback(proto, 2), cycle=1, timestamp=0) is None  # J5 lives on 'end'
    assert store.accept("end", fid, b"", cycle=1, timestamp=0, error_frame=True) is None
    assert store.dropped == {"repeated": 1, "crc_error": 1, "unknown_id": 1, "wrong_length": 1,
                             "wrong_bus": 1, "error_frame": 1}
    assert store.get("FB_DD_J5").cycle == 0


def test_a_node_sending_with_the_gateways_ids_is_detected_not_obeyed(proto):
    store = InputStore(proto)
    codec = proto.by_name("SP_LA_A")
    assert store.accept("base", codec.frame_id, codec.encode_e2e({"ForceSetpoint": 5.0, "StateRequest": 1, "StrokeVelocityRef": 0.0}, 0),
                        cycle=0, timestamp=0) is None
    assert store.collisions == {"SP_LA_A": 1} and store.get("SP_LA_A") is None


def test_setpoints_are_clamped_counted_and_carry_fresh_counters(proto):
    builder = FrameBuilder(proto, load_machine(), force_limit_n=100_000.0, torque_limit_nm=20_000.0)
    frames = builder.setpoints({"LA_A": 150_000.0, "DD_J6": -1.0, "LA_B": float("nan")}, 1)
    by_id = {m.arbitration_id: (bus, m) for bus, m in frames}
    bus, msg = by_id[0x111]
    assert bus == "base" and msg.is_fd and msg.bitrate_switch
    decoded = proto.decode_frame(0x111, bytes(msg.data))
    assert decoded.ok and decoded.values["ForceSetpoint"] == 100_000.0 and decoded.values["StateRequest"] == 1
    assert proto.decode_frame(0x112, bytes(by_id[0x112][1].data)).values["ForceSetpoint"] == 0.0
    assert by_id[0x116][0] == "end"
    assert builder.clamped == {"LA_A": 1, "LA_B": 1}
    again = {m.arbitration_id: m for _, m in builder.setpoints({"LA_A": 1.0}, 1)}
    assert proto.by_name("SP_LA_A").counter_of(bytes(again[0x111].data)) == 1


def test_actuator_setpoints_carry_their_stroke_velocity_reference_clamped_and_counted(proto):
    builder = FrameBuilder(proto, load_machine(), force_limit_n=100_000.0, torque_limit_nm=20_000.0)
    values = [1000.0, 2000.0, 3000.0, 10.0, 20.0, 30.0]
    frames = builder.setpoint_frames(values, 1, [0.0125, -9.0, float("nan")])
    by_id = {m.arbitration_id: bytes(m.data) for _, m in frames}
    refs = [proto.decode_frame(fid, by_id[fid]).values["StrokeVelocityRef"] for fid in (0x111, 0x112, 0x113)]
    assert refs == [pytest.approx(0.0125), pytest.approx(-8.388608), 0.0]  # the DBC's range; NaN: no direction
    assert builder.clamped == {"LA_B.StrokeVelocityRef": 1, "LA_J3.StrokeVelocityRef": 1}
    assert len(by_id[0x111]) == 12 and len(by_id[0x116]) == 8  # the direct drives' setpoints carry none
    # the mapping form builds the same bytes (its own counters, both at 0 here)
    twin = FrameBuilder(proto, load_machine(), force_limit_n=100_000.0, torque_limit_nm=20_000.0)
    mapped = twin.setpoints({"LA_A": 1000.0}, 1, {"LA_A": 0.0125})
    assert bytes(mapped[0][1].data) == by_id[0x111]


def test_status_and_heartbeat_go_on_every_bus_with_own_counters(proto):
    builder = FrameBuilder(proto, load_machine(), force_limit_n=1e5, torque_limit_nm=1e4)
    frames = builder.heartbeats(5)
    assert sorted(bus for bus, _ in frames) == ["base", "end", "tool"]
    assert all(bytes(m.data) == bytes([5, 0]) for _, m in frames)
    values = {s.name: 0 for s in proto.by_name("CTRL_STATUS").signals if s.name not in ("Counter", "CRC")}
    first, second = builder.status(values), builder.status(values)
    codec = proto.by_name("CTRL_STATUS")
    assert [codec.counter_of(bytes(m.data)) for _, m in first] == [0, 0, 0]
    assert [codec.counter_of(bytes(m.data)) for _, m in second] == [1, 1, 1]


def test_receive_takes_the_raw_fields_and_flags_and_checks_them_in_the_same_order(proto):
    from heavylift.dbc.frame_flags import FLAG_ERROR as ERROR_FRAME
    from heavylift.dbc.frame_flags import FLAG_EXTENDED as EXTENDED
    from heavylift.dbc.frame_flags import FLAG_FD as FD
    from heavylift.dbc.frame_flags import FLAG_REMOTE as REMOTE

    store = InputStore(proto)
    fid, data = feedback(proto, 4)
    latest = store.receive("end", 2.5, fid, bytearray(data), FD, 7)
    assert latest is store.get("FB_DD_J5") and latest.cycle == 7 and latest.timestamp == 2.5 and latest.received == 1
    assert type(latest.data) is bytes and latest.data == data
    assert store.receive("end", 0.0, fid, feedback(proto, 5)[1], 0, 8) is None  # classic frame where FD is defined
    assert store.receive("end", 0.0, fid, data, FD | ERROR_FRAME, 8) is None
    assert store.receive("end", 0.0, fid, data, FD | REMOTE, 8) is None
    assert store.receive("end", 0.0, fid, data, FD | EXTENDED, 8) is None  # no extended ID in the DBC
    assert store.dropped == {"wrong_format": 1, "error_frame": 1, "remote_frame": 1, "unknown_id": 1}
    assert store.get("FB_DD_J5").cycle == 7
    assert store.counters()["received"] == {"FB_DD_J5": 1}


def test_a_stream_is_read_in_place_as_the_codec_decodes_it(proto):
    """Field reads each signal from the latest bytes: the decoded value, bit for bit, for every signal."""
    import random

    store = InputStore(proto)
    rng = random.Random(5)
    for codec in proto.messages:
        latest = store.stream(codec.name)
        fields = [latest.field(s.name) for s in codec.signals]
        for _ in range(20):
            latest.data = bytes(rng.getrandbits(8) for _ in range(codec.length))
            decoded = codec.decode(latest.data)
            assert latest.values == decoded
            for f, s in zip(fields, codec.signals):
                assert f.value() == float(decoded[s.name]), (codec.name, s.name)
                if s.is_integer_valued:
                    assert f.integer_value() == decoded[s.name]


def test_every_collision_is_counted_where_the_cycle_reads_it(proto):
    store = InputStore(proto)
    codec = proto.by_name("SP_LA_A")
    data = codec.encode_e2e({"ForceSetpoint": 5.0, "StateRequest": 1, "StrokeVelocityRef": 0.0}, 0)
    for _ in range(3):
        store.accept("base", codec.frame_id, data, cycle=0, timestamp=0)
    assert store.collision_count == store.collisions.total() == 3
