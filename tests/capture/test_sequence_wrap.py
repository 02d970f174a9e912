"""The MCAP `sequence` of raw frames (a uint32 counting each bus's frames across
rotated files) wraps modulo 2**32 instead of failing the capture after 2**32 frames
(3.6 days of a bus at full load), and `heavylift inspect`'s recording-gap count
reads across the wrap. The counter is started just below the wrap, so no test
writes four billion frames."""

import io

import can
import pytest
from mcap.reader import make_reader

from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.capture.inspect_summary import BusSummary, sequence_gaps, summarise
from heavylift.gateway.capture.mcap_file import McapFileWriter
from heavylift.gateway.capture.raw_frame import MESSAGE_ENCODING, SCHEMA_ENCODING, SCHEMA_NAME, sequence_step

from capture_frames import T0, edge_case_frames
from ros1_reference import add_frames, recorder

WRAP = 2**32


def _frames(n: int, t0: float = T0) -> list[can.Message]:
    base = edge_case_frames()
    return [can.Message(timestamp=t0 + i * 1e-5, arbitration_id=base[i % len(base)].arbitration_id,
                        is_extended_id=base[i % len(base)].is_extended_id, is_fd=base[i % len(base)].is_fd,
                        data=bytes((i + j) & 0xFF for j in range(len(base[i % len(base)].data))), check=False)
            for i in range(n)]


def _start_near_the_wrap(w: CaptureWriter, bus: str, last: int) -> None:
    """Make `last` the bus's last sequence number given out. Safe before the first frame
    of the bus is queued: the writer thread reads the counter only to number frames."""
    assert w.backlog == 0 and w.stats.frames == 0
    w._recorder.set_sequence(bus, last)


def test_sequence_step_is_serial_number_arithmetic():
    assert sequence_step(5, 6) == 1 and sequence_step(5, 9) == 4
    assert sequence_step(WRAP - 1, 0) == 1 and sequence_step(WRAP - 2, 1) == 3
    assert sequence_step(5, 5) == 0 and sequence_step(5, 4) == -1 and sequence_step(0, WRAP - 1) == -1


def test_the_writer_numbers_across_the_wrap_in_one_batch_and_skips_a_malformed_frame_there():
    out = io.BytesIO()
    w = McapFileWriter(out, compression="none", chunk_size=256)
    w.start()
    cid = w.register_channel("/can/x/raw", MESSAGE_ENCODING, w.register_schema(SCHEMA_NAME, SCHEMA_ENCODING, b""))
    rec = recorder(w, cid)
    msgs = _frames(6)
    msgs[3] = can.Message(timestamp=T0, arbitration_id=0x800, is_extended_id=False, check=False)  # unwritable
    assert add_frames(rec, msgs, None, WRAP - 4) == 2  # WRAP - 3 .. WRAP - 1, then 0 (left out), 1, 2
    assert rec.notes == [(3, "id_out_of_range", False)]
    assert add_frames(rec, _frames(2), None, WRAP - 1) == 1  # 0xFFFFFFFF was the last: 0, 1
    assert add_frames(rec, _frames(1), None, WRAP + 7) == 8  # any counter is taken modulo 2**32
    w.add_message(cid, 1, b"{}", 1, WRAP + 5)
    w.finish()
    got = [m.sequence for _s, _c, m in make_reader(io.BytesIO(out.getvalue())).iter_messages(log_time_order=False)]
    assert got == [WRAP - 3, WRAP - 2, WRAP - 1, 1, 2] + [0, 1] + [8] + [5]


