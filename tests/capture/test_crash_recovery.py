"""A capture killed with SIGKILL loses at most the chunk it had open."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from heavylift.gateway.capture import CaptureReader, NotFinalisedError, recover_file

CHILD = Path(__file__).with_name("capture_child.py")


def test_sigkill_mid_run_loses_at_most_one_chunk(tmp_path):
    path = tmp_path / "killed.mcap"
    chunk_size = 64 * 1024
    proc = subprocess.Popen([sys.executable, str(CHILD), str(path), str(chunk_size)], stdout=subprocess.PIPE,
                            text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    written = 0
    deadline = time.monotonic() + 30
    try:
        while written < 30_000 and time.monotonic() < deadline:  # several chunks and flushes in
            line = proc.stdout.readline()
            if not line:
                break
            written = int(line)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(10)
        for line in proc.stdout:  # what it reported up to the kill
            if line.strip():
                written = max(written, int(line))
    finally:
        if proc.poll() is None:
            proc.kill()
    assert written >= 30_000, "the child never got going"

    with pytest.raises(NotFinalisedError):
        CaptureReader(path)
    report = recover_file(path)
    assert not report.finalised and report.chunks > 0
    with CaptureReader(report.output) as reader:
        sequences = [r.sequence for r in reader.iter_raw(log_time_order=False)]
    assert sequences == list(range(1, len(sequences) + 1)), "recovered frames must be a gapless prefix"
    # the child's raw frame records are 63 bytes uncompressed (31 of Message record header, 16 of frame head, 16
    # of data), so a 64 KiB chunk holds at most 1041 of them
    frames_per_chunk = chunk_size // 63 + 1
    lost = written - len(sequences)
    assert lost <= frames_per_chunk, f"lost {lost} frames of {written}; one chunk holds at most {frames_per_chunk}"


def test_recovering_a_finalised_file_copies_it(tmp_path, protocol):
    from heavylift.gateway.capture import CaptureWriter
    from capture_frames import edge_case_frames

    path = tmp_path / "ok.mcap"
    with CaptureWriter(path, ["base"], protocol=protocol, config={"gains": {"kp": 1.5}}) as w:
        for m in edge_case_frames():
            w.write_frame("base", m)
    report = recover_file(path, tmp_path / "copy.mcap")
    assert report.finalised
    with CaptureReader(path) as a, CaptureReader(report.output) as b:
        assert list(a.iter_raw()) == list(b.iter_raw())
        assert a.metadata() == b.metadata() and a.attachments() == b.attachments()


# -- damage mid-file: every intact chunk is kept (issue 21, defect 6) ------------------------------------

def _chunked_capture(path, n=6000):
    """A capture of n frames in many small chunks; returns the frames' data (their sequence numbers)."""
    import can

    from heavylift.gateway.capture import CaptureWriter

    with CaptureWriter(path, ["base"], decode=False, chunk_size=4 * 1024) as w:
        for i in range(n):
            w.write_frame_ns("base", 10**9 + i * 10**6, can.Message(arbitration_id=0x100 + i % 5, is_extended_id=False,
                                                                    data=i.to_bytes(8, "little")))
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    chunks = sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)
    assert len(chunks) >= min(10, n // 100)
    return chunks


def _recovered_values(path):
    with CaptureReader(path) as reader:
        return [int.from_bytes(m.data, "little") for _b, m in reader.iter_frames(log_time_order=False)]


def _values_in(path, chunk):
    """The frame values a chunk holds, read from the intact file's bytes."""
    import io

    from mcap.data_stream import ReadDataStream
    from mcap.reader import make_reader
    from mcap.records import Chunk, Message
    from mcap.stream_reader import breakup_chunk

    from ros1_reference import decode

    with open(path, "rb") as f:
        [schema] = make_reader(f).get_summary().schemas.values()
        f.seek(chunk.chunk_start_offset + 9)
        record = Chunk.read(ReadDataStream(io.BytesIO(f.read(chunk.chunk_length - 9))))
    return sorted(int.from_bytes(decode(schema.data.decode(), r.data)["data"], "little")
                  for r in breakup_chunk(record, validate_crc=True) if isinstance(r, Message))


@pytest.mark.parametrize("where", ["data", "length", "opcode"])
def test_a_damaged_chunk_loses_that_chunk_only(tmp_path, where):
    """One flipped byte mid-file used to end the recovery there (59,476 of 114,372 messages of a 3 s heavy
    sim capture kept, 2.8 MB of intact chunks after it discarded); now the scan resynchronises on the next
    chunk that checks out."""
    path = tmp_path / "cap.mcap"
    chunks = _chunked_capture(path)
    victim = chunks[len(chunks) // 2]
    lost = set(_values_in(path, victim))
    data = bytearray(path.read_bytes())
    offset = {"data": victim.chunk_start_offset + victim.chunk_length - 100,  # compressed data: the CRC fails
              "length": victim.chunk_start_offset + 3,  # the record length: the framing is lost
              "opcode": victim.chunk_start_offset}[where]
    data[offset] ^= 0x40
    (tmp_path / "bad.mcap").write_bytes(bytes(data))
    report = recover_file(tmp_path / "bad.mcap", tmp_path / "rec.mcap")
    assert _recovered_values(tmp_path / "rec.mcap") == [v for v in range(6000) if v not in lost]
    assert report.messages == 6000 - len(lost) and report.chunks == len(chunks) - 1
    next_chunk = chunks[len(chunks) // 2 + 1].chunk_start_offset
    assert [(s, e) for s, e, _ in report.damaged] == [(victim.chunk_start_offset, next_chunk)]
    assert not report.finalised and report.stopped_at == victim.chunk_start_offset
    assert f"bytes {victim.chunk_start_offset}-{next_chunk}" in report.summary()


def test_two_damaged_stretches_and_a_torn_tail(tmp_path):
    path = tmp_path / "cap.mcap"
    chunks = _chunked_capture(path)
    first, second = chunks[2], chunks[7]
    lost = set(_values_in(path, first)) | set(_values_in(path, second)) | set(_values_in(path, chunks[-1]))
    data = bytearray(path.read_bytes())
    for chunk in (first, second):
        data[chunk.chunk_start_offset + 60] ^= 0xFF
    data = data[: chunks[-1].chunk_start_offset + 500]  # killed while writing its last chunk
    (tmp_path / "bad.mcap").write_bytes(bytes(data))
    report = recover_file(tmp_path / "bad.mcap", tmp_path / "rec.mcap")
    assert _recovered_values(tmp_path / "rec.mcap") == [v for v in range(6000) if v not in lost]
    assert [s for s, _e, _ in report.damaged] == [first.chunk_start_offset, second.chunk_start_offset,
                                                  chunks[-1].chunk_start_offset]
    assert report.damaged[-1][1] == len(data)


@pytest.mark.parametrize("content", [b"", b"\x89MCAP0\r\n", bytes(range(256)) * 40],
                         ids=["empty", "magic-only", "not-mcap"])
def test_nothing_recoverable_is_said_and_can_write_nothing(tmp_path, content):
    src = tmp_path / "x.mcap"
    src.write_bytes(content)
    report = recover_file(src, tmp_path / "y.mcap", write_empty=False)
    assert report.empty and not report.written and not (tmp_path / "y.mcap").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.mcap"]


@pytest.mark.parametrize("content", [b"", b"\x89MCAP0\r\n", bytes(range(256)) * 40],
                         ids=["empty", "magic-only", "not-mcap"])
def test_nothing_recoverable_exits_non_zero_and_writes_nothing(tmp_path, capsys, content):
    from heavylift.gateway.cli import main

    src = tmp_path / "x.mcap"
    src.write_bytes(content)
    assert main(["capture", "--recover", str(src)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith(f"heavylift capture: nothing recoverable in {src} (")
    assert err[0].endswith("expected a capture with at least one intact record; nothing was written")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.mcap"]


def test_recover_keeps_an_earlier_file_of_the_output_name(tmp_path, capsys):
    from heavylift.gateway.cli import main

    path = tmp_path / "cap.mcap"
    _chunked_capture(path, n=200)
    out = tmp_path / "out.mcap"
    out.write_bytes(b"an earlier recovery")
    assert main(["capture", "--recover", str(path), "-o", str(out)]) == 0
    assert (tmp_path / "out.1.mcap").read_bytes() == b"an earlier recovery"
    assert _recovered_values(out) == list(range(200))
    assert f"kept as {tmp_path / 'out.1.mcap'}" in capsys.readouterr().out
