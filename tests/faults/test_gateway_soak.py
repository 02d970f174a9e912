"""Short form of the gateway soak (`heavylift soak gateway`): a few wall seconds of three bus servers, the
real-time plant and the gateway as separate processes, to show the harness works end to end.

Nothing here asserts on timing (overruns, compute times, memory slopes, whether the loop stayed
running): the machine is shared and noisy. What must hold on any machine: every process starts and
stops cleanly on SIGTERM, the capture is complete, and the report has every field. The gateway's capture
rotates as deployed, here every second (the least it accepts), so the few seconds give several files,
which the verdict reads as one recording."""

import json
import shutil
import subprocess

import can
import pytest

from heavylift.gateway.capture import CaptureWriter
from heavylift.gateway.capture.segment import rotated_files
from heavylift.virtual_bus.rig.soak.gateway_soak import ROTATE_S, default_rotate_seconds, soak_gateway
from heavylift.virtual_bus.rig.soak.gateway_soak_verdict import interruptions, read_capture, warmup_s

WALL_SECONDS = 5.0
ROTATE_SECONDS = 1.0
CRITERIA = {"processes start and stop cleanly", "gateway stayed running", "no missed cycles",
            "overruns within the benchmark's figures", "compute p50 within the benchmark's",
            "compute p99 within the benchmark's", "memory flat", "capture complete", "capture complete at exit"}


def _fifo_allowed() -> bool:
    chrt = shutil.which("chrt")
    return chrt is not None and subprocess.run([chrt, "-f", "50", "true"], capture_output=True).returncode == 0


@pytest.fixture(scope="module")
def soak(tmp_path_factory):
    out = tmp_path_factory.mktemp("soak-gateway")
    sched = "fifo:50" if _fifo_allowed() else "none"
    results = soak_gateway(out, wall_seconds=WALL_SECONDS, sample_s=0.5, bench_seconds=0.3, gateway_sched=sched,
                           bus_sched=sched, rotate_seconds=ROTATE_SECONDS, progress=None)
    return out, results


def test_processes_start_and_stop_cleanly(soak):
    out, res = soak
    assert res["harness_errors"] == []
    assert set(res["processes"]) == {"bus-base", "bus-end", "bus-tool", "plant", "gateway"}
    for name, p in res["processes"].items():
        assert p["returncode"] == 0 and not p["killed"], name
    assert res["gateway_stats"]["phase"] == "disabled"  # the safe hold ran, then the drives were disabled
    assert (out / "stats.json").exists() and (out / "plant_stats.json").exists()
    assert res["cycles"]["gateway"] > 0 and res["plant"]["cycles"] >= res["cycles"]["gateway"]


def test_the_capture_is_complete(soak):
    _, res = soak
    cap = res["capture"]
    assert next(c for c in res["criteria"] if c["criterion"] == "capture complete")["passed"], cap
    assert cap["read_back"]["frames_by_bus"] == cap["counters"]["frames_by_bus"]
    assert cap["counters"]["dropped"] == 0 and cap["snapshots_checked"] >= 3 and cap["snapshot_mismatches"] == []
    assert cap["read_back"]["telemetry"] == res["cycles"]["gateway"]
    # at exit: every frame the gateway received, by its own count after draining, is in the file
    assert next(c for c in res["criteria"] if c["criterion"] == "capture complete at exit")["passed"], cap["at_exit"]
    assert set(cap["at_exit"]) == {"base", "end", "tool"}
    for bus, t in cap["at_exit"].items():
        assert t["received"] == t["to_capture"] == t["in_file"] == cap["read_back"]["rx"][bus] > 0, bus
        assert res["gateway_stats"]["rx_by_bus"][bus] == {"received": t["received"], "to_capture": t["in_file"]}


def test_the_capture_rotates_and_its_files_read_as_one_recording(soak):
    out, res = soak
    argv = res["processes"]["gateway"]["argv"]
    assert argv[argv.index("--capture-rotate-seconds") + 1] == "1"
    files = res["capture"]["read_back"]["files"]
    assert len(files) >= 3  # rotated at least twice
    assert [f["file"] for f in files] == [p.name for p in rotated_files(out / "capture.mcap")] == [
        f"capture-{i:04d}.mcap" for i in range(1, len(files) + 1)]
    assert not (out / "capture.mcap").exists()
    assert [f["segment"] for f in files] == list(range(1, len(files) + 1))
    assert res["capture"]["counters"]["files"] == len(files)
    assert sum(f["frames"] for f in files) == res["capture"]["read_back"]["frames"]
    assert sum(f["telemetry"] for f in files) == res["capture"]["read_back"]["telemetry"] == res["cycles"]["gateway"]
    assert res["capture"]["read_back"]["sequence_gaps"] == {"base": 0, "end": 0, "tool": 0}
    assert all(f["sequence_gaps"] == 0 for f in files)
    first = {}
    for f in files:
        for bus, seq in f["first_sequence"].items():
            first.setdefault(bus, seq)
    assert first == {"base": 1, "end": 1, "tool": 1}
    crossings = 0
    for prev, nxt in zip(files, files[1:]):  # each bus goes on in the next file where it stopped
        for bus in set(prev["last_sequence"]) & set(nxt["first_sequence"]):
            assert nxt["first_sequence"][bus] == prev["last_sequence"][bus] + 1, (prev["file"], nxt["file"], bus)
            crossings += 1
    assert crossings >= 2 * 3
    assert f"in {len(files)} files (a new one every 1 s)" in (out / "results.md").read_text()


