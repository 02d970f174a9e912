"""The gateway killed, restarted and re-synchronised."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.common import STALE_S
from heavylift.virtual_bus.rig.faults.rules import WATCHDOG, Fault, Rule


def gateway_faults(short: bool, payload: str = "light") -> list[Fault]:
    del payload  # these stated times do not depend on the arm's dynamics
    from heavylift.virtual_bus.rig.faults.hooks import kill_gateway, restart_gateway

    return [Fault("gateway-restart", "gateway", lambda ctx: kill_gateway(ctx.sim),
                  clear=lambda ctx: restart_gateway(ctx.sim), duration_s=0.2, recovery_s=1.6,
                  description="the gateway process is killed; 0.2 s later a new one starts and re-synchronises",
                  rule=Rule(STALE_S, (WATCHDOG,), reaction="drives time out, brake"))]
