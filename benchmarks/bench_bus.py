"""Throughput of the heavylift virtual bus, against python-can's `virtual` interface.

    python benchmarks/bench_bus.py [--frames N] [--cross-frames N] [--replay-seconds S] [--rounds R]

Rows:
- in-process, 1 sender -> 1 receiver: send + bus timing + recv, the same work as
  the python-can virtual row below it (which has no timing at all); with Messages
  (send/recv) and raw frames (send_raw/recv_raw: no Message made);
- in-process, simulator pattern: 3 buses, a gateway and two drives on each, 7
  frames per bus per 1 ms cycle, every frame received by both other nodes; with
  Messages, and raw with the network's own loop (`Network.play`);
- across processes: a `heavylift bus serve` (sim clock) subprocess, a sender
  subprocess, the receiver here; frames/s from first to last frame, and lost.

The lockstep table replays the traffic of a recorded `heavylift sim` run (heavy,
compensated): the same frames at the same times, the plant host and the gateway's
cycle replaced by stand-ins that return what the real ones returned, so what is
left is the wire: the bus, the ports, the network, the lockstep loop and the
gateway daemon's I/O. It is timed per simulated ms, in CPU time (process_time)
beside wall time, the Message path (the loop in Python on recv()/send(), as the
runner had it) against the raw path (`virtual_bus/rig/lockstep.py`), alternated
over several rounds; medians and the ratio. Both replays must reproduce the
recording's frames exactly.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
import uuid
from types import SimpleNamespace

import can

from heavylift.virtual_bus.network import Network


def best_of(runs: int, fn) -> float:
    return min(fn() for _ in range(runs))


def in_process_pair(frames: int, raw: bool = False) -> float:
    """raw: send_raw/recv_raw (no Message made), else send/recv."""
    network = Network(["base"])
    sender, receiver = network.bus("base", node="tx"), network.bus("base", node="rx")
    data = bytes(8)
    msg = can.Message(arbitration_id=0x181, is_extended_id=False, data=data)
    send, args = (sender.send_raw, (0x181, data, 0)) if raw else (sender.send, (msg,))
    recv = receiver.recv_raw if raw else receiver.recv
    batch = 7  # what a 1 Mbit/s bus carries per millisecond
    started = time.perf_counter()
    for _ in range(frames // batch):
        for _ in range(batch):
            send(*args)
        network.run_until(network.now + 1e-3)
        while recv(0) is not None:
            pass
    elapsed = time.perf_counter() - started
    sender.shutdown()
    receiver.shutdown()
    return elapsed / (frames // batch * batch)


def _simulator_nodes() -> tuple[Network, dict]:
    """3 buses, a gateway and two drives on each: {bus: [gateway, drive_a, drive_b]}."""
    network = Network(["base", "end", "tool"])
    return network, {ch: [network.bus(ch, node=n) for n in ("gateway", "drive-a", "drive-b")] for ch in network.channels}


def _shut_down(nodes: dict) -> None:
    for buses in nodes.values():
        for bus in buses:
            bus.shutdown()


def in_process_simulator_pattern_raw(frames: int) -> float:
    network, nodes = _simulator_nodes()
    data = bytes(8)
    per_bus = 7
    cycles = frames // (per_bus * 3)
    drives = [(a.recv_raw, b.recv_raw) for _, a, b in nodes.values()]

    def after_delivery() -> None:
        for recv_a, recv_b in drives:
            while recv_a(0) is not None:
                pass
            while recv_b(0) is not None:
                pass

    started = time.perf_counter()
    for _ in range(cycles):
        for gateway, *_ in nodes.values():
            for k in range(per_bus):
                gateway.send_raw(0x200 + k, data, 0)
        end = network.now + 1e-3
        network.play(end + 1e-12, after_delivery)  # every delivery at or before end
        network.run_until(end)
    elapsed = time.perf_counter() - started
    _shut_down(nodes)
    return elapsed / (cycles * per_bus * 3)


def in_process_simulator_pattern(frames: int) -> float:
    network, nodes = _simulator_nodes()
    msg = can.Message(arbitration_id=0x200, is_extended_id=False, data=bytes(8))
    per_bus = 7
    cycles = frames // (per_bus * 3)
    started = time.perf_counter()
    for _ in range(cycles):
        for gateway, *_ in nodes.values():
            for k in range(per_bus):
                msg.arbitration_id = 0x200 + k
                gateway.send(msg)
        # the driver loop: deliver up to each next event, let nodes poll
        end = network.now + 1e-3
        while (t := network.next_event_time()) is not None and t <= end:
            network.run_until(t)
            for _, drive_a, drive_b in nodes.values():
                while drive_a.recv(0) is not None:
                    pass
                while drive_b.recv(0) is not None:
                    pass
        network.run_until(end)
    elapsed = time.perf_counter() - started
    _shut_down(nodes)
    return elapsed / (cycles * per_bus * 3)


def python_can_virtual_pair(frames: int) -> float:
    channel = "bench-" + uuid.uuid4().hex[:6]
    sender = can.Bus(interface="virtual", channel=channel)
    receiver = can.Bus(interface="virtual", channel=channel)
    msg = can.Message(arbitration_id=0x181, is_extended_id=False, data=bytes(8))
    batch = 7
    started = time.perf_counter()
    for _ in range(frames // batch):
        for _ in range(batch):
            sender.send(msg)
        while receiver.recv(0) is not None:
            pass
    elapsed = time.perf_counter() - started
    sender.shutdown()
    receiver.shutdown()
    return elapsed / (frames // batch * batch)


SENDER = """
import sys, can
count = int(sys.argv[2])
with can.Bus(interface="heavylift", channel=sys.argv[1], node="bench-sender") as bus:
    msg = can.Message(arbitration_id=0x123, is_extended_id=False, data=bytearray(8))
    for i in range(count):
        msg.data[:4] = i.to_bytes(4, "little")
        bus.send(msg)
    bus.statistics()
