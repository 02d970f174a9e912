"""CPU time of one `Controller.step`, compiled against pure Python, on the inputs of a real run.

    python benchmarks/bench_controller.py [--payload heavy] [--seconds 3] [--rounds 5] [--before TREE]

A closed-loop simulated run (compensated friction) records every call the gateway
cycle makes into its controller (step(now, meas) and restart(q)). Each round replays
that recording into a fresh controller in a fresh process, once compiled and once
under HEAVYLIFT_PURE=1, alternated, and times every step in thread CPU time and in
wall time. The table gives the medians over the rounds of each process's p50, p99 and
max, and the ratio of each row's CPU p50 to the first row's: the baseline measured in
the same run. The step includes Pinocchio and the friction compensator; the net
columns subtract the compensator's torque() call, timed apart.

--before TREE adds a row for another checkout of heavylift (for example the main
branch's sources, `git archive main | tar -x -C TREE`), run as pure Python from a
staged `heavylift` namespace over TREE: the control law before the change.
Target (issue 19): the compiled step under ~40 us of CPU, p99 under ~80 us.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
FOLDERS = ("dbc", "virtual_bus", "drives", "control", "gateway")


class Recorder:
    """Stands in for the cycle's controller: forwards every call and keeps its arguments."""

    def __init__(self, controller):
        self.controller, self.calls = controller, []

    def step(self, now, meas):
        self.calls.append(("step", now, pickle.dumps(meas)))
        return self.controller.step(now, meas)

    def restart(self, q):
        self.calls.append(("restart", pickle.dumps(q)))
        return self.controller.restart(q)

    def __getattr__(self, name):
        return getattr(self.controller, name)


class TimedFriction:
    """Stands in for the controller's friction compensator: forwards, and keeps the thread
    CPU time of each torque() call (another issue's code, reported apart from the step)."""

    def __init__(self, compensator):
        self.compensator, self.cpu_ns = compensator, []

    def torque(self, *args, **kwargs):
        start = time.thread_time_ns()
        try:
            return self.compensator.torque(*args, **kwargs)
        finally:
            self.cpu_ns.append(time.thread_time_ns() - start)

    def __getattr__(self, name):
        return getattr(self.compensator, name)


def record(payload: str, seconds: float, out: Path) -> int:
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

    sim = Simulation(SimSetup(payload=payload, friction="compensated"), None)
    sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
    recorder = Recorder(sim.cycle.controller)
    sim.cycle.controller = recorder
    sim.run(seconds)
    sim.close()
    out.write_bytes(pickle.dumps((sim.config, recorder.calls)))
    return sum(1 for c in recorder.calls if c[0] == "step")


def replay(recording: Path) -> dict:
    """One round in this process: a fresh controller, every recorded call, each step timed."""
    from heavylift.dbc.machine import load_machine
    from heavylift.gateway.controller_setup import build_controller

    config, calls = pickle.loads(recording.read_bytes())
    calls = [(c[0], c[1], pickle.loads(c[2])) if c[0] == "step" else (c[0], pickle.loads(c[1])) for c in calls]
    controller = build_controller(config, load_machine())
    friction = controller.friction = TimedFriction(controller.friction)
    cpu, wall, net = [], [], []
    thread_ns, perf_ns = time.thread_time_ns, time.perf_counter_ns
    for call in calls:
        if call[0] == "restart":
            controller.restart(call[1])
            continue
        c0, w0 = thread_ns(), perf_ns()
        calls_before = len(friction.cpu_ns)
        controller.step(call[1], call[2])
        w1, c1 = perf_ns(), thread_ns()
        cpu.append((c1 - c0) / 1e3)
        wall.append((w1 - w0) / 1e3)
        net.append((c1 - c0 - sum(friction.cpu_ns[calls_before:])) / 1e3)
    from heavylift.dbc import native
    return {"cpu_us": _quantiles(cpu), "wall_us": _quantiles(wall), "net_us": _quantiles(net), "compiled": native.select().compiled,
            "source": sys.modules[type(controller).__module__].__file__}


