"""What is in a capture: per bus and ID, counts, rates, gaps, E2E failures, bus load.

E2E: the CRC through the codec's `decode_frame`, the alive counter by a strict
check per (bus, ID): each frame's counter must be the previous one + 1 mod 256.
Bus load uses `dbc.frame_time.frame_seconds` (worst-case stuffing), the one
frame-length model of the project, at the bus's DBC bit rates.

Gaps are of two kinds: per ID, the longest time between two frames (`max_gap_ns`:
a quiet sender), and per bus, frames missing from the recording, from the raw
records' sequence numbers (`missing_frames` in `sequence_gaps` gaps: frames the
capture could not write, a chunk lost to a crash). Sequence numbers count each
bus's frames from 1 and wrap modulo 2**32, so consecutive records (in file order,
which is recording order) are compared modulo 2**32 (`raw_frame.sequence_step`):
0xFFFFFFFF then 0 is no gap. In the first file of a capture (product record
segment 1) frames missing before the first record count too.
"""

from __future__ import annotations

import base64
import json
from dataclasses import asdict, dataclass, field

from heavylift.dbc.frame_time import error_frame_bits, fd_length_for, frame_seconds

from heavylift.gateway.capture.metadata import PRODUCT_RECORD
from heavylift.gateway.capture.raw_frame import sequence_step
from heavylift.gateway.capture.reader import CaptureReader

DEFAULT_BITRATE = 1_000_000
DEFAULT_DATA_BITRATE = 5_000_000


@dataclass
class IdSummary:
    frame_id: int
    extended: bool
    name: str | None
    count: int = 0
    first_ns: int = 0
    last_ns: int = 0
    max_gap_ns: int = 0
    decode_failures: dict[str, int] = field(default_factory=dict)
    crc_failures: int = 0
    counter_failures: int = 0
    _counter: int | None = field(default=None, repr=False)

    @property
    def rate_hz(self) -> float:
        span = (self.last_ns - self.first_ns) / 1e9
        return (self.count - 1) / span if span > 0 and self.count > 1 else 0.0


@dataclass
class BusSummary:
    name: str
    frames: int = 0
    error_frames: int = 0
    remote_frames: int = 0
    first_ns: int | None = None
    last_ns: int = 0
    busy_s: float = 0.0
    load_windows: list[float] = field(default_factory=list)  # fraction busy per window
    ids: dict[tuple[int, bool], IdSummary] = field(default_factory=dict)
    missing_frames: int = 0  # frames missing from the recording, by sequence number
    sequence_gaps: int = 0  # places where frames are missing
    sequence_disorder: int = 0  # records whose sequence number repeats or steps back (not heavylift's numbering)
    first_sequence: int | None = None
    last_sequence: int | None = None

    @property
    def duration_s(self) -> float:
        return (self.last_ns - self.first_ns) / 1e9 if self.first_ns is not None else 0.0


