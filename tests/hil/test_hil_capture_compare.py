"""The HIL suite's capture-vs-candump comparison, on a capture written through the
gateway/capture API (CaptureWriter, CaptureReader). No vcan needed: runs in the
ordinary suite, so the HIL check is known to work before the gateway is wired."""

from __future__ import annotations

import can
import pytest

from hil_harness import compare_capture, parse_candump_line

LOG = """\
(1700000000.000100) vcan0 080##101000000
(1700000000.000120) vcan1 080##101000000
(1700000000.000150) vcan0 191##10000000000000000000000000100C0FE
(1700000000.000300) vcan0 111##1000000000001ABCD
(1700000000.000320) vcan1 114##1000000000001ABCD
(1700000000.001100) vcan0 080##102000000
(1700000000.001200) vcan0 123#DEADBEEF
(1700000000.001300) vcan0 111##1000000000101ABCD
"""
GATEWAY_IDS = {0x111, 0x114}


def _write(path, frames, *, drop=None, swap=False):
    from heavylift.gateway.capture import CaptureWriter

    msgs = []
    for f in frames:
        msgs.append((f.bus, can.Message(timestamp=f.timestamp, arbitration_id=f.id, is_extended_id=f.extended,
                                        is_fd=f.fd, bitrate_switch=f.brs, is_remote_frame=f.remote, data=f.data,
                                        is_rx=f.id not in GATEWAY_IDS)))
    if drop is not None:
        del msgs[drop]
    if swap:  # two received frames of one bus out of order
        msgs[0], msgs[2] = msgs[2], msgs[0]
    with CaptureWriter(path, ("base", "end", "tool")) as w:
        for bus, m in msgs:
            w.write_frame(bus, m)


def _records(path):
    from heavylift.gateway.capture import CaptureReader

    with CaptureReader(path) as r:
        return [(rec.bus, rec.fields()) for rec in r.iter_raw(log_time_order=False)]


@pytest.fixture
def frames():
    return [parse_candump_line(line) for line in LOG.splitlines()]


def test_identical_capture_matches(tmp_path, frames):
    _write(tmp_path / "c.mcap", frames)
    assert compare_capture(_records(tmp_path / "c.mcap"), frames, GATEWAY_IDS) == []


def test_missing_frame_is_reported(tmp_path, frames):
    _write(tmp_path / "c.mcap", frames, drop=6)
    problems = compare_capture(_records(tmp_path / "c.mcap"), frames, GATEWAY_IDS)
    assert len(problems) == 1 and problems[0].startswith("base rx"), problems


def test_reordered_frames_are_reported(tmp_path, frames):
    _write(tmp_path / "c.mcap", frames, swap=True)
    assert compare_capture(_records(tmp_path / "c.mcap"), frames, GATEWAY_IDS)


def test_tx_interleaving_is_not_an_error(tmp_path, frames):
    """The gateway records a received frame when its cycle takes it, maybe after it sent."""
    reordered = [frames[i] for i in (0, 1, 3, 2, 4, 5, 6, 7)]
    _write(tmp_path / "c.mcap", reordered)
    assert compare_capture(_records(tmp_path / "c.mcap"), frames, GATEWAY_IDS) == []


def test_candump_line_parser():
    f = parse_candump_line("(1700000000.000150) vcan2 224##5" + "00" * 24)
    assert (f.bus, f.id, f.fd, f.brs, len(f.data)) == ("tool", 0x224, True, True, 24)
    r = parse_candump_line("(1.5) vcan0 222#R")
    assert r.remote and not r.fd
    e = parse_candump_line("(1.5) vcan1 18FF0001#0102")
    assert e.extended and e.id == 0x18FF0001 and e.data == b"\x01\x02"
