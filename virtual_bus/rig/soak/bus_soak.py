"""Bus soak: one virtual bus at 100 % load for a long simulated time, checked against the timing model.

The traffic is the `base` bus's own cyclic schedule from the DBC (`dbc.busload`:
SYNC, setpoints, feedback, sensors, status, heartbeats, every one released at
its period from its own node, all Sync-triggered frames at the same instant: the
critical instant of every cycle), plus a filler node that always has a
lowest-priority 64-byte frame waiting, so the bus is never idle: 100 % load.

A listening port checks every delivery as it happens (no Message objects, so an
hour stays affordable):

- no frame lost: every frame of every ID arrives once, in order, with its
  sequence number and data intact, and nothing is left queued at the end;
- arbitration: when a frame starts, no frame of a higher-priority ID had been
  waiting at the moment the bus became free (or, on an idle bus, by the time it
  was submitted);
- timing: each frame occupies the bus exactly `dbc.frame_time` seconds, and the
  bus's busy time is the sum of those; each periodic ID's queueing latency
  stays within its worst-case response bound from classic CAN schedulability
  analysis (Tindell et al.: blocking by the longest lower-priority frame plus
  the interference of every higher-priority one), and the observed maximum is
  reported beside the bound;
- memory flat: resident memory sampled along the run, and every queue the
  medium and the checker keep stays bounded.
"""

from __future__ import annotations

import math
import os
from collections import deque
from dataclasses import asdict, dataclass, field

from heavylift.dbc import load_protocol
from heavylift.dbc.busload import bus_loads
from heavylift.dbc.frame_time import frame_seconds
from heavylift.virtual_bus.frame import frame_from_template, template_of
from heavylift.virtual_bus.medium import Medium
from heavylift.virtual_bus.port import Port

FILLER_ID = 0x7FF  # above every DBC ID: the filler never delays the schedule by priority
FILLER_LENGTH = 64
SEQ_BYTES = 4  # each frame's sequence number, little-endian, then zeros
FILLER_DEPTH = 8  # filler frames kept queued: more than a cycle's worth, so the bus never idles
RATE_HZ = 1000.0
MEMORY_GROWTH_MIB = 8.0  # resident growth allowed after the first tenth (allocator noise, not a leak)


@dataclass
class IdReport:
    name: str
    frame_id: int
    period_s: float
    frame_s: float
    frames: int = 0
    max_latency_s: float = 0.0
    bound_s: float = 0.0  # worst-case queueing latency from the schedulability analysis


