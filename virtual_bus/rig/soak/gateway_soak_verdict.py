"""The gateway soak's judgement: the capture read back, the counters compared, each criterion against its threshold.

Criteria (`judge`):

- clean start and stop: every process came up and exited 0 on SIGTERM (none
  killed); the gateway ended `disabled` after its safe hold;
- kept running: after reaching `running` the supervisor never left it before
  the stop (no safe hold from stale feedback, a drive fault, ...);
- cycles: no SYNC missed by the gateway; one telemetry record per cycle in the capture;
- overruns within the benchmark's figures: the fraction of cycles whose compute
  ran past the deadline (the daemon's own count: the setpoints would miss the
  next SYNC, `dbc/cycle_deadline.py`) at most the benchmark's fraction +
  OVERRUN_MARGIN; the cycles over #4's compute budget (a quarter of the period)
  are shown beside it, not judged: on this machine the benchmark's own median is
  above that budget, so both fractions sit near 100 % and the comparison would
  rest on the last few percent; compute p50 at most P50_FACTOR x the
  benchmark's and p99 at most P99_FACTOR x (the soak shares two cores with the
  plant and three bus servers; the benchmark runs alone in one process);
- memory flat: per process, the least-squares slope of VmRSS after the warm-up
  at most MEMORY_SLOPE_MIB_PER_MIN;
- capture complete: the capture rotates as deployed (`gateway_soak`), so it is a
  set of files, read in their order as one recording: every file is finalised,
  they are the capture's own (as many as it reports, product-record segments 1,
  2, ... in name order, none missing or left from another run); together they
  hold what the capture says it wrote (per bus); each bus's sequence numbers run
  from 1 without a gap, within a file and from one file into the next
  (`raw_frame.sequence_step`, modulo 2**32); nothing was dropped or unwritable;
  every frame the gateway handled is in them, and one telemetry record per cycle;
  and at every bus snapshot taken during the run the frames the bus server had
  handed to the gateway's port equal the frames in the files received on that bus
  up to the snapshot's bus time;
- capture complete at exit: per bus, the frames the daemon received (its exit
  statistics `rx_by_bus`, counted after it stopped its receive threads and
  handled what they had queued and what its buses still held) = the frames it
  handed to the capture = the received frames in the files, exactly. The bus
  server's last count for the gateway's port while it stopped is shown beside
  them, not judged: frames the bus delivered to the port after the daemon's last
  read, while it closed its buses, never reached the gateway.
"""

from __future__ import annotations

import json
import re
from bisect import bisect_right
from pathlib import Path

import numpy as np

from heavylift.gateway.capture.reader import NotFinalisedError
from heavylift.gateway.capture.segment import rotated_files, rotated_path
from heavylift.virtual_bus.rig.soak.layout import CAPTURE, GATEWAY_STATS, PLANT_STATS

OVERRUN_MARGIN = 0.05  # absolute: 5 % of the cycles more than the benchmark's fraction past the deadline
P50_FACTOR = 1.5  # the median is the cycle's own cost: contention for caches and memory only
P99_FACTOR = 3.0  # the tail is the scheduler: preemption by the plant, the buses and everyone else
# A leak worth the name grows with the traffic: one lost Python object per cycle (>= 16 bytes) at
# 1 kHz is >= 0.9 MiB/min, one per frame ~25x that. Allocator and ring-buffer noise over a
# 10-minute fit is ~0.05 MiB/min. 0.25 MiB/min (4 bytes per cycle, 15 MiB an hour) separates them.
MEMORY_SLOPE_MIB_PER_MIN = 0.25
WARMUP_S = 120.0  # ... or a quarter of the run if shorter: imports, first allocations, rings filling
TELEMETRY_TOPIC = "/controller/state"
TRANSFORMS_TOPIC = "/tf"  # the arm's links, every 20th cycle: telemetry records too, counted apart


def warmup_s(wall_s: float) -> float:
    """The memory fit's warm-up for a run of `wall_s` seconds: WARMUP_S, or a quarter of a shorter run."""
    return min(WARMUP_S, 0.25 * wall_s)