def _quantiles(xs: list[float]) -> dict:
    s = sorted(xs)
    at = lambda p: s[min(len(s) - 1, int(p * len(s)))]  # noqa: E731
    return {"p50": at(0.5), "p99": at(0.99), "max": s[-1], "mean": sum(s) / len(s)}


def _stage(tree: Path, stage: Path) -> Path:
    """A `heavylift` namespace whose folders are TREE's, for PYTHONPATH."""
    pkg = stage / "heavylift"
    pkg.mkdir(parents=True, exist_ok=True)
    for folder in FOLDERS:
        link = pkg / folder
        if not link.exists():
            link.symlink_to(tree.resolve() / folder, target_is_directory=True)
    return stage


def _run(variant: str, env: dict, recording: Path) -> dict:
    out = subprocess.run([sys.executable, __file__, "--replay", str(recording)], env=env, check=True,
                         capture_output=True, text=True)
    result = json.loads(out.stdout.strip().splitlines()[-1])
    if variant == "compiled" and not result["compiled"]:
        raise SystemExit("the compiled modules are missing or stale: rebuild (pip install -e .) first\n" + out.stderr)
    return result


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--payload", default="heavy", choices=("heavy", "light"))
    ap.add_argument("--seconds", type=float, default=3.0, help="simulated seconds recorded")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--before", type=Path, help="another heavylift tree, run pure, as a further row")
    ap.add_argument("--replay", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.replay:
        print(json.dumps(replay(args.replay)))
        return

    with tempfile.TemporaryDirectory() as tmp:
        recording = Path(tmp) / "calls.pickle"
        steps = record(args.payload, args.seconds, recording)
        base = {k: v for k, v in os.environ.items() if k != "HEAVYLIFT_PURE"}
        variants = {"compiled": base, "pure (HEAVYLIFT_PURE=1)": {**base, "HEAVYLIFT_PURE": "1"}}
        if args.before:
            stage = _stage(args.before, Path(tmp) / "before")
            variants["before (pure)"] = {**base, "HEAVYLIFT_PURE": "1",
                                         "PYTHONPATH": os.pathsep.join([str(stage), base.get("PYTHONPATH", "")])}
        results: dict[str, list[dict]] = {v: [] for v in variants}
        for _ in range(args.rounds):  # alternated: the machine's load drifts alike over every variant
            for variant, env in variants.items():
                results[variant].append(_run(variant, env, recording))

    print(f"Controller.step, {args.payload} / compensated, {steps} steps replayed per round, {args.rounds} rounds "
          f"(medians over rounds; us per step)")
    print(f"  {'variant':<26} {'cpu p50':>8} {'cpu p99':>8} {'cpu max':>8} {'cpu mean':>8} "
          f"{'wall p50':>8} {'wall p99':>8} {'net p50':>8} {'net p99':>8} {'cpu p50 ratio':>14}")
    first = None
    for variant, rounds in results.items():
        med = {kind: {q: statistics.median(r[kind][q] for r in rounds) for q in ("p50", "p99", "max", "mean")}
               for kind in ("cpu_us", "wall_us", "net_us")}
        first = first or med["cpu_us"]["p50"]
        c, w, n = med["cpu_us"], med["wall_us"], med["net_us"]
        print(f"  {variant:<26} {c['p50']:>8.1f} {c['p99']:>8.1f} {c['max']:>8.1f} {c['mean']:>8.1f} "
              f"{w['p50']:>8.1f} {w['p99']:>8.1f} {n['p50']:>8.1f} {n['p99']:>8.1f} {c['p50'] / first:>13.2f}x")
    print("  net: the step's CPU time less its friction compensator's torque() call (control/friction, another issue)")


if __name__ == "__main__":
    main()
