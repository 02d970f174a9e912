"""What a fault is and what it must satisfy: the vocabulary shared by the catalogue and the campaign.

The issue's four rules, applied to every fault by `verdict.judge`:

1. no fault leads to motion beyond the 2.5 cm specification before it is detected
   (true payload against the controller's desired position, and the payload's
   displacement while the system holds it);
2. every fault is detected within its stated time (`Rule.deadline_s`, counted from
   the moment the fault first acts on the system: see `Context.struck_at`);
3. after recovery the system returns to normal operation (running, position mode,
   tracking within specification);
4. the capture records the fault and loses no frame that reached the capture.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

TRACKING_SPEC_M = 0.025
RATE_HZ = 1000.0

# Stated times that follow the arm's own dynamics are set for the light payload and
# stretched for another by the ratio of its dynamics (`dynamics_scale`), both from the
# machine description's payloads:
# - a loop that has to wind up (a frozen encoder caught once the joint has moved):
#   the position loop's bandwidth (0.9 / 0.5 Hz);
# - a force that has to build up through the boom (contact read at the wrist's F/T
#   sensor): the payload's structural mode (9 / 5 Hz).


def dynamics_scale(payload: str, kind: str) -> float:
    """How much longer than the light payload's a dynamics-bound stated time is for `payload`."""
    from heavylift.dbc.machine import load_machine

    machine = load_machine()
    rate = {"loop": lambda p: p.bandwidth_hz, "flex": lambda p: p.structural_mode_hz}.get(kind)
    if rate is None:
        raise ValueError(f"unknown dynamics {kind!r}; expected 'loop' or 'flex'")
    if payload not in machine.payloads:
        raise ValueError(f"unknown payload {payload!r}; expected one of {', '.join(machine.payloads)}")
    return rate(machine.payload("light")) / rate(machine.payload(payload))

# who can notice a fault (the Monitor timestamps each one's first reaction)
GATEWAY = "gateway supervisor"
WATCHDOG = "drive watchdog"
DRIVE = "drive fault"
GATEWAY_E2E = "gateway E2E"
DRIVE_E2E = "drive E2E"
COLLISION = "collision monitor"
CONTACT = "contact detector"
DETECTORS = (GATEWAY, WATCHDOG, DRIVE, GATEWAY_E2E, DRIVE_E2E, COLLISION, CONTACT)


@dataclass(frozen=True)
class Rule:
    """What must happen. must_detect: the fault has to be detected within
    deadline_s by one of `detectors`; otherwise tolerating it (staying in RUNNING
    with tracking within spec) passes too. recover: back to running/position after
    clearing (else `final` is the phase expected at the end)."""

    deadline_s: float
    detectors: tuple[str, ...]
    must_detect: bool = True
    reaction: str = "safe hold"
    final: str = "running"
    recover: bool = True
    # intermittent faults (random frame loss): isolated losses are tolerated by design, only
    # an outage (no valid frame of a stream for the stale time) trips the watchdog or the
    # staleness check; detection is then timed from the outage's start, the last valid
    # frame the detector had (Monitor.onset), not from the first frame ever lost
    timed_from_outage: bool = False


@dataclass
class Fault:
    name: str
    family: str
    inject: Callable  # (ctx) -> None
    rule: Rule
    clear: Callable | None = None  # (ctx) -> None
    duration_s: float = 0.3  # from injection to clearing
    recovery_s: float = 1.6  # after clearing, the longest it may take to be back
    description: str = ""
    at: float | None = None  # fixed injection offset after the warm-up (else seeded)
    check: Callable | None = None  # (ctx) -> (failures, notes): fault-specific verdicts
    fresh_start: bool = False  # inject right after power-up instead of after the warm-up


@dataclass
class Context:
    """What a fault's inject/clear see: the simulation, the time, per-cycle actors.

    struck_at: for faults that act later or at random (a bus injector drawing per
    frame, a replayer that first has to record), the time the fault first actually
    hit a frame; detection is timed from there, because before it nothing was
    wrong to detect. Strikers are whatever inject() put in state["strikers"] with
    a `first_strike` time. None: timed from the injection."""

    sim: object
    t: float
    seed: int
    actors: list = field(default_factory=list)
    state: dict = field(default_factory=dict)

    @property
    def struck_at(self) -> float | None:
        times = [s.first_strike for s in self.state.get("strikers", ()) if s.first_strike is not None]
        return min(times) if times else None