def capture_report_from_log(text: str) -> dict:
    """The capture's own counters, from the gateway's exit log (`CaptureStats.report`)."""
    out: dict = {}
    m = re.search(r"frames written\s+(\d+) \(([^)]*)\)", text)
    if m:
        out["frames"] = int(m.group(1))
        out["frames_by_bus"] = {b: int(n) for b, n in re.findall(r"(\w+) (\d+)", m.group(2))}
    if m := re.search(r"^telemetry\s+(\d+)", text, re.M):
        out["telemetry"] = int(m.group(1))
    if m := re.search(r"^dropped\s+(\d+) \(frames (\d+), telemetry (\d+); queue peak (\d+) of (\d+)\)", text, re.M):
        out.update(dropped=int(m.group(1)), dropped_frames=int(m.group(2)), dropped_telemetry=int(m.group(3)),
                   queue_peak=int(m.group(4)), queue_capacity=int(m.group(5)))
    if m := re.search(r"^malformed\s+(\d+) frames not written", text, re.M):
        out["unwritable_frames"] = int(m.group(1))
    if m := re.search(r"^files\s+(\d+), ", text, re.M):
        out["files"] = int(m.group(1))
    out["error"] = bool(re.search(r"^ERROR\s", text, re.M))
    return out


def read_capture(paths: list[Path], snapshots: dict[str, list[float]]) -> dict:
    """One pass over the capture's files in order, as one recording: frames per bus and direction,
    sequence gaps (each bus numbered from 1, carried from file to file), the received frames up to
    each snapshot time (bus clock, s), telemetry records, the arm's motion and tracking error; and
    per file its segment number, counts and each bus's first and last sequence number."""
    from heavylift.gateway.capture import topics as capture_topics
    from heavylift.gateway.capture.metadata import PRODUCT_RECORD
    from heavylift.gateway.capture.raw_frame import is_rx, sequence_step
    from heavylift.gateway.capture.reader import CaptureReader
    from heavylift.gateway.telemetry import state_record

    buses: list[str] = []
    rx: dict[str, int] = {}
    tx: dict[str, int] = {}
    gaps: dict[str, int] = {}
    rx_backwards: dict[str, int] = {}
    last_seq: dict[str, int] = {}
    last_rx_ns: dict[str, int] = {}
    thresholds: dict[str, list[int]] = {}
    counts_at: dict[str, list[int]] = {}
    rx_times: dict[str, list[int]] = {}  # only near the thresholds, see below
    telemetry = 0
    transforms = 0
    max_err = 0.0
    travel = np.zeros(6)
    last_q = None
    moving_cycles = 0
    files = []
    for path in paths:
        with CaptureReader(path) as reader:
            raw = reader.raw_channels
            bus_of = {i: c.metadata[capture_topics.BUS_KEY] for i, c in raw.items()}
            for b in sorted(set(bus_of.values()) - set(buses)):
                buses.append(b)
                rx[b] = tx[b] = gaps[b] = rx_backwards[b] = last_rx_ns[b] = 0
                last_seq[b] = 0  # the first frame of a bus is number 1
                thresholds[b] = sorted(round(t * 1e9) for t in snapshots.get(b, ()))
                counts_at[b] = [0] * len(thresholds[b])
                rx_times[b] = []
            segment = reader.metadata().get(PRODUCT_RECORD, {}).get("segment")
            info = {"file": path.name, "segment": int(segment) if segment and segment.isdigit() else segment,
                    "bytes": path.stat().st_size, "frames": 0, "telemetry": 0, "first_sequence": {},
                    "last_sequence": {}, "sequence_gaps": 0}
            files.append(info)
            topics = [c.topic for c in raw.values()] + [TELEMETRY_TOPIC]
            transforms += reader.message_counts().get(TRANSFORMS_TOPIC, 0)
            for schema, channel, message in reader.iter_messages(topics, log_time_order=False):
                if channel.topic == TELEMETRY_TOPIC:
                    telemetry += 1
                    info["telemetry"] += 1
                    v = state_record(reader.values(schema, channel, message))
                    if "q" in v:
                        q = np.array(v["q"])
                        if last_q is not None:
                            step = np.abs(q - last_q)
                            travel += step
                            moving_cycles += bool(step.max() > 1e-6)
                        last_q = q
                        if v.get("phase") == "running":
                            max_err = max(max_err, float(v.get("tracking_error_m", 0.0)))
                    continue
                bus = bus_of[channel.id]
                info["frames"] += 1
                info["first_sequence"].setdefault(bus, message.sequence)
                info["last_sequence"][bus] = message.sequence
                if sequence_step(last_seq[bus], message.sequence) != 1:
                    gaps[bus] += 1
                    info["sequence_gaps"] += 1
                last_seq[bus] = message.sequence
                if is_rx(message.data, channel.message_encoding):
                    rx[bus] += 1
                    if message.log_time < last_rx_ns[bus]:
                        rx_backwards[bus] += 1
                    last_rx_ns[bus] = message.log_time
                    rx_times[bus].append(message.log_time)
                    if len(rx_times[bus]) >= 1 << 16:  # fold into the counts: memory stays bounded
                        _fold(rx_times[bus], thresholds[bus], counts_at[bus])
                else:
                    tx[bus] += 1
    for b in buses:
        _fold(rx_times[b], thresholds[b], counts_at[b])
    buses.sort()
    return {"buses": buses, "rx": rx, "tx": tx, "frames_by_bus": {b: rx[b] + tx[b] for b in buses},
            "frames": sum(rx.values()) + sum(tx.values()), "sequence_gaps": gaps, "rx_out_of_order": rx_backwards,
            "rx_up_to": {b: dict(zip(thresholds[b], counts_at[b])) for b in buses}, "telemetry": telemetry, "transforms": transforms,
            "max_tracking_error_m": max_err, "joint_travel": travel.tolist(), "moving_cycles": moving_cycles,
            "files": files}


