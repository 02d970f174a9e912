"""The gateway's compute deadline in a control cycle, from the DBC's schedule.

The drives apply their latest valid setpoint when the next SYNC arrives (see
`drives/node.py`). A cycle therefore overruns when its setpoints can no longer
finish on the bus before the next SYNC starts, not when it exceeds some share of
the period. The gateway starts computing when it has received SYNC n; from the
moment it queues its setpoints, the last of them is on the wire at worst after
(CAN response-time analysis, non-preemptive fixed priority):

    R = B + sum C(gateway Sync frames) + sum C(other higher-priority frames) + C(event)

- B: the longest lower-priority frame, which may have just won the bus;
- the gateway's own Sync-triggered frames on that bus (the setpoints);
- every other node's periodic frame with a higher priority than the gateway's
  lowest, once (each is sent at most once a cycle);
- the bus's longest event frame, once (a drive command or an emergency stop
  goes out with the setpoints; the same reserve `heavylift busload` charges).

The deadline on a bus is period - C(SYNC) - R; the gateway's is the smallest over
the buses that carry its setpoints. It bounds compute only: the time between the
SYNC reaching the bus and the cycle starting (the gateway's wake-up from select)
is not in it, and the drives' own watchdogs judge the whole path.
"""

from __future__ import annotations

from dataclasses import dataclass

from heavylift.dbc.busload import message_seconds
from heavylift.dbc.protocol import Protocol

SYNC_MESSAGE = "SYNC"


@dataclass(frozen=True)
class BusDeadline:
    bus: str
    sync_s: float
    blocking_s: float
    setpoints_s: float
    interference_s: float
    event_s: float
    period_s: float

    @property
    def response_s(self) -> float:
        return self.blocking_s + self.setpoints_s + self.interference_s + self.event_s

    @property
    def deadline_s(self) -> float:
        return self.period_s - self.sync_s - self.response_s


def bus_deadlines(protocol: Protocol, rate_hz: float, sender: str = "GATEWAY") -> list[BusDeadline]:
    """Per bus that carries `sender`'s Sync-triggered frames: the compute deadline's terms."""
    if not rate_hz > 0:
        raise ValueError(f"the control rate must be positive, got {rate_hz} Hz")
    result = []
    for name, spec in protocol.buses.items():
        codecs = protocol.on_bus(name)
        seconds = {c.name: message_seconds(c, spec.bitrate, spec.data_bitrate) for c in codecs}
        own = [c for c in codecs if c.send_type == "Sync" and sender in c.senders]
        if not own:
            continue
        sync = [c for c in codecs if c.name == SYNC_MESSAGE]
        if not sync:
            raise ValueError(f"bus {name} carries {sender}'s Sync frames but no {SYNC_MESSAGE}")
        lowest = max(c.frame_id for c in own)
        others = [c for c in codecs if c not in own and c.name != SYNC_MESSAGE]
        periodic = [c for c in others if c.send_type != "Event"]
        events = [c for c in others if c.send_type == "Event"]
        result.append(BusDeadline(
            bus=name,
            sync_s=seconds[SYNC_MESSAGE],
            blocking_s=max((seconds[c.name] for c in others if c.frame_id > lowest), default=0.0),
            setpoints_s=sum(seconds[c.name] for c in own),
            interference_s=sum(seconds[c.name] for c in periodic if c.frame_id < lowest),
            event_s=max((seconds[c.name] for c in events), default=0.0),
            period_s=1.0 / rate_hz,
        ))
    return result


def compute_deadline_s(protocol: Protocol, rate_hz: float, sender: str = "GATEWAY") -> float:
    """Seconds after SYNC's reception by which `sender` must have queued its setpoints."""
    buses = bus_deadlines(protocol, rate_hz, sender)
    if not buses:
        raise ValueError(f"{sender} sends no Sync-triggered frames; buses are {sorted(protocol.buses)}")
    return min(b.deadline_s for b in buses)


def format_deadlines(buses: list[BusDeadline]) -> str:
    lines = ["gateway compute deadline (setpoints on the wire before the next SYNC), per bus:"]
    for b in buses:
        lines.append(f"  {b.bus:<5} {b.period_s * 1e6:.0f} - SYNC {b.sync_s * 1e6:.1f} - (blocking {b.blocking_s * 1e6:.1f}"
                     f" + setpoints {b.setpoints_s * 1e6:.1f} + higher priority {b.interference_s * 1e6:.1f}"
                     f" + event {b.event_s * 1e6:.1f}) = {b.deadline_s * 1e6:.1f} us"
                     + ("" if b.deadline_s > 0 else ": NO TIME LEFT to compute"))
    return "\n".join(lines) + "\n"
