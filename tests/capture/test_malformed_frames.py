"""Malformed frames handed to the capture are counted by reason and never stop it
(the project rule: counted and dropped, never crash the daemon; lose no data).

An FD frame whose length is no FD length is written as it came (nothing lost) and
counted as irregular; a frame the raw encoding cannot represent is counted as
unwritable and left out, and its sequence number is skipped so that the file, and
`heavylift inspect`, show the gap. Every other frame is written."""

import io
import json
import math
from collections import Counter

import can
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader

from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.capture.candump_convert import export_candump
from heavylift.gateway.capture.inspect_summary import as_json, as_table, summarise
from heavylift.gateway.capture.mcap_file import McapFileWriter
from heavylift.gateway.capture.raw_frame import MESSAGE_ENCODING, SCHEMA_ENCODING, SCHEMA_NAME, timestamp_ns
from heavylift.gateway.capture.reader import RawRecord

from capture_frames import T0, edge_case_frames, frame_key
from ros1_reference import add_frames, recorder


def _msg(**kw) -> can.Message:
    kw.setdefault("timestamp", T0)
    kw.setdefault("arbitration_id", 0x123)
    kw.setdefault("is_extended_id", False)
    return can.Message(check=False, **kw)


def _with_data(m: can.Message, data) -> can.Message:
    m.data = data  # after construction: python-can would have turned it into a bytearray
    return m


def malformed_frames() -> list[tuple[can.Message, str, bool]]:
    """(frame, reason, written) for every kind of malformed frame."""
    return [
        (_msg(is_fd=True, data=bytes(range(10))), "fd_length", True),
        (_msg(is_fd=True, bitrate_switch=True, data=bytes(range(33))), "fd_length", True),
        (_msg(is_fd=True, data=bytes(65)), "fd_too_long", False),
        (_msg(data=bytes(9)), "classic_too_long", False),
        (_msg(arbitration_id=0x800, data=b"\x01"), "id_out_of_range", False),
        (_msg(arbitration_id=0x20000000, is_extended_id=True, data=b"\x01"), "id_out_of_range", False),
        (_msg(arbitration_id=-1, data=b"\x01"), "id_out_of_range", False),
        (_msg(arbitration_id=12.5, data=b"\x01"), "id_out_of_range", False),
        (_msg(dlc=16, data=bytes(8)), "bad_dlc", False),
        (_msg(dlc=-1, data=b""), "bad_dlc", False),
        (_msg(is_fd=None, data=b"\x01"), "bad_flags", False),
        (_msg(is_rx=2, data=b"\x01"), "bad_flags", False),
        (_msg(timestamp=math.nan, data=b"\x01"), "bad_timestamp", False),
        (_msg(timestamp=math.inf, data=b"\x01"), "bad_timestamp", False),
        (_msg(timestamp=-1.0, data=b"\x01"), "bad_timestamp", False),
        (_msg(timestamp=2.0**65, data=b"\x01"), "bad_timestamp", False),
        (_with_data(_msg(data=b"\x01\x02"), "ab"), "bad_data", False),
        (None, "not_a_frame", False),
    ]


def good_frames(protocol, n: int, t0: float) -> list[can.Message]:
    """Edge case frames and decodable FB_* frames, timestamps advancing."""
    codecs = [c for c in protocol.messages if c.name.startswith("FB_")]
    base = edge_case_frames()
    out = []
    for i in range(n):
        t = t0 + i * 1e-4
        if i % 2:
            c = codecs[i % len(codecs)]
            values = {s.name: 0 for s in c.signals if s.name not in ("Counter", "CRC")}
            out.append(can.Message(timestamp=t, arbitration_id=c.frame_id, is_extended_id=False, is_fd=True,
                                   bitrate_switch=True, data=c.encode_e2e(values, i % 256)))
        else:
            m = base[i % len(base)]
            out.append(can.Message(timestamp=t, arbitration_id=m.arbitration_id, is_extended_id=m.is_extended_id,
                                   is_fd=m.is_fd, bitrate_switch=m.bitrate_switch,
                                   error_state_indicator=m.error_state_indicator, is_error_frame=m.is_error_frame,
                                   is_remote_frame=m.is_remote_frame, is_rx=m.is_rx, dlc=m.dlc, data=m.data,
                                   check=False))
    return out


