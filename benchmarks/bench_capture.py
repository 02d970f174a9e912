"""Capture throughput: frames/s written through CaptureWriter's queue + thread
(decode on and off) and read back, against a bare mcap Writer/reader loop
measured in the same run; then "no frame lost capturing ten simulated minutes
at full bus load"; then what the capture costs a `heavylift sim` run.

    python benchmarks/bench_capture.py [--frames N] [--repeat R] [--minutes M] [--speed X]
                                       [--sim-seconds S] [--sim-rounds K]

The throughput table is measured `--repeat` times (default 3; the machine is
shared and noisy) and the rates and ratios against the same round's baseline
are summarised as ranges. Every file written is read back and counted.

Full load is 16-byte CAN FD frames with BRS back to back on a 1/5 Mbit/s bus,
timed by `dbc.frame_time.frame_seconds` (72.6 us each, 13 774 frames/s). The
load run offers them in 1 ms cycles at `--speed` times real time and checks that
every frame comes back, in order, with nothing dropped. The default 10 minutes
(8.3 M frames) takes about 4 minutes on a 2-core machine (76 s writing, 120 s
reading back); `--minutes 2` for a quick run, `--minutes 0` to leave it out.

The sim rows run `heavylift sim --payload heavy --duration S` (default 10 s)
with the default capture and with `--no-capture`, alternately, `--sim-rounds`
pairs (default 3; 0 leaves them out), each as a child process: its CPU time
(user + sys, from getrusage of the children) beside its wall time, and the
ratio capture on / off pair by pair; the medians are the figures to quote.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import can
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from heavylift.dbc import load_protocol
from heavylift.dbc.frame_time import frame_seconds
from heavylift.gateway.capture import CaptureReader, CaptureWriter
from heavylift.gateway.capture.mcap_file import McapFileWriter
from heavylift.gateway.capture.raw_frame import (FLAG_BRS, FLAG_FD, MESSAGE_ENCODING, RAW_FRAME_SCHEMA_BYTES,
                                                SCHEMA_ENCODING, SCHEMA_NAME, encode_frame, timestamp_ns)

CYCLE_FRAMES = 20  # frames per 1 ms cycle handed over in one write_frames call


def feedback_frames(protocol, n: int) -> list[can.Message]:
    """Valid FB_* frames (decodable, CRC right) with advancing counters."""
    codecs = [c for c in protocol.messages if c.name.startswith("FB_")]
    out = []
    for i in range(n):
        c = codecs[i % len(codecs)]
        values = {s.name: 0 for s in c.signals if s.name not in ("Counter", "CRC")}
        values["Position"] = (i % 1000) * 1e-3
        out.append(can.Message(timestamp=1.7e9 + i * 5e-5, arbitration_id=c.frame_id, is_extended_id=False,
                               is_fd=True, bitrate_switch=True, data=c.encode_e2e(values, i // len(codecs))))
    return out


def _bench_writer(path: Path, msgs, open_writer) -> float:
    """Pre-encoded payloads straight into a writer, same chunking: only the writer is timed."""
    payloads = [(timestamp_ns(m.timestamp), encode_frame(m)) for m in msgs]
    with open(path, "wb") as f:
        w = open_writer(f)
        w.start()
        cid = w.register_channel("/can/base/raw", MESSAGE_ENCODING, w.register_schema(SCHEMA_NAME, SCHEMA_ENCODING,
                                                                                        RAW_FRAME_SCHEMA_BYTES))
        t = time.perf_counter()
        for seq, (ns, data) in enumerate(payloads, 1):
            w.add_message(cid, ns, data, ns, seq)
        w.finish()
        return len(msgs) / (time.perf_counter() - t)


def bench_bare_writer(path: Path, msgs) -> float:
    """The floor: mcap's own Writer."""
    return _bench_writer(path, msgs, lambda f: Writer(f, chunk_size=128 * 1024, compression=CompressionType.ZSTD))


def bench_lean_writer(path: Path, msgs) -> float:
    """Our McapFileWriter given the same payloads: the two writers like for like."""
    return _bench_writer(path, msgs, lambda f: McapFileWriter(f, chunk_size=128 * 1024, compression="zstd"))