@dataclass
class SoakReport:
    bus: str
    sim_seconds: float
    frames: int
    filler_frames: int
    load: float
    lost: int
    out_of_order: int
    corrupted: int
    arbitration_violations: int
    duration_mismatches: int
    busy_time_s: float
    model_busy_time_s: float
    latency_over_bound: int
    rss_mib: list[float]
    queue_high_water: dict[str, int]
    queue_limits: dict[str, int]  # what each queue may hold by construction
    ids: list[IdReport] = field(default_factory=list)

    @property
    def memory_growth_mib(self) -> float:
        """Resident growth from the first tenth of the run to its end (warm-up excluded)."""
        if len(self.rss_mib) < 2:
            return 0.0
        return self.rss_mib[-1] - self.rss_mib[max(1, len(self.rss_mib) // 10)]

    @property
    def passed(self) -> bool:
        return (self.lost == 0 and self.out_of_order == 0 and self.corrupted == 0
                and self.arbitration_violations == 0 and self.duration_mismatches == 0
                and self.latency_over_bound == 0 and self.load > 0.999
                and math.isclose(self.busy_time_s, self.model_busy_time_s, rel_tol=1e-9, abs_tol=1e-9)
                and self.memory_growth_mib < MEMORY_GROWTH_MIB
                and all(self.queue_high_water[k] <= limit for k, limit in self.queue_limits.items()))

    def as_dict(self) -> dict:
        d = asdict(self)
        d["memory_growth_mib"] = self.memory_growth_mib
        d["passed"] = self.passed
        return d


def response_bounds(ids: list[IdReport], blocking_s: float, bit_s: float) -> None:
    """Worst-case queueing latency per ID (fills bound_s): w = B + sum_hp ceil((w + bit) / T_j) C_j."""
    ordered = sorted(ids, key=lambda r: r.frame_id)
    for i, r in enumerate(ordered):
        higher = ordered[:i]
        w = blocking_s
        for _ in range(1000):
            nxt = blocking_s + sum(math.ceil((w + bit_s) / h.period_s - 1e-12) * h.frame_s for h in higher)
            if nxt <= w + 1e-15:
                break
            w = nxt
        r.bound_s = w


class _Checker(Port):
    """The listener: checks each delivery in Port.deliver instead of queueing a Message."""

    def __init__(self, medium: Medium, ids: dict[int, IdReport]):
        super().__init__(medium, "soak-check")
        self.ids = ids
        self.order = sorted(ids)  # arbitration IDs by priority (standard IDs: lower wins)
        self.pending: dict[int, deque] = {i: deque() for i in ids}  # submit times not yet delivered
        self.next_seq: dict[int, int] = dict.fromkeys(ids, 0)
        self.last_end = medium.start_time
        self.frames = self.lost = self.out_of_order = self.corrupted = 0
        self.arbitration_violations = self.duration_mismatches = self.over_bound = 0
        self.model_busy = 0.0
        self.high_water = 0

    def submitted(self, frame_id: int, t: float) -> None:
        q = self.pending[frame_id]
        q.append(t)
        if len(q) > self.high_water:
            self.high_water = len(q)

    def deliver(self, frame, timestamp, data, own) -> int:
        fid = frame.arbitration_id
        report = self.ids[fid]
        start = timestamp - frame.duration
        if abs(frame.duration - report.frame_s) > 1e-12:
            self.duration_mismatches += 1
        self.model_busy += report.frame_s
        pending = self.pending[fid]
        while pending and pending[0] < frame.submit_time:
            pending.popleft()  # never delivered: the sequence gap below counts it as lost
        if pending and pending[0] == frame.submit_time:
            pending.popleft()
        else:
            self.out_of_order += 1
        n = min(SEQ_BYTES, len(data))
        expected = self.next_seq[fid]
        seq = int.from_bytes(data[:n], "little")
        wrap = 1 << 8 * n
        if seq != expected % wrap:
            gap = (seq - expected) % wrap
            self.lost += gap if gap < wrap // 2 else 0
            self.out_of_order += gap >= wrap // 2
            expected += gap if gap < wrap // 2 else 0
        self.next_seq[fid] = expected + 1
        if any(data[n:]) or len(data) != len(frame.data):
            self.corrupted += 1
        ready = max(self.last_end, frame.submit_time)
        for other in self.order:  # a higher-priority frame waiting when this one won: wrong
            if other >= fid:
                break
            q = self.pending[other]
            if q and q[0] <= ready - 1e-12:
                self.arbitration_violations += 1
                break
        latency = start - frame.submit_time
        if latency > report.max_latency_s:
            report.max_latency_s = latency
        if fid != FILLER_ID and latency > report.bound_s + 1e-12:
            self.over_bound += 1
        report.frames += 1
        self.frames += 1
        self.last_end = timestamp
        return 1


class _Sender(Port):
    """A sending node whose acceptance filter takes nothing (it would only queue others' frames)."""

    def deliver(self, frame, timestamp, data, own) -> int:
        return 0


def _rss_mib() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def soak_bus(sim_seconds: float, *, bus: str = "base", samples: int = 60, progress=None,
             faults: list[str] | None = None, seed: int = 0) -> SoakReport:
    """faults: optional virtual_bus fault specs ("drop:ids=0x191:p=0.01"), to show the
    checker catching what it claims to (a soak must not pass a lossy bus)."""
    from heavylift.virtual_bus.fault_injection import FaultInjector, parse_fault

    protocol = load_protocol()
    loads = {b.bus: b for b in bus_loads(protocol, RATE_HZ)}
    if bus not in loads:
        raise ValueError(f"unknown bus {bus!r}; buses: {', '.join(loads)}")
    load = loads[bus]
    injector = FaultInjector([parse_fault(f) for f in faults], seed=seed) if faults else None
    medium = Medium(bus, bitrate=load.bitrate, data_bitrate=load.data_bitrate, faults=injector)
    ids: dict[int, IdReport] = {}
    for m in load.periodic:
        ids[m.frame_id] = IdReport(m.name, m.frame_id, 1.0 / m.frames_per_second, m.frame_seconds)
    filler_s = frame_seconds(FILLER_LENGTH, bitrate=load.bitrate, data_bitrate=load.data_bitrate, fd=True, brs=True)
    ids[FILLER_ID] = IdReport("FILLER", FILLER_ID, math.inf, filler_s)
    response_bounds([r for i, r in ids.items() if i != FILLER_ID], blocking_s=filler_s, bit_s=1.0 / load.bitrate)
    checker = _Checker(medium, ids)
    medium.attach_port(checker)
    senders = {fid: medium.attach_port(_Sender(medium, f"node-{fid:03X}")) for fid in ids}
    lengths = {m.frame_id: m.length for m in load.periodic} | {FILLER_ID: FILLER_LENGTH}
    seq = dict.fromkeys(ids, 0)
    every = {fid: max(1, round(r.period_s * RATE_HZ)) for fid, r in ids.items() if fid != FILLER_ID}
    templates = {}

    def send(fid: int, t: float) -> None:
        n = min(SEQ_BYTES, lengths[fid])  # a 1-byte SYNC carries its sequence modulo 256
        payload = (seq[fid] % (1 << 8 * n)).to_bytes(n, "little") + bytes(lengths[fid] - n)
        seq[fid] += 1
        if fid not in templates:
            frame = medium.make_frame(fid, False, False, False, True, True, False, payload, lengths[fid], t)
            templates[fid] = template_of(frame)
        else:
            frame = frame_from_template(templates[fid], payload, t)
        checker.submitted(fid, t)
        medium.submit_frame(senders[fid], frame)

    cycles = int(round(sim_seconds * RATE_HZ))
    sample_every = max(1, cycles // samples)
    rss: list[float] = [_rss_mib()]
    high = {"tx": 0, "recent": 0, "delayed": 0}
    filler_port = senders[FILLER_ID]
    for k in range(cycles):
        t = k / RATE_HZ
        for fid, n in every.items():
            if k % n == 0:
                send(fid, t)
        while len(filler_port.tx) < FILLER_DEPTH:
            send(FILLER_ID, t)
        medium.run_until((k + 1) / RATE_HZ)
        if (k + 1) % sample_every == 0:
            rss.append(_rss_mib())
            high["tx"] = max(high["tx"], max(len(p.tx) for p in senders.values()))
            high["recent"] = max(high["recent"], len(medium._recent))
            high["delayed"] = max(high["delayed"], len(medium._delayed))
            if progress is not None:
                progress((k + 1) / RATE_HZ, medium.load())
    busy_load = medium.load()
    # stop the filler and let the last frames out: nothing may stay behind
    medium.run_until_idle()
    left = sum(len(q) for q in checker.pending.values())
    high["checker"] = checker.high_water
    shortest = min(r.frame_s for r in ids.values())
    limits = {"tx": FILLER_DEPTH, "checker": FILLER_DEPTH + 1, "delayed": 0,
              "recent": math.ceil(medium.load_window / shortest) + 1}
    return SoakReport(
        bus=bus, sim_seconds=cycles / RATE_HZ, frames=checker.frames, filler_frames=ids[FILLER_ID].frames,
        load=busy_load, lost=checker.lost + left, out_of_order=checker.out_of_order, corrupted=checker.corrupted,
        arbitration_violations=checker.arbitration_violations, duration_mismatches=checker.duration_mismatches,
        busy_time_s=medium.busy_time, model_busy_time_s=checker.model_busy, latency_over_bound=checker.over_bound,
        rss_mib=rss, queue_high_water=high, queue_limits=limits, ids=sorted(ids.values(), key=lambda r: r.frame_id))
