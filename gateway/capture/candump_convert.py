"""candump log <-> capture file."""

from __future__ import annotations

import base64
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field, fields
from pathlib import Path

import can

from heavylift.gateway.capture import candump, topics
from heavylift.gateway.capture.reader import CaptureReader
from heavylift.gateway.capture.writer import CaptureStats, CaptureWriter

_BACKLOG_LIMIT = 50_000  # a batch import waits for the writer instead of overrunning its queue


@dataclass
class ImportStats(CaptureStats):
    """The capture's totals, and what of the log was not a frame."""

    skipped_lines: int = 0  # not starting with '(' (comments, blank lines): skipped as canplayer skips them
    invalid_lines: list[tuple[int, str]] = field(default_factory=list)  # (line number, reason), --skip-invalid

    def report(self) -> str:
        lines = [super().report(), f"log lines        {self.skipped_lines} skipped (not frames: comments, blank), "
                                   f"{len(self.invalid_lines)} invalid and left out"]
        lines += [f"  {reason}" for _, reason in self.invalid_lines[: candump.InvalidLinesError.SHOWN]]
        if len(self.invalid_lines) > candump.InvalidLinesError.SHOWN:
            lines.append(f"  and {len(self.invalid_lines) - candump.InvalidLinesError.SHOWN} more")
        return "\n".join(lines)


def _message(frame: candump.Frame) -> can.Message:
    return can.Message(arbitration_id=frame.id, is_extended_id=frame.extended, is_fd=frame.fd,
                       bitrate_switch=frame.brs, error_state_indicator=frame.esi, is_error_frame=frame.error,
                       is_remote_frame=frame.remote, dlc=frame.dlc, data=frame.data, is_rx=frame.direction == "rx",
                       channel=frame.device, check=False)


_PROGRESS_EVERY = 4096  # lines or frames between progress reports: the report's cost stays out of the loop


def _lines(path, on_bytes=None):
    """The log's lines as bytes; `on_bytes(n)` hears of every n bytes read (every few thousand lines)."""
    with open(path, "rb") as f:  # bytes: a comment line need not be ASCII (parse_lines decodes frame lines)
        if on_bytes is None:
            yield from f
            return
        read = 0
        for k, line in enumerate(f, 1):
            read += len(line)
            if k % _PROGRESS_EVERY == 0:
                on_bytes(read)
                read = 0
            yield line
        on_bytes(read)


def _layout_exceptions(log_path, style: candump.LogStyle, bus_map: dict[str, str]) -> dict[str, dict]:
    """The lines laid out otherwise than `style` says, by "<bus>/<sequence>" (the raw records' sequence
    numbers count a bus's frames from 1, in log order)."""
    exceptions: dict[str, dict] = {}
    sequence: dict[str, int] = {}
    for frame, layout in candump.parse_lines(_lines(log_path), []):
        bus = bus_map.get(frame.device, frame.device)
        sequence[bus] = sequence.get(bus, 0) + 1
        differences = layout.differences(style.layout(frame.device, frame.fd))
        if differences:
            exceptions[f"{bus}/{sequence[bus]}"] = differences
    return exceptions