def _fold(times: list[int], thresholds: list[int], counts: list[int]) -> None:
    """Add to counts[i] the number of times <= thresholds[i]; empties `times`."""
    times.sort()
    for i, t in enumerate(thresholds):
        counts[i] += bisect_right(times, t)
    times.clear()


def memory(rss: list[dict], names: list[str], warmup_s: float) -> dict:
    out = {}
    for name in names:
        pts = [(r["t_s"], r[name]) for r in rss if r.get(name) is not None]
        if len(pts) < 2:
            out[name] = {"samples": len(pts)}
            continue
        t0 = pts[0][0]
        after = [(t, m) for t, m in pts if t - t0 >= warmup_s]
        slope = None
        if len(after) >= 3:
            t, m = np.array(after).T
            slope = float(np.polyfit(t / 60.0, m, 1)[0])
        out[name] = {"start_mib": pts[0][1], "after_warmup_mib": after[0][1] if after else None,
                     "end_mib": pts[-1][1], "max_mib": max(m for _, m in pts), "slope_mib_per_min": slope,
                     "samples": len(pts), "fit_samples": len(after)}
    return out


def interruptions(events: list) -> list:
    """Safe holds after the gateway first reached `running`, other than the one the stop asked for."""
    phases = [(t, e) for t, e in events if " -> " in e and not e.startswith("mode ")]
    first = next((i for i, (_, e) in enumerate(phases) if e.split(" -> ")[1].startswith("running")), None)
    if first is None:
        return [[None, "never reached running"]]
    return [[t, e] for t, e in phases[first + 1:] if " -> safe_hold" in e and "(shutdown)" not in e]


