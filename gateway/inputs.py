"""What the gateway has heard: the latest valid frame of every stream, and why others were dropped.

Every received frame goes through `InputStore.receive` (or `accept`, the same with
keyword flags): length, format and CRC checked, counter-checked per (bus, message),
and only then kept as the latest frame of its stream with the control cycle it
arrived in. Anything else is counted under its reason and dropped; nothing here
raises into the cycle.

A stream keeps its frame's bytes, not a decoded mapping: the cycle reads the
signals it needs in place (`Field`), and `Latest.values` decodes the whole frame
for whoever asks. Nothing is built per frame.
"""

from __future__ import annotations

from collections import Counter

from heavylift.dbc import DecodeStatus, Protocol
from heavylift.dbc.e2e import E2EReceiver, E2EStatus
from heavylift.dbc.frame_flags import FLAG_ERROR, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE, flags_of
from heavylift.dbc.generated_codec import crc16

_OK, _INITIAL, _SOME_LOST = E2EStatus.OK, E2EStatus.INITIAL, E2EStatus.OK_SOME_LOST


class Latest:
    """The latest valid frame of one message: its bytes, the control cycle and the bus time it arrived.

    One per message, updated in place by each valid frame: the stream's latest, not a snapshot.
    """

    def __init__(self, codec):
        self.codec = codec
        self.name = codec.name
        self.data = bytes(codec.length)
        self.cycle = -1  # control cycle in which it arrived (-1: before the first SYNC)
        self.timestamp = 0.0  # bus timestamp of the frame
        self.received = 0  # valid frames so far; 0: never heard

    @property
    def values(self) -> dict:
        """Every signal's physical value, decoded now."""
        return self.codec.decode(self.data)

    def field(self, signal: str) -> Field:
        return Field(self, self.codec.signal(signal))

    def fresh(self, cycle: int, max_age: int) -> bool:
        """Heard within the last max_age cycles."""
        return self.received > 0 and cycle - self.cycle <= max_age

    def __repr__(self) -> str:
        return f"Latest({self.name}, cycle={self.cycle}, timestamp={self.timestamp}, received={self.received})"


class Field:
    """One signal of a stream, read from its latest bytes as the codec decodes it (raw * scale + offset)."""

    def __init__(self, latest: Latest, spec):
        self.latest = latest
        self.name = spec.name
        self.first = spec.start // 8
        self.nbytes = (spec.start + spec.length - 1) // 8 - self.first + 1
        self.shift = spec.start % 8
        self.mask = (1 << spec.length) - 1
        self.sign = 1 << (spec.length - 1) if spec.is_signed else 0
        self.integer = spec.is_integer_valued
        self.scale, self.offset = float(spec.scale), float(spec.offset)
        self.iscale, self.ioffset = (int(spec.scale), int(spec.offset)) if self.integer else (1, 0)
        if self.nbytes > 7:
            raise ValueError(f"{latest.name}.{spec.name} spans {self.nbytes} bytes; a Field reads at most 7")

    def raw(self) -> int:
        data = self.latest.data
        b = data
        r = 0
        for k in range(self.first + self.nbytes - 1, self.first - 1, -1):  # little-endian
            r = (r << 8) | b[k]
        r = (r >> self.shift) & self.mask
        if self.sign:
            r = (r ^ self.sign) - self.sign
        return r

    def integer_value(self) -> int:
        """The value of an integer-valued signal (an enum, a flag, a count)."""
        return self.raw() * self.iscale + self.ioffset

    def value(self) -> float:
        if self.integer:
            return float(self.raw() * self.iscale + self.ioffset)
        if self.offset == 0.0:
            return self.raw() * self.scale  # as the decoder: raw * scale is never -0.0, + 0.0 changes nothing
        return self.raw() * self.scale + self.offset


class _Inlet:
    """What receive() checks for one standard ID, in its order."""

    def __init__(self, codec, latest: Latest, own: bool):
        self.latest = latest
        self.name = codec.name
        self.length = codec.length
        self.fd = codec.is_fd
        self.buses = tuple(codec.buses)
        self.own = own
        self.e2e = codec.e2e
        self.crc_seed = codec.crc_seed
        self.receivers = {}  # bus -> E2EReceiver: receivers check each bus separately