"""


def across_processes(frames: int) -> tuple[float, int, int]:
    """(frames/s, lost, out of order) through a served bus between two processes."""
    channel = "bench-" + uuid.uuid4().hex[:6]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    server = subprocess.Popen(
        [sys.executable, "-m", "heavylift.gateway.cli", "bus", "serve", "--channel", channel],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env,
    )
    try:
        if "serving on" not in server.stdout.readline():
            raise RuntimeError("heavylift bus serve did not start")
        with can.Bus(interface="heavylift", channel=channel, node="bench-receiver") as receiver:
            sender = subprocess.Popen([sys.executable, "-c", SENDER, channel, str(frames)], env=env)
            try:
                received = disorder = 0
                expected = 0
                first = last = None
                while received < frames:
                    msg = receiver.recv(timeout=5.0)
                    if msg is None:
                        break
                    last = time.perf_counter()
                    if first is None:
                        first = last
                    value = int.from_bytes(msg.data[:4], "little")
                    disorder += value != expected
                    expected = value + 1
                    received += 1
            finally:
                sender.wait(30)
        rate = (received - 1) / (last - first) if received > 1 else 0.0
        return rate, frames - received, disorder
    finally:
        server.terminate()
        server.wait(5)


# -- the lockstep replay ---------------------------------------------------------------------

BUSES = ("base", "end", "tool")
PLANT_REACTION_S, GATEWAY_COMPUTE_S = 20e-6, 150e-6  # as in virtual_bus/rig/runner.py


def record_sim(seconds: float) -> SimpleNamespace:
    """What the plant host and the gateway's cycle returned in a real `heavylift sim` run (heavy,
    compensated), call by call, and every frame on the wires."""
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

    tap = TapFrames()
    sim = Simulation(SimSetup(payload="heavy", friction="compensated"), None, raw_sink=tap)
    sim.attach_operator(RepresentativeTask(TASKS["heavy"](), sim.plant))
    rec = SimpleNamespace(start=None, cycles=[], replies=[], results=[], period=sim.period,
                          cycles_n=int(round(seconds / sim.period)), tap=tap)
    host, cycle = sim.host, sim.cycle
    begin_cycle, on_frame, start, cycle_on_frame = host.begin_cycle, host.on_frame, host.start, cycle.on_frame

    def recorded_start(now):
        rec.start = start(now)
        return rec.start

    def recorded_begin(now):
        rec.cycles.append(begin_cycle(now))
        return rec.cycles[-1]

    def recorded_reply(*args):
        rec.replies.append(on_frame(*args))
        return rec.replies[-1]

    def recorded_result(*args):
        result = cycle_on_frame(*args)
        rec.results.append(None if result is None else SimpleNamespace(frames=list(result.frames)))
        return result

    host.start, host.begin_cycle, host.on_frame, cycle.on_frame = recorded_start, recorded_begin, recorded_reply, recorded_result
    sim.run(seconds)
    sim.close()
    return rec


class TapFrames(list):
    """A tap's sink: every frame as (bus, timestamp, ID, data), compared after the timing."""

    def __call__(self, bus, timestamp, frame_id, data, flags, rx) -> None:
        self.append((bus, timestamp, frame_id, data))

    def message(self, bus, msg) -> None:
        self.append((bus, msg.timestamp, msg.arbitration_id, bytes(msg.data)))


