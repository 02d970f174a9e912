"""One campaign run, as a Dask task: the sim command's own run function, timed, with where it ran.

It returns the summary instead of writing it: the worker may be another machine, the client owns the
output folder. Its frames depend on the run's seed only (the sim is deterministic), never on the worker.
"""

from __future__ import annotations

import os
import socket
import time


def where() -> dict:
    """This process: host, pid and, inside a Dask worker, the worker's address."""
    try:
        from distributed import get_worker

        address = get_worker().address
    except (ImportError, ValueError):  # not in a worker (a test calling it directly, the client)
        address = ""
    return {"host": socket.gethostname(), "pid": os.getpid(), "worker": address}


def run_one(spec: dict, duration_s: float | None, options: dict | None = None) -> dict:
    """Run the sim for one grid point (`Run.as_dict()`) with the campaign's `options` (SimConfig fields);
    return {"summary", "cpu_seconds", "wall_seconds", where}."""
    from heavylift.virtual_bus.commands.sim import simulate
    from heavylift.virtual_bus.rig.campaign.grid import AXES, Run

    run = Run(spec["seed"], tuple((a.name, spec[a.name]) for a in AXES))
    cpu, wall = time.thread_time(), time.perf_counter()  # the task's own thread: one task per worker thread
    summary = simulate(run.config(duration_s, **(options or {})), None, plot=False, capture=False)
    return {"summary": summary, "cpu_seconds": time.thread_time() - cpu,
            "wall_seconds": time.perf_counter() - wall, **where()}