def judge(run) -> dict:
    out = Path(run.out)
    res: dict = {"payload": run.payload, "wall_seconds": run.wall_seconds, "measured_wall_s": run.measured_wall_s,
                 "gateway_sched": run.gateway_sched, "bus_sched": run.bus_sched,
                 "gateway_cpus": run.gateway_cpus, "other_cpus": run.other_cpus, "harness_errors": run.errors,
                 "processes": run.processes, "criteria": []}

    def criterion(name, passed, value, threshold):
        res["criteria"].append({"criterion": name, "passed": bool(passed), "value": value, "threshold": threshold})

    def load(name):
        p = out / name
        return json.loads(p.read_text()) if p.exists() else None

    stats, plant = load(GATEWAY_STATS), load(PLANT_STATS)
    log_file = out / "logs" / "gateway.log"
    gw_log = log_file.read_text(errors="replace") if log_file.exists() else ""
    res["gateway_stats"], res["plant_stats"] = stats, plant

    # 1. clean start and stop
    rcs = {n: p.get("returncode") for n, p in run.processes.items()}
    killed = [n for n, p in run.processes.items() if p.get("killed")]
    phase = stats.get("phase") if stats else None
    criterion("processes start and stop cleanly", len(rcs) == 5 and all(rc == 0 for rc in rcs.values())
              and not killed and phase == "disabled" and not run.errors,
              f"exit codes {rcs}; gateway ended {phase}; killed {killed or 'none'}; errors {len(run.errors)}",
              "5 processes, all exit 0 on SIGTERM, gateway ends disabled after its safe hold, no harness error")
    if stats is None:
        res["passed"] = False
        return res

    # 2. kept running
    away = interruptions(stats.get("events", []))
    criterion("gateway stayed running", not away, f"{len(away)} departures from running before the stop"
              + (f": {away[:3]}" if away else ""), "0")

    # 3. cycles
    compute = stats.get("compute", {})
    cycles = stats["cycles"]
    res["cycles"] = {"gateway": cycles, "missed": stats["missed_cycles"], "not_computed": stats["not_computed"],
                     "plant": plant.get("cycles") if plant else None, "send_errors": stats["send_errors"]}
    criterion("no missed cycles", stats["missed_cycles"] == 0, f"{stats['missed_cycles']} SYNC numbers skipped "
              f"in {cycles} cycles", "0")

    # 4. overruns vs the benchmark
    bench = run.benchmark
    computed = max(compute.get("cycles", 0), 1)
    frac = compute.get("overruns", 0) / computed
    res["compute"] = {**compute, "overrun_fraction": frac, "over_budget_fraction": compute.get("over_budget", 0) / computed}
    res["benchmark"] = bench
    if bench and bench.get("cycles"):
        bfrac = bench["overruns"] / bench["cycles"]
        res["benchmark"]["overrun_fraction"] = bfrac
        res["benchmark"]["over_budget_fraction"] = bench.get("over_budget", 0) / bench["cycles"]
        criterion("overruns within the benchmark's figures", frac <= bfrac + OVERRUN_MARGIN,
                  f"{compute.get('overruns')} of {compute.get('cycles')} cycles ({frac:.2%}) past the "
                  f"{bench['deadline_us']:.0f} us deadline; benchmark {bfrac:.2%}", f"<= benchmark + {OVERRUN_MARGIN:.0%}")
        criterion("compute p50 within the benchmark's", compute["p50_us"] <= P50_FACTOR * bench["p50_us"],
                  f"{compute['p50_us']:.0f} us vs benchmark {bench['p50_us']:.0f} us",
                  f"<= {P50_FACTOR}x benchmark ({P50_FACTOR * bench['p50_us']:.0f} us)")
        criterion("compute p99 within the benchmark's", compute["p99_us"] <= P99_FACTOR * bench["p99_us"],
                  f"{compute['p99_us']:.0f} us vs benchmark {bench['p99_us']:.0f} us",
                  f"<= {P99_FACTOR}x benchmark ({P99_FACTOR * bench['p99_us']:.0f} us)")

    # 5. memory
    warmup = warmup_s(run.measured_wall_s or run.wall_seconds)
    names = [n for n in run.processes]
    mem = memory(run.rss, names, warmup)
    res["memory"] = {"warmup_s": warmup, "per_process": mem}
    slopes = {n: m.get("slope_mib_per_min") for n, m in mem.items()}
    criterion("memory flat", all(s is not None and s <= MEMORY_SLOPE_MIB_PER_MIN for s in slopes.values()),
              ", ".join(f"{n} {m.get('start_mib', 0):.1f}->{m.get('end_mib', 0):.1f} MiB "
                        f"({'-' if slopes[n] is None else f'{slopes[n]:+.3f}'} MiB/min)" for n, m in mem.items()),
              f"slope after {warmup:.0f} s warm-up <= {MEMORY_SLOPE_MIB_PER_MIN} MiB/min per process")

    # 6. capture complete
    snaps: dict[str, list[float]] = {}
    for s in run.bus_snapshots + list(run.tail_snapshots.values()):
        if "gateway_rx" in s:
            snaps.setdefault(s["bus"], []).append(s["now"])
    base = out / CAPTURE
    paths = rotated_files(base)
    counters = capture_report_from_log(gw_log)
    res["capture"] = {"file": str(base), "rotate_seconds": run.capture_rotate_seconds,
                      "bytes": sum(p.stat().st_size for p in paths), "counters": counters}
    cap, unreadable = None, None
    if paths:
        try:
            cap = read_capture(paths, snaps)
        except NotFinalisedError as e:  # a file the gateway did not finalise, or a corrupt one
            unreadable = str(e)
    res["capture"]["read_back"] = cap
    if cap is None:
        why = unreadable or f"no capture file {rotated_path(base, 1).name}, ..."
        criterion("capture complete", False, why, "finalised capture files")
        criterion("capture complete at exit", False, why, "finalised capture files")
    else:
        handled = sum(stats["received"].values()) + sum(stats["dropped"].values())
        mismatches, checked = [], 0
        for s in run.bus_snapshots:
            if "gateway_rx" not in s:
                continue
            checked += 1
            have = cap["rx_up_to"][s["bus"]].get(round(s["now"] * 1e9))
            if have != s["gateway_rx"]:
                mismatches.append({"bus": s["bus"], "t_s": s["t_s"], "delivered": s["gateway_rx"], "in_file": have})
        rx_by_bus = stats.get("rx_by_bus", {})
        tail = {}
        for b in cap["buses"]:
            g, snap = rx_by_bus.get(b, {}), run.tail_snapshots.get(b, {})
            tail[b] = {"received": g.get("received"), "to_capture": g.get("to_capture"), "in_file": cap["rx"].get(b),
                       "bus_last_count": snap.get("gateway_rx"), "gateway_tx": snap.get("gateway_tx"),
                       "tx_in_file": cap["tx"].get(b)}
        res["capture"]["snapshot_mismatches"] = mismatches
        res["capture"]["snapshots_checked"] = checked
        res["capture"]["at_exit"] = tail
        problems = []
        segments = [f["segment"] for f in cap["files"]]
        if segments != list(range(1, len(paths) + 1)) or counters.get("files") != len(paths):
            problems.append(f"files {[f['file'] for f in cap['files']]} with segments {segments}; the capture "
                            f"reports {counters.get('files')} files")
        if counters.get("frames_by_bus") != cap["frames_by_bus"]:
            problems.append(f"file {cap['frames_by_bus']} vs capture counters {counters.get('frames_by_bus')}")
        if counters.get("dropped", 1) or counters.get("unwritable_frames", 1) or counters.get("error"):
            problems.append(f"dropped {counters.get('dropped')}, unwritable {counters.get('unwritable_frames')}")
        if any(cap["sequence_gaps"].values()):
            problems.append(f"sequence gaps {cap['sequence_gaps']}")
        if sum(cap["rx"].values()) != handled:
            problems.append(f"{sum(cap['rx'].values())} received frames in the file, the gateway handled {handled}")
        if cap["telemetry"] != cycles or counters.get("telemetry") != cycles + cap["transforms"]:
            problems.append(f"telemetry {cap['telemetry']} state and {cap['transforms']} transform records in the "
                            f"file, {counters.get('telemetry')} written, {cycles} cycles")
        if mismatches:
            problems.append(f"{len(mismatches)} of {checked} bus snapshots disagree: {mismatches[:2]}")
        if checked == 0:
            problems.append("no bus snapshot with the gateway on it")
        criterion("capture complete", not problems,
                  "; ".join(problems) or f"{len(paths)} files, {cap['frames']} frames ({cap['frames_by_bus']}), "
                  f"{cap['telemetry']} telemetry; sequences continuous across files; {checked} bus snapshots agree",
                  "files (finalised, segments 1..N, as many as the capture reports) = capture counters = frames "
                  "handled; each bus numbered from 1 with no gap across the files; no drop or unwritable; every "
                  "bus snapshot (frames handed to the gateway's port) = received frames in the files up to its time")
        disagree = {b: t for b, t in tail.items()
                    if t["received"] is None or not t["received"] == t["to_capture"] == t["in_file"]}
        criterion("capture complete at exit", bool(tail) and not disagree,
                  f"disagree: {disagree}" if disagree else
                  "every frame received is in the files: " + ", ".join(f"{b} {t['in_file']}" for b, t in tail.items()),
                  "per bus: frames the gateway received (exit statistics, after draining its receive queue and "
                  "buses) = handed to the capture = received frames in the files")

    # information, not judged: the plant (the machine's stand-in, not the system under test)
    if plant:
        res["plant"] = {**plant, "overrun_fraction": plant["overruns"] / max(plant["cycles"], 1),
                        "real_time_factor": plant["sim_seconds"] / max(plant["wall_s"], 1e-9)}
    res["passed"] = all(c["passed"] for c in res["criteria"])
    return res


