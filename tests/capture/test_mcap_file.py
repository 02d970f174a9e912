"""The lean MCAP writer (gateway/capture/mcap_file.py) behind every capture:
bit-exact raw frames, files the mcap library reads seekable and streamed, a
summary whose statistics and chunk indexes match what is in the file, and the
structure of the specification checked record by record by an independent parser."""

import io
import json
import struct
import zlib

import can
import lz4.frame
import pytest
import zstandard
from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.capture.mcap_file import McapFileWriter
from heavylift.gateway.capture.raw_frame import (FD_LENGTHS, MESSAGE_ENCODING, RAW_FRAME_SCHEMA, RAW_FRAME_SCHEMA_BYTES,
                                                 SCHEMA_ENCODING, SCHEMA_NAME, encode_frame, timestamp_ns)

from capture_frames import NonSeekable, edge_case_frames, frame_key
from ros1_reference import add_frames, decode, recorder

COMPRESSIONS = ["zstd", "lz4", "none"]
MAGIC = b"\x89MCAP0\r\n"



def many_frames(n: int, t0: float = 1_700_000_000.0) -> list[can.Message]:
    """Every edge case frame, many times over, with advancing timestamps and data."""
    base = edge_case_frames()
    out = []
    for i in range(n):
        m = base[i % len(base)]
        data = bytes((b + i) & 0xFF for b in m.data)
        out.append(can.Message(timestamp=t0 + i * 1e-5 + (i % 7) * 1e-9, arbitration_id=m.arbitration_id,
                               is_extended_id=m.is_extended_id, is_fd=m.is_fd, bitrate_switch=m.bitrate_switch,
                               error_state_indicator=m.error_state_indicator, is_error_frame=m.is_error_frame,
                               is_remote_frame=m.is_remote_frame, is_rx=m.is_rx, dlc=m.dlc, data=data, check=False))
    return out