class ReplayHost:
    """The plant host's calls answered from a recording."""

    def __init__(self, rec: SimpleNamespace):
        self._start, self._cycles, self._replies = rec.start, iter(rec.cycles), iter(rec.replies)

    def start(self, now):
        return self._start

    def begin_cycle(self, now):
        return next(self._cycles)

    def on_frame(self, now, bus, frame_id, data, is_fd):
        return next(self._replies)

    def physics_step(self, now) -> None:
        pass


class ReplayCycle:
    """The gateway's cycle answered from a recording (what GatewayDaemon reads of one)."""

    def __init__(self, rec: SimpleNamespace, protocol):
        self.protocol, self.rate_hz, self.cycle = protocol, 1000.0, None
        self._results = iter(rec.results)

    def on_frame(self, bus, timestamp, frame_id, data, flags):
        return next(self._results)


def _replay_network(rec, protocol, tapped: bool):
    from heavylift.gateway.daemon import GatewayDaemon

    network = Network(BUSES)
    plant = {b: network.bus(b, node="plant", reaction_delay=PLANT_REACTION_S) for b in BUSES}
    gateway = GatewayDaemon(ReplayCycle(rec, protocol),
                            {b: network.bus(b, node="gateway", reaction_delay=GATEWAY_COMPUTE_S) for b in BUSES})
    taps = {b: network.bus(b, node="tap") for b in BUSES} if tapped else {}
    return network, plant, gateway, taps


def replay_messages(rec, protocol) -> tuple[float, float, TapFrames]:
    """The runner's loop as it was: in Python, every frame a Message at every node."""
    from heavylift.gateway.frames import make_message

    network, plant, gateway, taps = _replay_network(rec, protocol, True)
    host, tapped = ReplayHost(rec), TapFrames()

    def send(frames) -> None:
        for bus, frame in frames:
            plant[bus].send(make_message(frame.frame_id, frame.data, False, True, True))

    def poll() -> None:
        now = network.now
        for name, bus in taps.items():
            while (msg := bus.recv(0)) is not None:
                tapped.message(name, msg)
        for name, bus in plant.items():
            while (msg := bus.recv(0)) is not None:
                if not msg.is_error_frame:
                    send(host.on_frame(now, name, msg.arbitration_id, bytes(msg.data), msg.is_fd))
        for name, bus in gateway.buses.items():
            while (msg := bus.recv(0)) is not None:
                gateway.handle(name, msg)

    cpu, wall = time.process_time(), time.perf_counter()
    send(host.start(0.0))
    for k in range(rec.cycles_n):
        t = k * rec.period
        t_end = t + rec.period
        network.run_until(t)
        poll()
        send(host.begin_cycle(t))
        while (te := network.next_event_time()) is not None and te < t_end - 1e-12:
            network.run_until(te)
            poll()
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    network.close()
    return cpu, wall, tapped


def replay_raw(rec, protocol) -> tuple[float, float, TapFrames]:
    """The runner's loop now: virtual_bus/rig/lockstep.py on raw frames."""
    from heavylift.virtual_bus.rig.lockstep import Lockstep

    network, plant, gateway, taps = _replay_network(rec, protocol, True)
    host, tapped = ReplayHost(rec), TapFrames()
    wire = Lockstep(network, host, plant, tap_buses=taps, raw_sink=tapped)
    wire.attach_gateway(gateway)
    cpu, wall = time.process_time(), time.perf_counter()
    wire.send(host.start(0.0))
    for k in range(rec.cycles_n):
        t = k * rec.period
        network.run_until(t)
        wire.poll()
        wire.send(host.begin_cycle(t))
        wire.play(t + rec.period - 1e-12)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    network.close()
    return cpu, wall, tapped


