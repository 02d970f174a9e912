"""`heavylift soak bus`: one virtual bus at 100 % load for a long simulated time, checked against the timing model.
`heavylift soak gateway`: the gateway daemon in real time for ten wall minutes, as separate processes."""

from __future__ import annotations

import json
import time
from pathlib import Path

from heavylift.gateway.cli_args import OutputDir, Number, seconds
from heavylift.gateway.config import LOGICAL_BUSES
from heavylift.gateway.progress import Progress, add_progress

HOUR = 3600.0


def register(subparsers) -> None:
    p = subparsers.add_parser("soak", help="soak tests: the virtual bus at 100 %% load for a simulated hour, "
                                           "the gateway in real time for ten wall minutes")
    kinds = p.add_subparsers(dest="soak_kind", required=True)
    b = kinds.add_parser("bus", help="the bus's DBC schedule plus a lowest-priority filler: no frame lost, "
                                     "arbitration and latency as the timing model predicts, memory flat")
    b.add_argument("--sim-seconds", type=seconds(1e7), default=HOUR, help="simulated seconds (default 3600)")
    b.add_argument("--bus", choices=LOGICAL_BUSES, default="base", help="which bus's schedule (default base)")
    b.add_argument("--out", type=OutputDir("soak's results"), default=None,
                   help="write results.json here (default runs/soak-bus-<bus>)")
    add_progress(b)
    b.set_defaults(handler=run)
    g = kinds.add_parser("gateway", help="buses, plant and gateway as separate processes in real time: overruns "
                                         "against the benchmark, memory flat, capture complete")
    g.add_argument("--wall-seconds", type=seconds(1e6), default=600.0, help="wall seconds of soak (default 600)")
    g.add_argument("--payload", choices=("heavy", "light"), default="heavy")
    g.add_argument("--out", type=OutputDir("soak's results"), default=None,
                   help="results, capture and logs here (default runs/soak-gateway)")
    g.add_argument("--bench-seconds", type=seconds(3600.0, zero=True), default=5.0,
                   help="simulated seconds of the benchmark's compute measurement first, the reference (0: skip)")
    # the gateway's [capture] range; the soak's own minimum (MIN_ROTATE_S) is checked when it runs
    g.add_argument("--capture-rotate-seconds", type=Number("seconds", 1.0, 7 * 24 * 3600.0), default=None, metavar="S",
                   help="the gateway's capture rotation, as deployed: a new capture file every S seconds (default 60, "
                        "or half the memory fit's warm-up in a run under 480 s; at least 1)")
    g.add_argument("--gateway-sched", default=None, metavar="fifo:N|rr:N|none",
                   help="the gateway's scheduling (default fifo:50, as gateway/deploy/heavylift-gateway.service)")
    g.add_argument("--bus-sched", default=None, metavar="fifo:N|rr:N|none",
                   help="the bus servers' scheduling (default fifo:50: they stand for CAN hardware)")
    g.add_argument("--gateway-cpus", default="auto", metavar="auto|none|LIST",
                   help="the gateway's CPUs, the buses and the plant on the others (default auto: the last CPU, "
                        "as the systemd unit's CPUAffinity; none: no pinning)")
    add_progress(g)
    g.set_defaults(handler=run_gateway)


def run(args) -> int:
    from heavylift.virtual_bus.rig.soak.bus_soak import soak_bus  # the bus stack loads only when the command runs

    out = args.out or Path("runs") / f"soak-bus-{args.bus}"
    start = time.perf_counter()
    with Progress(args.sim_seconds, mode=args.progress, desc=f"heavylift soak bus {args.bus}") as progress:
        # soak_bus reports 60 times a run: the simulated time and the load so far
        report = soak_bus(args.sim_seconds, bus=args.bus,
                          progress=lambda t, load: progress.update(t, f"load {load:.1%}"))
    wall = time.perf_counter() - start
    out.mkdir(parents=True, exist_ok=True)
    data = report.as_dict() | {"wall_s": wall}
    (out / "results.json").write_text(json.dumps(data, indent=2) + "\n")
    print(table(report, wall))
    print(f"results in {out}/")
    return 0 if report.passed else 1


def table(report, wall: float) -> str:
    r = report
    lines = [f"bus soak `{r.bus}`: {r.sim_seconds:.0f} s simulated in {wall:.0f} s wall: "
             f"{'PASS' if r.passed else 'FAIL'}", "",
             "| check | result |", "|---|---|",
             f"| load (busy / elapsed) | {r.load:.4%} |",
             f"| frames delivered (of them filler) | {r.frames} ({r.filler_frames}) |",
             f"| lost / out of order / corrupted | {r.lost} / {r.out_of_order} / {r.corrupted} |",
             f"| arbitration: a higher-priority frame was waiting | {r.arbitration_violations} |",
             f"| frame times off the model / busy time vs model | {r.duration_mismatches} / "
             f"{r.busy_time_s:.6f} s vs {r.model_busy_time_s:.6f} s |",
             f"| latencies over their worst-case bound | {r.latency_over_bound} |",
             f"| resident memory start / end, growth after the first tenth | {r.rss_mib[0]:.1f} / "
             f"{r.rss_mib[-1]:.1f} MiB, {r.memory_growth_mib:+.2f} MiB |",
             "| queue high water (limit) | " + ", ".join(f"{k} {v} ({r.queue_limits.get(k, '-')})"
                                                       for k, v in r.queue_high_water.items()) + " |",
             "", "| ID | message | frames | max queueing latency | worst-case bound |", "|---|---|---|---|---|"]
    for i in r.ids:
        bound = "-" if i.name == "FILLER" else f"{i.bound_s * 1e6:.1f} us"
        lines.append(f"| 0x{i.frame_id:03X} | {i.name} | {i.frames} | {i.max_latency_s * 1e6:.1f} us | {bound} |")
    return "\n".join(lines)


def run_gateway(args) -> int:
    from heavylift.virtual_bus.rig.soak.gateway_soak import (BUS_SCHED, GATEWAY_SCHED, MIN_ROTATE_S, cpu_split, sched_prefix,
                                             soak_gateway)
    from heavylift.virtual_bus.rig.soak.gateway_soak_verdict import table

    if args.capture_rotate_seconds is not None and not args.capture_rotate_seconds >= MIN_ROTATE_S:
        raise SystemExit(f"heavylift soak gateway: --capture-rotate-seconds {args.capture_rotate_seconds:g} is too "
                         f"short; expected at least {MIN_ROTATE_S:g} seconds")
    gateway_sched, bus_sched = args.gateway_sched or GATEWAY_SCHED, args.bus_sched or BUS_SCHED
    try:
        sched_prefix(gateway_sched), sched_prefix(bus_sched), cpu_split(args.gateway_cpus)
    except ValueError as e:
        raise SystemExit(f"heavylift soak gateway: {e}") from None
    out = args.out or Path("runs") / "soak-gateway"
    start = time.perf_counter()
    with Progress(args.wall_seconds, mode=args.progress, desc="heavylift soak gateway", unit="s soaked") as progress:
        results = soak_gateway(out, payload=args.payload, wall_seconds=args.wall_seconds,
                               bench_seconds=args.bench_seconds, gateway_sched=gateway_sched, bus_sched=bus_sched,
                               rotate_seconds=args.capture_rotate_seconds, gateway_cpus=args.gateway_cpus,
                               progress=lambda line: print(line, flush=True), on_wall=progress.update)
    print(table(results))
    print(f"results in {out}/ ({time.perf_counter() - start:.0f} s wall in all)")
    return 0 if results["passed"] else 1