def decodable_frames(protocol, n: int, t0: float) -> list[can.Message]:
    """Valid FB_* frames (they go to decoded channels too), interleaved with `many_frames`."""
    codecs = [c for c in protocol.messages if c.name.startswith("FB_")]
    out = []
    for i, m in enumerate(many_frames(n, t0)):
        c = codecs[i % len(codecs)]
        values = {s.name: 0 for s in c.signals if s.name not in ("Counter", "CRC")}
        out.append(m if i % 2 else can.Message(timestamp=m.timestamp, arbitration_id=c.frame_id, is_extended_id=False,
                                               is_fd=True, bitrate_switch=True,
                                               data=c.encode_e2e(values, i // len(codecs))))
    return out


def write_capture(path, frames_by_bus: dict[str, list[can.Message]], *, compression="zstd", chunk_size=4096,
                  decode=False, protocol=None, batch=20):
    """Frames through every producer call: batches, ns batches, single frames, single ns frames."""
    with CaptureWriter(path, sorted(frames_by_bus), protocol=protocol, decode=decode, compression=compression,
                       chunk_size=chunk_size, durable=False) as w:
        for bus, frames in frames_by_bus.items():
            for k, i in enumerate(range(0, len(frames), batch)):
                part = frames[i:i + batch]
                mode = k % 4
                if mode == 0:
                    w.write_frames(bus, part)
                elif mode == 1:
                    w.write_frames_ns(bus, [timestamp_ns(m.timestamp) for m in part], part)
                elif mode == 2:
                    for m in part:
                        w.write_frame(bus, m)
                else:
                    for m in part:
                        w.write_frame_ns(bus, timestamp_ns(m.timestamp), m)
    return w.stats


# ---- an independent reading of the file structure -------------------------------------------

def _string(buf, pos):
    (n,) = struct.unpack_from("<I", buf, pos)
    return buf[pos + 4:pos + 4 + n].decode(), pos + 4 + n


def parse_records(buf: bytes, start: int, end: int):
    """(offset, opcode, content) of the records in buf[start:end]."""
    pos = start
    while pos < end:
        op, length = struct.unpack_from("<BQ", buf, pos)
        yield pos, op, buf[pos + 9:pos + 9 + length]
        pos += 9 + length
    assert pos == end


def decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == "zstd":
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        return lz4.frame.decompress(data)
    assert compression == ""
    return data


def check_structure(path) -> dict:
    """Walks the whole file by the MCAP specification; returns what it counted."""
    buf = path.read_bytes()
    assert buf[:8] == MAGIC and buf[-8:] == MAGIC
    footer_op, footer_len = struct.unpack_from("<BQ", buf, len(buf) - 8 - 29)
    assert (footer_op, footer_len) == (0x02, 20)
    summary_start, summary_offset_start, summary_crc = struct.unpack_from("<QQI", buf, len(buf) - 8 - 20)
    assert summary_crc == zlib.crc32(buf[summary_start:len(buf) - 8 - 4])

    data_section = list(parse_records(buf, 8, summary_start))
    assert data_section[0][1] == 0x01, "Header first"
    assert data_section[-1][1] == 0x0F, "Data End last"
    seen_channels: set[int] = set()
    seen_schemas: set[int] = {0}
    chunks = {}
    messages_by_channel: dict[int, int] = {}
    all_times = []
    counts = {"metadata": 0, "attachment": 0}
    i = 0
    while i < len(data_section):
        offset, op, content = data_section[i]
        i += 1
        if op == 0x03:
            seen_schemas.add(struct.unpack_from("<H", content)[0])
        elif op == 0x04:
            cid, sid = struct.unpack_from("<HH", content)
            assert sid in seen_schemas, "Schema before the Channel that refers to it"
            seen_channels.add(cid)
        elif op == 0x05:
            raise AssertionError("a Message outside a chunk in an indexed file")
        elif op == 0x0C:
            counts["metadata"] += 1
        elif op == 0x09:
            counts["attachment"] += 1
            assert zlib.crc32(content[:-4]) == struct.unpack_from("<I", content, len(content) - 4)[0]
        elif op == 0x06:
            start, end, usize, ucrc = struct.unpack_from("<QQQI", content)
            compression, p = _string(content, 28)
            (n,) = struct.unpack_from("<Q", content, p)
            records = decompress(compression, content[p + 8:p + 8 + n], usize)
            assert p + 8 + n == len(content)
            assert len(records) == usize and zlib.crc32(records) == ucrc and ucrc != 0
            inner = {}  # offset -> (channel, log_time)
            for roff, rop, rc in parse_records(records, 0, len(records)):
                assert rop == 0x05, "only Message records in our chunks"
                cid, _seq, log_time, publish_time = struct.unpack_from("<HIQQ", rc)
                assert cid in seen_channels, "Channel before its messages"
                assert publish_time == log_time
                inner[roff] = (cid, log_time)
                messages_by_channel[cid] = messages_by_channel.get(cid, 0) + 1
                all_times.append(log_time)
            times = [t for _c, t in inner.values()]
            assert (start, end) == (min(times), max(times))
            # the Message Index records right after the chunk: one per channel, every message once
            indexed = {}
            index_offsets = {}
            index_start = offset + 9 + len(content)
            while i < len(data_section) and data_section[i][1] == 0x07:
                ioff, _op, ic = data_section[i]
                i += 1
                cid, nbytes = struct.unpack_from("<HI", ic)
                assert cid not in index_offsets and len(ic) == 6 + nbytes and nbytes % 16 == 0
                index_offsets[cid] = ioff
                entries = list(struct.iter_unpack("<QQ", ic[6:]))
                assert [o for _t, o in entries] == sorted(o for o, (c, _t) in inner.items() if c == cid)
                for t, o in entries:
                    assert inner[o] == (cid, t)
                    indexed[o] = cid
            assert set(indexed) == set(inner)
            index_end = data_section[i][0] if i < len(data_section) else summary_start
            chunks[offset] = dict(start=start, end=end, length=9 + len(content), usize=usize, compression=compression,
                                  csize=n, index_offsets=index_offsets, index_length=index_end - index_start)
        elif op == 0x07:
            raise AssertionError("a Message Index not right after a chunk")

    summary = list(parse_records(buf, summary_start, summary_offset_start))
    groups = {}
    for offset, op, content in summary:
        groups.setdefault(op, []).append((offset, content))
    ops = [op for _o, op, _c in summary]
    assert ops == sorted(ops, key=ops.index), "summary records grouped by opcode"
    # chunk indexes: one per chunk, each exactly right
    assert len(groups.get(0x08, [])) == len(chunks)
    for _off, c in groups.get(0x08, []):
        start, end, chunk_offset, chunk_length, map_len = struct.unpack_from("<QQQQI", c)
        offsets = dict(struct.iter_unpack("<HQ", c[36:36 + map_len]))
        (index_length,) = struct.unpack_from("<Q", c, 36 + map_len)
        compression, p = _string(c, 44 + map_len)
        csize, usize = struct.unpack_from("<QQ", c, p)
        want = chunks[chunk_offset]
        assert (start, end, chunk_length, usize, csize, compression) == (
            want["start"], want["end"], want["length"], want["usize"], want["csize"], want["compression"])
        assert offsets == want["index_offsets"] and index_length == want["index_length"]
    # statistics
    [(_off, st_)] = groups[0x0B]
    msg_count, n_schemas, n_channels, n_att, n_meta, n_chunks, t0, t1, map_len = struct.unpack_from("<QHIIIIQQI", st_)
    channel_counts = dict(struct.iter_unpack("<HQ", st_[46:46 + map_len]))
    assert msg_count == sum(messages_by_channel.values()) and channel_counts == messages_by_channel
    assert n_chunks == len(chunks) and n_att == counts["attachment"] and n_meta == counts["metadata"]
    assert n_channels == len(seen_channels) == len(groups[0x04]) and n_schemas == len(seen_schemas) - 1
    assert (t0, t1) == ((min(all_times), max(all_times)) if all_times else (0, 0))
    # summary offsets: one per group, pointing at it
    offsets = list(parse_records(buf, summary_offset_start, len(buf) - 8 - 29))
    for _o, op, c in offsets:
        assert op == 0x0E
        gop, gstart, glen = struct.unpack_from("<BQQ", c)
        members = groups.get(gop, [])
        if members:
            assert gstart == members[0][0] and glen == members[-1][0] + 9 + len(members[-1][1]) - gstart
    return {"messages": msg_count, "chunks": len(chunks), "channel_counts": channel_counts}


# ---- tests --------------------------------------------------------------------------------

@pytest.mark.parametrize("compression", COMPRESSIONS)
def test_round_trip_bit_exact_through_every_producer_call(tmp_path, protocol, compression):
    frames = {"base": many_frames(3000), "end": many_frames(1000, t0=1_700_000_000.5)}
    path = tmp_path / "rt.mcap"
    stats = write_capture(path, frames, compression=compression, protocol=protocol)
    assert stats.frames == 4000 and stats.dropped == 0
    with CaptureReader(path) as r:
        back = {bus: [] for bus in frames}
        recs = {bus: [] for bus in frames}
        for rec in r.iter_raw(log_time_order=False):
            back[rec.bus].append(rec.message())
            recs[rec.bus].append(rec)
    for bus, sent in frames.items():
        assert [frame_key(m) for m in back[bus]] == [frame_key(m) for m in sent]
        # the cached-layout payload is exactly raw_frame.encode_frame's, and sequences count from 1
        assert [rec.payload for rec in recs[bus]] == [encode_frame(m) for m in sent]
        assert [rec.sequence for rec in recs[bus]] == list(range(1, len(sent) + 1))
        assert [rec.log_time for rec in recs[bus]] == [timestamp_ns(m.timestamp) for m in sent]


@pytest.mark.parametrize("compression", COMPRESSIONS)
def test_mcap_readers_seekable_and_streamed_read_every_message(tmp_path, protocol, compression):
    frames = {"base": decodable_frames(protocol, 2500, 1_700_000_000.0), "tool": many_frames(700, t0=1_699_999_999.0)}
    path = tmp_path / "std.mcap"
    write_capture(path, frames, compression=compression, protocol=protocol, decode=True)
    data = path.read_bytes()

    def key(item):
        _schema, channel, m = item
        return channel.topic, m.sequence, m.log_time, m.publish_time, m.data

    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        in_file_order = [key(x) for x in reader.iter_messages(log_time_order=False)]
        in_time_order = [key(x) for x in reader.iter_messages(log_time_order=True)]
        raw_only = [key(x) for x in reader.iter_messages(topics=["/can/base/raw"])]
    streamed = [key(x) for x in make_reader(NonSeekable(data), validate_crcs=True).iter_messages(log_time_order=False)]
    streamed_sorted = [key(x) for x in make_reader(NonSeekable(data)).iter_messages(log_time_order=True)]

    n = summary.statistics.message_count
    assert n == len(in_file_order) == len(streamed) == len(in_time_order) == len(streamed_sorted)
    assert n == 3200 + 1250  # the raw frames, and the decoded messages of the valid half of base's
    assert in_file_order == streamed
    assert sorted(in_file_order) == sorted(in_time_order) == sorted(streamed_sorted)
    assert [k[2] for k in in_time_order] == sorted(k[2] for k in in_file_order)
    assert [k[2] for k in streamed_sorted] == sorted(k[2] for k in in_file_order)
    assert [k[1] for k in raw_only] == list(range(1, 2501))
    for schema, channel, message in make_reader(io.BytesIO(data)).iter_messages():
        # every message is exactly one message of its channel's schema, read from the file alone
        assert (schema.encoding, channel.message_encoding) == (SCHEMA_ENCODING, MESSAGE_ENCODING)
        decode(schema.data.decode(), message.data)


@pytest.mark.parametrize("compression", COMPRESSIONS)
def test_summary_statistics_and_chunk_indexes_match_the_file(tmp_path, protocol, compression):
    frames = {"base": decodable_frames(protocol, 2000, 1_700_000_000.0), "end": many_frames(900, t0=1_700_000_000.003)}
    path = tmp_path / "sum.mcap"
    write_capture(path, frames, compression=compression, protocol=protocol, decode=True, chunk_size=2048)
    with CaptureWriter(tmp_path / "tele.mcap", ["base"], protocol=protocol, compression=compression) as w:
        w.add_telemetry("/controller/state", 5, {"mode": "HOLD", "q": [0.0] * 6})
    found = check_structure(path)
    check_structure(tmp_path / "tele.mcap")

    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        counted: dict[int, int] = {}
        times = []
        for _s, channel, m in reader.iter_messages(log_time_order=False):
            counted[channel.id] = counted.get(channel.id, 0) + 1
            times.append(m.log_time)
    st_ = summary.statistics
    assert st_.message_count == sum(counted.values()) == found["messages"]
    assert dict(st_.channel_message_counts) == counted == found["channel_counts"]
    assert (st_.message_start_time, st_.message_end_time) == (min(times), max(times))
    assert st_.chunk_count == len(summary.chunk_indexes) == found["chunks"] > 10
    assert st_.channel_count == len(summary.channels) and st_.schema_count == len(summary.schemas)
    assert st_.attachment_count == len(summary.attachment_indexes) == 1  # the DBC
    assert st_.metadata_count == len(summary.metadata_indexes) >= 1
    with CaptureReader(path) as r:
        assert r.message_counts()["/can/base/raw"] == 2000 and r.message_counts()["/can/end/raw"] == 900
        assert r.attachments() and r.metadata()


def test_chunks_close_as_mcaps_do_and_flush_writes_the_open_chunk():
    out = io.BytesIO()
    w = McapFileWriter(out, chunk_size=1000, compression="none")
    w.start(library="test")
    cid = w.register_channel("/x", "json", w.register_schema("s", "jsonschema", b"{}"))
    for i in range(100):
        w.add_message(cid, 1000 - i, b"x" * 50, 1000 - i, i)  # log times going backwards
    assert 0 < w.chunk_bytes <= 1000
    before = w.position
    w.flush()
    assert w.chunk_bytes == 0 and w.position > before
    w.flush()  # nothing open: nothing written
    w.finish()
    data = out.getvalue()
    reader = make_reader(io.BytesIO(data))
    summary = reader.get_summary()
    # a chunk closes once it holds more than chunk_size bytes: 81-byte records, 13 per chunk
    assert [c.uncompressed_size for c in summary.chunk_indexes][:3] == [81 * 13] * 3
    for c in summary.chunk_indexes:
        assert c.message_start_time <= c.message_end_time
    assert summary.statistics.message_start_time == 901 and summary.statistics.message_end_time == 1000
    assert [m.log_time for _s, _c, m in reader.iter_messages()] == list(range(901, 1001))


def test_same_messages_as_mcaps_own_writer():
    """Message for message, what mcap's Writer would have written (only chunk boundaries may differ:
    mcap's Writer puts Schema and Channel records inside its first chunk)."""
    frames = many_frames(1500)
    ours, theirs = io.BytesIO(), io.BytesIO()
    w = McapFileWriter(ours, chunk_size=8192, compression="zstd")
    w.start(library="test")
    cid = w.register_channel("/can/base/raw", MESSAGE_ENCODING, w.register_schema(SCHEMA_NAME, SCHEMA_ENCODING,
                                                                                    RAW_FRAME_SCHEMA_BYTES), {"k": "v"})
    rec = recorder(w, cid)
    seq = 0
    for i in range(0, len(frames), 37):
        seq = add_frames(rec, frames[i:i + 37], None, seq)
    w.finish()
    m = Writer(theirs, chunk_size=8192, compression=CompressionType.ZSTD)
    m.start()
    mcid = m.register_channel("/can/base/raw", MESSAGE_ENCODING, m.register_schema(SCHEMA_NAME, SCHEMA_ENCODING,
                                                                                     RAW_FRAME_SCHEMA_BYTES), {"k": "v"})
    for s, f in enumerate(frames, 1):
        ns = timestamp_ns(f.timestamp)
        m.add_message(mcid, ns, encode_frame(f), ns, s)
    m.finish()

    def read(buf):
        reader = make_reader(io.BytesIO(buf.getvalue()), validate_crcs=True)
        msgs = [(c.topic, c.metadata, s.name, s.data, x.sequence, x.log_time, x.publish_time, x.data)
                for s, c, x in reader.iter_messages()]
        st_ = reader.get_summary().statistics
        return msgs, (st_.message_count, st_.channel_message_counts, st_.message_start_time, st_.message_end_time)

    assert read(ours) == read(theirs)


FD_OR_CLASSIC = st.one_of(
    st.builds(lambda n, brs, esi: dict(is_fd=True, bitrate_switch=brs, error_state_indicator=esi,
                                       data=bytes(range(n))), st.sampled_from(FD_LENGTHS), st.booleans(), st.booleans()),
    st.builds(lambda n, dlc: dict(is_fd=False, dlc=max(n, dlc) if n == 8 else n, data=bytes(range(n))),
              st.integers(0, 8), st.integers(0, 15)),
    st.builds(lambda dlc: dict(is_remote_frame=True, dlc=dlc, data=b""), st.integers(0, 8)),
    st.builds(lambda n: dict(is_error_frame=True, data=bytes(n)), st.integers(0, 8)),
)


@settings(max_examples=150, derandomize=True, deadline=None, database=None)
@given(st.lists(st.tuples(st.sampled_from([0, 0x100, 0x7FF, 0x1ABCDEF, 0x1FFFFFFF]), st.booleans(), st.booleans(),
                          FD_OR_CLASSIC,
                          st.integers(0, 2**40)), min_size=1, max_size=60))
def test_every_frame_layout_gives_encode_frames_bytes(frames):
    """Whatever mix of layouts, each payload is encode_frame's and each log time exact."""
    msgs, stamps = [], []
    for arb, ext, rx, kind, ns in frames:
        arb = arb if ext else arb & 0x7FF
        msgs.append(can.Message(timestamp=1.7e9, arbitration_id=arb, is_extended_id=ext, is_rx=rx, check=False,
                                **kind))
        stamps.append(ns)
    out = io.BytesIO()
    w = McapFileWriter(out, chunk_size=300, compression="none")
    w.start()
    cid = w.register_channel("/can/x/raw", MESSAGE_ENCODING, w.register_schema(SCHEMA_NAME, SCHEMA_ENCODING, b""))
    rec = recorder(w, cid)
    half = len(msgs) // 2
    seq = add_frames(rec, msgs[:half], stamps[:half], 0)
    seq = add_frames(rec, msgs[half:] + msgs[:half], stamps[half:] + stamps[:half], seq)
    assert seq == len(msgs) + half
    w.finish()
    got = [(m.sequence, m.log_time, m.data) for _s, _c, m in make_reader(io.BytesIO(out.getvalue())).iter_messages(
        log_time_order=False)]
    order = list(range(half)) + list(range(half, len(msgs))) + list(range(half))
    assert got == [(k + 1, stamps[i], encode_frame(msgs[i])) for k, i in enumerate(order)]


def test_frames_differing_only_in_dlc_or_flags_keep_them():
    """Same ID and length, another DLC (remote frames, Linux len8_dlc) or flag: another layout."""
    variants = [dict(is_remote_frame=True, dlc=d, data=b"") for d in range(9)]
    variants += [dict(dlc=d, data=bytes(8)) for d in range(8, 16)]
    variants += [dict(is_fd=True, data=bytes(8), **flags) for flags in (
        {}, {"bitrate_switch": True}, {"error_state_indicator": True}, {"bitrate_switch": True, "is_rx": False})]
    variants += [dict(is_error_frame=True, data=bytes(8)), dict(is_extended_id=True, data=bytes(8))]
    msgs = [can.Message(arbitration_id=0x123, is_extended_id=v.pop("is_extended_id", False), check=False, **v)
            for v in variants]
    out = io.BytesIO()
    w = McapFileWriter(out, compression="none")
    w.start()
    cid = w.register_channel("/can/x/raw", MESSAGE_ENCODING, 0)
    add_frames(recorder(w, cid), msgs + msgs, list(range(2 * len(msgs))), 0)
    w.finish()
    got = [m.data for _s, _c, m in make_reader(io.BytesIO(out.getvalue())).iter_messages(log_time_order=False)]
    assert got == [encode_frame(m) for m in msgs + msgs]
    assert len(set(got)) == len(msgs)


def test_an_fd_frame_of_no_fd_length_is_written_as_it_came_and_one_of_65_bytes_is_left_out():
    """Neither raises (a raise here used to stop the whole capture): 9 bytes is kept with
    its real length and the DLC it goes on the wire with (9: 12 bytes, padded); 65 bytes
    cannot be represented, is left out and still takes its sequence number."""
    out = io.BytesIO()
    w = McapFileWriter(out, compression="none")
    w.start()
    cid = w.register_channel("/can/x/raw", MESSAGE_ENCODING, 0)
    odd = can.Message(arbitration_id=0x191, is_fd=True, is_extended_id=False, data=bytes(range(9)), check=False)
    huge = can.Message(arbitration_id=0x191, is_fd=True, is_extended_id=False, data=bytes(65), check=False)
    good = can.Message(arbitration_id=0x191, is_fd=True, is_extended_id=False, data=bytes(12))
    rec = recorder(w, cid)
    assert add_frames(rec, [odd, huge, good, odd], [1, 2, 3, 4], 0) == 4
    assert rec.notes == [(0, "fd_length", True), (1, "fd_too_long", False), (3, "fd_length", True)]
    w.finish()
    got = [(m.sequence, m.data) for _s, _c, m in make_reader(io.BytesIO(out.getvalue())).iter_messages(
        log_time_order=False)]
    assert got == [(1, encode_frame(odd)), (3, encode_frame(good)), (4, encode_frame(odd))]
    fields = [decode(RAW_FRAME_SCHEMA.text, encode_frame(m)) for m in (odd, good)]
    assert [f["dlc"] for f in fields] == [9, 9] and [f["data"] for f in fields] == [bytes(range(9)), bytes(12)]
    with pytest.raises(ValueError, match="0x191 has 65 data bytes"):
        encode_frame(huge)
    with pytest.raises(ValueError, match="schema 7 is not registered"):
        w.register_channel("/y", "json", 7)


def test_empty_and_rotated_files_are_complete_mcaps(tmp_path, protocol):
    with CaptureWriter(tmp_path / "empty.mcap", ["base", "end"], protocol=protocol) as w:
        pass
    found = check_structure(tmp_path / "empty.mcap")
    assert found == {"messages": 0, "chunks": 0, "channel_counts": {}}
    with open(tmp_path / "empty.mcap", "rb") as f:
        reader = make_reader(f)
        assert list(reader.iter_messages()) == [] and len(reader.get_summary().channels) > 2
    assert list(make_reader(NonSeekable((tmp_path / "empty.mcap").read_bytes())).iter_messages()) == []

    frames = many_frames(6000)
    with CaptureWriter(tmp_path / "rot.mcap", ["base"], protocol=protocol, decode=False, chunk_size=8 * 1024,
                       compression="none", max_bytes=32 * 1024) as w:
        for m in frames:  # single frames, coalesced by the writer thread
            w.write_frame("base", m)
    files = sorted(tmp_path.glob("rot-*.mcap"))
    assert len(files) >= 3
    total = 0
    for f in files:
        n = check_structure(f)["messages"]
        with open(f, "rb") as fh:
            assert sum(1 for _ in make_reader(fh, validate_crcs=True).iter_messages()) == n
        assert sum(1 for _ in make_reader(NonSeekable(f.read_bytes()), validate_crcs=True).iter_messages()) == n
        total += n
    assert total == len(frames)
    seqs = []
    for f in files:
        with CaptureReader(f) as r:
            seqs += [rec.sequence for rec in r.iter_raw(log_time_order=False)]
    assert seqs == list(range(1, len(frames) + 1))
