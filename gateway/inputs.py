"""What the gateway has heard: the latest valid frame of every stream, and why others were dropped.

Every received frame goes through `InputStore.accept`: decoded by the generated
codec, CRC-checked, counter-checked per (bus, message), and only then stored as
the latest value of its stream with the control cycle it arrived in. Anything
else is counted under its reason and dropped; nothing here raises into the cycle.
"""

from __future__ import annotations

import binascii
from collections import Counter
from dataclasses import dataclass

from heavylift.dbc import DecodeStatus, E2EReceiver, Protocol
from heavylift.dbc.e2e import E2EStatus

_ACCEPTED = frozenset(s for s in E2EStatus if s.accepted)
_crc_hqx = binascii.crc_hqx
_from_bytes = int.from_bytes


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
        # per standard ID, what accept() checks, in its order: no Decoded record per frame
        self._plans = {c.frame_id: (c.name, c.length, c.is_fd, c.decode, frozenset(c.buses),
                                    c.frame_id in self._own_ids, c.e2e, getattr(c, "_crc_seed", None))
                       for c in protocol.messages if not c.is_extended}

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
        plan = None if extended else self._plans.get(frame_id)
        if plan is not None:
            # protocol.decode_frame and the checks below, inlined: same statuses, same order
            name, length, fd, decode, buses, own, e2e, seed = plan
            if len(data) != length:
                self.dropped["wrong_length"] += 1
                return None
            if is_fd is not None and is_fd != fd:
                self.dropped["wrong_format"] += 1
                return None
            if e2e and _crc_hqx(data[:length - 2], seed) != _from_bytes(data[length - 2:], "little"):
                self.dropped["crc_error"] += 1
                return None
            if bus not in buses:
                self.dropped["wrong_bus"] += 1
                return None
            if own:
                self.collisions[name] += 1
                self.dropped["id_collision"] += 1
                return None
            values = decode(data)
            if e2e:
                key = (bus, frame_id)
                receiver = self._receivers.get(key)
                if receiver is None:
                    receiver = self._receivers[key] = E2EReceiver(self.max_counter_delta)
                lost_before = receiver.lost
                status = receiver.check(values["Counter"])
                if status not in _ACCEPTED:
                    self.dropped[status.value] += 1
                    return None
                if receiver.lost != lost_before:
                    self.lost_by_counter[name] += receiver.lost - lost_before
            self.received[name] += 1
            self.latest[name] = Latest(values, cycle, timestamp)
            return name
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
