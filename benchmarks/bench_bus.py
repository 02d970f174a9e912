"""Throughput of the heavylift virtual bus, against python-can's `virtual` interface.

    python benchmarks/bench_bus.py [--frames N] [--cross-frames N]

Rows:
- in-process, 1 sender -> 1 receiver: send + bus timing + recv, the same work as
  the python-can virtual row below it (which has no timing at all);
- in-process, simulator pattern: 3 buses, a gateway and two drives on each, 7
  frames per bus per 1 ms cycle, every frame received by both other nodes;
- across processes: a `heavylift bus serve` (sim clock) subprocess, a sender
  subprocess, the receiver here; frames/s from first to last frame, and lost.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
import uuid

import can

from heavylift.virtual_bus.network import Network


def best_of(runs: int, fn) -> float:
    return min(fn() for _ in range(runs))


def in_process_pair(frames: int) -> float:
    network = Network(["base"])
    sender, receiver = network.bus("base", node="tx"), network.bus("base", node="rx")
    msg = can.Message(arbitration_id=0x181, is_extended_id=False, data=bytes(8))
    batch = 7  # what a 1 Mbit/s bus carries per millisecond
    started = time.perf_counter()
    for _ in range(frames // batch):
        for _ in range(batch):
            sender.send(msg)
        network.run_until(network.now + 1e-3)
        while receiver.recv(0) is not None:
            pass
    elapsed = time.perf_counter() - started
    sender.shutdown()
    receiver.shutdown()
    return elapsed / (frames // batch * batch)


def in_process_simulator_pattern(frames: int) -> float:
    network = Network(["base", "end", "tool"])
    nodes = {ch: [network.bus(ch, node=n) for n in ("gateway", "drive-a", "drive-b")] for ch in network.channels}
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
    for buses in nodes.values():
        for bus in buses:
            bus.shutdown()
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=200_000, help="frames per in-process run (default 200000)")
    parser.add_argument("--cross-frames", type=int, default=200_000, help="frames across processes (default 200000)")
    args = parser.parse_args()

    pair = best_of(3, lambda: in_process_pair(args.frames))
    pattern = best_of(3, lambda: in_process_simulator_pattern(args.frames))
    virtual = best_of(3, lambda: python_can_virtual_pair(args.frames))
    rate, lost, disorder = across_processes(args.cross_frames)

    rows = [
        ("in-process heavylift, 1 -> 1 (timed, arbitrated)", f"{1 / pair:,.0f}", f"{pair * 1e6:.2f}", f"{virtual / pair:.2f}x"),
        ("python-can virtual, 1 -> 1 (no timing)", f"{1 / virtual:,.0f}", f"{virtual * 1e6:.2f}", "1.00x"),
        ("in-process heavylift, 3 buses x 3 nodes, 1 ms cycle", f"{1 / pattern:,.0f}", f"{pattern * 1e6:.2f}", ""),
        ("across processes, heavylift bus serve (sim clock)", f"{rate:,.0f}", f"{1e6 / rate:.2f}" if rate else "-", ""),
    ]
    widths = [max(len(r[i]) for r in rows + [("path", "frames/s", "us/frame", "vs virtual")]) for i in range(4)]
    header = ("path", "frames/s", "us/frame", "vs virtual")
    print("  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(header, widths))))
    for row in rows:
        print("  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths))))
    print(f"across processes: {args.cross_frames} sent, {lost} lost, {disorder} out of order")
    return 0 if lost == 0 and disorder == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
