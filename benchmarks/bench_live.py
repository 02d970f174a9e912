"""What the live view costs the gateway's cycle: `heavylift sim` without it, with its server and no
client, with a client subscribed to what the shipped layout shows, and to every channel.

    python benchmarks/bench_live.py [--seconds S] [--rounds N]

Each case is the sim's own run (plant and gateway over the timed virtual bus, the heavy task, with
its capture, as `heavylift sim` runs by default) for 0.6 s of start-up, then S simulated seconds
measured: the gateway's compute per cycle (`on_frame` of a SYNC: decode, supervise, control,
encode) in wall and thread CPU time, p50 and p99; the process's CPU per simulated second (every
thread: the capture's writer, the live server's and the SDK's); and the run's real-time factor.
The client is another process (as Foxglove is): it subscribes to everything advertised and reads
as fast as it can (only draining its socket once subscribed: a remote Foxglove's work is not this machine's), and reports the bytes it got. The cases alternate for N rounds; the table
shows each case's median over the rounds, and the ratios to the case without the live view.
"""

from __future__ import annotations

import argparse
import json
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

CLIENT = r"""
import base64, json, os, socket, sys, time
# A client as light as a remote Foxglove is for this machine: the handshake, the advertisements and a
# subscription in stdlib WebSocket framing, then it only drains the socket (counting bytes, not parsing).
port = int(sys.argv[1])
wanted = sys.argv[2:]  # topics to subscribe to (none given: everything advertised)
for _ in range(300):
    try:
        sock = socket.create_connection(("127.0.0.1", port))
        break
    except OSError:
        time.sleep(0.1)
key = base64.b64encode(os.urandom(16)).decode()
sock.sendall((f"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
              "Sec-WebSocket-Protocol: foxglove.websocket.v1, foxglove.sdk.v1\r\n\r\n").encode())
buf = b""
while b"\r\n\r\n" not in buf:
    buf += sock.recv(65536)
head, buf = buf.split(b"\r\n\r\n", 1)
assert head.startswith(b"HTTP/1.1 101"), head
print("connected", flush=True)

def frames():
    global buf
    while True:
        while len(buf) < 2 or len(buf) < _need(buf):
            buf += sock.recv(1 << 20)
        n, start = _length(buf)
        yield buf[0] & 0x0F, buf[start:start + n]
        buf = buf[start + n:]

def _length(b):
    n = b[1] & 0x7F
    if n == 126:
        return int.from_bytes(b[2:4], "big"), 4
    if n == 127:
        return int.from_bytes(b[2:10], "big"), 10
    return n, 2

def _need(b):
    if (b[1] & 0x7F) == 126 and len(b) < 4 or (b[1] & 0x7F) == 127 and len(b) < 10:
        return len(b) + 1
    n, start = _length(b)
    return start + n

def send_text(text):
    data, mask = text.encode(), os.urandom(4)
    n = len(data)
    head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + n.to_bytes(2, "big")
                            if n < 65536 else bytes([0x80 | 127]) + n.to_bytes(8, "big"))
    sock.sendall(head + mask + bytes(c ^ mask[i % 4] for i, c in enumerate(data)))

seen = set()
for opcode, payload in frames():
    if opcode == 1:
        op = json.loads(payload)
        if op["op"] == "advertise":
            subs = [{"id": c["id"], "channelId": c["id"]} for c in op["channels"]
                    if not wanted or c["topic"] in wanted]
            send_text(json.dumps({"op": "subscribe", "subscriptions": subs}))
            seen.update(c["topic"] for c in op["channels"])
            if {"/controller/state", "/tf"} <= seen:  # advertised last, once the first cycles ran
                break
total = len(buf)
view = bytearray(1 << 20)
while True:
    try:
        n = sock.recv_into(view)
    except OSError:
        break
    if not n:
        break
    total += n
print(total, flush=True)
"""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def layout_topics() -> list[str]:
    """The topics the shipped layout's panels and scripts read (what Foxglove subscribes to with it)."""
    import re

    layout = json.loads((Path(__file__).resolve().parents[1] / "docs" / "foxglove" / "heavylift_layout.json").read_text())
    text = json.dumps(layout["configById"]) + " ".join(n["sourceCode"] for n in layout["userNodes"].values())
    return sorted({t for t in re.findall(r'"?(/(?:can|controller|tf)[A-Za-z0-9_/]*)', text)})


