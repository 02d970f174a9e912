"""Acceptance of received frames: decode, CRC, alive counter, value checks.

A drive listens to SYNC, ESTOP, its SP_x and its DRIVE_CMD_x. Everything else is
ignored (a hardware acceptance filter would drop it), except IDs the protocol does
not know at all, which are counted. For its own IDs every failure is counted by
reason and the frame is never applied: wrong length / format and CRC come from
the codec (`Protocol.decode_frame`), repeated and wrong-sequence counters from one
`E2EReceiver` per message. SYNC carries no E2E (its cycle counter is its content).

ESTOP exception: an ESTOP that says ACTIVE with a correct CRC is applied even if
its counter is repeated or out of sequence, because stopping is always safe and a
gateway may repeat its stop frame; the anomaly is still counted. A RELEASE is
applied only with a valid counter, since a replayed old RELEASE must not let a
RESET through while the stop is really active.
"""
from __future__ import annotations

from heavylift.dbc import DecodeStatus, Protocol
from heavylift.dbc.e2e import E2EReceiver, E2EStatus
from heavylift.dbc.enums import Command, StateRequest
from heavylift.dbc.machine import Drive
from heavylift.drives.diagnostics import DriveDiagnostics, RejectReason

_DECODE_REASONS = {DecodeStatus.WRONG_LENGTH: RejectReason.WRONG_LENGTH,
                   DecodeStatus.WRONG_FORMAT: RejectReason.WRONG_FORMAT,
                   DecodeStatus.CRC_ERROR: RejectReason.CRC,
                   DecodeStatus.UNKNOWN_ID: RejectReason.UNKNOWN_ID}
_COUNTER_REASONS = {E2EStatus.REPEATED: RejectReason.REPEATED, E2EStatus.WRONG_SEQUENCE: RejectReason.WRONG_SEQUENCE}


class Received:
    """An accepted frame: its kind ("SYNC", "ESTOP", "SP", "CMD") and decoded values."""

    def __init__(self, kind: str, values: dict):
        self.kind = kind
        self.values = values


class _Stream:
    """What the gate knows of one message it consumes: its kind, its codec's checks and
    decoder, and the sender's alive counter (None for SYNC, which carries no E2E)."""

    def __init__(self, kind: str, codec, counter: E2EReceiver | None):
        self.kind = kind
        self.name = codec.name
        self.length = codec.length
        self.is_fd = codec.is_fd
        self.e2e = codec.e2e
        self.crc_ok = codec.crc_ok
        self.decode = codec.decode
        self.counter = counter


class FrameGate:
    def __init__(self, protocol: Protocol, drive: Drive, diagnostics: DriveDiagnostics, max_delta: int = 3):
        self._protocol = protocol
        self._diag = diagnostics
        sp, cmd = protocol.by_name(drive.setpoint), protocol.by_name(drive.command)
        estop, sync = protocol.by_name("ESTOP"), protocol.by_name("SYNC")
        self._kinds = {sync.frame_id: "SYNC", estop.frame_id: "ESTOP", sp.frame_id: "SP", cmd.frame_id: "CMD"}
        self._counters = {fid: E2EReceiver(max_delta=max_delta) for fid in (estop.frame_id, sp.frame_id, cmd.frame_id)}
        # standard-ID messages are checked here in Protocol.decode_frame's order; others go through it
        self._streams = {c.frame_id: _Stream(self._kinds[c.frame_id], c, self._counters.get(c.frame_id))
                         for c in (sync, estop, sp, cmd) if not c.is_extended}
        self._max_delta = max_delta
        self.rejections = 0  # frames of its own rejected so far: = diagnostics.rejected_total, kept as one count

    @property
    def frame_ids(self) -> frozenset[int]:
        return frozenset(self._kinds)

    def reset_counters(self) -> None:
        """Forget the senders' counters (e.g. after RESET_FAULT, the gateway may restart)."""
        for r in self._counters.values():
            r.reset()

    def _reject(self, message: str | None, reason: RejectReason) -> None:
        self.rejections += 1
        self._diag.reject(message, reason)

    def receive(self, frame_id: int, data: bytes, is_fd: bool | None = None) -> Received | None:
        stream = self._streams.get(frame_id)
        if stream is not None:
            # Protocol.decode_frame's checks, in its order, without a Decoded record
            kind, name = stream.kind, stream.name
            if type(data) is not bytes:
                data = bytes(data)
            if len(data) != stream.length:
                self._reject(name, RejectReason.WRONG_LENGTH)
                return None
            if is_fd is not None and is_fd != stream.is_fd:
                self._reject(name, RejectReason.WRONG_FORMAT)
                return None
            if stream.e2e and not stream.crc_ok(data):
                self._reject(name, RejectReason.CRC)
                return None
            values = stream.decode(data)
            counter = stream.counter
        else:
            kind = self._kinds.get(frame_id)
            if kind is None:
                if self._protocol.by_id(frame_id) is None:
                    self._reject(None, RejectReason.UNKNOWN_ID)
                else:
                    self._diag.ignored += 1
                return None
            decoded = self._protocol.decode_frame(frame_id, bytes(data), is_fd=is_fd)
            name = decoded.codec.name if decoded.codec else None
            if not decoded.ok:
                self._reject(name, _DECODE_REASONS.get(decoded.status, RejectReason.UNKNOWN_ID))
                return None
            values = decoded.values
            counter = self._counters.get(frame_id)
        if counter is not None:
            status = counter.check(int(values["Counter"]))
            if not status.accepted:
                self._reject(name, _COUNTER_REASONS[status])
                if not (kind == "ESTOP" and values["EStopActive"] == 1):
                    return None
        if not _values_ok(kind, values):
            self._reject(name, RejectReason.BAD_VALUE)
            return None
        self._diag.accepted[name] += 1
        return Received(kind, values)


def _values_ok(kind: str, values: dict) -> bool:
    if kind == "SP":
        return values["StateRequest"] in StateRequest._value2member_map_
    if kind == "CMD":
        return values["Command"] in Command._value2member_map_
    return True
