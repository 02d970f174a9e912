"""Receiver side of the end-to-end protection: the alive-counter check.

The CRC is checked statelessly by the codec (`MessageCodec.crc_ok`); the counter
needs memory of the last accepted frame, so each receiver keeps one `E2EReceiver`
per message it consumes. The states follow the AUTOSAR E2E profiles' vocabulary.
"""

from __future__ import annotations

import enum


class E2EStatus(enum.Enum):
    INITIAL = "initial"  # first frame seen: accepted, nothing to compare with
    OK = "ok"  # counter advanced by exactly one
    OK_SOME_LOST = "ok_some_lost"  # advanced by 2..max_delta: frames were lost, data is fresh
    REPEATED = "repeated"  # same counter again: stale or replayed frame
    WRONG_SEQUENCE = "wrong_sequence"  # jumped back or too far: replayed or out of order

    @property
    def accepted(self) -> bool:
        return self in (E2EStatus.INITIAL, E2EStatus.OK, E2EStatus.OK_SOME_LOST)


class E2EReceiver:
    """Checks that a message's 8-bit alive counter advances.

    A frame whose counter moved by 1..max_delta (mod 256) is accepted. A repeated
    counter is rejected without moving the reference, so a replayed frame cannot
    shift it; a wrong sequence is rejected and, after `resync_after` consecutive
    rejections, the reference re-synchronises to the sender (a restarted node).
    """

    def __init__(self, max_delta: int = 3, resync_after: int = 3):
        if not 1 <= max_delta <= 127:
            raise ValueError(f"max_delta must be in 1..127, got {max_delta}")
        self.max_delta = max_delta
        self.resync_after = resync_after
        self.last: int | None = None
        self._rejected_in_row = 0
        self.lost = 0  # frames inferred lost from counter gaps

    def check(self, counter: int) -> E2EStatus:
        if self.last is None:
            self.last = counter
            return E2EStatus.INITIAL
        delta = (counter - self.last) & 0xFF
        if delta == 0:
            status = E2EStatus.REPEATED
        elif delta <= self.max_delta:
            self.lost += delta - 1
            self.last = counter
            self._rejected_in_row = 0
            return E2EStatus.OK if delta == 1 else E2EStatus.OK_SOME_LOST
        else:
            status = E2EStatus.WRONG_SEQUENCE
        self._rejected_in_row += 1
        if self._rejected_in_row >= self.resync_after:
            self.last = counter
            self._rejected_in_row = 0
        return status

    def reset(self) -> None:
        self.last = None
        self._rejected_in_row = 0


class AliveCounter:
    """Sender side: the next counter value, +1 mod 256 per transmission."""

    def __init__(self, start: int = 0):
        self._next = start & 0xFF

    def next(self) -> int:
        value = self._next
        self._next = (value + 1) & 0xFF
        return value
