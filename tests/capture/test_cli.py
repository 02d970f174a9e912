"""The capture, replay, export, import and inspect commands, end to end on
python-can's in-process virtual bus."""

import json
import time

import can

from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.cli import main

from capture_frames import edge_case_frames, frame_key, send_when_exists


def test_capture_command_records_a_virtual_bus(tmp_path, capsys):
    frames = [can.Message(arbitration_id=0x123, is_extended_id=False, data=bytes([i])) for i in range(50)]
    out = tmp_path / "cap.mcap"
    sender = send_when_exists(out, "cli-cap", frames)
    assert main(["capture", "--bus", "base=virtual:cli-cap", "-o", str(out), "--duration", "1.0"]) == 0
    sender.join()
    with CaptureReader(out) as reader:
        assert reader.buses == ["base"]
        got = [m.data[0] for _b, m in reader.iter_frames()]
    assert got == list(range(50))
    assert "frames written   50" in capsys.readouterr().out


def test_replay_keeps_order_and_timing(tmp_path):
    path = tmp_path / "rec.mcap"
    frames = [m for m in edge_case_frames() if not m.is_error_frame][:6]
    with CaptureWriter(path, ["base"], decode=False) as w:
        for m in frames:
            w.write_frame("base", m)
    with can.Bus(interface="virtual", channel="cli-replay") as rx:
        t0 = time.perf_counter()
        assert main(["replay", str(path), "--bus", "virtual:cli-replay", "--speed", "1"]) == 0
        elapsed = time.perf_counter() - t0
        got = [rx.recv(1.0) for _ in frames]
    assert [frame_key(m)[1:] for m in got] == [frame_key(m)[1:] for m in frames]
    assert elapsed < 2.0  # the six frames span 10 us


def test_rotation_by_size(tmp_path):
    path = tmp_path / "long.mcap"
    with CaptureWriter(path, ["base"], decode=False, chunk_size=16 * 1024, max_bytes=64 * 1024) as w:
        for i in range(5000):
            w.write_frame("base", can.Message(timestamp=1.7e9 + i * 1e-3, arbitration_id=0x100 + i % 7,
                                              is_extended_id=False, data=i.to_bytes(8, "little")))
    files = sorted(tmp_path.glob("long-*.mcap"))
    assert len(files) >= 2 and files[0].name == "long-0001.mcap"
    seqs = []
    for f in files:
        with CaptureReader(f) as r:
            assert r.attachments()  # every file carries the DBC
            seqs += [rec.sequence for rec in r.iter_raw(log_time_order=False)]
    assert seqs == list(range(1, 5001))


def test_import_export_inspect_commands(tmp_path, capsys):
    from pathlib import Path

    golden = Path(__file__).with_name("data") / "golden_candump.log"
    mcap = tmp_path / "g.mcap"
    assert main(["import", str(golden), "-o", str(mcap), "--bus-map", "vcan0=base"]) == 0
    assert main(["export", str(mcap), "--candump", str(tmp_path / "g.log")]) == 0
    assert (tmp_path / "g.log").read_text() == golden.read_text()
    capsys.readouterr()
    assert main(["inspect", str(mcap), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    base = summary["base"]
    assert base["frames"] == 14 and base["error_frames"] == 2
    fb = next(i for i in base["ids"] if i["name"] == "FB_LA_A")
    assert fb["crc_failures"] == 2 and fb["count"] == 2
    assert main(["inspect", str(mcap)]) == 0
    assert "FB_LA_A" in capsys.readouterr().out
