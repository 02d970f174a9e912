"""What the families share: the drive buses' IDs, the stated times, bus fault injection."""

from __future__ import annotations

SP = {"base": "0x111-0x113", "end": "0x114-0x116"}
FB = {"base": "0x191-0x193", "end": "0x194-0x196"}
GATEWAY_TX = {"base": "0x000,0x111-0x113,0x281,0x311-0x313,0x701", "end": "0x000,0x114-0x116,0x281,0x314-0x316,0x701"}
STALE_S = 0.008
NEXT_CYCLE_S = 0.003


def bus_fault(specs: dict[str, list[str]]):
    """inject/clear installing seeded, strike-timed FaultInjectors on the named channels."""
    from heavylift.virtual_bus.rig.faults import injector

    return (lambda ctx: injector.install(ctx, specs)), (lambda ctx: injector.remove(ctx, specs))


def both(kind: str, table: dict[str, str], opts: str) -> dict[str, list[str]]:
    return {bus: [f"{kind}:ids={ids}{opts}"] for bus, ids in table.items()}
