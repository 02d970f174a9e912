"""candump log <-> capture file."""

from __future__ import annotations

import base64
import time
from pathlib import Path

import can

from heavylift.gateway.capture import candump, topics
from heavylift.gateway.capture.reader import CaptureReader
from heavylift.gateway.capture.writer import CaptureStats, CaptureWriter

_BACKLOG_LIMIT = 50_000  # a batch import waits for the writer instead of overrunning its queue


def _message(frame: candump.Frame) -> can.Message:
    return can.Message(arbitration_id=frame.id, is_extended_id=frame.extended, is_fd=frame.fd,
                       bitrate_switch=frame.brs, error_state_indicator=frame.esi, is_error_frame=frame.error,
                       is_remote_frame=frame.remote, dlc=frame.dlc, data=frame.data, is_rx=frame.direction == "rx",
                       channel=frame.device, check=False)


def import_candump(log_path: str | Path, mcap_path: str | Path, *, bus_map: dict[str, str] | None = None,
                   protocol=None, decode: bool = True) -> CaptureStats:
    """Write the frames of a candump log to a capture file; devices become buses
    (renamed by `bus_map`, device -> bus)."""
    bus_map = dict(bus_map or {})
    # first pass: the file's layout and devices (and every syntax error, before a file is created)
    style = candump.LogStyle()
    devices: dict[str, None] = {}
    with open(log_path, encoding="ascii") as f:
        for fr in candump.parse_log(f, style):
            devices.setdefault(fr.device)
    writer = CaptureWriter(mcap_path, [bus_map.get(d, d) for d in devices], protocol=protocol, decode=decode,
                           extra_metadata={candump.METADATA_RECORD: {**style.as_record(), "source": str(log_path)}},
                           sources={bus_map.get(d, d): f"candump:{d}" for d in devices})
    try:
        with open(log_path, encoding="ascii") as f:
            for fr in candump.parse_log(f, candump.LogStyle()):
                while writer.backlog > _BACKLOG_LIMIT:
                    time.sleep(0.001)
                writer.write_frame_ns(bus_map.get(fr.device, fr.device), fr.timestamp_ns, _message(fr))
    finally:
        stats = writer.close()
    return stats


def export_candump(mcap_path: str | Path, log_path: str | Path, *, bus_map: dict[str, str] | None = None,
                   style: candump.LogStyle | None = None) -> int:
    """Write the raw frames of a capture as a candump log in recording order; buses
    become devices (`bus_map`, bus -> device; default the device the bus was
    imported from, else the bus name). Returns the number of lines."""
    bus_map = dict(bus_map or {})
    with CaptureReader(mcap_path) as reader:
        devices = {}
        for ch in reader.raw_channels.values():
            bus = ch.metadata[topics.BUS_KEY]
            source = ch.metadata.get(topics.SOURCE_KEY, "")
            imported = source[len("candump:"):] if source.startswith("candump:") else None
            devices[bus] = bus_map.get(bus) or imported or bus
        if style is None:
            style = candump.LogStyle.from_record(reader.metadata().get(candump.METADATA_RECORD))
        if not style.device_width:
            style.device_width = max((len(d) for d in devices.values()), default=0)
        n = 0
        with open(log_path, "w", encoding="ascii", newline="\n") as out:
            for rec in reader.iter_raw(log_time_order=False):
                fields = rec.fields()
                fields["data"] = base64.b64decode(fields["data"])
                out.write(candump.format_line(rec.log_time, devices[rec.bus], fields, style) + "\n")
                n += 1
    return n
