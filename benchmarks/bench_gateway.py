"""Gateway compute time per cycle and the real-time factor of `heavylift sim`.

    python benchmarks/bench_gateway.py [--seconds S]

The gateway's per-cycle compute (decode, supervise, control, encode) is timed
inside a closed-loop simulated run, with the bus timing on. The baseline, measured
in the same run, is the bare MuJoCo step of the same model: the ratio says what
the whole machine (bus, firmware, controller) costs on top of the physics.
Targets (issue): p99 under 250 us per cycle; sim at least 10x real time.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import mujoco  # noqa: E402

from gateway.sim.runner import SimSetup, Simulation, maneuver_errors  # noqa: E402
from virtual_bus.plant.names import model_path  # noqa: E402
from virtual_bus.plant.tasks import TASKS, RepresentativeTask  # noqa: E402


def physics_only(payload: str, steps: int) -> float:
    m = mujoco.MjModel.from_xml_path(str(model_path(payload)))
    d = mujoco.MjData(m)
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(m, d)
    return (time.perf_counter() - start) / steps


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=5.0, help="simulated seconds per case")
    args = parser.parse_args()
    print(f"{'case':<26} {'p50 us':>7} {'p99 us':>7} {'max us':>8} {'sim x real':>10} {'physics-only x':>14} {'ratio':>6}")
    for payload, friction in (("heavy", "compensated"), ("light", "compensated"), ("heavy", "none")):
        sim = Simulation(SimSetup(payload=payload, friction=friction), None)
        sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
        sim.run(0.6)  # start-up, enabling; then measure the maneuver
        start = time.perf_counter()
        sim.run(args.seconds)
        wall = time.perf_counter() - start
        sim.close()
        c = sim.gateway.compute.summary()
        step = physics_only(payload, 2000)
        rtf, phys = args.seconds / wall, 1e-3 / step
        print(f"{payload + ' / ' + friction:<26} {c['p50_us']:>7.0f} {c['p99_us']:>7.0f} {c['max_us']:>8.0f}"
              f" {rtf:>10.2f} {phys:>14.0f} {phys / rtf:>6.0f}")
    print("targets: p99 < 250 us per cycle; sim >= 10x real time")


if __name__ == "__main__":
    main()
