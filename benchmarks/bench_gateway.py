"""Gateway compute time per cycle and the real-time factor of `heavylift sim`.

    python benchmarks/bench_gateway.py [--seconds S]

The gateway's per-cycle compute (decode, supervise, control, encode) is timed
inside a closed-loop simulated run, with the bus timing on. The baseline, measured
in the same run, is the bare MuJoCo step of the same model: the ratio says what
the whole machine (bus, firmware, controller) costs on top of the physics.
Targets (issue): p99 under 250 us per cycle; sim at least 10x real time.

The compute time is also reported in thread CPU time: on a shared machine the
wall-clock p99 is mostly the scheduler (another process holding the core for a
time slice), which no change to the cycle can remove.

The garbage-collector rows replay, in real time, the frames a gateway heard in a closed-loop run
into a fresh gateway with a capture (as `heavylift gateway --capture` runs in the
soak), the sim torn down first so the process holds what a gateway process holds:
CPython's default collector against the daemon's GcPolicy (gc.freeze after
start-up, collections only in the cycle's idle time), alternated, in the same run.
They print the tail (p99.9, max) of the compute per cycle, the collector's pauses
inside the timed cycle by generation, and what one full collection costs in each
state (the stall the automatic collector can start inside any cycle).

A second, instrumented run of the heavy case splits one simulated millisecond by
component (self time: nested components are subtracted from their callers) and
applies the shares to the plain run's wall time: where a 10x real-time budget of
100 us per simulated ms would have to come from. The instrumentation's own cost
(a timer pair per wrapped call) shows as the instrumented run's extra wall time.
"""

from __future__ import annotations

import argparse
import gc
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from heavylift.control.controller import Controller, ControllerConfig  # noqa: E402
from heavylift.dbc import load_protocol  # noqa: E402
from heavylift.dbc.frame_flags import FLAG_FD  # noqa: E402
from heavylift.dbc.machine import load_machine  # noqa: E402
from heavylift.gateway.capture import CaptureWriter  # noqa: E402
from heavylift.gateway.config import Controller as ControllerSection  # noqa: E402
from heavylift.gateway.config import GatewayConfig  # noqa: E402
from heavylift.gateway.controller_setup import build_controller  # noqa: E402
from heavylift.gateway.cycle import GatewayCycle  # noqa: E402
from heavylift.gateway.daemon import GatewayDaemon, GcPolicy  # noqa: E402
from heavylift.gateway.frames import make_message  # noqa: E402
from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask  # noqa: E402
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation, maneuver_errors  # noqa: E402


def physics_only(payload: str, steps: int) -> float:
    m = mujoco.MjModel.from_xml_path(str(load_machine().payload(payload).model))
    d = mujoco.MjData(m)
    start = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(m, d)
    return (time.perf_counter() - start) / steps


def cpu_times(sim: Simulation) -> list[float]:
    """Thread CPU time of every gateway cycle from now on (the SYNCs the daemon times)."""
    samples: list[float] = []
    cycle = sim.gateway.cycle
    on_frame, clock = cycle.on_frame, time.thread_time

    def timed(bus, *frame):  # on_frame(bus, timestamp, frame_id, data, flags)
        start = clock()
        result = on_frame(bus, *frame)
        if result is not None:
            samples.append(clock() - start)
        return result

    cycle.on_frame = timed
    return samples


class Budget:
    """Self time per component of wrapped callables (nested wrapped calls subtracted)."""

    def __init__(self):
        self.self_time: dict[str, float] = defaultdict(float)
        self.calls: dict[str, int] = defaultdict(int)
        self._stack: list[float] = []

    def wrap(self, obj, attr: str, component: str) -> None:
        f = getattr(obj, attr)
        setattr(obj, attr, self.wrapped(f, component))

    def wrapped(self, f, component: str):
        clock, stack, acc, calls = time.perf_counter, self._stack, self.self_time, self.calls

        def w(*args, **kwargs):
            stack.append(0.0)
            start = clock()
            try:
                return f(*args, **kwargs)
            finally:
                spent = clock() - start
                nested = stack.pop()
                acc[component] += spent - nested
                calls[component] += 1
                if stack:
                    stack[-1] += spent
        return w


COMPONENTS = (
    "physics (MuJoCo step + plant model)", "drive firmware (6 drives: SYNC, setpoints, loops)",
    "sensor nodes + SYNC master", "operator (task script)", "plant host glue (routing, heartbeats)",
    "wire: bus, ports, lockstep loop (plant-side I/O)", "gateway: controller",
    "gateway: cycle (supervise, measurements, frames)", "gateway: input store (decode, E2E)",
    "gateway: daemon I/O (recv polling, send)", "runner (cycle loop, trace)",
)


