"""A capture never replaces a file (the project rule: it loses no data).

A rotating capture continues the numbering after the highest file of its series
already in the directory (a gateway restarted after a crash keeps the run before
it, torn last file included); a single-file capture moves an existing file aside
to NAME.1.mcap, NAME.2.mcap, ... and writes NAME.mcap afresh; the segment itself
is created with O_EXCL, so even a file that appears between the writer's look at
the directory and its create is left alone."""

import hashlib
from pathlib import Path

import can
import pytest

from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.capture import writer as writer_module
from heavylift.gateway.capture.inspect_summary import summarise
from heavylift.gateway.capture.metadata import PRODUCT_RECORD
from heavylift.gateway.capture.segment import Segment, next_rotated_index, rotated_files, rotated_path, set_aside
from heavylift.gateway.cli import main

from capture_frames import send_when_exists

ROTATING = dict(decode=False, chunk_size=8 * 1024, compression="none", max_bytes=32 * 1024, durable=False)


def _frames(n: int, first: int = 0) -> list:
    return [can.Message(timestamp=1.7e9 + (first + i) * 1e-3, arbitration_id=0x100 + i % 7, is_extended_id=False,
                        data=(first + i).to_bytes(8, "little")) for i in range(n)]


def _record(path, frames, **kw):
    with CaptureWriter(path, ["base"], **kw) as w:
        for m in frames:
            w.write_frame("base", m)
    return w.stats


def _digests(paths) -> dict:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in paths}


def _sequences(path) -> list:
    with CaptureReader(path) as r:
        return [rec.sequence for rec in r.iter_raw(log_time_order=False)]


