"""`heavylift experiment`: the paper's experiments (figures 7-11, Table I) and the friction-robustness study."""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path

from heavylift.gateway.cli_args import SEED, Number, OutputDir
from heavylift.gateway.progress import Progress, add_progress
from heavylift.virtual_bus.commands import add_plant_options, add_sea_state, plant_options

log = logging.getLogger("heavylift.experiment")

# names only: the experiment suite (MuJoCo, Pinocchio, scipy) loads when the command runs;
# tests/experiments keeps them equal to gateway.experiments.suite.EXPERIMENTS
NAMES = ("tracking", "repeatability", "estimator", "fit", "robustness")
CHOICES = {**{n: (n,) for n in NAMES}, "all": NAMES}


def register(subparsers) -> None:
    p = subparsers.add_parser("experiment", help="run the paper's experiments in simulation and compare with the paper")
    p.add_argument("which", choices=tuple(CHOICES),
                   help="tracking (fig. 7, 8), repeatability (fig. 9), estimator (fig. 10), fit (fig. 11, Table I), "
                        "robustness (other friction forms, drift), all")
    p.add_argument("--out", type=OutputDir("experiments' results"), default=None,
                   help="output folder (default: a new folder under runs/)")
    p.add_argument("--quick", action="store_true", help="reduced forms: shorter tasks, fewer repetitions")
    p.add_argument("--seed", type=SEED, default=0)
    add_sea_state(p)
    add_plant_options(p)
    p.add_argument("--jobs", type=Number("worker processes", 1, 64, integer=True), default=min(2, os.cpu_count() or 1),
                   help="closed-loop runs in parallel worker processes (default: up to 2)")
    p.add_argument("--keep-runs", action="store_true", help="also save the runs (runs.pkl) for re-analysis")
    add_progress(p)
    p.set_defaults(handler=run)


def run(args) -> int:
    from heavylift.virtual_bus.rig.experiments.suite import run_experiments

    friction_file, variation = plant_options(args)
    out = args.out or Path("runs") / f"{time.strftime('%Y%m%d-%H%M%S')}-experiment-{args.which}"
    names = CHOICES[args.which]

    # the runs are known only once the suite has planned them (on_plan); their lengths vary: it counts runs
    with Progress(0, mode=args.progress, desc="heavylift experiment", unit="runs") as progress:
        def on_run(res):
            log.info("%s: %.1f s simulated in %.1f s wall", res.scenario.key, res.sim_s, res.wall_s)
            progress.advance(1)

        def on_plan(n: int) -> None:
            progress.total = float(n)

        results = run_experiments(names, out, quick=args.quick, seed=args.seed, jobs=max(1, args.jobs), log=on_run,
                                  keep_runs=args.keep_runs, sea_state=args.sea_state, on_plan=on_plan,
                                  plant_friction_file=friction_file, plant_variation=variation)
    print((out / "results.md").read_text(), end="")
    print(f"results in {out}/ ({results['wall_s']:.0f} s wall)")
    return 0