def lockstep_table(seconds: float, rounds: int) -> bool:
    from heavylift.dbc import load_protocol

    protocol = load_protocol()
    rec = record_sim(seconds)
    ms = rec.cycles_n * rec.period * 1e3
    runs = {"message": [], "raw": []}
    ok = True
    for _ in range(rounds):
        for name, replay in (("message", replay_messages), ("raw", replay_raw)):
            cpu, wall, tapped = replay(rec, protocol)
            ok &= tapped == rec.tap
            runs[name].append((cpu / ms * 1e6, wall / ms * 1e6))
    med = {name: (statistics.median(c for c, _ in r), statistics.median(w for _, w in r)) for name, r in runs.items()}
    ratios = sorted(m[0] / r[0] for m, r in zip(runs["message"], runs["raw"]))
    print(f"\nlockstep replay of {seconds:g} simulated s of `heavylift sim` heavy/compensated "
          f"({len(rec.tap) / ms:.1f} frames/ms on the wires), x{rounds} alternated; us per simulated ms, median:")
    print(f"  {'path':<58} {'cpu':>7} {'wall':>7} {'vs message':>11}")
    for name, label in (("message", "Message path: the loop in Python on recv()/send()"),
                        ("raw", "raw path: lockstep.py, recv_raw/send_raw")):
        cpu, wall = med[name]
        print(f"  {label:<58} {cpu:>7.1f} {wall:>7.1f} {med['message'][0] / cpu:>10.2f}x")
    print(f"  cpu ratio message/raw per round: min {ratios[0]:.2f}, median {statistics.median(ratios):.2f}, "
          f"max {ratios[-1]:.2f}; frames {'identical to the recording' if ok else 'DIFFER from the recording'}")
    return ok


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=200_000, help="frames per in-process run (default 200000)")
    parser.add_argument("--cross-frames", type=int, default=200_000, help="frames across processes (default 200000)")
    parser.add_argument("--replay-seconds", type=float, default=0.5,
                        help="simulated seconds of `heavylift sim` recorded for the lockstep replay (default 0.5; 0: skip)")
    parser.add_argument("--rounds", type=int, default=5, help="alternated rounds of the lockstep replay (default 5)")
    args = parser.parse_args()

    pair = best_of(3, lambda: in_process_pair(args.frames))
    pair_raw = best_of(3, lambda: in_process_pair(args.frames, raw=True))
    pattern = best_of(3, lambda: in_process_simulator_pattern(args.frames))
    pattern_raw = best_of(3, lambda: in_process_simulator_pattern_raw(args.frames))
    virtual = best_of(3, lambda: python_can_virtual_pair(args.frames))
    rate, lost, disorder = across_processes(args.cross_frames)

    rows = [
        ("in-process heavylift, 1 -> 1 (timed, arbitrated)", f"{1 / pair:,.0f}", f"{pair * 1e6:.2f}", f"{virtual / pair:.2f}x"),
        ("in-process heavylift, 1 -> 1, raw (send_raw/recv_raw)", f"{1 / pair_raw:,.0f}", f"{pair_raw * 1e6:.2f}",
         f"{virtual / pair_raw:.2f}x"),
        ("python-can virtual, 1 -> 1 (no timing)", f"{1 / virtual:,.0f}", f"{virtual * 1e6:.2f}", "1.00x"),
        ("in-process heavylift, 3 buses x 3 nodes, 1 ms cycle", f"{1 / pattern:,.0f}", f"{pattern * 1e6:.2f}", ""),
        ("in-process heavylift, 3 buses x 3 nodes, raw, Network.play", f"{1 / pattern_raw:,.0f}",
         f"{pattern_raw * 1e6:.2f}", ""),
        ("across processes, heavylift bus serve (sim clock)", f"{rate:,.0f}", f"{1e6 / rate:.2f}" if rate else "-", ""),
    ]
    widths = [max(len(r[i]) for r in rows + [("path", "frames/s", "us/frame", "vs virtual")]) for i in range(4)]
    header = ("path", "frames/s", "us/frame", "vs virtual")
    print("  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(header, widths))))
    for row in rows:
        print("  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths))))
    print(f"across processes: {args.cross_frames} sent, {lost} lost, {disorder} out of order")
    replayed = lockstep_table(args.replay_seconds, args.rounds) if args.replay_seconds > 0 else True
    return 0 if lost == 0 and disorder == 0 and replayed else 1


if __name__ == "__main__":
    sys.exit(main())
