"""`heavylift campaign` end to end on Dask: a tiny real grid on a LocalCluster, resume, a failing run,
and an external cluster (`dask scheduler` + `dask worker` as processes). Runs of 1 s simulated."""

import csv
import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from heavylift.gateway.cli import main
from heavylift.virtual_bus.rig.campaign.grid import expand
from heavylift.virtual_bus.rig.campaign.store import Store, read_table

BIN = Path(sys.executable).parent


def _table(out: Path) -> list[dict]:
    return read_table(out / "runs.csv")


def test_a_tiny_campaign_writes_everything_and_a_rerun_skips_it(tmp_path, capsys):
    out = tmp_path / "c"
    argv = ["campaign", "--seeds", "2", "--payload", "light", "--duration", "1", "--workers", "2",
            "--out", str(out), "--progress", "none"]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "2 ran, 0 done before, 0 failed" in printed
    rows = _table(out)
    assert [r["key"] for r in rows] == ["light-compensated-calm-nominal-seed0", "light-compensated-calm-nominal-seed1"]
    for row in rows:
        assert row["status"] == "ok" and row["error"] == "" and row["resumed"] is False
        summary = json.loads((out / "runs" / row["key"] / "summary.json").read_text())
        assert summary["seed"] == row["seed"] and summary["payload"] == "light" and summary["cycles"] == 1000
        assert row["max_tracking_error_m"] == pytest.approx(summary["max_tracking_error_m"])
        assert row["cpu_seconds"] > 0 and row["wall_seconds"] > 0 and row["real_time_factor"] > 0
        assert row["pid"] != os.getpid() and row["worker"].startswith("tcp://127.0.0.1:")  # ran on a worker
    # the seeds differ, so the runs do
    assert rows[0]["max_tracking_error_m"] != rows[1]["max_tracking_error_m"]
    md = (out / "results.md").read_text()
    assert "| light | compensated | calm | nominal | 2 | 2 |" in md and "median / p90 / max" in md
    png = out / "campaign.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and 5_000 < png.stat().st_size < 100_000

    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("summary.json")}
    assert main(argv) == 0
    assert "0 ran, 2 done before, 0 failed" in capsys.readouterr().out
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("summary.json")} == stamps
    again = _table(out)
    assert all(r["resumed"] is True and r["status"] == "ok" for r in again)
    assert [r["max_tracking_error_m"] for r in again] == [r["max_tracking_error_m"] for r in rows]


def _raises_for_seed_1(spec, duration_s):
    if spec["seed"] == 1:
        raise RuntimeError("the plant exploded | on purpose")
    from heavylift.virtual_bus.rig.campaign.run import run_one

    return run_one(spec, duration_s)


def test_a_run_that_raises_is_recorded_and_the_others_complete(tmp_path):
    from distributed import Client, LocalCluster

    from heavylift.virtual_bus.rig.campaign import report
    from heavylift.virtual_bus.rig.campaign.execute import run_grid

    runs = expand(range(3), {"payload": ("light",)})
    store = Store(tmp_path)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        outcome = run_grid(client, runs, store, 0.3, task=_raises_for_seed_1)
    assert sorted(r.seed for r in outcome.ran) == [0, 2]
    assert [(r.seed, e) for r, e in outcome.failed] == [(1, "RuntimeError: the plant exploded | on purpose")]
    rows = [store.row(r) for r in runs]
    assert [r["status"] for r in rows] == ["ok", "failed", "ok"]
    assert rows[1]["error"] == "RuntimeError: the plant exploded | on purpose"
    assert not (tmp_path / "runs" / runs[1].key / "summary.json").exists()  # a rerun tries it again
    md = report.markdown(rows, title="t", wall_s=1.0, workers="w")
    assert "| 3 | 2 |" in md and "## Failed runs" in md and "the plant exploded / on purpose" in md
    # the failure is retried by a rerun, and replaced once it succeeds
    store.record_ok(runs[1], {"summary": json.loads((tmp_path / "runs" / runs[0].key / "summary.json").read_text()),
                              "cpu_seconds": 1.0, "wall_seconds": 1.0, "worker": "w", "pid": 1, "host": "h"})
    assert store.row(runs[1])["status"] == "ok" and store.row(runs[1])["error"] == ""


