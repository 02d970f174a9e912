"""`heavylift faults`: seeded fault campaigns on the simulated closed loop."""

from __future__ import annotations

import logging
import time
from pathlib import Path

from heavylift.gateway.cli_args import SEED, OutputDir
from heavylift.gateway.progress import Progress, add_progress

log = logging.getLogger("heavylift.faults")
CAMPAIGNS = ("all", "comms", "drives", "sensors", "bus", "integrity", "estop", "gateway", "contact")


def register(subparsers) -> None:
    p = subparsers.add_parser("faults", help="fault campaigns: the closed loop under injected faults, judged by rules")
    p.add_argument("--campaign", choices=CAMPAIGNS, default="all", help="fault family to run (default: all)")
    p.add_argument("--seed", type=SEED, default=0, help="seeds the plant, the fault moments and the faults (default 0)")
    p.add_argument("--out", type=OutputDir("campaign's results"), default=None,
                   help="output folder (default: runs/faults-<campaign>-<payload>-seed<N>)")
    p.add_argument("--payload", choices=("light", "heavy"), default="light",
                   help="the payload every fault's closed loop carries (default light)")
    p.add_argument("--short", action="store_true", help="the short form (as in the test suite)")
    p.add_argument("--only", default=None, metavar="NAME", help="run only the faults whose name contains NAME")
    p.add_argument("--no-capture", action="store_true", help="do not write an MCAP capture per fault")
    add_progress(p)
    p.set_defaults(handler=run)


def run(args) -> int:
    # the simulation stack loads only when the command runs: `heavylift --help` stays quick
    from heavylift.virtual_bus.rig.faults import report
    from heavylift.virtual_bus.rig.faults.campaign import Campaign
    from heavylift.virtual_bus.rig.faults.catalog import campaign

    out = args.out or Path("runs") / f"faults-{args.campaign}-{args.payload}-seed{args.seed}"
    faults = campaign(args.campaign, short=args.short, payload=args.payload)
    if args.only:
        faults = [f for f in faults if args.only in f.name]
    if not faults:
        raise SystemExit(f"heavylift faults: --only {args.only!r} matches no fault of campaign {args.campaign}; "
                         "expected part of a fault's name (see the campaign's results.md)")
    runner = Campaign(args.seed, payload=args.payload, out=out / "captures", capture=not args.no_capture)
    start = time.perf_counter()
    results = []
    try:
        # a fault's simulated length depends on its recovery: the progress counts faults
        with Progress(len(faults), mode=args.progress, desc="heavylift faults", unit="faults") as progress:
            for fault in faults:
                r = runner.run(fault)
                log.info("%-26s %s (%.1f s wall)", fault.name, "PASS" if r.passed else "FAIL " + "; ".join(r.failures),
                         r.wall_s)
                results.append(r)
                progress.advance(1, f"{sum(not x.passed for x in results)} failed")
    finally:
        runner.close()
    wall = time.perf_counter() - start
    _, md = report.write(out, results, campaign=args.campaign, seed=args.seed, wall_s=wall,
                         payload=args.payload)
    print(md.read_text(), end="")
    print(f"results in {out}/")
    return 0 if all(r.passed for r in results) else 1
