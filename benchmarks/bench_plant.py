"""The simulated vessel's side per simulated millisecond: plant, drives' firmware, sensor nodes, host.

    python benchmarks/bench_plant.py [--seconds S] [--rounds R] [--payload heavy|light]

A closed-loop run (compensated, the payload's representative task) is recorded
once at the plant host's interface: every call the simulation makes into it
(start, begin_cycle, on_frame with the gateway's frames, physics_step) and the
points where the runner refreshes the kinematics. The recording is then replayed
into a fresh plant and host, with the same seed, in child processes, pure Python
(HEAVYLIFT_PURE=1) and compiled in turn, R rounds: the host gets exactly the
inputs it had in the closed loop, so it walks the same trajectory, and every
replay checks that it sent the recorded frames bit for bit.

Per replay, two passes: a plain one (CPU and wall time of the whole replay) and
an instrumented one that times what is not the plant side's own work: MuJoCo's
mj_step1/mj_step2, the operator's task script, the runner's kinematics refresh,
and the codecs' encode/decode calls (another module's work, counted apart so the
firmware's own cost shows). Those timers read perf_counter around each call (a
CPU-time clock is a system call here, several us), less the timer's own cost
measured on an empty call, and are turned into CPU time by the instrumented
pass's CPU/wall ratio; each is then subtracted from the plain pass's CPU time.
Figures are medians over the rounds in us per simulated ms; the ratio is pure
over compiled, pair by pair.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

STARTUP_S = 0.6  # power-up and enabling; recorded and replayed, not timed


# -- recording (parent) --------------------------------------------------------------------------
def record(payload: str, seconds: float, path: Path) -> str:
    """Run the closed loop, writing the host's call sequence to `path`; returns the frames' hash."""
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

    calls: list[tuple] = []

    class Recorder:
        """Stands in for the host in the simulation, forwarding every call and noting it."""

        def __init__(self, host):
            object.__setattr__(self, "_host", host)

        def __getattr__(self, name):
            return getattr(self._host, name)

        def __setattr__(self, name, value):
            setattr(self._host, name, value)

        def start(self, now):
            calls.append(("start", now))
            return self._host.start(now)

        def begin_cycle(self, now):
            calls.append(("begin_cycle", now))
            return self._host.begin_cycle(now)

        def physics_step(self, now):
            calls.append(("physics_step", now))
            return self._host.physics_step(now)

        def on_frame(self, now, bus, frame_id, data, is_fd=None):
            calls.append(("on_frame", now, bus, frame_id, data, is_fd))
            return self._host.on_frame(now, bus, frame_id, data, is_fd)

    class Recording(Simulation):
        def _record(self, t):
            pending = self._last_result
            if pending is not None and pending.commands is not None:
                calls.append(("kinematics",))  # the runner's payload_pose: mj_kinematics
            super()._record(t)

    sim = Recording(SimSetup(payload=payload, friction="compensated"), None)
    sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
    sim.host = Recorder(sim.host)
    sim.run(STARTUP_S + seconds)
    sim.close()
    startup = next(i for i, c in enumerate(calls) if c[0] == "begin_cycle" and c[1] >= STARTUP_S - 1e-9)
    path.write_bytes(pickle.dumps({"payload": payload, "calls": calls, "startup": startup, "seconds": seconds}))
    return replay(path, instrumented=False)["frames"]


# -- replay (child) ------------------------------------------------------------------------------
class _Timer:
    """Time spent in wrapped callables, outermost calls only."""

    def __init__(self):
        self.spent = 0.0
        self.calls = 0
        self._depth = 0

    def wrap(self, f):
        clock = time.perf_counter

        def timed(*args, **kwargs):
            if self._depth:
                return f(*args, **kwargs)
            self._depth += 1
            self.calls += 1
            start = clock()
            try:
                return f(*args, **kwargs)
            finally:
                self.spent += clock() - start
                self._depth -= 1
        return timed

    def clear(self) -> None:
        self.spent, self.calls = 0.0, 0


def _timer_cost() -> float:
    """What one timed call adds to a timer by itself (the clock reads): measured on an empty call."""
    probe = _Timer()
    empty = probe.wrap(lambda: None)
    for _ in range(20_000):
        empty()
    return probe.spent / probe.calls


class _TimedModule:
    """The mujoco module as the plant sees it, with mj_step1/mj_step2 timed."""

    def __init__(self, module, timer: _Timer):
        self._module = module
        self.mj_step1 = timer.wrap(module.mj_step1)
        self.mj_step2 = timer.wrap(module.mj_step2)

    def __getattr__(self, name):
        return getattr(self._module, name)


def replay(path: Path, instrumented: bool) -> dict:
    import mujoco

    from heavylift.dbc import load_protocol
    from heavylift.dbc.native import select
    from heavylift.virtual_bus.plant import physics
    from heavylift.virtual_bus.plant.host import PlantHost
    from heavylift.virtual_bus.plant.physics import Plant
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.cases import FRICTION_CASES

    rec = pickle.loads(path.read_bytes())
    timers = {k: _Timer() for k in ("mujoco", "operator", "kinematics", "codec")}
    protocol = load_protocol()
    if instrumented:
        for codec in protocol.messages:
            for attr in ("decode", "encode", "encode_args", "encode_e2e", "crc_ok"):
                setattr(codec, attr, timers["codec"].wrap(getattr(codec, attr)))
        physics.mujoco = _TimedModule(mujoco, timers["mujoco"])
    try:
        plant = Plant(rec["payload"], friction=FRICTION_CASES["compensated"][0], seed=0)
        host = PlantHost(protocol, plant, None, screw_friction=True)
        task = RepresentativeTask(TASKS[rec["payload"]](), plant)
        host.operator = timers["operator"].wrap(task)
        host.sample = host.read_sensors(plant.time)
        kinematics = timers["kinematics"].wrap(plant.payload_pose)
        digest = hashlib.sha256()
        calls, startup = rec["calls"], rec["startup"]
        methods = {"start": host.start, "begin_cycle": host.begin_cycle, "physics_step": host.physics_step}
        on_frame = host.on_frame

        def run(part):
            for call in part:
                kind = call[0]
                if kind == "on_frame":
                    out = on_frame(*call[1:])
                elif kind == "kinematics":
                    kinematics()
                    continue
                else:
                    out = methods[kind](call[1])
                if out is not None:
                    digest.update(repr(out).encode())

        run(calls[:startup])
        for t in timers.values():
            t.clear()
        cpu0, wall0 = time.process_time(), time.perf_counter()
        run(calls[startup:])
        cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    finally:
        physics.mujoco = mujoco
    ms = rec["seconds"] * 1e3
    cost, to_cpu = _timer_cost(), cpu / wall
    parts = {f"{k}_us": max(t.spent - t.calls * cost, 0.0) * to_cpu / ms * 1e6 for k, t in timers.items()}
    return {"compiled": select().compiled, "frames": digest.hexdigest(), "cpu_us": cpu / ms * 1e6,
            "wall_us": wall / ms * 1e6, **parts}


def child(path: Path) -> None:
    plain = replay(path, instrumented=False)
    parts = replay(path, instrumented=True)
    assert parts["frames"] == plain["frames"], "the instrumented replay sent other frames"
    print(json.dumps({**plain, **{k: v for k, v in parts.items() if k not in ("cpu_us", "wall_us", "frames")}}))


# -- the table (parent) ---------------------------------------------------------------------------
ROWS = (
    ("plant side, all (CPU)", lambda r: r["cpu_us"] - r["operator_us"] - r["kinematics_us"]),
    ("  of which MuJoCo mj_step1 + mj_step2", lambda r: r["mujoco_us"]),
    ("  of which codec calls (dbc)", lambda r: r["codec_us"]),
    ("plant side without MuJoCo", lambda r: r["cpu_us"] - r["operator_us"] - r["kinematics_us"] - r["mujoco_us"]),
    ("plant side without MuJoCo and codecs",
     lambda r: r["cpu_us"] - r["operator_us"] - r["kinematics_us"] - r["mujoco_us"] - r["codec_us"]),
    ("replay wall time, all", lambda r: r["wall_us"]),
)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=3.0, help="simulated seconds timed (after 0.6 s start-up)")
    parser.add_argument("--rounds", type=int, default=3, help="pure/compiled alternations")
    parser.add_argument("--payload", default="heavy", choices=("heavy", "light"))
    parser.add_argument("--replay", type=Path, help=argparse.SUPPRESS)  # child mode
    args = parser.parse_args()
    if args.replay:
        child(args.replay)
        return
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "calls.pickle"
        recorded = record(args.payload, args.seconds, path)
        runs: dict[str, list[dict]] = {"pure": [], "compiled": []}
        for _ in range(args.rounds):
            for mode in ("pure", "compiled"):
                env = {k: v for k, v in os.environ.items() if k != "HEAVYLIFT_PURE"}
                if mode == "pure":
                    env["HEAVYLIFT_PURE"] = "1"
                out = subprocess.run([sys.executable, __file__, "--replay", str(path)], env=env, check=True,
                                     capture_output=True, text=True)
                result = json.loads(out.stdout.splitlines()[-1])
                if result["frames"] != recorded:
                    raise SystemExit(f"{mode} replay sent other frames than the closed-loop run")
                runs[mode].append(result)
    compiled_ok = all(r["compiled"] for r in runs["compiled"])
    print(f"plant side per simulated ms, {args.payload} / compensated, {args.seconds:g} s replayed, "
          f"{args.rounds} rounds, median us (frames identical to the closed loop in every replay)")
    if not compiled_ok:
        print("  NOTE: the 'compiled' replays ran pure Python (not built, or stale): rebuild first")
    print(f"  {'':<40} {'pure':>8} {'compiled':>9} {'pure/compiled':>14}")
    for name, f in ROWS:
        pure = [f(r) for r in runs["pure"]]
        comp = [f(r) for r in runs["compiled"]]
        ratio = statistics.median(p / c for p, c in zip(pure, comp)) if all(comp) else float("nan")
        print(f"  {name:<40} {statistics.median(pure):>8.1f} {statistics.median(comp):>9.1f} {ratio:>13.1f}x")
    print("  (operator task script and the runner's kinematics refresh are excluded throughout)")


if __name__ == "__main__":
    main()