def instrument(sim: Simulation) -> Budget:
    """Wrap the entry points of each component (few and coarse: every wrapper costs
    a timer pair, which the self times of the callers absorb)."""
    b = Budget()
    host, plant, gw, cycle = sim.host, sim.plant, sim.gateway, sim.cycle
    b.wrap(plant, "step", COMPONENTS[0])
    b.wrap(plant, "read_sensors", COMPONENTS[0])
    for drive in host.drives.values():
        b.wrap(drive, "on_frame", COMPONENTS[1])
        b.wrap(drive, "control_step", COMPONENTS[1])
    for node in (host.imu, host.ft, host.handle, host.joystick):
        b.wrap(node, "frame", COMPONENTS[2])
    b.wrap(host.sync, "frames", COMPONENTS[2])
    host.operator = b.wrapped(host.operator, COMPONENTS[3])
    for attr in ("begin_cycle", "physics_step", "on_frame"):
        b.wrap(host, attr, COMPONENTS[4])
    # the bus and the lockstep loop are compiled classes (no attributes to wrap): timed at the runner's calls into them
    for attr in ("_play", "_poll", "_send"):
        b.wrap(sim, attr, COMPONENTS[5])
    b.wrap(sim.controller, "step", COMPONENTS[6])
    b.wrap(cycle, "run_cycle", COMPONENTS[7])
    b.wrap(cycle, "on_frame", COMPONENTS[8])
    b.wrap(gw, "poll", COMPONENTS[9])
    for attr in ("step_cycle", "_record"):
        b.wrap(sim, attr, COMPONENTS[10])
    return b


def budget(payload: str, seconds: float, plain_wall: float) -> None:
    sim = Simulation(SimSetup(payload=payload, friction="compensated"), None)
    sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
    sim.run(0.6)
    stats0 = {c: sim.network.medium(c).statistics().frames for c in sim.network.channels}
    b = instrument(sim)
    start = time.perf_counter()
    sim.run(seconds)
    wall = time.perf_counter() - start
    frames = sum(sim.network.medium(c).statistics().frames - stats0[c] for c in sim.network.channels)
    sim.close()
    ms = seconds * 1e3
    total = sum(b.self_time.values())
    plain = plain_wall / ms * 1e6
    print(f"\nbudget per simulated ms, {payload} / compensated ({frames / ms:.1f} frames on the wires per ms); "
          f"'us/ms' is the component's share of the instrumented run applied to the plain run's wall time:")
    print(f"  {'component':<50} {'us/ms':>7} {'share':>6} {'calls/ms':>9}")
    for c in COMPONENTS:
        t = b.self_time.get(c, 0.0)
        print(f"  {c:<50} {t / total * plain:>7.1f} {t / total:>6.1%} {b.calls.get(c, 0) / ms:>9.1f}")
    print(f"  {'total (plain run)':<50} {plain:>7.1f}   real-time factor {seconds / plain_wall:.2f}")
    print(f"  {'(instrumented run)':<50} {wall / ms * 1e6:>7.1f}   real-time factor {seconds / wall:.2f}")
    timing = b.self_time.get(COMPONENTS[5], 0.0) / total * plain_wall
    print(f"  wire (bus + lockstep): {timing / max(frames, 1) * 1e6:.1f} us per frame x {frames / ms:.1f} frames/ms;"
          f" 10x real time allows 100 us per simulated ms for everything")


def record_frames(payload: str, seconds: float) -> list[tuple]:
    """The frames the gateway receives in a closed-loop run (compensated), as plain tuples
    (untracked by the collector once it has seen them: the recording adds no GC work)."""
    sim = Simulation(SimSetup(payload=payload, friction="compensated"), None)
    sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
    frames: list[tuple] = []
    handle, add = sim.gateway.handle_raw, frames.append

    def recording(bus, timestamp, frame_id, data, flags):
        add((bus, frame_id, bytes(data), timestamp, bool(flags & FLAG_FD)))
        return handle(bus, timestamp, frame_id, data, flags)

    sim.gateway.handle_raw = recording
    sim.run(0.6 + seconds)
    sim.close()
    return frames


def replay(payload: str, frames: list[tuple], policy: bool, capture_dir: str) -> dict:
    """Replay into a fresh gateway with a capture; policy: the daemon's GcPolicy, else CPython's default."""
    protocol = load_protocol()
    config = GatewayConfig(controller=ControllerSection(payload=payload, rate_hz=1000.0, friction="compensated"))
    machine = load_machine()
    controller = build_controller(config, machine)
    cycle = GatewayCycle(protocol, machine, config, controller)
    capture = CaptureWriter(Path(capture_dir) / f"gc-{policy}-{time.perf_counter_ns()}.mcap", ("base", "end", "tool"),
                            protocol=protocol)
    daemon = GatewayDaemon(cycle, {}, capture=capture)
    gc.collect()
    pauses: dict[int, list[float]] = defaultdict(list)
    in_cycle = [0.0]
    started = [0.0]

    def on_gc(phase, info):
        if phase == "start":
            started[0] = time.perf_counter()
        else:
            pauses[info["generation"]].append(time.perf_counter() - started[0])
            in_cycle[0] += time.perf_counter() - started[0]

    if policy:
        daemon.gc_policy.start()
    gc.callbacks.append(on_gc)
    gc_in_cycles: list[float] = []
    t0, clock, sleep = frames[0][3], time.perf_counter, time.sleep
    start = clock()
    try:
        for bus, frame_id, data, timestamp, fd in frames:
            ahead = (timestamp - t0) - (clock() - start)  # in real time, as the frames came: the capture keeps up
            if ahead > 2e-4:
                sleep(ahead)
            msg = make_message(frame_id, data, False, fd, fd)
            msg.timestamp = timestamp
            in_cycle[0] = 0.0
            if daemon.handle(bus, msg) is not None:
                gc_in_cycles.append(in_cycle[0])
    finally:
        gc.callbacks.remove(on_gc)
        start = time.perf_counter()
        gc.collect()  # one full collection in this state: the stall an automatic one causes
        full = time.perf_counter() - start
        daemon.gc_policy.stop()
        capture.close()
    c = daemon.compute
    return {"p50": c.percentile(50) * 1e6, "p99": c.percentile(99) * 1e6, "p999": c.percentile(99.9) * 1e6,
            "max": c.summary()["max_us"], "pauses": pauses, "gc_max_in_cycle": max(gc_in_cycles) * 1e6,
            "full_ms": full * 1e3, "tracked": len(gc.get_objects())}