def test_a_restarted_rotating_capture_continues_the_numbering_and_keeps_every_earlier_file(tmp_path, protocol):
    base = tmp_path / "gateway.mcap"
    first = _record(base, _frames(3000), protocol=protocol, **ROTATING)
    assert len(first.files) >= 3 and first.files[0] == str(tmp_path / "gateway-0001.mcap")
    torn = Path(first.files[-1])  # the first run's last file as a crash leaves it: no summary, no footer
    torn.write_bytes(torn.read_bytes()[: torn.stat().st_size // 2])
    before = _digests(rotated_files(base))
    assert len(before) == len(first.files)

    second = _record(base, _frames(3000, first=3000), protocol=protocol, **ROTATING)
    n_before = len(before)
    assert second.files == [str(rotated_path(base, n_before + 1 + i)) for i in range(len(second.files))]
    assert _digests(rotated_files(base)[:n_before]) == before  # not one byte of the earlier run changed
    assert [p.name for p in rotated_files(base)] == [f"gateway-{i:04d}.mcap" for i in
                                                    range(1, n_before + len(second.files) + 1)]
    # the second run is a capture of its own: segments from 1, frames numbered from 1
    seqs = []
    for k, f in enumerate(second.files, start=1):
        with CaptureReader(f) as r:
            assert r.metadata()[PRODUCT_RECORD]["segment"] == str(k)
        seqs += _sequences(f)
    assert seqs == list(range(1, 3001))
    head = summarise(second.files[0], protocol)["base"]  # inspect: nothing missing before the first frame
    assert (head.first_sequence, head.missing_frames, head.sequence_gaps) == (1, 0, 0)


def test_the_numbering_goes_on_after_the_highest_file_and_past_9999(tmp_path):
    base = tmp_path / "g.mcap"
    assert next_rotated_index(base) == 1 and rotated_files(base) == []
    for name in ("g-0003.mcap", "g-0007.mcap", "g.mcap", "g-12.mcap", "g-0002.mcap.part", "h-0009.mcap",
                 "g-0001.lz4", "gx-0010.mcap"):
        (tmp_path / name).write_bytes(b"other")
    assert next_rotated_index(base) == 8  # after the highest, not into the gap left by log retention
    assert [p.name for p in rotated_files(base)] == ["g-0003.mcap", "g-0007.mcap"]
    (tmp_path / "g-9999.mcap").write_bytes(b"x")
    assert rotated_path(base, next_rotated_index(base)).name == "g-10000.mcap"
    (tmp_path / "g-10000.mcap").write_bytes(b"x")
    assert [p.name for p in rotated_files(base)][-2:] == ["g-9999.mcap", "g-10000.mcap"]  # by number, not name
    assert next_rotated_index(tmp_path / "missing" / "g.mcap") == 1  # no directory yet


def test_a_single_file_capture_moves_an_existing_file_aside(tmp_path, protocol):
    path = tmp_path / "run.mcap"
    _record(path, _frames(10), protocol=protocol, decode=False)
    first = path.read_bytes()
    stats = _record(path, _frames(20), protocol=protocol, decode=False)
    assert stats.files == [str(path)] and stats.set_aside == [str(tmp_path / "run.1.mcap")]
    assert "earlier file     kept as " + str(tmp_path / "run.1.mcap") in stats.report()
    assert (tmp_path / "run.1.mcap").read_bytes() == first
    assert _sequences(path) == list(range(1, 21))  # run.mcap is always the latest run
    second = path.read_bytes()
    (tmp_path / "run.5.mcap").write_bytes(b"kept by hand")
    stats = _record(path, _frames(5), protocol=protocol, decode=False)
    assert stats.set_aside == [str(tmp_path / "run.6.mcap")]  # one past the highest: never over one
    assert (tmp_path / "run.6.mcap").read_bytes() == second
    assert (tmp_path / "run.5.mcap").read_bytes() == b"kept by hand"
    assert (tmp_path / "run.1.mcap").read_bytes() == first
    assert _sequences(path) == list(range(1, 6))
    stats = _record(tmp_path / "fresh.mcap", _frames(1), protocol=protocol, decode=False)
    assert stats.set_aside == [] and "earlier file" not in stats.report()


def test_set_aside_keeps_names_without_a_suffix_and_refuses_a_directory(tmp_path):
    assert set_aside(tmp_path / "nothing.mcap") is None
    (tmp_path / "cap").write_bytes(b"old")
    assert set_aside(tmp_path / "cap") == tmp_path / "cap.1" and (tmp_path / "cap.1").read_bytes() == b"old"
    assert not (tmp_path / "cap").exists()
    (tmp_path / "dir.mcap").mkdir()
    with pytest.raises(IsADirectoryError):
        set_aside(tmp_path / "dir.mcap")
    with pytest.raises(IsADirectoryError):  # the capture fails in its caller and the directory stays
        CaptureWriter(tmp_path / "dir.mcap", ["base"], decode=False)
    assert (tmp_path / "dir.mcap").is_dir() and not list((tmp_path / "dir.mcap").iterdir())


def test_set_aside_without_hard_links_renames_and_still_replaces_nothing(tmp_path, monkeypatch):
    import errno
    import os

    def no_links(*_a, **_k):
        raise OSError(errno.EPERM, "hard links not supported")

    monkeypatch.setattr(os, "link", no_links)
    (tmp_path / "x.mcap").write_bytes(b"second")
    (tmp_path / "x.1.mcap").write_bytes(b"first")
    assert set_aside(tmp_path / "x.mcap") == tmp_path / "x.2.mcap"
    assert (tmp_path / "x.1.mcap").read_bytes() == b"first" and (tmp_path / "x.2.mcap").read_bytes() == b"second"


def test_a_segment_never_truncates_a_file(tmp_path, protocol):
    path = tmp_path / "s.mcap"
    path.write_bytes(b"precious")
    with pytest.raises(FileExistsError):
        Segment(path, chunk_size=4096, compression="none", library="test", metadata={}, attachments=())
    assert path.read_bytes() == b"precious"


def test_a_file_appearing_under_the_writer_is_skipped_not_replaced(tmp_path, protocol, monkeypatch):
    base = tmp_path / "r.mcap"
    (tmp_path / "r-0001.mcap").write_bytes(b"appeared")
    # the writer's look at the directory misses it (another process created it just after)
    monkeypatch.setattr(writer_module, "next_rotated_index", lambda _base: 1)
    stats = _record(base, _frames(10), protocol=protocol, decode=False, rotate_seconds=600.0)
    assert stats.files == [str(tmp_path / "r-0002.mcap")] and (tmp_path / "r-0001.mcap").read_bytes() == b"appeared"
    assert _sequences(tmp_path / "r-0002.mcap") == list(range(1, 11))
    # single file: it reappears after every move aside; the writer gives up, naming it, and replaced nothing
    single = tmp_path / "s.mcap"
    single.write_bytes(b"mine")
    monkeypatch.setattr(writer_module, "set_aside", lambda _path: None)
    with pytest.raises(FileExistsError, match="s.mcap"):
        CaptureWriter(single, ["base"], protocol=protocol, decode=False)
    assert single.read_bytes() == b"mine"


def test_the_capture_command_keeps_the_previous_file(tmp_path, capsys):
    out = tmp_path / "cap.mcap"
    out.write_bytes(b"yesterday's capture")
    frames = [can.Message(arbitration_id=0x123, is_extended_id=False, data=bytes([i])) for i in range(30)]
    sender = send_when_exists(tmp_path / "cap.1.mcap", "cli-keep", frames)  # moved aside once the bus is open
    assert main(["capture", "--bus", "base=virtual:cli-keep", "-o", str(out), "--duration", "1.0"]) == 0
    sender.join()
    assert (tmp_path / "cap.1.mcap").read_bytes() == b"yesterday's capture"
    with CaptureReader(out) as reader:
        assert [m.data[0] for _b, m in reader.iter_frames()] == list(range(30))
    printed = capsys.readouterr().out
    assert "frames written   30" in printed and f"kept as {tmp_path / 'cap.1.mcap'}" in printed


def test_the_capture_command_reports_a_directory_in_the_way(tmp_path, capsys):
    (tmp_path / "d.mcap").mkdir()
    assert main(["capture", "--bus", "base=virtual:cli-dir", "-o", str(tmp_path / "d.mcap"), "--duration", "0.1"]) == 1
    assert f"cannot write {tmp_path / 'd.mcap'}" in capsys.readouterr().err
    assert (tmp_path / "d.mcap").is_dir()