def _rotated_capture(path, frames_per_bus: int) -> list:
    with CaptureWriter(path, ["base", "end"], decode=False, chunk_size=8 * 1024, compression="none",
                       max_bytes=32 * 1024, durable=False) as w:
        for i in range(frames_per_bus):
            for k, bus in enumerate(("base", "end")):
                w.write_frame(bus, can.Message(timestamp=1.7e9 + i * 1e-3 + k * 1e-4, arbitration_id=0x100 + k,
                                               is_extended_id=False, data=i.to_bytes(8, "little"), is_rx=k == 0))
    return [p for p in rotated_files(path)]


def test_read_capture_follows_the_sequence_across_files_and_finds_a_missing_one(tmp_path):
    paths = _rotated_capture(tmp_path / "capture.mcap", 3000)
    assert len(paths) >= 4
    t_mid = 1.7e9 + 1.5005  # a snapshot half way (between frames 1500 and 1501), on the bus clock
    cap = read_capture(paths, {"base": [t_mid]})
    assert cap["frames_by_bus"] == {"base": 3000, "end": 3000} and cap["rx"] == {"base": 3000, "end": 0}
    assert cap["sequence_gaps"] == {"base": 0, "end": 0}
    assert [f["segment"] for f in cap["files"]] == list(range(1, len(paths) + 1))
    assert cap["rx_up_to"]["base"] == {round(t_mid * 1e9): 1501}  # frames 0..1500 are at or before it
    for prev, nxt in zip(cap["files"], cap["files"][1:]):
        for bus in nxt["first_sequence"]:
            assert nxt["first_sequence"][bus] == prev["last_sequence"][bus] + 1
    # a file lost from the middle of the set: its segment is missing and each bus has a gap where it was
    without = read_capture(paths[:1] + paths[2:], {})
    assert [f["segment"] for f in without["files"]] == [1] + list(range(3, len(paths) + 1))
    assert without["sequence_gaps"] == {"base": 1, "end": 1} and without["files"][1]["sequence_gaps"] == 2
    # ... and the first file lost: the frames no longer start at 1
    assert read_capture(paths[1:], {})["sequence_gaps"] == {"base": 1, "end": 1}


def test_the_soak_rotates_its_capture_so_the_first_file_ends_within_the_warm_up():
    assert default_rotate_seconds(600.0) == ROTATE_S == 60.0  # the standard soak: ten files
    assert default_rotate_seconds(90.0) == warmup_s(90.0) / 2 == 11.25
    assert default_rotate_seconds(2.0) == 1.0  # the least the gateway accepts
    for wall in (30.0, 90.0, 300.0, 600.0, 3600.0):
        assert default_rotate_seconds(wall) <= warmup_s(wall) / 2


def test_the_report_has_every_field(soak):
    out, res = soak
    assert {c["criterion"] for c in res["criteria"]} == CRITERIA
    for c in res["criteria"]:
        assert c["threshold"] and c["value"] is not None, c["criterion"]
    for key in ("p50_us", "p99_us", "max_us", "overruns", "overrun_fraction", "deadline_us", "over_budget",
                "over_budget_fraction", "budget_us"):
        assert key in res["compute"] and key in res["benchmark"], key
    # the deadline the soak is judged on is the DBC's, the same in the daemon and in the benchmark
    assert res["compute"]["deadline_us"] == res["benchmark"]["deadline_us"] == pytest.approx(634.4, abs=0.1)
    for key in ("cycles", "overruns", "real_time_factor", "slip_s", "longest_cycle_ms", "laps"):
        assert key in res["plant"], key
    assert res["plant"]["task"] == "patrol" and res["plant"]["realtime"] is True  # `heavylift plant` itself
    assert "whole run" in res["compute"]["percentiles"]
    mem = res["memory"]["per_process"]
    assert set(mem) == set(res["processes"])
    for name, m in mem.items():
        assert m["start_mib"] > 0 and m["end_mib"] > 0 and m["slope_mib_per_min"] is not None, name
    assert json.loads((out / "results.json").read_text())["criteria"] == res["criteria"]
    text = (out / "results.md").read_text()
    for c in CRITERIA:
        assert f"| {c} |" in text


def test_interruptions_ignore_start_up_and_the_stop():
    events = [[0.0, "wait_nodes -> enabling"], [0.01, "enabling -> safe_hold (stale_feedback)"],
              [0.5, "safe_hold -> enabling"], [0.6, "enabling -> running"], [1.0, "mode hold -> position"],
              [9.0, "running -> safe_hold (shutdown)"], [9.5, "safe_hold -> disabled"]]
    assert interruptions(events) == []
    drive_fault = [3.0, "running -> safe_hold (drive)"]
    assert interruptions(events[:5] + [drive_fault]) == [drive_fault]
    assert interruptions(events[:2]) == [[None, "never reached running"]]


def test_the_gateway_gets_a_cpu_of_its_own_and_the_others_the_rest(monkeypatch):
    from heavylift.virtual_bus.rig.soak import gateway_soak

    monkeypatch.setattr(gateway_soak.os, "sched_getaffinity", lambda pid: {0, 1, 2, 3})
    assert gateway_soak.cpu_split("auto") == ("3", "0,1,2")
    assert gateway_soak.cpu_split("2-3") == ("2,3", "0,1")
    assert gateway_soak.cpu_split("none") == ("none", "none")
    for bad, why in (("0-3", "at least one left"), ("7", "among"), ("x", "use auto, none or a list")):
        with pytest.raises(ValueError, match=why):
            gateway_soak.cpu_split(bad)
    monkeypatch.setattr(gateway_soak.os, "sched_getaffinity", lambda pid: {0})
    assert gateway_soak.cpu_split("auto") == ("none", "none")  # one CPU: nothing to split
    assert gateway_soak.affinity_prefix("none") == []
