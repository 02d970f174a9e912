"""frames -> MCAP -> frames, bit exact; and mcap's own reader reads what we write."""

import json

import jsonschema
from mcap.reader import make_reader

from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.capture.raw_frame import (FLAG_BRS, FLAG_ERROR, FLAG_ESI, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE,
                                               RAW_FRAME_SCHEMA, SCHEMA_NAME, seconds_from_ns, timestamp_ns)

from capture_frames import NonSeekable, edge_case_frames, frame_key
from ros1_reference import decode



def test_frames_round_trip_bit_exact(tmp_path, protocol):
    path = tmp_path / "edge.mcap"
    frames = edge_case_frames()
    with CaptureWriter(path, ["base", "end"], protocol=protocol) as writer:
        for i, m in enumerate(frames):
            writer.write_frame("base" if i % 2 else "end", m)
    with CaptureReader(path) as reader:
        back = [m for _bus, m in reader.iter_frames(log_time_order=False)]
    assert [frame_key(m) for m in back] == [frame_key(m) for m in frames]


def test_batches_and_ns_timestamps(tmp_path, protocol):
    path = tmp_path / "batch.mcap"
    frames = edge_case_frames()
    with CaptureWriter(path, ["base"], protocol=protocol, decode=False) as writer:
        writer.write_frames("base", frames[:6])
        writer.write_frames_ns("base", [5, 6], frames[6:8])
    with CaptureReader(path) as reader:
        recs = list(reader.iter_raw(log_time_order=False))
    assert [r.sequence for r in recs] == list(range(1, 9))
    assert [r.log_time for r in recs[6:]] == [5, 6]


def test_timestamp_conversion_is_exact_for_epoch_times():
    for t in (1_700_000_000.123456, 1436509052.249713, 1e9 + 2**-20, 2_000_000_000.999999):
        assert seconds_from_ns(timestamp_ns(t)) == t


def test_mcap_library_reads_every_message_and_schemas_validate(tmp_path, protocol):
    path = tmp_path / "std.mcap"
    frames = edge_case_frames()
    with CaptureWriter(path, ["base"], protocol=protocol) as writer:
        for m in frames:
            writer.write_frame("base", m)
        writer.add_telemetry("/controller/joints", 1, {"q_desired": [0.1] * 6, "mode": "POSITION"})
    with open(path, "rb") as f:
        reader = make_reader(f)
        messages = list(reader.iter_messages())
        summary = reader.get_summary()
    assert len(messages) == summary.statistics.message_count == len(frames) + 1
    # and read as a stream (a pipe: mcap's NonSeekingReader), the same messages
    with open(path, "rb") as f:
        streamed = list(make_reader(NonSeekable(f.read())).iter_messages())
    assert [(c.topic, m.sequence, m.log_time, m.data) for _s, c, m in streamed] == \
        [(c.topic, m.sequence, m.log_time, m.data) for _s, c, m in messages]
    for schema, channel, message in messages:
        # frames in ROS 1, each exactly one message of its schema; telemetry given as a dict in JSON
        if channel.topic.startswith("/can/"):
            assert schema.encoding == "ros1msg" and channel.message_encoding == "ros1"
            decode(schema.data.decode(), message.data)
        else:
            assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
            jsonschema.validate(json.loads(message.data), json.loads(schema.data))
    raw_schema = next(s for s in summary.schemas.values() if s.name == SCHEMA_NAME)
    assert raw_schema.data == RAW_FRAME_SCHEMA.data
    assert {c.topic for c in summary.channels.values()} >= {"/can/base/raw", "/controller/joints"}


def test_write_raw_writes_what_write_frame_writes(tmp_path, protocol):
    """The raw entry point (a frame's fields, flags as one bitmask) and the python-can wrapper give
    the same records: log time, sequence, payload, and the decoded channels."""
    frames = edge_case_frames()
    by_fields, by_message = tmp_path / "raw.mcap", tmp_path / "msg.mcap"
    with CaptureWriter(by_fields, ["base"], protocol=protocol) as writer:
        for m in frames:
            flags = ((FLAG_EXTENDED if m.is_extended_id else 0) | (FLAG_FD if m.is_fd else 0)
                     | (FLAG_BRS if m.bitrate_switch else 0) | (FLAG_ESI if m.error_state_indicator else 0)
                     | (FLAG_ERROR if m.is_error_frame else 0) | (FLAG_REMOTE if m.is_remote_frame else 0))
            dlc = m.dlc if not m.is_fd and m.dlc != len(m.data) else None
            writer.write_raw("base", m.timestamp, m.arbitration_id, bytes(m.data), flags, m.is_rx, dlc)
    with CaptureWriter(by_message, ["base"], protocol=protocol) as writer:
        for m in frames:
            writer.write_frame("base", m)

    def records(path):
        with open(path, "rb") as f:
            return [(c.topic, m.sequence, m.log_time, m.data) for _s, c, m in make_reader(f).iter_messages()]

    assert records(by_fields) == records(by_message)
    with CaptureReader(by_fields) as reader:
        back = [m for _bus, m in reader.iter_frames(log_time_order=False)]
    assert [frame_key(m) for m in back] == [frame_key(m) for m in frames]


def test_flag_bits_are_the_agreed_ones():
    # until virtual_bus/frame.py defines them for the bus: the values the daemon hands to write_raw
    assert (FLAG_EXTENDED, FLAG_FD, FLAG_BRS, FLAG_ESI, FLAG_ERROR, FLAG_REMOTE) == (1, 2, 4, 8, 16, 32)
