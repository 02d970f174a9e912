"""Per-drive counters and a bounded event log, for the gateway's diagnostics.

Counting every rejection by reason is what makes a flaky bus visible before it
trips a watchdog; the event log (time, from, to, cause) is what a post-mortem
needs. Bounded, so a long run cannot grow it without limit.
"""
from __future__ import annotations

import enum
from collections import Counter, deque
from dataclasses import dataclass, field

from heavylift.drives.state_machine import Transition


class RejectReason(enum.Enum):
    CRC = "crc"
    REPEATED = "repeated_counter"
    WRONG_SEQUENCE = "wrong_sequence"
    WRONG_LENGTH = "wrong_length"
    WRONG_FORMAT = "wrong_format"
    UNKNOWN_ID = "unknown_id"
    BAD_VALUE = "bad_value"  # decodes but a value is not one the drive accepts


@dataclass
class DriveDiagnostics:
    accepted: Counter = field(default_factory=Counter)  # message name -> frames accepted
    rejected: Counter = field(default_factory=Counter)  # RejectReason -> frames rejected
    rejected_by_message: Counter = field(default_factory=Counter)  # (message, RejectReason) -> count
    ignored: int = 0  # well-formed frames addressed to other nodes
    refused: Counter = field(default_factory=Counter)  # state_machine.Event -> refused requests
    watchdog_trips: int = 0
    estops: int = 0
    sensor_faults: int = 0
    encoder_faults: int = 0  # of those, encoder implausible against the motor (encoder_check)
    stuck_load_cell: int = 0  # of those, a load cell that kept repeating one reading (stuck_signal)
    transitions: deque = field(default_factory=lambda: deque(maxlen=256))

    def reject(self, message: str | None, reason: RejectReason) -> None:
        self.rejected[reason] += 1
        self.rejected_by_message[(message, reason)] += 1

    def log(self, transition: Transition) -> None:
        self.transitions.append(transition)

    @property
    def rejected_total(self) -> int:
        return sum(self.rejected.values())