def _retimed(m, t: float):
    """A copy of malformed frame `m` at time t (unless its timestamp is what is wrong with it)."""
    if m is None:
        return None
    keep = isinstance(m.timestamp, float) and not (math.isfinite(m.timestamp) and 0 <= m.timestamp < 2.0**63 / 1e9)
    c = can.Message(timestamp=m.timestamp if keep else t, arbitration_id=m.arbitration_id,
                    is_extended_id=m.is_extended_id, is_fd=m.is_fd, bitrate_switch=m.bitrate_switch,
                    error_state_indicator=m.error_state_indicator, is_error_frame=m.is_error_frame,
                    is_remote_frame=m.is_remote_frame, is_rx=m.is_rx, dlc=m.dlc, data=b"", check=False)
    c.data = m.data
    return c


@pytest.mark.parametrize("decode", [True, False], ids=["decode", "raw-only"])
def test_malformed_frames_mid_stream_are_counted_and_every_good_frame_is_written(tmp_path, protocol, decode):
    bad = malformed_frames()
    # per bus, what is offered in order: ("good" | reason, written, frame, ns or None)
    offered: dict[str, list[tuple]] = {"base": [], "end": []}
    path = tmp_path / "malformed.mcap"
    with CaptureWriter(path, ["base", "end"], protocol=protocol, decode=decode, chunk_size=2048,
                       compression="zstd", durable=False) as w:
        # 'end' starts with a malformed frame: inspect sees the first sequence number 1 missing
        first = _retimed(bad[3][0], T0)
        w.write_frame("end", first)
        offered["end"].append((bad[3][1], False, first, None))
        goods = good_frames(protocol, 600, T0 + 0.001)
        k = 0
        for i, g in enumerate(goods):
            bus = "base" if i % 3 else "end"
            how = i % 4
            b, reason, written = bad[k % len(bad)]
            b = _retimed(b, g.timestamp + 1e-6)
            if how == 0:  # single frames, coalesced into one batch on the writer thread
                w.write_frame(bus, g)
                w.write_frame(bus, b)
                offered[bus] += [("good", True, g, None), (reason, written, b, None)]
            elif how == 1:  # one batch with the malformed frame in the middle
                g2 = good_frames(protocol, 1, g.timestamp + 2e-6)[0]
                w.write_frames(bus, [g, b, g2])
                offered[bus] += [("good", True, g, None), (reason, written, b, None), ("good", True, g2, None)]
            elif how == 2:  # an ns batch: a log time that is no time is malformed too
                ns = timestamp_ns(g.timestamp)
                w.write_frames_ns(bus, [ns, -5, ns + 1], [g, g, g])
                offered[bus] += [("good", True, g, ns), ("bad_timestamp", False, g, -5), ("good", True, g, ns + 1)]
            else:
                w.write_frame_ns(bus, timestamp_ns(g.timestamp), g)
                w.write_frame_ns(bus, 2**64, g)
                offered[bus] += [("good", True, g, timestamp_ns(g.timestamp)), ("bad_timestamp", False, g, 2**64)]
            k += 1
            if i % 50 == 0:  # telemetry goes on, and a record that cannot be encoded is counted, not fatal
                w.add_telemetry("/controller/state", timestamp_ns(g.timestamp), {"cycle": i, "ok": True})
                w.add_telemetry("/controller/state", timestamp_ns(g.timestamp), {"cycle": object()})
        w.write_frame("", goods[1])  # frames of no bus (an empty or no name) cannot be put on a channel
        w.write_frames(None, goods[:3])
        # after all that, the writer thread is still writing
        last = can.Message(timestamp=T0 + 1.0, arbitration_id=0x7FF, is_extended_id=False, data=b"\xaa")
        w.write_frame("base", last)
        offered["base"].append(("good", True, last, None))
        assert w._thread.is_alive()
    stats = w.stats
    assert stats.error is None and w._failure is None and not w._thread.is_alive()

    expected_unwritable = Counter(r for rows in offered.values() for r, written, _m, _ns in rows
                                  if r != "good" and not written)
    expected_irregular = Counter(r for rows in offered.values() for r, written, _m, _ns in rows
                                 if r != "good" and written)
    assert set(expected_unwritable) == {r for _m, r, written in bad if not written}  # every reason met
    expected_unwritable["bad_bus"] = 4
    assert stats.unwritable_by_reason == dict(expected_unwritable)
    assert stats.unwritable_frames == sum(expected_unwritable.values())
    assert stats.irregular_by_reason == dict(expected_irregular) == {"fd_length": expected_irregular["fd_length"]}
    assert stats.irregular_frames == sum(expected_irregular.values())
    n_written = {bus: sum(1 for _r, written, _m, _ns in rows if written) for bus, rows in offered.items()}
    assert stats.frames == sum(n_written.values()) and stats.frames_by_bus == n_written
    assert stats.dropped == 0 and stats.unwritable_telemetry == 12 and stats.telemetry == 12
    report = stats.report()
    assert f"malformed        {stats.unwritable_frames} frames not written" in report and "fd_length" in report

    with CaptureReader(path) as r:
        recs = {bus: [rec for rec in r.iter_raw([bus], log_time_order=False)] for bus in offered}
        counts = r.message_counts()
    assert counts["/controller/state"] == 12
    for bus, rows in offered.items():
        # every written frame is in the file, in order, bit exact; its sequence number is its
        # place among all the frames offered, so each malformed frame left out leaves a gap
        want = [(number, m, ns) for number, (_r, written, m, ns) in enumerate(rows, 1) if written]
        got = recs[bus]
        assert [rec.sequence for rec in got] == [number for number, _m, _ns in want]
        assert [rec.log_time for rec in got] == [timestamp_ns(m.timestamp) if ns is None else ns
                                                for _n, m, ns in want]
        assert [frame_key(rec.message())[1:] for rec in got] == [frame_key(m)[1:] for _n, m, _ns in want]
    if decode:
        with open(path, "rb") as f:
            decoded = [(c.topic, m.sequence, m.log_time) for _s, c, m in make_reader(f).iter_messages(
                log_time_order=False) if c.topic.startswith("/can/") and not c.topic.endswith("/raw")]
        raw_of = {(bus, rec.sequence): rec.log_time for bus, rs in recs.items() for rec in rs}
        assert len(decoded) == stats.decoded > 250
        assert all(raw_of[(topic.split("/")[2], seq)] == t for topic, seq, t in decoded)

    # inspect: the frames missing from the recording, per bus, by sequence number
    buses = summarise(path, protocol)
    for bus, rows in offered.items():
        missing = [not written for _r, written, _m, _ns in rows]
        runs = sum(1 for i, m in enumerate(missing) if m and (i == 0 or not missing[i - 1]))
        s = buses[bus]
        assert (s.missing_frames, s.sequence_gaps, s.sequence_disorder) == (sum(missing), runs, 0)
        assert s.frames == n_written[bus]
    assert json.loads(as_json(buses))["end"]["missing_frames"] == buses["end"].missing_frames
    assert f"recording: {buses['base'].missing_frames} frames missing in" in as_table(buses)

    # and the file exports: irregular FD frames keep their real length
    export_candump(path, tmp_path / "out.log")
    lines = (tmp_path / "out.log").read_text().splitlines()
    assert len(lines) == stats.frames
    assert any(line.endswith("123##4" + bytes(range(10)).hex().upper()) for line in lines)


