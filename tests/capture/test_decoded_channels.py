"""Decoded DBC channels: one per (bus, message), each record valid against the message's schema from the DBC."""

import can
import jsonschema
from mcap.reader import make_reader

from heavylift.gateway.capture import CaptureWriter
from heavylift.gateway.capture.signal_schema import decoded_values, message_schema

from ros1_reference import decode


def _frames(protocol, n_cycles: int):
    out = []
    for k in range(n_cycles):
        for codec in protocol.messages:
            values = {s.name: (s.minimum + s.maximum) / 2 if not s.is_integer_valued else int(s.minimum)
                      for s in codec.signals if s.name not in ("Counter", "CRC")}
            data = codec.encode_e2e(values, k) if codec.e2e else codec.encode(values)
            for bus in codec.buses:
                out.append((bus, can.Message(timestamp=1.7e9 + k * 1e-3, arbitration_id=codec.frame_id,
                                             is_extended_id=False, is_fd=codec.is_fd, bitrate_switch=codec.brs,
                                             data=data)))
    return out


def test_every_message_decodes_and_validates(tmp_path, protocol):
    path = tmp_path / "dec.mcap"
    frames = _frames(protocol, 3)
    bad = can.Message(timestamp=1.7e9 + 1, arbitration_id=0x191, is_extended_id=False, is_fd=True,
                      bitrate_switch=True, data=bytes(16))  # CRC of all zeros is wrong
    with CaptureWriter(path, sorted(protocol.buses), protocol=protocol) as writer:
        for bus, m in frames:
            writer.write_frame(bus, m)
        writer.write_frame("base", bad)
        writer.write_frame("base", can.Message(timestamp=1.7e9 + 2, arbitration_id=0x5A5, is_extended_id=False))
    stats = writer.stats
    assert stats.decoded == len(frames)
    assert stats.undecoded_by_status == {"crc_error": 1, "unknown_id": 1}
    seen = set()
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            if channel.metadata.get("heavylift.kind") != "decoded":
                continue
            seen.add(channel.topic)
            # read from the schema in the file alone, checked against the one made from the DBC
            sch = message_schema(protocol.by_name(channel.metadata["heavylift.message"]))
            value = decoded_values(decode(schema.data.decode(), message.data))
            jsonschema.validate(value, sch)
            assert set(sch["required"]) <= set(value)
    expected = {f"/can/{bus}/{c.name}" for c in protocol.messages for bus in c.buses}
    assert seen == expected


def test_schema_carries_units_ranges_and_choices(protocol):
    from heavylift.gateway.capture.signal_schema import message_schema

    sch = message_schema(protocol.by_name("FB_LA_A"))
    pos = sch["properties"]["Position"]
    assert pos["x-unit"] == "rad" and pos["minimum"] == -10 and pos["maximum"] == 10
    assert "J1 yaw joint encoder" in pos["description"]
    assert sch["properties"]["DriveState"]["type"] == "integer"
    assert "FAULT" in sch["properties"]["DriveState_label"]["enum"]
