"""Read-only views of a bus's statistics, and their table and dict forms.

The medium keeps raw counters in the cheapest shape it can update per frame; these
dataclasses are what everyone else reads (in process, or as JSON from a server).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field


@dataclass(frozen=True)
class IdStatistics:
    """Traffic of one identifier. Intervals are between end-of-frame times (what
    receivers see); latency is submit time to start of transmission (queueing plus
    lost arbitrations)."""

    arbitration_id: int
    is_extended_id: bool
    count: int
    bytes: int
    min_interval: float | None
    max_interval: float | None
    max_latency: float
    mean_latency: float


@dataclass(frozen=True)
class PortStatistics:
    node: str
    tx_frames: int
    rx_frames: int
    tx_pending: int
    rx_pending: int  # in process exact; on a served bus frames not yet read by the client (approximate: kernel accounting)
    rx_dropped: int  # receive queue full: counted, never silent
    tx_errors: int  # failed transmissions (error frames) of this node's frames
    tec: int = 0  # transmit error counter of the port's controller
    rec: int = 0  # receive error counter
    error_state: str = "error-active"  # can_controller.ErrorState value
    bus_off_count: int = 0  # times it went bus-off


@dataclass(frozen=True)
class BusStatistics:
    channel: str
    now: float
    bitrate: float
    data_bitrate: float
    load: float  # busy time / elapsed since the bus started
    window_load: float  # busy time / elapsed over the last `window` seconds
    window: float
    frames: int
    error_frames: int
    busy_time: float
    tx_discarded: int = 0  # frames still queued when their node left the bus (never transmitted)
    faults: dict[str, int] = field(default_factory=dict)
    per_id: tuple[IdStatistics, ...] = ()
    ports: tuple[PortStatistics, ...] = ()

    def id_statistics(self, arbitration_id: int, *, extended: bool = False) -> IdStatistics | None:
        for entry in self.per_id:
            if entry.arbitration_id == arbitration_id and entry.is_extended_id == extended:
                return entry
        return None

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> BusStatistics:
        values = dict(data)
        values["per_id"] = tuple(IdStatistics(**entry) for entry in data.get("per_id", ()))
        values["ports"] = tuple(PortStatistics(**entry) for entry in data.get("ports", ()))
        return cls(**values)

    def format_table(self) -> str:
        """Human-readable summary: load line, per-port and per-ID tables."""
        lines = [
            f"bus {self.channel!r} at t={self.now:.6f} s, {self.bitrate:.0f} bit/s (data {self.data_bitrate:.0f} bit/s)",
            f"load {100 * self.load:.2f} % overall, {100 * self.window_load:.2f} % over the last {self.window:g} s; "
            f"{self.frames} frames, {self.error_frames} error frames",
        ]
        if self.tx_discarded:
            lines.append(f"{self.tx_discarded} frames discarded unsent: their node left the bus first")
        if any(self.faults.values()):
            lines.append("faults injected: " + ", ".join(f"{k} {v}" for k, v in self.faults.items() if v))
        if self.ports:
            lines.append(
                f"{'node':<20} {'tx':>9} {'rx':>9} {'tx queue':>9} {'rx queue':>9} {'rx dropped':>10} {'tx errors':>9} "
                f"{'tec':>4} {'rec':>4} {'state':<13} {'bus-off':>7}"
            )
            for p in self.ports:
                lines.append(
                    f"{p.node:<20} {p.tx_frames:>9} {p.rx_frames:>9} {p.tx_pending:>9} {p.rx_pending:>9} {p.rx_dropped:>10} {p.tx_errors:>9} "
                    f"{p.tec:>4} {p.rec:>4} {p.error_state:<13} {p.bus_off_count:>7}"
                )
        if self.per_id:
            lines.append(
                f"{'id':>10} {'count':>9} {'bytes':>10} {'min intvl ms':>12} {'max intvl ms':>12} {'max lat us':>10} {'mean lat us':>11}"
            )
            for e in self.per_id:
                ident = f"0x{e.arbitration_id:08X}" if e.is_extended_id else f"0x{e.arbitration_id:03X}"
                min_iv = "-" if e.min_interval is None else f"{1e3 * e.min_interval:.3f}"
                max_iv = "-" if e.max_interval is None else f"{1e3 * e.max_interval:.3f}"
                lines.append(
                    f"{ident:>10} {e.count:>9} {e.bytes:>10} {min_iv:>12} {max_iv:>12} "
                    f"{1e6 * e.max_latency:>10.1f} {1e6 * e.mean_latency:>11.1f}"
                )
        return "\n".join(lines)