def timed_cycles(sim) -> tuple[list[float], list[float]]:
    """Wall and thread CPU time of every gateway cycle from now on (bench_gateway's way, both clocks)."""
    walls: list[float] = []
    cpus: list[float] = []
    cycle = sim.gateway.cycle
    on_frame, wall, cpu = cycle.on_frame, time.perf_counter, time.thread_time

    def timed(bus, *frame):
        w, c = wall(), cpu()
        result = on_frame(bus, *frame)
        if result is not None:
            cpus.append(cpu() - c)
            walls.append(wall() - w)
        return result

    cycle.on_frame = timed
    return walls, cpus


def run_case(case: str, seconds: float, out: Path) -> dict:
    import numpy as np

    from heavylift.dbc import load_protocol
    from heavylift.gateway.capture import CaptureWriter
    from heavylift.gateway.live import LiveAddress, fan_out
    from heavylift.gateway.live.server import LiveServer
    from heavylift.gateway.transforms import CycleTelemetry
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.runner import BUSES, SimSetup, Simulation

    setup = SimSetup(payload="heavy", friction="compensated", seed=0)
    writer = CaptureWriter(out / f"{case}.mcap", BUSES, protocol=load_protocol())
    live = client = None
    if case != "no live view":
        live = LiveServer(LiveAddress("127.0.0.1", _free_port()), BUSES)
    if case.startswith("client"):
        topics = layout_topics() if case == "client, layout" else []
        client = subprocess.Popen([sys.executable, "-c", CLIENT, str(live.address.port), *topics],
                                  stdout=subprocess.PIPE, text=True)
        assert client.stdout.readline().strip() == "connected"
    sink = fan_out(writer, live)
    sim = Simulation(setup, None, raw_sink=sink.write_raw,
                     on_cycle=lambda result: telemetry.add(result, sim.cycle.cycle, sim.cycle.cycle * 1_000_000))
    telemetry = CycleTelemetry(sink, sim.controller.model, setup.rate_hz)
    sim.attach_operator(RepresentativeTask(TASKS["heavy"](), sim.plant))
    sim.run(0.6)  # start-up and enabling; the client subscribes meanwhile
    walls, cpus = timed_cycles(sim)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    sim.run(seconds)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    sim.close()
    writer.close()
    row = {"case": case, "p50_us": np.percentile(walls, 50) * 1e6, "p99_us": np.percentile(walls, 99) * 1e6,
           "cpu_p50_us": np.percentile(cpus, 50) * 1e6, "cpu_p99_us": np.percentile(cpus, 99) * 1e6,
           "process_cpu_per_s": cpu / seconds, "real_time_factor": seconds / wall, "received_MB": 0,
           "refused": 0}
    if live is not None:
        live.close()
        row["refused"] = live.dropped
    if client is not None:
        row["received_MB"] = int(client.communicate(timeout=60)[0].strip().splitlines()[-1]) / 1e6
    return row


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="simulated seconds measured per case")
    parser.add_argument("--rounds", type=int, default=2, help="alternations of the four cases")
    args = parser.parse_args()
    import tempfile

    cases = ("no live view", "server, no client", "client, layout", "client, everything")
    rows: dict[str, list[dict]] = {c: [] for c in cases}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.rounds):
            for case in cases:
                rows[case].append(run_case(case, args.seconds, Path(tmp)))
    med = {c: {k: statistics.median(r[k] for r in rs) for k in rs[0] if k != "case"} for c, rs in rows.items()}
    base = med[cases[0]]
    print(f"heavy task, {args.seconds:g} s simulated per case, median of {args.rounds} rounds; compute per cycle")
    print(f"{'case':<20} {'p50 us':>7} {'p99 us':>7} {'cpu p50':>7} {'cpu p99':>7} {'cpu s/sim s':>11} "
          f"{'x real':>7} {'p99 ratio':>9} {'cpu p99 ratio':>13} {'cpu/s ratio':>11} {'client MB':>9} {'refused':>7}")
    for case in cases:
        m = med[case]
        print(f"{case:<20} {m['p50_us']:>7.1f} {m['p99_us']:>7.1f} {m['cpu_p50_us']:>7.1f} {m['cpu_p99_us']:>7.1f} "
              f"{m['process_cpu_per_s']:>11.3f} {m['real_time_factor']:>7.2f} {m['p99_us'] / base['p99_us']:>9.2f} "
              f"{m['cpu_p99_us'] / base['cpu_p99_us']:>13.2f} "
              f"{m['process_cpu_per_s'] / base['process_cpu_per_s']:>11.2f} {m['received_MB']:>9.1f} {m['refused']:>7.0f}")
    print("compute: the gateway's on_frame of a SYNC; cpu s/sim s: the process, every thread; client MB: what the "
          "client received; refused: records the live server's queue turned away (full)")
    print(json.dumps(med))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
