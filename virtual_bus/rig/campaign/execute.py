"""Running the grid on a Dask client: submit what is not done, collect each run as it finishes.

Dask does the scheduling (a LocalCluster of processes by default, or an existing cluster): one task per
run, no retries of a run that raised (the sim is deterministic: it would raise again). A worker lost
mid-run makes Dask move the task to another worker, up to `distributed.scheduler.allowed-failures`
times; then the run is recorded as failed (KilledWorker) like any other error, and the campaign goes on.
"""

from __future__ import annotations

import contextlib
import logging
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

from heavylift.virtual_bus.rig.campaign.grid import Run
from heavylift.virtual_bus.rig.campaign.run import run_one
from heavylift.virtual_bus.rig.campaign.store import Store

log = logging.getLogger("heavylift.campaign")


@dataclass
class Outcome:
    ran: list[Run] = field(default_factory=list)  # completed now
    failed: list[tuple[Run, str]] = field(default_factory=list)
    skipped: list[Run] = field(default_factory=list)  # completed by an earlier campaign (resume)


WORKER_WAIT_S = 60.0  # s: for the first worker of an external cluster


@contextlib.contextmanager
def client_for(scheduler: str | None, workers: int) -> Iterator:
    """A Dask client: on `scheduler` (tcp://HOST:PORT) if given, else on a LocalCluster of `workers`
    processes with one thread each (the simulation holds the GIL: threads would not run in parallel)."""
    from distributed import Client, LocalCluster

    # Dask's scheduler and nannies log every connection at INFO in this process: its warnings only,
    # unless the command runs with -vv
    if logging.getLogger().getEffectiveLevel() > logging.DEBUG:
        logging.getLogger("distributed").setLevel(logging.WARNING)
    if scheduler is not None:
        with Client(scheduler) as client:  # waits distributed.comm.timeouts.connect (30 s) for it
            # a scheduler answers before its workers have joined: wait for one, so the campaign
            # reports the cluster it ran on and never waits for ever on an empty one
            try:
                client.wait_for_workers(1, timeout=WORKER_WAIT_S)
            except TimeoutError:
                raise TimeoutError(f"no worker joined it within {WORKER_WAIT_S:g} s") from None
            yield client
        return
    # a run goes to a worker only when the worker is free (saturation 1): a run never waits queued
    # behind another on a worker that may die, and a lost worker takes only the run it was running
    import dask

    with dask.config.set({"distributed.scheduler.worker-saturation": 1.0}), \
            LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                         silence_logs=logging.WARNING) as cluster, Client(cluster) as client:
        yield client


def error_text(exc: BaseException) -> str:
    """One line for runs.csv: the exception's type and message."""
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def run_grid(client, runs: list[Run], store: Store, duration_s: float | None, *, options: dict | None = None,
             on_done: Callable[[Run, bool], None] | None = None, on_tick: Callable[[], None] | None = None,
             tick_s: float = 1.0, task: Callable = run_one) -> Outcome:
    """Run every run of `runs` without a summary in `store` on `client`; record each as it finishes.
    `on_done(run, ok)` after each, `on_tick()` every `tick_s` seconds while none finishes (the progress
    display: a line every few seconds in a CI log even while every run is long); `task` is the worker's
    function (a test's stand-in); `options`: the campaign's SimConfig fields for every run, sent to the task
    only when there are any."""
    from distributed import wait

    outcome = Outcome()
    todo = []
    for run in runs:
        (outcome.skipped if store.done(run) else todo).append(run)
    # a key of its own per submission: on a shared cluster, another campaign's run of the same grid
    # point is another task
    tag = uuid.uuid4().hex[:8]
    extra = (options,) if options else ()
    futures = {client.submit(task, run.as_dict(), duration_s, *extra, key=f"sim-{run.key}-{tag}", retries=0): run
               for run in todo}
    pending = set(futures)
    while pending:
        try:
            finished, pending = wait(pending, timeout=tick_s, return_when="FIRST_COMPLETED")
        except TimeoutError:  # none finished within tick_s
            if on_tick is not None:
                on_tick()
            continue
        for future in sorted(finished, key=lambda f: futures[f].key):
            run = futures[future]
            try:
                result = future.result()
            except Exception as exc:  # noqa: BLE001 - any run's failure is recorded, the campaign goes on
                error = error_text(exc)
                log.warning("%s failed: %s", run.key, error)
                store.record_failure(run, error)
                outcome.failed.append((run, error))
                ok = False
            else:
                store.record_ok(run, result)
                outcome.ran.append(run)
                ok = True
            future.release()
            if on_done is not None:
                on_done(run, ok)
    return outcome
