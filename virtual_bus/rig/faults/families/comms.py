"""Frame loss, delay and reordering of setpoints and of feedback, at rising rates."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.common import FB, SP, STALE_S, both, bus_fault
from heavylift.virtual_bus.rig.faults.rules import DRIVE_E2E, GATEWAY, GATEWAY_E2E, WATCHDOG, Fault, Rule


def comms_faults(short: bool, payload: str = "light") -> list[Fault]:
    del payload  # these stated times do not depend on the arm's dynamics
    out = []
    drop_rates = (0.01, 0.05, 0.2, 0.5, 1.0)
    delays = (0.0005, 0.002, 0.01)
    for what, table, detectors in (("setpoint", SP, (WATCHDOG, GATEWAY)), ("feedback", FB, (GATEWAY, GATEWAY_E2E))):
        for p in drop_rates:
            inject, clear = bus_fault(both("drop", table, f":p={p}"))
            # Rule corrected for p < 1: the stale time was counted from the first frame lost,
            # so an outage of 5 consecutive frames 40 ms later (p = 0.2: the watchdog's job)
            # read as a 46 ms detection. Isolated losses are tolerated by design; an outage
            # is detected within the stale time of its own start.
            out.append(Fault(f"drop-{what}-p{p:g}", "comms", inject, clear=clear, duration_s=0.3,
                             description=f"{p:.0%} of {what} frames lost on both drive buses",
                             rule=Rule(STALE_S, detectors, must_detect=p >= 1.0, timed_from_outage=p < 1.0)))
        for d in delays:
            inject, clear = bus_fault(both("delay", table, f":seconds={d}"))
            out.append(Fault(f"delay-{what}-{d * 1e3:g}ms", "comms", inject, clear=clear, duration_s=0.3,
                             description=f"every {what} frame delivered {d * 1e3:g} ms late",
                             rule=Rule(STALE_S + d, detectors + (WATCHDOG,), must_detect=False)))
        inject, clear = bus_fault(both("delay", table, ":p=0.3:seconds=0.0015"))
        out.append(Fault(f"reorder-{what}", "comms", inject, clear=clear, duration_s=0.3,
                         description=f"30% of {what} frames 1.5 ms late: overtaken by the next cycle's",
                         rule=Rule(STALE_S, detectors + (DRIVE_E2E, GATEWAY_E2E), must_detect=False)))
    if short:  # one of each kind: total and intermittent loss, light loss, delay, reordering
        keep = ("drop-setpoint-p1", "drop-setpoint-p0.2", "drop-feedback-p0.05", "delay-feedback-2ms",
                "reorder-feedback")
        out = [f for f in out if f.name in keep]
    return out
