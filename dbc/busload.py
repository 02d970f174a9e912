"""Worst-case bus load of the cyclic schedule the DBC describes.

Each message says which buses carry it (`HL_Buses`) and how it is triggered
(`HL_SendType`): `Sync` messages go once per control cycle, `Cyclic` ones every
`GenMsgCycleTime` ms, `Event` ones sporadically. The budget charges every
periodic frame at its worst-case stuffed length and, for the sporadic traffic,
reserves the longest event frame of the bus once per control cycle (the gateway
sends at most one management frame per bus per cycle; an emergency stop is a
single frame).
"""

from __future__ import annotations

from dataclasses import dataclass

from heavylift.dbc.frame_time import frame_seconds
from heavylift.dbc.protocol import Protocol

DESIGN_LIMIT = 0.60  # highest load the design accepts at the control rate


@dataclass(frozen=True)
class MessageLoad:
    name: str
    frame_id: int
    length: int
    frames_per_second: float
    frame_seconds: float

    @property
    def load(self) -> float:
        return self.frames_per_second * self.frame_seconds


@dataclass(frozen=True)
class BusLoad:
    bus: str
    bitrate: int
    data_bitrate: int
    rate_hz: float
    periodic: tuple[MessageLoad, ...]
    event_reserve: MessageLoad | None

    @property
    def periodic_load(self) -> float:
        return sum(m.load for m in self.periodic)

    @property
    def worst_case_load(self) -> float:
        return self.periodic_load + (self.event_reserve.load if self.event_reserve else 0.0)

    @property
    def cycle_seconds(self) -> float:
        """Bus time one control cycle's Sync-triggered frames need."""
        return sum(m.frame_seconds for m in self.periodic if m.frames_per_second == self.rate_hz)

    def within(self, limit: float = DESIGN_LIMIT) -> bool:
        return self.worst_case_load <= limit


def message_seconds(codec, bitrate: float, data_bitrate: float) -> float:
    return frame_seconds(codec.length, bitrate=bitrate, data_bitrate=data_bitrate,
                         fd=codec.is_fd, brs=codec.brs, extended=codec.is_extended)


def bus_loads(protocol: Protocol, rate_hz: float = 1000.0) -> list[BusLoad]:
    if rate_hz <= 0:
        raise ValueError(f"the control rate must be positive, got {rate_hz} Hz")
    result = []
    for name, spec in protocol.buses.items():
        periodic, events = [], []
        for codec in protocol.on_bus(name):
            seconds = message_seconds(codec, spec.bitrate, spec.data_bitrate)
            if codec.send_type == "Sync":
                per_second = rate_hz
            elif codec.send_type == "Cyclic":
                if not codec.cycle_ms:
                    raise ValueError(f"{codec.name} is Cyclic but has no GenMsgCycleTime")
                per_second = 1000.0 / codec.cycle_ms
            else:
                events.append(MessageLoad(codec.name, codec.frame_id, codec.length, rate_hz, seconds))
                continue
            periodic.append(MessageLoad(codec.name, codec.frame_id, codec.length, per_second, seconds))
        reserve = max(events, key=lambda m: m.frame_seconds, default=None)
        result.append(BusLoad(name, spec.bitrate, spec.data_bitrate, rate_hz, tuple(periodic), reserve))
    return result


def format_table(loads: list[BusLoad], limit: float = DESIGN_LIMIT) -> str:
    lines = []
    for b in loads:
        lines.append(f"bus {b.bus}: CAN FD {b.bitrate / 1e6:g} Mbit/s arbitration, "
                     f"{b.data_bitrate / 1e6:g} Mbit/s data, control cycle {b.rate_hz:g} Hz")
        lines.append(f"  {'message':<16} {'ID':>5} {'bytes':>5} {'frames/s':>9} {'us/frame':>9} {'load %':>7}")
        for m in sorted(b.periodic, key=lambda m: m.frame_id):
            lines.append(f"  {m.name:<16} {m.frame_id:>#5x} {m.length:>5} {m.frames_per_second:>9.0f} "
                         f"{m.frame_seconds * 1e6:>9.1f} {m.load * 100:>7.2f}")
        if b.event_reserve:
            r = b.event_reserve
            lines.append(f"  {'event reserve':<16} {'':>5} {r.length:>5} {r.frames_per_second:>9.0f} "
                         f"{r.frame_seconds * 1e6:>9.1f} {r.load * 100:>7.2f}   (longest event frame: {r.name})")
        verdict = "ok" if b.within(limit) else f"OVER the {limit:.0%} design limit"
        lines.append(f"  periodic {b.periodic_load:.1%}, worst case {b.worst_case_load:.1%}: {verdict}")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"