@pytest.mark.parametrize("decode", [True, False], ids=["decode", "raw-only"])
def test_a_capture_crossing_the_wrap_keeps_writing_and_rotating_and_inspect_sees_no_gap(tmp_path, protocol, decode):
    codecs = [c for c in protocol.messages if c.name.startswith("FB_")]
    frames = []
    for i, m in enumerate(_frames(6000)):
        if i % 3 == 0:
            c = codecs[i % len(codecs)]
            values = {s.name: 0 for s in c.signals if s.name not in ("Counter", "CRC")}
            m = can.Message(timestamp=m.timestamp, arbitration_id=c.frame_id, is_extended_id=False, is_fd=True,
                            bitrate_switch=True, data=c.encode_e2e(values, i % 256))
        frames.append(m)
    start = WRAP - 3000  # the wrap falls in the middle, in a later file
    with CaptureWriter(tmp_path / "wrap.mcap", ["base"], protocol=protocol, decode=decode, chunk_size=8 * 1024,
                       compression="none", max_bytes=32 * 1024, durable=False) as w:
        _start_near_the_wrap(w, "base", start)
        for k in range(0, len(frames), 7):  # batches and single frames, coalesced
            if k % 2:
                w.write_frames("base", frames[k:k + 7])
            else:
                for m in frames[k:k + 7]:
                    w.write_frame("base", m)
    stats = w.stats
    assert stats.error is None and stats.frames == len(frames) and stats.unwritable_frames == 0
    files = sorted(tmp_path.glob("wrap-*.mcap"))
    assert len(files) >= 4
    seqs, per_file = [], []
    for f in files:
        with CaptureReader(f) as r:
            s = [rec.sequence for rec in r.iter_raw(log_time_order=False)]
        seqs += s
        per_file.append(s)
    assert seqs == [(start + 1 + i) % WRAP for i in range(len(frames))]
    wrapped_in = next(i for i, s in enumerate(per_file) if 0 in s)
    assert wrapped_in > 0 and per_file[wrapped_in][0] != 0  # the wrap is inside a rotated file
    if decode:  # each decoded message carries its raw frame's sequence number, wrapped alike
        n = 0
        for f in files:
            with open(f, "rb") as fh:
                by_time = {}
                decoded = []
                for _s, c, m in make_reader(fh).iter_messages(log_time_order=False):
                    if c.topic == "/can/base/raw":
                        by_time.setdefault(m.log_time, []).append(m.sequence)
                    else:
                        decoded.append((m.log_time, m.sequence))
            assert all(seq in by_time[t] for t, seq in decoded)
            n += len(decoded)
        assert n == stats.decoded == 2000
    for i, f in enumerate(files):
        if not per_file[i]:  # a rotation just before the end leaves the last file without frames
            continue
        if i == 0:  # the first file would start at 1: here the test started it near the wrap
            buses = {}
            with CaptureReader(f) as r:
                sequence_gaps(r, buses)
            bus = buses["base"]
        else:
            bus = summarise(f, protocol)["base"]
        assert (bus.missing_frames, bus.sequence_gaps, bus.sequence_disorder) == (0, 0, 0), f
        assert (bus.first_sequence, bus.last_sequence) == (per_file[i][0], per_file[i][-1])


def test_inspect_counts_frames_missing_across_the_wrap(tmp_path, protocol):
    """Frames left out (malformed) just before, at and after the wrap: each is one missing frame."""
    path = tmp_path / "gaps.mcap"
    frames = _frames(12)
    bad = {3: 0x800, 4: 0x801, 6: 0x802, 9: 0x803}  # sequence numbers 0xFFFFFFFF, 0, 2, 5 are left out
    with CaptureWriter(path, ["base"], protocol=protocol, decode=False, durable=False) as w:
        _start_near_the_wrap(w, "base", WRAP - 5)
        for i, m in enumerate(frames):
            if i in bad:
                m = can.Message(timestamp=m.timestamp, arbitration_id=bad[i], is_extended_id=False, check=False)
            w.write_frame("base", m)
    assert w.stats.unwritable_by_reason == {"id_out_of_range": 4}
    with CaptureReader(path) as r:
        assert [rec.sequence for rec in r.iter_raw(log_time_order=False)] == [
            WRAP - 4, WRAP - 3, WRAP - 2, 1, 3, 4, 6, 7]
        buses: dict[str, BusSummary] = {}
        sequence_gaps(r, buses)
    assert (buses["base"].missing_frames, buses["base"].sequence_gaps, buses["base"].sequence_disorder) == (4, 3, 0)