def test_the_writer_notes_each_malformed_frame_and_writes_the_others():
    bad = malformed_frames()
    good = edge_case_frames()
    msgs, expected = [], []
    for i, (b, reason, written) in enumerate(bad):
        msgs += [good[i % len(good)], b]
        expected.append((2 * i + 1, reason, written))
    out = io.BytesIO()
    w = McapFileWriter(out, compression="none", chunk_size=512)
    w.start()
    cid = w.register_channel("/can/x/raw", MESSAGE_ENCODING, w.register_schema(SCHEMA_NAME, SCHEMA_ENCODING, b""))
    rec = recorder(w, cid)
    assert add_frames(rec, msgs, None, 100) == 100 + len(msgs)
    assert rec.notes == expected
    assert add_frames(rec, good, None, 0) == len(good) and rec.notes == []  # cleared per call
    w.finish()
    got = [m.sequence for _s, _c, m in make_reader(io.BytesIO(out.getvalue())).iter_messages(log_time_order=False)]
    assert got == [101 + i for i in range(len(msgs)) if i % 2 == 0 or bad[i // 2][2]] + list(range(1, len(good) + 1))


# ---- anything at all: never raises, and whatever is written reads back as what was given -------

_ID = st.one_of(st.integers(0, 0x7FF), st.integers(0, 0x1FFFFFFF),
                st.sampled_from([-1, 0x800, 0x1FFFFFFF, 0x20000000, 2**70, 12.5, 7.0]))
_FLAG = st.sampled_from([False, True] * 40 + [0, 1, 2, None, 1.0, "x"])  # mostly booleans, so most frames are written
_TIME = st.one_of(st.floats(1.6e9, 1.8e9), st.floats(1.6e9, 1.8e9), st.floats(0, 1e3),
                  st.sampled_from([math.nan, math.inf, -math.inf, -1e-9, 1.9e10, 1e300]))
_DLC = st.one_of(st.integers(0, 15), st.integers(0, 15), st.sampled_from([-1, 16, 2**40, None]))


@st.composite
def any_frame(draw):
    """python-can messages built with check=False: any field may be out of range or of the wrong type."""
    return can.Message(timestamp=draw(_TIME), arbitration_id=draw(_ID), is_extended_id=draw(_FLAG),
                       is_fd=draw(_FLAG), bitrate_switch=draw(_FLAG), error_state_indicator=draw(_FLAG),
                       is_error_frame=draw(_FLAG), is_remote_frame=draw(_FLAG), is_rx=draw(_FLAG), dlc=draw(_DLC),
                       data=draw(st.binary(max_size=70)), check=False)


@settings(max_examples=300, derandomize=True, deadline=None, database=None)
@given(st.lists(any_frame(), min_size=1, max_size=40), st.one_of(st.integers(0, 2**32 - 1),
                                                                 st.integers(2**32 - 5, 2**32 - 1)))
def test_any_frames_never_raise_and_what_is_written_reads_back_exactly(frames, start):
    out = io.BytesIO()
    w = McapFileWriter(out, compression="none", chunk_size=700)
    w.start()
    cid = w.register_channel("/can/x/raw", MESSAGE_ENCODING, w.register_schema(SCHEMA_NAME, SCHEMA_ENCODING, b""),
                             {"heavylift.kind": "raw", "heavylift.bus": "x"})
    rec = recorder(w, cid)
    add_frames(rec, frames, None, start)
    left_out = {i for i, _reason, written in rec.notes if not written}
    w.finish()
    got = [m for _s, _c, m in make_reader(io.BytesIO(out.getvalue())).iter_messages(log_time_order=False)]
    kept = [(i, f) for i, f in enumerate(frames) if i not in left_out]
    assert len(got) == len(kept)
    for (i, f), m in zip(kept, got):
        assert m.sequence == (start + 1 + i) % 2**32
        assert m.log_time == timestamp_ns(f.timestamp)
        back = RawRecord("x", m.log_time, m.sequence, m.data).message()  # passes the reader's checks
        fd = bool(f.is_fd)
        assert (back.arbitration_id, back.is_extended_id, back.is_fd, back.bitrate_switch,
                back.error_state_indicator, back.is_error_frame, back.is_remote_frame, back.is_rx, bytes(back.data),
                back.dlc) == (f.arbitration_id, f.is_extended_id, f.is_fd, f.bitrate_switch, f.error_state_indicator,
                              f.is_error_frame, f.is_remote_frame, f.is_rx, bytes(f.data),
                              len(f.data) if fd else f.dlc)
