"""The fault catalogue: every fault of the campaigns, with its rule.

Campaign families (``heavylift faults --campaign NAME``):

comms     frame loss, delay and reordering of setpoints and of feedback, at rising rates
drives    a drive that stops answering, a drive that faults, a load cell that fails
sensors   an encoder that freezes or goes noisy, a sensor node that repeats its last frame
bus       bus-off of the gateway and of a drive, and recovery
integrity a second node with the gateway's IDs, corrupted and replayed setpoints, corrupted feedback
estop     emergency stop at seeded moments (and, in the full form, during enabling)
gateway   the gateway killed, restarted and re-synchronised
contact   contact with the environment while the friction observer adapts

Stated detection times (1 kHz cycle): stale feedback 5 cycles (+1 ms transport,
+1 cycle) = 8 ms; the drive watchdog 5 SYNC cycles, so a drive reports TIMEOUT
and the gateway holds within 8 ms (for random loss: from the start of the outage
that trips it); a drive fault or a frame rejected by E2E is seen in the next
cycle (3 ms allowed, from the first bad frame); the e-stop button comes with the
10 ms joystick frame (20 ms allowed); a stuck load cell after 10 identical
readings (50 ms allowed); a frozen encoder within 150 ms of its first misleading
reading; contact within 30 ms. The last two follow the arm's dynamics and are
stretched for the heavy payload (rules.dynamics_scale: 0.27 s and 54 ms). Where a
rule was corrected, the reason is written beside it.
"""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.bus import bus_faults
from heavylift.virtual_bus.rig.faults.families.comms import comms_faults
from heavylift.virtual_bus.rig.faults.families.contact import contact_faults
from heavylift.virtual_bus.rig.faults.families.drives import drive_faults
from heavylift.virtual_bus.rig.faults.families.estop import estop_faults
from heavylift.virtual_bus.rig.faults.families.integrity import integrity_faults
from heavylift.virtual_bus.rig.faults.families.restart import gateway_faults
from heavylift.virtual_bus.rig.faults.families.sensors import sensor_faults
from heavylift.virtual_bus.rig.faults.rules import Fault

FAMILIES = {
    "comms": comms_faults, "drives": drive_faults, "sensors": sensor_faults, "bus": bus_faults,
    "integrity": integrity_faults, "estop": estop_faults, "gateway": gateway_faults, "contact": contact_faults,
}


def campaign(name: str, *, short: bool = False, payload: str = "light") -> list[Fault]:
    """The faults of one family, or of all ('all'), with the stated times for `payload`."""
    if name == "all":
        return [f for family in FAMILIES.values() for f in family(short, payload)]
    try:
        family = FAMILIES[name]
    except KeyError:
        raise ValueError(f"unknown campaign {name!r}; campaigns: all, {', '.join(FAMILIES)}") from None
    return family(short, payload)
