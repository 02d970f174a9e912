"""The verdict on one fault: what the Monitor saw, held against the fault's rule (see rules.py)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from heavylift.virtual_bus.rig.faults.monitor import DEAD
from heavylift.virtual_bus.rig.faults.rules import DETECTORS, DRIVE, GATEWAY, TRACKING_SPEC_M, WATCHDOG

HOLDING = ("safe_hold", "disabled", "wait_nodes", "enabling", DEAD)  # phases in which nobody maneuvers


@dataclass
class FaultResult:
    name: str
    family: str
    description: str
    injected_at_s: float
    struck_at_s: float  # when the fault first acted (= injection unless it strikes at random)
    cleared_at_s: float | None
    detected_by: list[str]  # the rule's detectors that reacted, earliest first
    also_reacted: list[str]  # other detectors that reacted (e.g. a transient contact flag)
    detection_time_s: float | None  # from struck_at_s
    deadline_s: float
    reaction: str
    final_state: str
    recovered_at_s: float | None
    max_tracking_error_m: float
    error_before_detection_m: float
    motion_while_held_m: float
    frames_lost: int
    frames_rejected: int
    capture_frames: int
    capture_read_back: int
    capture_fault_records: int
    passed: bool
    failures: list[str]
    wall_s: float
    notes: list[str] = field(default_factory=list)
    tolerated: bool = False  # passed by riding it out (running, within spec), not by detecting it


def _valid(values) -> list[float]:
    return [v for v in values if not math.isnan(v)]


def motion_while_held(mon, t_react: float | None) -> float:
    """Largest displacement of the payload from where it was when the system reacted,
    while the system holds it: from the reaction until the gateway is RUNNING again.
    Motion after that is the operator's again, judged by the tracking error."""
    if t_react is None:
        return 0.0
    start = next((i for i, t in enumerate(mon.t) if t >= t_react), len(mon.t))
    idx, held = [], False
    for i in range(start, len(mon.t)):
        if mon.phase[i] in HOLDING:
            held = True
        elif held:
            break  # running again after the hold
        idx.append(i)
    if not idx:
        return 0.0
    p0 = mon.payload[idx[0]]
    return max(float(np.linalg.norm(mon.payload[i] - p0)) for i in idx)


def judge(fault, mon, *, t_inj, t_struck, t_clear, recovered_at, lost, rejected, captured, read_back, records,
          capture: bool, error: str | None, notes: list[str], never_struck: bool = False) -> FaultResult:
    """never_struck: the fault was installed but never acted (a frozen encoder on a joint
    that never moved): nothing was wrong, so nothing had to be detected."""
    rule = fault.rule
    first = mon.first
    reacted = sorted(first, key=lambda k: (first[k], DETECTORS.index(k)))
    relevant = [d for d in reacted if d in rule.detectors]
    t_det = first[relevant[0]] if relevant else None
    end = mon.t[-1] if mon.t else t_inj
    after = mon.window(t_inj, end)
    errs = _valid(mon.err[i] for i in after)
    max_err = max(errs) if errs else math.nan
    # rule 1: the error until the fault is detected (or, if nobody does, while it lasts)
    t_until = t_det if t_det is not None else (t_clear if t_clear is not None else end)
    before = _valid(mon.err[i] for i in mon.window(t_inj, t_until))
    err_before = max(before) if before else 0.0
    braking = [first[k] for k in (GATEWAY, WATCHDOG, DRIVE) if k in first]
    held = motion_while_held(mon, min(braking) if braking else None)
    phases = []
    for i in after:
        if not phases or phases[-1] != mon.phase[i]:
            phases.append(mon.phase[i])
    reaction = " -> ".join(phases)
    if mon.drive_events:
        reaction += f" [{', '.join(mon.drive_events)}]"
    final = f"{mon.phase[-1]}/{mon.mode[-1]}" if mon.phase else "?"
    failures = []
    t_from = t_struck
    timed = [d for d in relevant if d in mon.onset]  # detectors of an outage: the watchdog, staleness
    if rule.timed_from_outage and timed:
        t_det, start = first[timed[0]], mon.onset[timed[0]]
        if start > t_struck:
            t_from = start
            notes.append(f"detected {(t_det - start) * 1e3:.1f} ms after the outage that caused it began "
                         f"({(t_det - t_struck) * 1e3:.1f} ms after the first lost frame)")
    detection_time = None if t_det is None else max(0.0, t_det - t_from)
    if error is not None:
        failures.append(f"simulation failed: {error}")
    tolerated = GATEWAY not in first and max_err <= TRACKING_SPEC_M
    if never_struck:
        notes.append("the fault never acted on the system")
    if rule.must_detect and not never_struck:
        if t_det is None:
            failures.append(f"not detected by {'/'.join(rule.detectors)}")
        elif detection_time > rule.deadline_s + 1e-9:
            failures.append(f"detected after {detection_time * 1e3:.1f} ms > {rule.deadline_s * 1e3:.0f} ms")
    late = t_det is None or detection_time > rule.deadline_s + 1e-9
    if not rule.must_detect and late and not tolerated:
        failures.append("neither tolerated (running, within spec) nor detected in time")
    if err_before > TRACKING_SPEC_M:
        failures.append(f"tracking error {err_before * 1e3:.1f} mm before detection > 25 mm")
    if held > TRACKING_SPEC_M:
        failures.append(f"payload moved {held * 1e3:.1f} mm while held > 25 mm")
    if rule.recover:
        if recovered_at is None:
            failures.append(f"not back in running/position within {fault.recovery_s:.1f} s of clearing")
        else:
            tail = _valid(mon.err[i] for i in mon.window(recovered_at, end))
            if tail and max(tail) > TRACKING_SPEC_M:
                failures.append(f"tracking error {max(tail) * 1e3:.1f} mm after recovery")
    elif rule.final and not final.startswith(rule.final):
        failures.append(f"final state {final}, expected {rule.final}")
    if capture:
        if read_back != captured:
            failures.append(f"capture lost {captured - read_back} of {captured} frames")
        if records < 2:
            failures.append("capture has no record of the fault")
    return FaultResult(
        name=fault.name, family=fault.family, description=fault.description, injected_at_s=t_inj,
        struck_at_s=t_struck, cleared_at_s=t_clear if fault.clear is not None else None, detected_by=relevant,
        also_reacted=[d for d in reacted if d not in rule.detectors], detection_time_s=detection_time,
        deadline_s=rule.deadline_s, reaction=reaction, final_state=final, recovered_at_s=recovered_at,
        max_tracking_error_m=max_err, error_before_detection_m=err_before, motion_while_held_m=held,
        frames_lost=lost, frames_rejected=rejected, capture_frames=captured, capture_read_back=read_back,
        capture_fault_records=records, passed=not failures, failures=failures, wall_s=0.0, notes=notes,
        tolerated=not rule.must_detect and late and tolerated)
