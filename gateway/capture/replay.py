"""Playing a capture's raw frames back onto buses with their recorded timing."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import can

from heavylift.gateway.capture import topics
from heavylift.gateway.capture.reader import CaptureReader


@dataclass
class ReplayReport:
    sent: int = 0
    sent_by_bus: dict[str, int] = field(default_factory=dict)
    skipped_error_frames: int = 0
    skipped_unmapped: int = 0
    send_failures: int = 0
    max_late_s: float = 0.0  # worst lateness against the scaled schedule
    elapsed_s: float = 0.0
    recorded_s: float = 0.0

    def summary(self) -> str:
        buses = ", ".join(f"{b} {n}" for b, n in sorted(self.sent_by_bus.items()))
        return (f"sent {self.sent} frames ({buses}) in {self.elapsed_s:.3f} s for {self.recorded_s:.3f} s recorded; "
                f"worst lateness {self.max_late_s * 1e3:.3f} ms; skipped {self.skipped_error_frames} error frames, "
                f"{self.skipped_unmapped} frames of unmapped buses; {self.send_failures} send failures")


def replay(path, targets: dict[str, can.BusABC], *, default: can.BusABC | None = None, speed: float | None = 1.0,
           send_timeout: float = 1.0, stop=None) -> ReplayReport:
    """Send the raw frames of `path`: bus NAME goes to `targets[NAME]`, any other
    bus to `default` (skipped if None). `speed` scales time (2.0 = twice as fast);
    None sends as fast as the buses accept. Error frames cannot be sent and are
    counted. `stop` is an optional threading.Event."""
    if speed is not None and not 0 < speed < math.inf:  # nan too: it compares false, and paced nothing
        raise ValueError(f"speed must be a positive finite number (or None for as fast as possible), not {speed}")
    report = ReplayReport()
    with CaptureReader(path) as reader:
        wanted = [b for b in reader.buses if b in targets or default is not None]
        counts = reader.message_counts()
        report.skipped_unmapped = sum(counts.get(c.topic, 0) for c in reader.raw_channels.values()
                                      if c.metadata[topics.BUS_KEY] not in wanted)
        start_wall = time.perf_counter()
        first_log = last_log = None
        for rec in reader.iter_raw(wanted):
            if stop is not None and stop.is_set():
                break
            if first_log is None:
                first_log = rec.log_time
            last_log = rec.log_time
            msg = rec.message()
            if msg.is_error_frame:
                report.skipped_error_frames += 1
                continue
            if speed is not None:
                due = start_wall + (rec.log_time - first_log) / 1e9 / speed
                delay = due - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
                else:
                    report.max_late_s = max(report.max_late_s, -delay)
            msg.channel = None
            bus = targets.get(rec.bus, default)
            try:
                bus.send(msg, timeout=send_timeout)
            except can.CanError:
                report.send_failures += 1
                continue
            report.sent += 1
            report.sent_by_bus[rec.bus] = report.sent_by_bus.get(rec.bus, 0) + 1
        report.elapsed_s = time.perf_counter() - start_wall
        if first_log is not None:
            report.recorded_s = (last_log - first_log) / 1e9
    return report
