"""What the gateway has heard: the latest valid frame of every stream, and why others were dropped.

Every received frame goes through `InputStore.accept`: decoded by the generated
codec, CRC-checked, counter-checked per (bus, message), and only then stored as
the latest value of its stream with the control cycle it arrived in. Anything
else is counted under its reason and dropped; nothing here raises into the cycle.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from dbc import DecodeStatus, E2EReceiver, Protocol


@dataclass(slots=True)
class Latest:
    values: dict
    cycle: int  # control cycle in which it arrived
    timestamp: float  # bus timestamp of the frame


class InputStore:
    """Latest valid values per message name, with drop counters."""

    def __init__(self, protocol: Protocol, own_senders: frozenset[str] = frozenset({"GATEWAY"}), max_counter_delta: int = 3):
        self.protocol = protocol
        self.max_counter_delta = max_counter_delta
        self.latest: dict[str, Latest] = {}
        self.dropped: Counter[str] = Counter()
        self.received: Counter[str] = Counter()
        self.lost_by_counter: Counter[str] = Counter()
        self._receivers: dict[tuple[str, int], E2EReceiver] = {}
        # IDs only this node may send: hearing one means another node collides with us
        self._own_ids = {c.frame_id for c in protocol.messages if set(c.senders) <= own_senders}
        self.collisions: Counter[str] = Counter()

    def accept(self, bus: str, frame_id: int, data: bytes, *, cycle: int, timestamp: float,
               extended: bool = False, is_fd: bool | None = None, error_frame: bool = False,
               remote: bool = False) -> str | None:
        """Store a frame if valid; returns its message name, or None if dropped."""
        if error_frame:
            self.dropped["error_frame"] += 1
            return None
        if remote:
            self.dropped["remote_frame"] += 1
            return None
        decoded = self.protocol.decode_frame(frame_id, data, extended=extended, is_fd=is_fd)
        if not decoded.ok:
            self.dropped[decoded.status.value] += 1
            return None
        codec = decoded.codec
        if bus not in codec.buses:
            self.dropped["wrong_bus"] += 1
            return None
        if frame_id in self._own_ids and not extended:
            # a second node sending with our IDs: detected, never obeyed
            self.collisions[codec.name] += 1
            self.dropped["id_collision"] += 1
            return None
        if codec.e2e:
            key = (bus, frame_id)
            receiver = self._receivers.get(key)
            if receiver is None:
                receiver = self._receivers[key] = E2EReceiver(self.max_counter_delta)
            lost_before = receiver.lost
            status = receiver.check(decoded.values["Counter"])
            if not status.accepted:
                self.dropped[status.value] += 1
                return None
            if receiver.lost != lost_before:
                self.lost_by_counter[codec.name] += receiver.lost - lost_before
        self.received[codec.name] += 1
        self.latest[codec.name] = Latest(decoded.values, cycle, timestamp)
        return codec.name

    def get(self, name: str) -> Latest | None:
        return self.latest.get(name)

    def age_cycles(self, name: str, cycle: int) -> int | None:
        """Cycles since the stream's last valid frame, None if never heard."""
        latest = self.latest.get(name)
        return None if latest is None else cycle - latest.cycle

    def counters(self) -> dict:
        return {
            "received": dict(self.received),
            "dropped": dict(self.dropped),
            "lost_by_counter": dict(self.lost_by_counter),
            "id_collisions": dict(self.collisions),
        }


DROP_REASONS = tuple(s.value for s in DecodeStatus if s is not DecodeStatus.OK) + (
    "repeated", "wrong_sequence", "wrong_bus", "id_collision", "error_frame", "remote_frame")