class InputStore:
    """Latest valid frame per message name, with drop counters."""

    def __init__(self, protocol: Protocol, own_senders: frozenset[str] = frozenset({"GATEWAY"}), max_counter_delta: int = 3):
        self.protocol = protocol
        self.max_counter_delta = max_counter_delta
        self.latest: dict[str, Latest] = {}  # the streams heard so far
        self.dropped: Counter[str] = Counter()
        self.lost_by_counter: Counter[str] = Counter()
        self.collisions: Counter[str] = Counter()
        self.collision_count = 0  # collisions.total(), kept as it counts (read every cycle)
        self._streams = {c.name: Latest(c) for c in protocol.messages}
        self._receivers: dict[tuple[str, int], E2EReceiver] = {}  # extended IDs (the generic path)
        # IDs only this node may send: hearing one means another node collides with us
        self._own_ids = {c.frame_id for c in protocol.messages if set(c.senders) <= own_senders}
        self._inlets = {c.frame_id: _Inlet(c, self._streams[c.name], c.frame_id in self._own_ids)
                        for c in protocol.messages if not c.is_extended}

    def stream(self, name: str) -> Latest:
        """The stream of a message, heard or not (its `received` says): for readers that keep it."""
        try:
            return self._streams[name]
        except KeyError:
            raise KeyError(f"no message {name!r} in {self.protocol.path.name}") from None

    @property
    def received(self) -> Counter[str]:
        return Counter({name: latest.received for name, latest in self.latest.items()})

    def accept(self, bus: str, frame_id: int, data: bytes, *, cycle: int, timestamp: float,
               extended: bool = False, is_fd: bool | None = None, error_frame: bool = False,
               remote: bool = False) -> str | None:
        """Store a frame if valid; returns its message name, or None if dropped. is_fd None: not checked."""
        flags = flags_of(extended, bool(is_fd), False, False, error_frame, remote)
        latest = self._take(bus, frame_id, data, flags, is_fd is not None, cycle, timestamp)
        return None if latest is None else latest.name

    def receive(self, bus: str, timestamp: float, frame_id: int, data, flags: int, cycle: int) -> Latest | None:
        """Store a frame if valid (flags: heavylift.dbc.frame_flags); returns its stream, or None if dropped."""
        return self._take(bus, frame_id, data, flags, True, cycle, timestamp)

    def _take(self, bus, frame_id, data, flags, check_format, cycle, timestamp):
        if flags & FLAG_ERROR:
            self.dropped["error_frame"] += 1
            return None
        if flags & FLAG_REMOTE:
            self.dropped["remote_frame"] += 1
            return None
        inlet = None if flags & FLAG_EXTENDED else self._inlets.get(frame_id)
        if inlet is None:
            return self._take_generic(bus, frame_id, data, flags, check_format, cycle, timestamp)
        # protocol.decode_frame's checks and those below: same statuses, same order
        if len(data) != inlet.length:
            self.dropped["wrong_length"] += 1
            return None
        if check_format and ((flags & FLAG_FD) != 0) != inlet.fd:
            self.dropped["wrong_format"] += 1
            return None
        if type(data) is not bytes:
            data = bytes(data)
        b = data
        n = inlet.length - 2
        if inlet.e2e and crc16(data, n, inlet.crc_seed) != (b[n] | b[n + 1] << 8):
            self.dropped["crc_error"] += 1
            return None
        if bus not in inlet.buses:
            self.dropped["wrong_bus"] += 1
            return None
        if inlet.own:
            # a second node sending with our IDs: detected, never obeyed
            self.collisions[inlet.name] += 1
            self.collision_count += 1
            self.dropped["id_collision"] += 1
            return None
        if inlet.e2e:
            receiver = inlet.receivers.get(bus)
            if receiver is None:
                receiver = inlet.receivers[bus] = E2EReceiver(self.max_counter_delta)
            lost_before = receiver.lost
            status = receiver.check(b[n - 1])
            if status is not _OK and status is not _INITIAL and status is not _SOME_LOST:
                self.dropped[status.value] += 1
                return None
            if receiver.lost != lost_before:
                self.lost_by_counter[inlet.name] += receiver.lost - lost_before
        return self._keep(inlet.latest, data, cycle, timestamp)

    def _keep(self, latest, data, cycle, timestamp):
        latest.data = data
        latest.cycle = cycle
        latest.timestamp = timestamp
        latest.received += 1
        if latest.received == 1:
            self.latest[latest.name] = latest
        return latest

    def _take_generic(self, bus, frame_id, data, flags, check_format, cycle, timestamp):
        """Extended and unknown IDs: through protocol.decode_frame."""
        extended = (flags & FLAG_EXTENDED) != 0
        decoded = self.protocol.decode_frame(frame_id, bytes(data), extended=extended,
                                             is_fd=((flags & FLAG_FD) != 0) if check_format else None)
        if not decoded.ok:
            self.dropped[decoded.status.value] += 1
            return None
        codec = decoded.codec
        if bus not in codec.buses:
            self.dropped["wrong_bus"] += 1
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
        return self._keep(self._streams[codec.name], bytes(data), cycle, timestamp)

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
