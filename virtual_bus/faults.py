"""Seeded fault injection on a bus medium.

A `FaultInjector` holds rules ("drop 10 % of 0x180-0x1FF") and one seeded random
generator; the medium asks it once per transmission, so the same seed and the
same traffic give the same faults, run after run.

Kinds of fault, as seen by the receivers:

- drop:    the frame occupies the bus but reaches no receiver.
- delay:   the frame is delivered `seconds` after its end of frame (a slow stack).
- corrupt: `bits` random bits of the data are flipped in what the receivers get
           (a corruption the CRC missed; the bus itself saw a valid frame).
- error:   the transmission fails: an error frame follows and the sender retries
           the frame (CAN's automatic retransmission). This is the medium's
           "transmission failed" path that error confinement (error counters,
           bus-off) builds on; see `Medium._fail_transmission`.

Command-line spec (`heavylift bus serve --fault SPEC`), e.g.

    drop:ids=0x180-0x1FF:p=0.1
    delay:ids=0x201,0x202:seconds=0.002
    corrupt:p=0.01:bits=2
    error:ids=0x100:p=0.05
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

DROP = "drop"
DELAY = "delay"
CORRUPT = "corrupt"
ERROR = "error"
FAULT_KINDS = (DROP, DELAY, CORRUPT, ERROR)
_SPEC_KEYS = ("ids", "p", "seconds", "bits")


@dataclass(frozen=True)
class IdSelector:
    """Arbitration IDs a rule applies to: exact IDs and inclusive ranges; empty = all."""

    ids: frozenset[int] = frozenset()
    ranges: tuple[tuple[int, int], ...] = ()

    @property
    def matches_all(self) -> bool:
        return not self.ids and not self.ranges

    def matches(self, arbitration_id: int) -> bool:
        if self.matches_all or arbitration_id in self.ids:
            return True
        return any(low <= arbitration_id <= high for low, high in self.ranges)

    @classmethod
    def of(cls, ids: Iterable[int] | range | None = None) -> IdSelector:
        """From None (all), a range object, or an iterable of IDs."""
        if ids is None:
            return cls()
        if isinstance(ids, range):
            if ids.step != 1:
                raise ValueError(f"an ID range must have step 1, got {ids!r}")
            return cls(ranges=((ids.start, ids.stop - 1),))
        return cls(ids=frozenset(int(i) for i in ids))

    @classmethod
    def parse(cls, text: str) -> IdSelector:
        """'*', or comma-separated IDs and LO-HI ranges: '0x100-0x1FF,0x300'."""
        text = text.strip()
        if text in ("", "*", "all"):
            return cls()
        ids: set[int] = set()
        ranges: list[tuple[int, int]] = []
        for part in text.split(","):
            try:
                if "-" in part:
                    low_text, high_text = part.split("-", 1)
                    low, high = int(low_text, 0), int(high_text, 0)
                    if low > high:
                        raise ValueError
                    ranges.append((low, high))
                else:
                    ids.add(int(part, 0))
            except ValueError:
                raise ValueError(
                    f"bad ID selector {part!r} in {text!r}: expected an ID (0x181 or 385), a range LO-HI, or '*'"
                ) from None
        return cls(ids=frozenset(ids), ranges=tuple(ranges))


@dataclass(frozen=True)
class FaultRule:
    kind: str
    ids: IdSelector = field(default_factory=IdSelector)
    probability: float = 1.0
    seconds: float = 0.0  # delay only
    bits: int = 1  # corrupt only

    def __post_init__(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault kind {self.kind!r}; valid kinds: {', '.join(FAULT_KINDS)}")
        if not 0.0 <= self.probability <= 1.0:
            raise ValueError(f"fault probability must be in [0, 1], got {self.probability!r}")
        if self.kind == DELAY and self.seconds <= 0:
            raise ValueError(f"a delay fault needs seconds > 0, got {self.seconds!r}")
        if self.kind == CORRUPT and self.bits < 1:
            raise ValueError(f"a corrupt fault flips at least 1 bit, got bits={self.bits!r}")


def parse_fault(spec: str) -> FaultRule:
    """A rule from 'KIND[:key=value]...' (keys: ids, p, seconds, bits)."""
    kind, *options = spec.split(":")
    values: dict[str, str] = {}
    for option in options:
        key, sep, value = option.partition("=")
        if not sep or key not in _SPEC_KEYS:
            raise ValueError(f"bad fault option {option!r} in {spec!r}: expected key=value with key one of {', '.join(_SPEC_KEYS)}")
        values[key] = value
    try:
        return FaultRule(
            kind=kind,
            ids=IdSelector.parse(values.get("ids", "*")),
            probability=float(values.get("p", 1.0)),
            seconds=float(values.get("seconds", 0.0)),
            bits=int(values.get("bits", 1)),
        )
    except ValueError as error:
        raise ValueError(f"bad fault spec {spec!r}: {error}") from None


@dataclass(frozen=True)
class Fault:
    """What happens to one transmission."""

    kind: str
    seconds: float = 0.0
    bits: int = 0


class FaultInjector:
    """Decides, per transmission, whether and which fault strikes. Deterministic per seed."""

    def __init__(self, rules: Sequence[FaultRule] = (), *, seed: int = 0):
        self.rules = tuple(rules)
        self.seed = seed
        self._random = random.Random(seed)
        self._rules_by_id: dict[int, tuple[FaultRule, ...]] = {}
        self.counts: dict[str, int] = dict.fromkeys(FAULT_KINDS, 0)

    def _rules_for(self, arbitration_id: int) -> tuple[FaultRule, ...]:
        rules = self._rules_by_id.get(arbitration_id)
        if rules is None:
            rules = tuple(rule for rule in self.rules if rule.ids.matches(arbitration_id))
            self._rules_by_id[arbitration_id] = rules
        return rules

    def decide(self, arbitration_id: int) -> Fault | None:
        """The fault for this transmission, or None. The first matching rule that fires wins."""
        for rule in self._rules_for(arbitration_id):
            # draws happen only for matching rules, in rule order, so the random
            # stream depends on the traffic alone: same seed + same traffic = same faults
            if self._random.random() < rule.probability:
                self.counts[rule.kind] += 1
                return Fault(rule.kind, rule.seconds, rule.bits)
        return None

    def corrupt(self, data: bytes, bits: int) -> bytes:
        """`data` with `bits` distinct random bits flipped (all of them if fewer)."""
        total = 8 * len(data)
        if total == 0:
            return data
        corrupted = bytearray(data)
        for position in self._random.sample(range(total), min(bits, total)):
            corrupted[position >> 3] ^= 1 << (position & 7)
        return bytes(corrupted)