def summarise(path, protocol, *, window_s: float = 1.0) -> dict[str, BusSummary]:
    buses: dict[str, BusSummary] = {}
    frame_time_cache: dict[tuple, float] = {}
    window_ns = int(window_s * 1e9)
    with CaptureReader(path) as reader:
        start = None
        for rec in reader.iter_raw():
            f = rec.fields()
            bus = buses.get(rec.bus)
            if bus is None:
                bus = buses[rec.bus] = BusSummary(rec.bus)
            if start is None:
                start = rec.log_time
            if bus.first_ns is None:
                bus.first_ns = rec.log_time
            bus.last_ns = rec.log_time
            bus.frames += 1
            data = base64.b64decode(f["data"])
            spec = protocol.buses.get(rec.bus) if hasattr(protocol, "buses") else None
            key = (rec.bus, len(data), f["fd"], f["brs"], f["extended"], f["remote"], f["error"])
            seconds = frame_time_cache.get(key)
            if seconds is None:
                bitrate = spec.bitrate if spec else DEFAULT_BITRATE
                data_bitrate = spec.data_bitrate if spec else DEFAULT_DATA_BITRATE
                if f["error"]:
                    seconds = error_frame_bits().seconds(bitrate, bitrate)
                else:
                    # an FD frame of no FD length (kept as it came) is padded to the next one on the wire
                    seconds = frame_seconds(fd_length_for(min(len(data), 64)) if f["fd"] else min(len(data), 8),
                                            bitrate=bitrate,
                                            data_bitrate=data_bitrate, fd=f["fd"], brs=f["brs"] and f["fd"],
                                            extended=f["extended"], remote=f["remote"] and not f["fd"])
                frame_time_cache[key] = seconds
            bus.busy_s += seconds
            w = max(0, (rec.log_time - start) // window_ns)  # a clock stepping back lands in window 0
            while len(bus.load_windows) <= w:
                bus.load_windows.append(0.0)
            bus.load_windows[w] += seconds / window_s
            if f["error"]:
                bus.error_frames += 1
                continue
            if f["remote"]:
                bus.remote_frames += 1
            ident = (f["id"], f["extended"])
            s = bus.ids.get(ident)
            if s is None:
                codec = protocol.by_id(f["id"], f["extended"])
                s = bus.ids[ident] = IdSummary(f["id"], f["extended"], codec.name if codec else None,
                                               first_ns=rec.log_time, last_ns=rec.log_time)
            else:
                s.max_gap_ns = max(s.max_gap_ns, rec.log_time - s.last_ns)
                s.last_ns = rec.log_time
            s.count += 1
            if f["remote"] or s.name is None:
                continue
            d = protocol.decode_frame(f["id"], data, extended=f["extended"], is_fd=f["fd"])
            if not d.ok:
                status = d.status.value
                s.decode_failures[status] = s.decode_failures.get(status, 0) + 1
                if status == "crc_error":
                    s.crc_failures += 1
            codec = d.codec
            if codec is not None and codec.e2e and len(data) == codec.length:
                counter = codec.counter_of(data)
                if s._counter is not None and (counter - s._counter) & 0xFF != 1:
                    s.counter_failures += 1
                s._counter = counter
        first_segment = reader.metadata().get(PRODUCT_RECORD, {}).get("segment") == "1"
        sequence_gaps(reader, buses, numbered_from_one=first_segment)
    return buses


def sequence_gaps(reader: CaptureReader, buses: dict[str, BusSummary], *, numbered_from_one: bool = False) -> None:
    """Fill each bus's missing_frames, sequence_gaps and first/last_sequence from
    the raw records in file order. `numbered_from_one`: the file starts its buses'
    numbering (the first file of a capture), so a first record numbered k > 1 means
    k - 1 frames missing before it."""
    previous: dict[str, int] = {}
    for rec in reader.iter_raw(log_time_order=False):
        bus = buses.get(rec.bus)
        if bus is None:
            bus = buses[rec.bus] = BusSummary(rec.bus)
        seq = rec.sequence
        last = previous.get(rec.bus)
        if last is None:
            bus.first_sequence = seq
            last = 0 if numbered_from_one else seq - 1
        step = sequence_step(last, seq)
        if step > 1:
            bus.sequence_gaps += 1
            bus.missing_frames += step - 1
        elif step < 1:
            bus.sequence_disorder += 1
        previous[rec.bus] = seq
        bus.last_sequence = seq


def as_json(buses: dict[str, BusSummary]) -> str:
    out = {}
    for name, b in buses.items():
        loads = b.load_windows
        out[name] = {
            "frames": b.frames, "error_frames": b.error_frames, "remote_frames": b.remote_frames,
            "duration_s": b.duration_s, "bus_load_mean": b.busy_s / b.duration_s if b.duration_s else None,
            "bus_load_max_window": max(loads) if loads else None, "bus_load_windows": loads,
            "missing_frames": b.missing_frames, "sequence_gaps": b.sequence_gaps,
            "sequence_disorder": b.sequence_disorder, "first_sequence": b.first_sequence,
            "last_sequence": b.last_sequence,
            "ids": [{**{k: v for k, v in asdict(s).items() if not k.startswith("_")}, "rate_hz": s.rate_hz,
                     "max_gap_s": s.max_gap_ns / 1e9} for s in sorted(b.ids.values(), key=lambda s: (s.extended, s.frame_id))],
        }
    return json.dumps(out, indent=1)


def _bar(fraction: float, width: int = 20) -> str:
    n = max(0, min(width, round(fraction * width)))
    return "#" * n + "." * (width - n)


def as_table(buses: dict[str, BusSummary], *, window_s: float = 1.0, max_windows: int = 30) -> str:
    lines: list[str] = []
    for name, b in buses.items():
        mean = b.busy_s / b.duration_s if b.duration_s else 0.0
        peak = max(b.load_windows) if b.load_windows else 0.0
        lines.append(f"bus {name}: {b.frames} frames over {b.duration_s:.3f} s, {b.error_frames} error frames, "
                     f"{b.remote_frames} remote; load mean {mean:.1%}, peak {peak:.1%} per {window_s:g} s window")
        recording = (f"{b.missing_frames} frames missing in {b.sequence_gaps} gaps" if b.missing_frames
                     else "no frame missing")
        if b.sequence_disorder:
            recording += f", {b.sequence_disorder} sequence numbers repeated or out of order"
        lines.append(f"  recording: {recording} (sequence {b.first_sequence} .. {b.last_sequence})")
        lines.append(f"  {'ID':>10} {'message':<16} {'frames':>9} {'rate Hz':>9} {'max gap ms':>10} "
                     f"{'CRC fail':>8} {'ctr fail':>8} {'other fail':>10}")
        for s in sorted(b.ids.values(), key=lambda s: (s.extended, s.frame_id)):
            ident = f"{s.frame_id:08X}" if s.extended else f"{s.frame_id:03X}"
            other = sum(n for k, n in s.decode_failures.items() if k != "crc_error")
            lines.append(f"  {ident:>10} {s.name or '?':<16} {s.count:>9} {s.rate_hz:>9.1f} {s.max_gap_ns / 1e6:>10.3f} "
                         f"{s.crc_failures:>8} {s.counter_failures:>8} {other:>10}")
        if b.load_windows:
            lines.append(f"  bus load per {window_s:g} s:")
            step = max(1, -(-len(b.load_windows) // max_windows))
            for i in range(0, len(b.load_windows), step):
                chunk = b.load_windows[i:i + step]
                value = max(chunk)
                label = f"{i * window_s:g}-{(i + len(chunk)) * window_s:g} s"
                lines.append(f"    {label:>14} {_bar(value)} {value:6.1%}" + (" (peak)" if step > 1 else ""))
        lines.append("")
    return "\n".join(lines)