def gc_rows(payload: str, seconds: float, rounds: int) -> None:
    frames = record_frames(payload, seconds)
    gc.collect()
    print(f"\ngarbage collector, {payload} / compensated, {seconds:g} simulated s replayed in real time into a fresh gateway with a "
          f"capture, x{rounds} alternated (compute per cycle in wall time, us):")
    print(f"  {'collector':<26} {'p50':>6} {'p99':>6} {'p99.9':>6} {'max':>7} {'gen0 n/max':>12} {'gen1 n/max':>12}"
          f" {'gen2 n/max':>12} {'GC in handle':>13} {'full collect':>12}")
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(rounds):
            for policy in (False, True):
                r = replay(payload, frames, policy, tmp)
                gens = []
                for g in (0, 1, 2):
                    x = r["pauses"].get(g, [])
                    gens.append(f"{len(x)}/{max(x) * 1e6:.0f}" if x else "0/-")
                name = "GcPolicy (freeze, idle)" if policy else "CPython default"
                print(f"  {name:<26} {r['p50']:>6.0f} {r['p99']:>6.0f} {r['p999']:>6.0f} {r['max']:>7.0f}"
                      f" {gens[0]:>12} {gens[1]:>12} {gens[2]:>12} {r['gc_max_in_cycle']:>10.0f} us"
                      f" {r['full_ms']:>9.1f} ms")
    print("  GC in handle: the longest collection inside one daemon.handle (wall time); the default collector's run\n"
          "  wherever allocation crosses a threshold (inside the timed compute too), GcPolicy's after the setpoints\n"
          "  are sent (outside it); gen n/max: collections in any thread and the longest, us\n"
          "  full collect: one gc.collect() at the end, in that state (default: every object the process tracks;\n"
          "  after gc.freeze: only what survived since start-up); the drives' watchdog is 5 cycles = 5 ms")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=5.0, help="simulated seconds per case")
    parser.add_argument("--no-budget", action="store_true", help="skip the per-component budget run")
    parser.add_argument("--gc-seconds", type=float, default=5.0, help="simulated seconds replayed per GC row (0: skip)")
    parser.add_argument("--gc-rounds", type=int, default=2, help="alternations of the two GC rows")
    args = parser.parse_args()
    walls = {}
    print(f"{'case':<26} {'p50 us':>7} {'p99 us':>7} {'max us':>8} {'cpu p50':>7} {'cpu p99':>7} {'sim x real':>10}"
          f" {'physics-only x':>14} {'ratio':>6}")
    for payload, friction in (("heavy", "compensated"), ("light", "compensated"), ("heavy", "none")):
        sim = Simulation(SimSetup(payload=payload, friction=friction), None)
        sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
        sim.run(0.6)  # start-up, enabling; then measure the maneuver
        cpu = cpu_times(sim)
        start = time.perf_counter()
        sim.run(args.seconds)
        wall = time.perf_counter() - start
        walls.setdefault(payload, wall)
        sim.close()
        c = sim.gateway.compute.summary()
        step = physics_only(payload, 2000)
        rtf, phys = args.seconds / wall, 1e-3 / step
        cpu_p50, cpu_p99 = (float(np.percentile(cpu, q)) * 1e6 for q in (50, 99))
        print(f"{payload + ' / ' + friction:<26} {c['p50_us']:>7.0f} {c['p99_us']:>7.0f} {c['max_us']:>8.0f}"
              f" {cpu_p50:>7.0f} {cpu_p99:>7.0f} {rtf:>10.2f} {phys:>14.0f} {phys / rtf:>6.0f}")
    print("targets: p99 < 250 us per cycle; sim >= 10x real time")
    print("p50/p99/max: the daemon's own wall-clock compute time per cycle (what the vessel sees); cpu: the same calls\n"
          "in thread CPU time, which leaves out the time the process was preempted on a shared machine")
    if args.gc_seconds > 0:
        gc_rows("heavy", args.gc_seconds, args.gc_rounds)
    if not args.no_budget:
        budget("heavy", args.seconds, walls["heavy"])


if __name__ == "__main__":
    main()
