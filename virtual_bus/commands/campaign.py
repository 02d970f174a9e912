"""`heavylift campaign`: a Monte Carlo grid of `heavylift sim` runs on Dask distributed.

Seeds x the grid's axes (virtual_bus/rig/campaign/grid.py: payload, friction case, sea state, plant
variation), each run a full sim (the sim command's own run function), on a LocalCluster of this
machine's cores or an existing cluster (`--scheduler`). Dask loads only when the command runs:
`heavylift gateway` and `heavylift --help` never import it.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import time
from pathlib import Path

from heavylift.gateway.cli_args import CommandError, Number, OutputDir, seconds
from heavylift.gateway.progress import Progress, add_progress
from heavylift.virtual_bus.commands import add_friction_file, add_plant_friction
from heavylift.virtual_bus.rig.campaign.grid import AXES, MAX_RUNS, NameList, expand, seed_range

log = logging.getLogger("heavylift.campaign")
DEFAULT_SEEDS = 5


def scheduler_address(text: str) -> str:
    """tcp://HOST:PORT (a `dask scheduler`'s address)."""
    expected = "expected tcp://HOST:PORT, a running dask scheduler's address"
    rest = text[len("tcp://"):] if text.startswith("tcp://") else None
    host, _, port = (rest or "").rpartition(":")
    if rest is None or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(f"{text!r} is not a scheduler address; {expected}")
    return text


scheduler_address.__name__ = "address"


def register(subparsers) -> None:
    p = subparsers.add_parser("campaign", help="Monte Carlo campaign: seeds x payload x friction x sea state, "
                                               "each a full sim run, on Dask distributed")
    p.add_argument("--seeds", type=Number("seeds", 1, MAX_RUNS, integer=True), default=None, metavar="N",
                   help=f"seeds 0 to N-1 (default {DEFAULT_SEEDS})")
    p.add_argument("--seed", type=seed_range, default=None, metavar="A-B", help="seeds A to B inclusive")
    for axis in AXES:
        p.add_argument(axis.option, dest=axis.name, type=axis.parse or NameList(axis.option, axis.choices),
                       default=None, metavar=axis.metavar or ",".join(axis.choices),
                       help=f"{axis.help} (default {','.join(axis.default)})")
    add_plant_friction(p)
    add_friction_file(p)
    p.add_argument("--duration", type=seconds(1e6), default=None, metavar="S",
                   help="stop each run after S simulated seconds (default: the task's own length)")
    p.add_argument("--out", type=OutputDir("campaign's results"), default=None,
                   help="output folder; a rerun with the same folder skips the runs already done "
                        "(default: a new folder under runs/)")
    p.add_argument("--workers", type=Number("worker processes", 1, 256, integer=True), default=os.cpu_count() or 1,
                   help="worker processes of the local cluster, one thread each (default: this machine's cores)")
    p.add_argument("--scheduler", type=scheduler_address, default=None, metavar="tcp://HOST:PORT",
                   help="run on an existing Dask cluster instead of a local one")
    p.add_argument("--strict", action="store_true", help="exit 1 if any run failed (default: only if none completed)")
    add_progress(p)
    p.set_defaults(handler=run)


def _grid(args):
    if args.seeds is not None and args.seed is not None:
        raise CommandError("--seeds and --seed both given; expected one of them (N seeds from 0, or a range A-B)")
    first, last = args.seed if args.seed is not None else (0, (args.seeds or DEFAULT_SEEDS) - 1)
    try:
        return expand(range(first, last + 1), {a.name: getattr(args, a.name) for a in AXES})
    except ValueError as e:
        raise CommandError(f"the grid is too large: {e}") from None


def run(args) -> int:
    from heavylift.virtual_bus.commands.sim import simulated_duration
    from heavylift.virtual_bus.rig.campaign import report
    from heavylift.virtual_bus.rig.campaign.execute import client_for, run_grid
    from heavylift.virtual_bus.rig.campaign.store import Store

    runs = _grid(args)
    options = {}
    if args.plant_friction is not None:  # read here, once: the workers get its contents, not a path
        from heavylift.dbc.machine import load_machine
        from heavylift.virtual_bus.plant.plant_friction import load_plant_friction

        options["plant_friction_file"] = load_plant_friction(args.plant_friction, load_machine())
    if args.friction_file is not None:  # the gateway reads it as its [friction] file: workers share this filesystem
        options["friction_file"] = str(Path(args.friction_file).resolve())
    out = args.out or Path("runs") / f"campaign-{time.strftime('%Y%m%d-%H%M%S')}"
    start = time.perf_counter()
    with contextlib.ExitStack() as stack:
        try:
            client = stack.enter_context(client_for(args.scheduler, args.workers))
        except OSError as e:  # distributed raises OSError (a TimeoutError) when no scheduler answers
            raise CommandError(f"cannot reach the Dask scheduler at {args.scheduler}: {' '.join(str(e).split())}; "
                               "expected a running `dask scheduler` with workers") from None
        n_workers = len(client.scheduler_info()["workers"])
        where = (f"the cluster at {args.scheduler} ({n_workers} workers)" if args.scheduler
                 else f"a local cluster of {n_workers} worker processes")
        out.mkdir(parents=True, exist_ok=True)
        store = Store(out)
        todo = [r for r in runs if not store.done(r)]
        log.info("campaign: %d runs, %d done before, %d to run on %s -> %s", len(runs), len(runs) - len(todo),
                 len(todo), where, out)
        durations = {r.key: simulated_duration(r.config(args.duration, **options)) for r in todo}
        counts = {"done": 0, "failed": 0}
        with Progress(sum(durations.values()), mode=args.progress, desc="heavylift campaign") as progress:
            def on_done(r, ok: bool) -> None:  # the runs' simulated seconds, as each finishes
                counts["done"] += 1
                counts["failed"] += not ok
                progress.advance(durations[r.key], f"{counts['done']}/{len(todo)} runs, {counts['failed']} failed")

            outcome = run_grid(client, runs, store, args.duration, options=options, on_done=on_done,
                               on_tick=lambda: progress.update(progress.done))
    skipped = {r.key for r in outcome.skipped}
    rows = [store.row(r, resumed=r.key in skipped) for r in runs]
    store.write_table(rows)
    seeds = sorted({r.seed for r in runs})
    title = (f"heavylift campaign: seeds {seeds[0]}-{seeds[-1]}, "
             + ", ".join(f"{a.name} {','.join(getattr(args, a.name) or a.default)}" for a in AXES)
             + (f", {args.duration:g} s runs" if args.duration is not None else "")
             + (f", plant friction {args.plant_friction}" if args.plant_friction is not None else "")
             + (f", commissioned friction {args.friction_file}" if args.friction_file is not None else ""))
    md, _ = report.write(out, rows, title=title, wall_s=time.perf_counter() - start, workers=where)
    print(md.read_text(), end="")
    print(f"{len(outcome.ran)} ran, {len(outcome.skipped)} done before, {len(outcome.failed)} failed; "
          f"results in {out}/")
    completed = sum(r["status"] == "ok" for r in rows)
    return 1 if completed == 0 or (args.strict and outcome.failed) else 0