def bench_write_raw(path: Path, msgs, protocol) -> float:
    """us per `write_raw` call, the fields at hand as the daemon and the simulation have them,
    timed while the writer thread competes for the GIL as it would in use."""
    fields = [(m.timestamp, m.arbitration_id, bytes(m.data), FLAG_FD | FLAG_BRS, True) for m in msgs]
    w = CaptureWriter(path, ["base"], protocol=protocol, decode=True, queue_capacity=len(fields) + 1)
    write_raw = w.write_raw
    t = time.perf_counter()
    for timestamp, frame_id, data, flags, rx in fields:
        write_raw("base", timestamp, frame_id, data, flags, rx)
    us = (time.perf_counter() - t) / len(fields) * 1e6
    stats = w.close()
    if stats.frames != len(fields) or stats.dropped:
        raise SystemExit(f"{path}: write_raw wrote {stats.frames} of {len(fields)} frames, dropped {stats.dropped}")
    return us


def bench_capture(path: Path, msgs, protocol, decode: bool) -> tuple[float, float, float, int]:
    """(frames/s end to end, enqueue us/frame batched, enqueue us/frame single, dropped)."""
    batches = [msgs[i:i + CYCLE_FRAMES] for i in range(0, len(msgs), CYCLE_FRAMES)]
    w = CaptureWriter(path, ["base"], protocol=protocol, decode=decode, queue_capacity=len(msgs) + 1)
    t = time.perf_counter()
    for b in batches:
        w.write_frames("base", b)
    enqueue = time.perf_counter() - t
    stats = w.close()
    total = time.perf_counter() - t
    # the single-frame call, timed while the writer thread competes for the GIL as it would in use
    single = CaptureWriter(path.with_name("single.mcap"), ["base"], protocol=protocol, decode=False,
                           queue_capacity=len(msgs) + 1)
    probe = msgs[: min(len(msgs), 200_000)]
    t = time.perf_counter()
    for m in probe:
        single.write_frame("base", m)
    single_us = (time.perf_counter() - t) / len(probe) * 1e6
    single.close()
    return len(msgs) / total, enqueue / len(msgs) * 1e6, single_us, stats.dropped


def bench_read(path: Path, expected: int) -> tuple[float, float, float]:
    """(bare mcap iter_messages, CaptureReader raw records, CaptureReader -> can.Message) frames/s;
    each pass must read back all `expected` frames."""
    with open(path, "rb") as f:
        reader = make_reader(f)
        t = time.perf_counter()
        n = sum(1 for _ in reader.iter_messages(topics=["/can/base/raw"]))
        bare = n / (time.perf_counter() - t)
        counts = [n, reader.get_summary().statistics.message_count]
    with CaptureReader(path) as r:
        t = time.perf_counter()
        n = sum(1 for _ in r.iter_raw())
        raw = n / (time.perf_counter() - t)
        counts.append(n)
        t = time.perf_counter()
        n = sum(1 for _ in r.iter_frames())
        frames = n / (time.perf_counter() - t)
        counts.append(n)
    if counts != [expected] * 4:
        raise SystemExit(f"{path}: read back {counts} frames (mcap, summary, raw, frames), wrote {expected}")
    return bare, raw, frames


def throughput_round(d: Path, msgs, protocol) -> dict:
    bare = bench_bare_writer(d / "bare.mcap", msgs)
    lean = bench_lean_writer(d / "lean.mcap", msgs)
    raw_rate, raw_enq, single_enq, raw_drop = bench_capture(d / "raw.mcap", msgs, protocol, decode=False)
    dec_rate, dec_enq, _, dec_drop = bench_capture(d / "dec.mcap", msgs, protocol, decode=True)
    read_bare, read_raw, read_frames = bench_read(d / "raw.mcap", len(msgs))
    write_raw_us = bench_write_raw(d / "write_raw.mcap", msgs, protocol)
    return dict(bare=bare, lean=lean, raw=raw_rate, dec=dec_rate, read_bare=read_bare, read_raw=read_raw,
                read_frames=read_frames, raw_enq=raw_enq, dec_enq=dec_enq, single_enq=single_enq,
                write_raw_us=write_raw_us, dropped=raw_drop + dec_drop)