def _dies_for_seed_1(spec, duration_s):
    """A worker that dies mid-run (as if killed or out of memory) on seed 1; the others return at once."""
    if spec["seed"] == 1:
        time.sleep(1.0)  # mid-run: the worker has told the scheduler of the run before this one
        os._exit(3)
    return {"summary": {"seed": spec["seed"], "tracking_ok": True, "inserted": False}, "cpu_seconds": 0.0,
            "wall_seconds": 0.0, "worker": "w", "pid": os.getpid(), "host": "h"}


def test_a_lost_worker_is_a_failed_run_and_the_campaign_goes_on(tmp_path):
    import dask
    from distributed import Client, LocalCluster

    from heavylift.virtual_bus.rig.campaign.execute import run_grid

    runs = expand(range(3), {"payload": ("light",)})
    store = Store(tmp_path)
    # no second chance on another worker: the first loss fails the run (the default moves it up to 3
    # times); one run on the worker at a time, as client_for sets it: the loss takes only that run
    with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                          "distributed.scheduler.worker-saturation": 1.0}), \
            LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        outcome = run_grid(client, runs, store, 0.3, task=_dies_for_seed_1)
    assert sorted(r.seed for r in outcome.ran) == [0, 2]
    ((lost, error),) = outcome.failed
    assert lost.seed == 1 and error.startswith("KilledWorker")
    assert store.row(lost)["status"] == "failed" and store.row(lost)["error"].startswith("KilledWorker")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_against_an_external_cluster_the_worker_runs_the_runs(tmp_path):
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    logs = tmp_path / "logs"
    logs.mkdir()
    scheduler = subprocess.Popen([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                  "--no-dashboard"], stdout=subprocess.DEVNULL,
                                 stderr=open(logs / "scheduler.log", "w"))
    worker = None
    try:
        # the worker without a nanny: the process that runs the tasks is the one started here
        worker = subprocess.Popen([str(BIN / "dask"), "worker", address, "--nthreads", "1", "--no-nanny",
                                   "--no-dashboard"], stdout=subprocess.DEVNULL,
                                  stderr=open(logs / "worker.log", "w"))
        out = tmp_path / "c"
        done = subprocess.run([str(BIN / "heavylift"), "campaign", "--scheduler", address, "--seeds", "2",
                               "--payload", "light", "--duration", "1", "--out", str(out)],
                              capture_output=True, text=True, timeout=240)
        assert done.returncode == 0, done.stderr + (logs / "worker.log").read_text()
        assert "2 ran, 0 done before, 0 failed" in done.stdout
        assert f"the cluster at {address} (1 workers)" in (out / "results.md").read_text()
        rows = _table(out)
        assert len(rows) == 2 and all(r["status"] == "ok" for r in rows)
        assert {r["pid"] for r in rows} == {worker.pid}  # the hand-started worker ran both, not the client
        assert all(r["worker"].startswith("tcp://127.0.0.1:") and r["worker"] != address for r in rows)
    finally:
        for proc in (worker, scheduler):
            if proc is not None:
                proc.terminate()
                try:
                    proc.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    proc.kill()


def test_an_unreachable_scheduler_is_one_line_and_writes_nothing(tmp_path):
    out = tmp_path / "c"
    done = subprocess.run([str(BIN / "heavylift"), "campaign", "--scheduler", f"tcp://127.0.0.1:{_free_port()}",
                           "--out", str(out)], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "2s"})
    assert done.returncode == 2 and done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("heavylift campaign: cannot reach the Dask scheduler at"), lines
    assert "expected a running `dask scheduler`" in lines[0] and not out.exists()