def write_results(out: Path, res: dict) -> None:
    (out / "results.json").write_text(json.dumps(res, indent=1) + "\n")
    (out / "results.md").write_text(table(res) + "\n")


def table(res: dict) -> str:
    lines = [f"gateway soak, {res['payload']} payload, {res['measured_wall_s'] or 0:.0f} s wall "
             f"(asked {res['wall_seconds']:.0f} s; gateway {res['gateway_sched']} on CPUs "
             f"{res.get('gateway_cpus', 'none')}, buses {res['bus_sched']}, buses and plant on CPUs "
             f"{res.get('other_cpus', 'none')}): "
             f"**{'PASS' if res['passed'] else 'FAIL'}**", "",
             "| criterion | result | value | threshold |", "|---|---|---|---|"]
    for c in res["criteria"]:
        lines.append(f"| {c['criterion']} | {'PASS' if c['passed'] else 'FAIL'} | {c['value']} | {c['threshold']} |")
    c, cy = res.get("compute", {}), res.get("cycles", {})
    if c:
        lines += ["", "| figure | value |", "|---|---|",
                  f"| gateway cycles / missed / not computed / send errors | {cy.get('gateway')} / "
                  f"{cy.get('missed')} / {cy.get('not_computed')} / {cy.get('send_errors')} |",
                  f"| gateway compute p50 / p99 / max | {c.get('p50_us', 0):.0f} / {c.get('p99_us', 0):.0f} / "
                  f"{c.get('max_us', 0):.0f} us ({c.get('percentiles', '')}) |",
                  f"| gateway overruns (past the {c.get('deadline_us', 0):.0f} us deadline) / over the "
                  f"{c.get('budget_us', 0):.0f} us budget (information) | {c.get('overruns')} "
                  f"({c.get('overrun_fraction', 0):.2%}) / {c.get('over_budget')} ({c.get('over_budget_fraction', 0):.1%}) |"]
    b = res.get("benchmark")
    if b:
        lines.append(f"| benchmark ({b['case']}, {b['sim_seconds']:g} s lockstep) p50 / p99 / max, overruns, over budget | "
                     f"{b['p50_us']:.0f} / {b['p99_us']:.0f} / {b['max_us']:.0f} us, "
                     f"{b.get('overrun_fraction', 0):.2%}, {b.get('over_budget_fraction', 0):.1%} |")
    p = res.get("plant")
    if p:
        lines.append(f"| plant (information): cycles, overruns, real-time factor, slipped, longest cycle | "
                     f"{p['cycles']}, {p['overruns']} ({p['overrun_fraction']:.1%}), {p['real_time_factor']:.2f}x, "
                     f"{p['slip_s']:.1f} s, {p['longest_cycle_ms']:.1f} ms; {p['laps']:.2f} patrol laps |")
    cap = res.get("capture", {}).get("read_back")
    if cap:
        lines.append(f"| capture | {cap['frames']} frames, rx {cap['rx']}, tx {cap['tx']}, {cap['telemetry']} "
                     f"telemetry, {res['capture']['bytes'] / 1e6:.1f} MB in {len(cap['files'])} files "
                     f"(a new one every {res['capture']['rotate_seconds']:g} s) |")
        lines.append("| capture files | " + ", ".join(f"{f['file']} {f['frames']}+{f['telemetry']}"
                                                       for f in cap["files"]) + " (frames + telemetry) |")
        lines.append(f"| arm | joint travel {', '.join(f'{x:.2f}' for x in cap['joint_travel'])} (rad, m for j3); "
                     f"moving in {cap['moving_cycles']} cycles; max tracking error while running "
                     f"{cap['max_tracking_error_m'] * 1e3:.1f} mm |")
        for bus, t in res["capture"].get("at_exit", {}).items():
            lines.append(f"| at exit, {bus} | gateway received {t['received']}, to capture {t['to_capture']}, "
                         f"in the files {t['in_file']}; the bus's last count {t['bus_last_count']}; gateway sent {t['gateway_tx']}, "
                         f"tx in file {t['tx_in_file']} |")
    m = res.get("memory", {}).get("per_process", {})
    for name, v in m.items():
        if "start_mib" in v:
            s = v["slope_mib_per_min"]
            lines.append(f"| memory {name} | {v['start_mib']:.1f} -> {v['end_mib']:.1f} MiB (max {v['max_mib']:.1f}), "
                         f"slope {'-' if s is None else f'{s:+.3f}'} MiB/min over {v['fit_samples']} samples |")
    if res.get("harness_errors"):
        lines += ["", "harness errors: " + "; ".join(res["harness_errors"])]
    return "\n".join(lines)