def full_load_run(path: Path, protocol, minutes: float, speed: float, decode: bool) -> dict:
    """Offer `minutes` of full-load traffic in 1 ms cycles at `speed` x real time."""
    frame_s = frame_seconds(16, bitrate=1e6, data_bitrate=5e6, fd=True, brs=True)
    rate = 1.0 / frame_s
    total = int(minutes * 60 * rate)
    pool = feedback_frames(protocol, 4096)  # reused objects (never mutated); stamps passed in ns
    pool_payloads = [encode_frame(m) for m in pool]
    w = CaptureWriter(path, ["base"], protocol=protocol, decode=decode)
    frame_ns = frame_s * 1e9
    t0_ns = 1_700_000_000 * 10**9
    start = time.perf_counter()
    sent = 0
    cycle = 0
    while sent < total:
        cycle += 1
        due = cycle * 1e-3 / speed  # wall time at which this cycle's traffic has "happened"
        n = min(int(cycle * 1e-3 * rate) - sent, total - sent)
        if n > 0:
            idx = [(sent + k) % 4096 for k in range(n)]
            w.write_frames_ns("base", [t0_ns + int((sent + k) * frame_ns) for k in range(n)], [pool[i] for i in idx])
            sent += n
        delay = start + due - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
    stats = w.close()
    write_s = time.perf_counter() - start
    t = time.perf_counter()
    count = 0
    in_order = True
    last_seq = 0
    with open(path, "rb") as f:
        for _s, _c, m in make_reader(f).iter_messages(topics=["/can/base/raw"], log_time_order=False):
            if m.sequence != last_seq + 1 or m.data != pool_payloads[count % 4096]:
                in_order = False
            last_seq = m.sequence
            count += 1
    return {"offered": total, "written": stats.frames, "read_back": count, "dropped": stats.dropped,
            "in_order": in_order, "write_s": write_s, "read_s": time.perf_counter() - t, "rate": rate,
            "queue_peak": stats.queue_high_water, "bytes": stats.bytes, "decoded": stats.decoded}


