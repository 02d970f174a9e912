"""Emergency stop at seeded moments, and while the gateway enables the drives."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.rules import DRIVE, GATEWAY, Fault, Rule


def estop_faults(short: bool, payload: str = "light") -> list[Fault]:
    del payload  # these stated times do not depend on the arm's dynamics
    def inject(ctx):
        ctx.sim.host.operator.estop = True

    def clear(ctx):
        ctx.sim.host.operator.estop = False

    out = [Fault(f"estop-{i + 1}", "estop", inject, clear=clear, duration_s=0.2,
                 description="the operator hits the emergency stop mid-maneuver, releases it after 0.2 s",
                 rule=Rule(0.02, (GATEWAY, DRIVE)))
           for i in range(1 if short else 3)]
    if not short:
        out.append(Fault("estop-while-enabling", "estop", inject, clear=clear, duration_s=0.2, at=0.003,
                         fresh_start=True, recovery_s=1.6,
                         description="the e-stop at 3 ms, while the gateway enables the drives",
                         rule=Rule(0.02, (GATEWAY, DRIVE))))
    return out