def import_candump(log_path: str | Path, mcap_path: str | Path, *, bus_map: dict[str, str] | None = None,
                   protocol=None, decode: bool = True, skip_invalid: bool = False,
                   on_bytes: Callable[[int], None] | None = None) -> ImportStats:
    """Write the frames of a candump log to a capture file; devices become buses (renamed by
    `bus_map`, device -> bus). A log with invalid lines raises InvalidLinesError naming every one and
    writes nothing, unless `skip_invalid`: then the valid frames are written and the rest counted.
    `on_bytes(n)`: n more bytes of the log read, in the check and in the writing pass (the file's size
    twice in all; a log laid out unevenly is read a third time, unreported)."""
    bus_map = dict(bus_map or {})
    # first pass: the file's layout and devices (and every invalid line, before a file is created)
    style = candump.LogStyle()
    devices: dict[str, None] = {}
    invalid: list[tuple[int, str]] = []
    skipped: list[int] = []
    alignments: dict[str, set[str]] = {}  # device -> the white space before it, as the lines show
    consistent = True  # every line as the style lays it out (the alignment checked below)
    for fr, layout in candump.parse_lines(_lines(log_path, on_bytes), invalid, skipped):
        style.learn(layout, fr.device)
        devices.setdefault(fr.device)
        alignments.setdefault(fr.device, set()).add(layout.before_device)
        consistent = consistent and layout.end == "" and layout.before_frame == " " and (
            layout.before_suffix in (None, " ") and (layout.before_suffix is not None) == style.direction_suffix
            and (layout.fdf is None or layout.fdf == style.fd_flags_fdf)
            and (layout.seconds_width, layout.fraction_digits) == (style.seconds_width, style.fraction_digits))
    if invalid and not skip_invalid:
        raise candump.InvalidLinesError(str(log_path), invalid)
    if not devices:
        raise candump.CandumpFormatError(
            f"{log_path}: no frame lines ({len(skipped)} lines skipped: none starts with '('"
            + (f", {len(invalid)} invalid" if invalid else "") + "); expected a candump -L log")
    # a second look only for files with lines laid out otherwise (the alignment is known only now)
    if not consistent or any(seen != {style.layout(d, False).before_device} for d, seen in alignments.items()):
        style.exceptions = _layout_exceptions(log_path, style, bus_map)
    writer = CaptureWriter(mcap_path, [bus_map.get(d, d) for d in devices], protocol=protocol, decode=decode,
                           extra_metadata={candump.METADATA_RECORD: {**style.as_record(), "source": str(log_path)}},
                           sources={bus_map.get(d, d): f"candump:{d}" for d in devices})
    try:
        for fr, _layout in candump.parse_lines(_lines(log_path, on_bytes), []):
            while writer.backlog > _BACKLOG_LIMIT:
                time.sleep(0.001)
            writer.write_frame_ns(bus_map.get(fr.device, fr.device), fr.timestamp_ns, _message(fr))
    finally:
        stats = writer.close()
    return ImportStats(**{f.name: getattr(stats, f.name) for f in fields(CaptureStats)},
                       skipped_lines=len(skipped), invalid_lines=invalid)


def export_candump(mcap_path: str | Path, log_path: str | Path, *, bus_map: dict[str, str] | None = None,
                   style: candump.LogStyle | None = None,
                   on_frames: Callable[[int, int], None] | None = None) -> int:
    """Write the raw frames of a capture as a candump log in recording order; buses
    become devices (`bus_map`, bus -> device; default the device the bus was
    imported from, else the bus name). Returns the number of lines. The log is
    written beside `log_path` and renamed over it once complete: a failed export
    leaves an existing file as it was. `on_frames(done, total)`: progress in frames, every few thousand."""
    bus_map = dict(bus_map or {})
    log_path = Path(log_path)
    with CaptureReader(mcap_path) as reader:
        devices = {}
        for ch in reader.raw_channels.values():
            bus = ch.metadata[topics.BUS_KEY]
            source = ch.metadata.get(topics.SOURCE_KEY, "")
            imported = source[len("candump:"):] if source.startswith("candump:") else None
            devices[bus] = bus_map.get(bus) or imported or bus
        if style is None:
            style = candump.LogStyle.from_record(reader.metadata().get(candump.METADATA_RECORD))
        if not style.device_width and not style.exceptions and not reader.metadata().get(candump.METADATA_RECORD):
            # not imported from a log: align the names as `candump -L` given these devices does
            style.device_width = max((len(d) for d in devices.values()), default=0)
        exceptions = style.exceptions
        total = sum(reader.message_counts().get(ch.topic, 0) for ch in reader.raw_channels.values())
        n = 0
        tmp = log_path.with_name(f".{log_path.name}.{os.getpid()}.part")
        try:
            with open(tmp, "w", encoding="ascii", newline="\n") as out:
                for rec in reader.iter_raw(log_time_order=False):
                    fields_ = rec.fields()
                    fields_["data"] = base64.b64decode(fields_["data"])
                    device = devices[rec.bus]
                    layout = style.layout(device, fields_["fd"])
                    different = exceptions.get(f"{rec.bus}/{rec.sequence}") if exceptions else None
                    if different:
                        layout = layout.updated(different)
                    out.write(candump.format_line(rec.log_time, device, fields_, style, layout) + "\n")
                    n += 1
                    if on_frames is not None and n % _PROGRESS_EVERY == 0:
                        on_frames(n, total)
            if on_frames is not None:
                on_frames(n, total)
            os.replace(tmp, log_path)
        finally:
            if tmp.exists():
                tmp.unlink()
    return n
