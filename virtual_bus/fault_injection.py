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
           the frame (CAN's automatic retransmission). Counted as an error the
           transmitter detected: TEC += 8, every receiver REC += 1 (see
           confinement.py); repeated, the sender goes error-passive, bus-off.
- biterror: the same, reported as a bit error on the sender's transmission
           (CAN_ERR_PROT_BIT | CAN_ERR_PROT_TX for the sender). With `node=` only
           that port's frames, with `ids=` only those IDs: "bit errors on the
           frames 0x195,0x715 from the plant port".

Node and bus faults (time windows; `p` must be 1):

- stuck:   the bus is stuck dominant from `start` to `end`: nothing is
           transmitted; every 8 bit times each controller with a frame to send
           gets TEC += 8 and each other one REC += 8: senders go bus-off,
           listeners error-passive.
- unplug:  `node`'s port is disconnected: it receives nothing, its frames reach
           nobody and are not acknowledged (ACK errors, TEC += 8 per attempt
           until error-passive, where the ISO exception stops it: it stays
           error-passive, never bus-off). Others' traffic is unaffected.
- babble:  a babbling node `node` (default "babbler", a port of its own) sends
           the one ID in `ids` (default 0x001) back to back: lower-priority
           traffic waits (its arbitration latency grows) or starves.

Every rule takes `start=` and `end=` (bus time, seconds; default: always):
outside its window a rule draws no random number and does nothing.

Command-line spec (`heavylift bus serve --fault SPEC`), e.g.

    drop:ids=0x180-0x1FF:p=0.1
    delay:ids=0x201,0x202:seconds=0.002
    corrupt:p=0.01:bits=2
    error:ids=0x100:p=0.05
    biterror:node=gateway:start=1.5:end=1.6
    biterror:node=plant:ids=0x195,0x715
    stuck:start=2.0:end=2.01
    unplug:node=gateway:start=1.0:end=1.5
    babble:ids=0x001:start=1.0:end=1.2
"""

from __future__ import annotations

import math
import random
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

DROP = "drop"
DELAY = "delay"
CORRUPT = "corrupt"
ERROR = "error"
BIT_ERROR = "biterror"
STUCK = "stuck"
UNPLUG = "unplug"
BABBLE = "babble"
FAULT_KINDS = (DROP, DELAY, CORRUPT, ERROR, BIT_ERROR, STUCK, UNPLUG, BABBLE)
TRANSMISSION_KINDS = frozenset((DROP, DELAY, CORRUPT, ERROR, BIT_ERROR))  # decided per transmission
WINDOW_KINDS = frozenset((STUCK, UNPLUG, BABBLE))  # act on the bus or a node over a time window
FAILING_KINDS = frozenset((ERROR, BIT_ERROR))  # the transmission fails (error frame, retry)
DEFAULT_BABBLE_ID = 0x001
_SPEC_KEYS = ("ids", "p", "seconds", "bits", "node", "start", "end")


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
    node: str | None = None  # the sending port's node (None: any); unplug and babble: the node
    start: float = -math.inf  # bus time the rule starts to act
    end: float = math.inf  # bus time it stops (exclusive)

    def __post_init__(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault kind {self.kind!r}; valid kinds: {', '.join(FAULT_KINDS)}")
        # these three checks used to sit after the return of `babble_id`, where they never ran
        if not 0.0 <= self.probability <= 1.0:
            raise ValueError(f"fault probability must be in [0, 1], got {self.probability!r}")
        if self.kind == DELAY and self.seconds <= 0:
            raise ValueError(f"a delay fault needs seconds > 0, got {self.seconds!r}")
        if self.kind == CORRUPT and self.bits < 1:
            raise ValueError(f"a corrupt fault flips at least 1 bit, got bits={self.bits!r}")
        if not self.start < self.end:
            raise ValueError(f"a fault window needs start < end, got start={self.start!r}, end={self.end!r}")
        if self.kind in WINDOW_KINDS:
            if self.probability != 1.0:
                raise ValueError(f"a {self.kind} fault acts over its window; p must be 1, got {self.probability!r}")
            if self.kind == UNPLUG and not self.node:
                raise ValueError("an unplug fault needs node=NAME (the port to disconnect)")
            if self.kind == BABBLE and not (self.ids.matches_all or (len(self.ids.ids) == 1 and not self.ids.ranges)):
                raise ValueError(f"a babble fault sends one ID: ids=0x001, got {self.ids!r}")
            if self.kind == STUCK and (self.node or not self.ids.matches_all):
                raise ValueError("a stuck fault acts on the whole bus; it takes no node= or ids=")

    def active(self, t: float) -> bool:
        return self.start <= t < self.end

    @property
    def babble_id(self) -> int:
        return next(iter(self.ids.ids)) if self.ids.ids else DEFAULT_BABBLE_ID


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
            node=values.get("node") or None,
            start=float(values.get("start", -math.inf)),
            end=float(values.get("end", math.inf)),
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
        self._transmission_rules = tuple(rule for rule in self.rules if rule.kind in TRANSMISSION_KINDS)
        self.window_rules = tuple(rule for rule in self.rules if rule.kind in WINDOW_KINDS)
        self.can_fail = any(rule.kind in FAILING_KINDS for rule in self.rules)  # the medium then plays its timed loop
        self._rules_by_node: dict[str | None, dict[int, tuple[FaultRule, ...]]] = {}
        self.counts: dict[str, int] = dict.fromkeys(FAULT_KINDS, 0)

    def _rules_for(self, arbitration_id: int, node: str | None = None) -> tuple[FaultRule, ...]:
        by_id = self._rules_by_node.get(node)
        if by_id is None:
            by_id = self._rules_by_node[node] = {}
        rules = by_id.get(arbitration_id)
        if rules is None:
            rules = tuple(
                rule for rule in self._transmission_rules
                if rule.ids.matches(arbitration_id) and (rule.node is None or rule.node == node)
            )
            by_id[arbitration_id] = rules
        return rules

    def decide(self, arbitration_id: int, node: str | None = None, t: float = 0.0) -> Fault | None:
        """The fault for a transmission of `arbitration_id` by `node` starting at bus time
        `t`, or None. The first matching rule (in its window) that fires wins."""
        for rule in self._rules_for(arbitration_id, node):
            # draws happen only for matching rules in their window, in rule order, so the
            # random stream depends on the traffic alone: same seed + same traffic = same faults
            if rule.start <= t < rule.end and self._random.random() < rule.probability:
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
