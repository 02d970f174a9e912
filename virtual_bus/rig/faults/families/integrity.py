"""A second node with the gateway's IDs, corrupted and replayed setpoints, corrupted feedback."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.common import NEXT_CYCLE_S, bus_fault
from heavylift.virtual_bus.rig.faults.rules import COLLISION, DRIVE_E2E, GATEWAY_E2E, Fault, Rule


def integrity_faults(short: bool, payload: str = "light") -> list[Fault]:
    del payload  # these stated times do not depend on the arm's dynamics
    from heavylift.virtual_bus.rig.faults.hooks import RogueNode

    def rogue(bus, message, **kw):
        def inject(ctx):
            node = RogueNode(ctx.sim, bus, message, **kw)
            node.active = True
            ctx.state["rogue"] = node
            ctx.actors.append(node)
            ctx.state.setdefault("strikers", []).append(node)

        def clear(ctx):
            ctx.state["rogue"].active = False
        return inject, clear

    # The gateway keeps an ID collision as a fault for 1 s after the last intruding frame
    # (the intruder may still be on the bus), then recovers after its 0.5 s: so the watch
    # window after clearing is 1.0 + 0.5 s + enabling + settling, not the default 1.6 s.
    collision_recovery_s = 2.2
    out = []
    inject, clear = rogue("base", "SP_LA_J3", values={"ForceSetpoint": 3000.0, "StateRequest": 1,
                                                                  "StrokeVelocityRef": 0.0})
    out.append(Fault("id-collision", "integrity", inject, clear=clear, duration_s=0.2, recovery_s=collision_recovery_s,
                     description="a second node on the base bus sends SP_LA_J3 (3 kN) with its own valid counter",
                     rule=Rule(NEXT_CYCLE_S, (COLLISION,), reaction="detected, not obeyed")))
    # Rule corrected: it said "detected within 20 ms of the injection", but with 20 % of
    # frames corrupted at random the first bad frame comes whenever the dice say (26 ms
    # after the injection with seed 0, 0.8^26 = 0.3 % likely): that timed the dice, not the
    # drive. The safety claim is that every corrupted frame is rejected when it arrives
    # and none is obeyed: detection is timed from the first corrupted frame (next cycle),
    # and _every_frame_rejected checks that the drive rejected as many frames as were corrupted.
    inject, clear = bus_fault({"end": ["corrupt:ids=0x115:p=0.2:bits=1"]})
    out.append(Fault("corrupt-setpoint", "integrity", inject, clear=clear, duration_s=0.2,
                     description="20% of SP_DD_J5 frames arrive with a flipped bit (CRC must catch it)",
                     rule=Rule(NEXT_CYCLE_S, (DRIVE_E2E,), must_detect=True, reaction="frame rejected"),
                     check=_every_frame_rejected("DD_J5", "SP_DD_J5")))
    # Rule corrected the same way: the replayer has to record 50 cycles before its first
    # replayed frame, so "60 ms from the injection" was 50 ms of recording plus the check.
    # Timed from the first replayed frame, the counter check rejects it on arrival.
    inject, clear = rogue("end", "SP_DD_J5", replay_age=50)
    out.append(Fault("replay-setpoint", "integrity", inject, clear=clear, duration_s=0.2,
                     recovery_s=collision_recovery_s,
                     description="a node replays SP_DD_J5 frames it recorded 50 ms earlier",
                     rule=Rule(NEXT_CYCLE_S, (DRIVE_E2E, COLLISION), reaction="frame rejected")))
    if not short:  # timed from the first corrupted frame, as corrupt-setpoint (was 20 ms from injection)
        inject, clear = bus_fault({"end": ["corrupt:ids=0x195:p=0.2:bits=1"]})
        out.append(Fault("corrupt-feedback", "integrity", inject, clear=clear, duration_s=0.2,
                         description="20% of FB_DD_J5 frames arrive with a flipped bit",
                         rule=Rule(NEXT_CYCLE_S, (GATEWAY_E2E,), must_detect=True, reaction="frame rejected")))
    return out


def _every_frame_rejected(drive: str, message: str):
    """Check: the drive rejected (CRC) every frame of `message` the bus corrupted: none was obeyed."""
    from heavylift.drives.diagnostics import RejectReason

    def check(ctx) -> tuple[list[str], list[str]]:
        corrupted = sum(i.counts["corrupt"] for i in ctx.state.get("injectors", ()))
        diag = ctx.sim.host.drives[drive].diagnostics
        rejected = diag.rejected_by_message[(message, RejectReason.CRC)]
        notes = [f"{corrupted} frames corrupted, {rejected} rejected by {drive} (CRC)"]
        return ([] if rejected >= corrupted else [f"{corrupted - rejected} corrupted {message} frames obeyed"]), notes
    return check
