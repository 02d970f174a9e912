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
    # one raw frame record is > 150 bytes uncompressed, so a 64 KiB chunk holds < 450 of them
    frames_per_chunk = chunk_size // 150 + 1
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
