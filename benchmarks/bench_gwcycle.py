"""The gateway's own work per cycle, without the controller, and the codecs per frame.

    python benchmarks/bench_gwcycle.py [--seconds S] [--rounds N] [--json FILE]

A closed-loop run (heavy payload, compensated) records what the gateway heard
(every frame, in order) and what its controller answered each cycle. The
recording is then replayed into a fresh gateway whose controller hands back the
recorded commands: what is left is the gateway's own work per SYNC cycle (every
frame of the cycle through the input store, the supervisor, the measurements,
the frames out). The replay must send the recorded frames bit for bit, so the
figures are of the same work. The collector is kept out of the timed cycles, as
the daemon's GcPolicy keeps it.

The baseline, measured in the same run: the same replay under HEAVYLIFT_PURE=1
(the pure-Python sources of the compiled modules), in a subprocess, alternated
with the compiled one for N rounds; medians of the rounds are printed, CPU time
(this thread's) beside wall time, and the ratio pure / compiled.

The codec rows time decode and encode of one frame of every message layout,
again both ways. Targets (issue #19, this part): the gateway's own work under
~15 us per cycle; decode and encode of any frame under ~1 us.
"""

from __future__ import annotations

import argparse
import gc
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

from heavylift.dbc import load_protocol  # noqa: E402
from heavylift.dbc.machine import load_machine  # noqa: E402
from heavylift.dbc.native import select  # noqa: E402

EXTENDED, FD, BRS, ESI, ERROR, REMOTE = (1 << i for i in range(6))


def _flags(msg) -> int:
    return ((EXTENDED if msg.is_extended_id else 0) | (FD if msg.is_fd else 0) | (BRS if msg.bitrate_switch else 0)
            | (ESI if msg.error_state_indicator else 0) | (ERROR if msg.is_error_frame else 0)
            | (REMOTE if msg.is_remote_frame else 0))


def record(seconds: float) -> dict:
    """What the gateway heard and what its controller answered, in a closed-loop run from power-up."""
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

    sim = Simulation(SimSetup(payload="heavy", friction="compensated"), None)
    sim.attach_operator(RepresentativeTask(TASKS["heavy"](), sim.plant))
    heard, answers, sent, ends = [], [], [], []
    cycle, controller = sim.cycle, sim.controller
    on_frame, step = cycle.on_frame, controller.step

    raw_entry = hasattr(cycle, "on_message")  # on_frame takes the raw fields where on_message exists

    def recording(bus, *frame):
        fields = frame if raw_entry else (frame[0].timestamp, frame[0].arbitration_id, frame[0].data, _flags(frame[0]))
        heard.append((bus, fields[0], fields[1], bytes(fields[2]), fields[3]))
        result = on_frame(bus, *frame)
        if result is not None:
            sent.append([(b, m.arbitration_id, bytes(m.data)) for b, m in result.frames])
            ends.append(len(heard))
        return result

    def stepping(now, meas):
        commands = step(now, meas)
        answers.append(commands)
        return commands

    cycle.on_frame, controller.step = recording, stepping
    sim.run(seconds)
    sim.close()
    return {"heard": heard, "answers": answers, "sent": sent, "ends": ends}


class RecordedController:
    """The controller's recorded answers, in order; restart() is the controller's business."""

    def __init__(self, answers):
        self._answers = iter(answers)

    def step(self, now, meas):
        return next(self._answers)

    def restart(self, q):
        pass


def replay(recording: dict) -> dict:
    """Per SYNC cycle, the thread CPU and wall time of every frame of the cycle and its run_cycle."""
    import can

    from heavylift.gateway.config import Controller as ControllerSection
    from heavylift.gateway.config import GatewayConfig
    from heavylift.gateway.cycle import GatewayCycle

    protocol, machine = load_protocol(), load_machine()
    config = GatewayConfig(controller=ControllerSection(payload="heavy", rate_hz=1000.0, friction="compensated"))
    cycle = GatewayCycle(protocol, machine, config, RecordedController(recording["answers"]))
    raw = cycle.on_frame if hasattr(cycle, "on_message") else None  # the raw-field entry, where the gateway has one
    groups, group, ends = [], [], set(recording["ends"])
    for i, (bus, timestamp, frame_id, data, flags) in enumerate(recording["heard"], 1):
        if raw is not None:
            group.append((bus, timestamp, frame_id, data, flags))
        else:
            msg = can.Message(timestamp=timestamp, arbitration_id=frame_id, data=data,
                              is_extended_id=bool(flags & EXTENDED), is_fd=bool(flags & FD),
                              bitrate_switch=bool(flags & BRS), error_state_indicator=bool(flags & ESI),
                              is_error_frame=bool(flags & ERROR), is_remote_frame=bool(flags & REMOTE), check=False)
            group.append((bus, msg))
        if i in ends:  # the frame that ran a cycle closes the cycle's group
            groups.append(group)
            group = []
    cpu, wall, sent = [], [], []
    thread_time, perf_counter = time.thread_time, time.perf_counter
    handle = raw if raw is not None else cycle.on_frame
    gc.collect()
    gc.freeze()  # as the daemon's GcPolicy: no collection inside a cycle
    gc.disable()
    for group in groups:
        results = []
        c0, w0 = thread_time(), perf_counter()
        for frame in group:
            results.append(handle(*frame))
        w1, c1 = perf_counter(), thread_time()
        cpu.append(c1 - c0)
        wall.append(w1 - w0)
        sent += [[(b, m.arbitration_id, bytes(m.data)) for b, m in r.frames] for r in results if r is not None]
    gc.enable()
    assert sent == recording["sent"], "the replay did not send the recorded frames"
    c0 = thread_time()
    for _ in range(1000):
        thread_time()
    clock_cost = (thread_time() - c0) / 1000
    frames = len(recording["heard"]) / max(len(groups), 1)
    return {"cpu": cpu, "wall": wall, "clock_cost": clock_cost, "frames_per_cycle": frames}