def _run_child(argv: list[str]) -> tuple[float, float]:
    """(CPU seconds, wall seconds) of one child process run to completion."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime), wall


def sim_rounds(d: Path, seconds: float, rounds: int) -> list[dict]:
    """`heavylift sim --payload heavy` with the capture on and off, alternately (see the module docstring)."""
    heavylift = Path(sys.executable).with_name("heavylift")
    base = [str(heavylift), "sim", "--payload", "heavy", "--duration", f"{seconds:g}", "--no-plot"]
    out = []
    for k in range(1, rounds + 1):
        on = _run_child(base + ["--out", str(d / f"sim_on_{k}")])
        off = _run_child(base + ["--no-capture", "--out", str(d / f"sim_off_{k}")])
        out.append({"on_cpu": on[0], "on_wall": on[1], "off_cpu": off[0], "off_wall": off[1]})
        print(f"  round {k}: capture on {on[0]:6.1f} s CPU {on[1]:6.1f} s wall | off {off[0]:6.1f} s CPU "
              f"{off[1]:6.1f} s wall | on/off CPU {on[0] / off[0]:.3f}x, wall {on[1] / off[1]:.3f}x", flush=True)
    return out


def print_sim_table(rows: list[dict], seconds: float) -> None:
    def med(key):
        return statistics.median(r[key] for r in rows)

    cpu_ratio = statistics.median(r["on_cpu"] / r["off_cpu"] for r in rows)
    wall_ratio = statistics.median(r["on_wall"] / r["off_wall"] for r in rows)
    print(f"\n{'heavylift sim --payload heavy, ' + f'{seconds:g} s simulated':<46} {'CPU s':>8} {'wall s':>8} "
          f"{'x real time (CPU)':>18}")
    print(f"{'--no-capture (baseline)':<46} {med('off_cpu'):>8.1f} {med('off_wall'):>8.1f} "
          f"{seconds / med('off_cpu'):>18.2f}")
    print(f"{'default capture':<46} {med('on_cpu'):>8.1f} {med('on_wall'):>8.1f} {seconds / med('on_cpu'):>18.2f}")
    print(f"capture on / off, median of {len(rows)} pairs: CPU {cpu_ratio:.3f}x, wall {wall_ratio:.3f}x; "
          f"target CPU <= 1.15x: {'met' if cpu_ratio <= 1.15 else 'NOT met'}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--frames", type=int, default=300_000, help="frames for the throughput rows (default 300 000)")
    ap.add_argument("--repeat", type=int, default=3, help="throughput rounds (default 3)")
    ap.add_argument("--minutes", type=float, default=10.0, help="simulated minutes of full load (default 10)")
    ap.add_argument("--speed", type=float, default=8.0, help="full-load run at this multiple of real time (default 8)")
    ap.add_argument("--decode", action="store_true", help="decode frames in the full-load run too")
    ap.add_argument("--sim-seconds", type=float, default=10.0, help="simulated seconds per sim run (default 10)")
    ap.add_argument("--sim-rounds", type=int, default=3, help="sim pairs, capture on and off (default 3; 0: none)")
    args = ap.parse_args(argv)

    protocol = load_protocol()
    msgs = feedback_frames(protocol, args.frames)
    target = 200_000
    with tempfile.TemporaryDirectory(prefix="bench_capture_") as tmp:
        d = Path(tmp)
        print(f"capture throughput, {args.frames} FB_* CAN FD frames (16 B), {os.cpu_count()} CPUs, "
              f"Python {sys.version.split()[0]}, {args.repeat} rounds")
        rounds = []
        for k in range(1, args.repeat + 1):
            r = throughput_round(d, msgs, protocol)
            rounds.append(r)
            print(f"\nround {k}")
            print(f"{'path':<62} {'frames/s':>10} {'vs baseline':>11}")
            rows = [
                ("write: bare mcap Writer.add_message, pre-encoded (baseline)", r["bare"], r["bare"]),
                ("write: our McapFileWriter.add_message, pre-encoded", r["lean"], r["bare"]),
                ("write: CaptureWriter raw only (queue + thread, encode)", r["raw"], r["bare"]),
                ("write: CaptureWriter raw + decoded DBC channels", r["dec"], r["bare"]),
                ("read: bare mcap iter_messages (baseline)", r["read_bare"], r["read_bare"]),
                ("read: CaptureReader.iter_raw", r["read_raw"], r["read_bare"]),
                ("read: CaptureReader.iter_frames -> can.Message", r["read_frames"], r["read_bare"]),
            ]
            for name, rate, base in rows:
                print(f"{name:<62} {rate:>10,.0f} {rate / base:>10.2f}x")
            print(f"enqueue cost on the caller: {r['write_raw_us']:.3f} us per write_raw (fields), "
                  f"{r['single_enq']:.3f} us per single write_frame (can.Message), {r['raw_enq']:.3f} us/frame "
                  f"in {CYCLE_FRAMES}-frame write_frames (decode on: {r['dec_enq']:.3f}); "
                  f"dropped {r['dropped']}; every file read back complete")

        def span(key, base=None):
            vals = [r[key] / r[base] if base else r[key] for r in rounds]
            fmt = "{:.2f}x" if base else "{:,.0f}"
            return f"{fmt.format(min(vals))} .. {fmt.format(max(vals))}"

        print(f"\nover {len(rounds)} rounds (min .. max):")
        print(f"  baseline bare mcap write     {span('bare')} frames/s")
        print(f"  CaptureWriter raw write      {span('raw')} frames/s, {span('raw', 'bare')} the baseline")
        print(f"  CaptureWriter raw + decoded  {span('dec')} frames/s, {span('dec', 'bare')} the baseline")
        print(f"  CaptureReader.iter_raw read  {span('read_raw')} frames/s, {span('read_raw', 'read_bare')} "
              f"the bare mcap reader")
        worst, best = min(r["raw"] for r in rounds), max(r["raw"] for r in rounds)
        verdict = "met in every round" if worst >= target else "NOT met in every round"
        print(f"target >= {target:,} frames/s raw through queue + thread: {verdict} "
              f"(slowest round {worst:,.0f}, fastest {best:,.0f})")

        ok = True
        if args.minutes > 0:
            ok = full_load_report(d, protocol, args)
        if args.sim_rounds > 0:
            print(f"\ncapture cost in heavylift sim: {args.sim_rounds} pairs, capture on then off...", flush=True)
            print_sim_table(sim_rounds(d, args.sim_seconds, args.sim_rounds), args.sim_seconds)
        return 0 if ok else 1


def full_load_report(d: Path, protocol, args) -> bool:
    """The full-load run and its lines; whether no frame was lost."""
    print()
    print(f"full-load run: {args.minutes:g} simulated minutes (about {args.minutes * 0.4:.0f} min on 2 cores)...",
          flush=True)
    r = full_load_run(d / "load.mcap", protocol, args.minutes, args.speed, args.decode)
    ok = r["read_back"] == r["written"] == r["offered"] and r["dropped"] == 0 and r["in_order"]
    print(f"full load: {args.minutes:g} simulated min of 16 B FD/BRS frames at {r['rate']:,.0f} frames/s "
          f"(1/5 Mbit/s), offered at {args.speed:g}x real time, decode {'on' if args.decode else 'off'}")
    print(f"  offered {r['offered']:,}  written {r['written']:,}  read back {r['read_back']:,}  "
          f"dropped {r['dropped']}  in order {r['in_order']}  queue peak {r['queue_peak']} items")
    print(f"  write {r['write_s']:.1f} s, read {r['read_s']:.1f} s, file {r['bytes'] / 1e6:.1f} MB")
    print(f"  no frame lost: {'YES' if ok else 'NO'}")
    return ok


if __name__ == "__main__":
    sys.exit(main())
