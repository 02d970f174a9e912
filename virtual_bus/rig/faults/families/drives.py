"""A drive that stops answering, a drive that faults, a load cell that fails (NaN) or sticks."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.common import NEXT_CYCLE_S, STALE_S
from heavylift.virtual_bus.rig.faults.rules import DRIVE, GATEWAY, WATCHDOG, Fault, Rule


def drive_faults(short: bool, payload: str = "light") -> list[Fault]:
    del payload  # these stated times do not depend on the arm's dynamics
    from heavylift.virtual_bus.rig.faults.hooks import SensorTamper, mute_drive, trip_drive, unmute_drive

    def tamper(drive_index, mode, **kw):
        def inject(ctx):
            ctx.state["tamper"] = SensorTamper(ctx.sim, "load_cell", drive_index, mode, seed=ctx.seed, **kw)
            ctx.state["tamper"].install()

        def clear(ctx):
            ctx.state["tamper"].remove()
        return inject, clear

    out = [
        Fault("drive-stops-answering", "drives", lambda ctx: mute_drive(ctx.sim, "DD_J5"),
              clear=lambda ctx: unmute_drive(ctx.sim, "DD_J5"), duration_s=0.2,
              description="DD_J5's node goes silent (hears and sends nothing)",
              rule=Rule(STALE_S, (GATEWAY, WATCHDOG))),
        Fault("drive-faults", "drives", lambda ctx: trip_drive(ctx.sim, "LA_B", ctx.t), duration_s=0.05,
              description="LA_B latches an internal fault (the gateway's enabling resets it)",
              rule=Rule(NEXT_CYCLE_S, (DRIVE, GATEWAY))),
    ]
    inject, clear = tamper(2, "nan")
    out.append(Fault("load-cell-fails", "drives", inject, clear=clear, duration_s=0.2,
                     description="LA_J3's load cell reads NaN (open circuit): J1-J3 drive to its safe action",
                     rule=Rule(NEXT_CYCLE_S, (DRIVE, GATEWAY))))
    inject, clear = tamper(0, "stuck", value=0.0)
    out.append(Fault("load-cell-stuck-zero", "drives", inject, clear=clear, duration_s=0.2,
                     description="LA_A's load cell reads a plausible constant 0 N (amplifier stuck)",
                     rule=Rule(0.05, (DRIVE, GATEWAY))))
    return out