def codec_times(repeat: int = 5, number: int = 2000) -> dict:
    """Best-of-repeat seconds per call: decode and encode (mapping and positional) of one frame per layout."""
    import random
    import timeit

    protocol = load_protocol()
    rng = random.Random(1)
    rows = {}
    seen = set()
    for codec in protocol.messages:
        layout = tuple((s.start, s.length, s.is_signed, s.scale, s.offset) for s in codec.signals)
        if layout in seen:
            continue
        seen.add(layout)
        values = {}
        for s in codec.signals:
            lo, hi = round((s.minimum - s.offset) / s.scale), round((s.maximum - s.offset) / s.scale)
            values[s.name] = rng.randint(lo, hi) * s.scale + s.offset if not s.is_integer_valued else rng.randint(lo, hi)
        data = codec.encode(values)

        def best(fn):
            return min(timeit.repeat(fn, number=number, repeat=repeat, timer=time.thread_time)) / number

        row = {"decode": best(lambda: codec.decode(data)), "encode": best(lambda: codec.encode(values))}
        if codec.e2e:
            names = tuple(n for n in codec.signal_names if n not in ("Counter", "CRC"))
            body = {n: values[n] for n in names}
            args = [values[n] for n in names]
            encoder = codec.encoder(names)
            row["encode_e2e"] = best(lambda: codec.encode_e2e(body, 5))
            row["encoder"] = best(lambda: encoder(5, *args))
            row["crc_ok"] = best(lambda: codec.crc_ok(data))
        rows[codec.name] = row
    return rows


def child(recording_path: str, out_path: str) -> None:
    with open(recording_path, "rb") as f:
        recording = pickle.load(f)
    r = replay(recording)
    r["codec"] = codec_times()
    r["compiled"] = select().compiled
    with open(out_path, "w") as f:
        json.dump(r, f)


def run_child(recording_path: str, pure: bool) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "HEAVYLIFT_PURE"}
    if pure:
        env["HEAVYLIFT_PURE"] = "1"
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([sys.executable, __file__, "--child", recording_path, out.name], check=True, env=env)
        return json.loads(Path(out.name).read_text())


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q / 100 * (len(xs) - 1))))]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=3.0, help="simulated seconds recorded (from power-up)")
    parser.add_argument("--rounds", type=int, default=3, help="alternations of compiled and pure")
    parser.add_argument("--json", help="write the medians here")
    parser.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(*args.child)
        return
    if not select().compiled:
        sys.exit(f"bench_gwcycle: this process runs the pure modules ({select().reason}); build them first")
    with tempfile.TemporaryDirectory() as tmp:
        path = str(Path(tmp) / "recording.pickle")
        with open(path, "wb") as f:
            pickle.dump(record(args.seconds), f)
        runs = {"compiled": [], "pure": []}
        for _ in range(args.rounds):
            for mode in ("compiled", "pure"):
                r = run_child(path, pure=mode == "pure")
                assert r["compiled"] == (mode == "compiled"), r["compiled"]
                runs[mode].append(r)

    def summary(mode, key, q):
        return statistics.median(pct(r[key], q) * 1e6 for r in runs[mode])

    out = {}
    print(f"gateway's own work per SYNC cycle (controller replayed), heavy / compensated, {args.seconds:g} s from power-up, "
          f"{runs['compiled'][0]['frames_per_cycle']:.1f} frames heard per cycle; medians of {args.rounds} alternated rounds, us")
    print(f"  {'':<10} {'cpu p50':>8} {'cpu p99':>8} {'cpu max':>8} {'wall p50':>9} {'wall p99':>9}")
    for mode in ("pure", "compiled"):
        row = {f"{key}_us": {f"p{q}": summary(mode, key, q) for q in (50, 99, 100)} for key in ("cpu", "wall")}
        out[mode] = row
        print(f"  {mode:<10} {row['cpu_us']['p50']:>8.1f} {row['cpu_us']['p99']:>8.1f} {row['cpu_us']['p100']:>8.1f}"
              f" {row['wall_us']['p50']:>9.1f} {row['wall_us']['p99']:>9.1f}")
    ratio = out["pure"]["cpu_us"]["p50"] / out["compiled"]["cpu_us"]["p50"]
    print(f"  ratio pure / compiled (cpu p50): {ratio:.1f}x; thread clock pair ~{runs['compiled'][0]['clock_cost'] * 2e6:.2f} us"
          " included; target: compiled under ~15 us")
    print("\ncodecs per frame, best of 5, us (compiled / pure):")
    names = list(runs["compiled"][0]["codec"])
    ops = ("decode", "encode", "encode_e2e", "encoder", "crc_ok")
    print(f"  {'message':<14}" + "".join(f" {op:>16}" for op in ops))
    worst = 0.0
    for name in names:
        cells = []
        for op in ops:
            if op not in runs["compiled"][0]["codec"][name]:
                cells.append(f" {'-':>16}")
                continue
            c = statistics.median(r["codec"][name][op] for r in runs["compiled"]) * 1e6
            p = statistics.median(r["codec"][name][op] for r in runs["pure"]) * 1e6
            if op != "crc_ok":
                worst = max(worst, c)
            cells.append(f" {c:>7.2f} / {p:>6.2f}")
        print(f"  {name:<14}" + "".join(cells))
    print(f"  slowest compiled decode or encode: {worst:.2f} us; target under ~1 us")
    out["codec_worst_us"] = worst
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
