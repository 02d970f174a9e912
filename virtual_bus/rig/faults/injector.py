"""A bus fault injector that remembers when it first struck.

A fault drawn per frame (20 % of setpoints corrupted) starts doing harm only at
its first hit; timing detection from the injection instead would charge the
detectors for the dice. The medium passes the transmission's bus time to
`decide`, so the first strike time is exact.
"""

from __future__ import annotations

from heavylift.virtual_bus.fault_injection import FaultInjector, parse_fault


class TimedInjector(FaultInjector):
    def __init__(self, rules, *, seed: int = 0):
        super().__init__(rules, seed=seed)
        self.first_strike: float | None = None

    def decide(self, arbitration_id: int, node: str | None = None, t: float = 0.0):
        fault = super().decide(arbitration_id, node, t)
        if fault is not None and self.first_strike is None:
            self.first_strike = t
        return fault


def install(ctx, specs: dict[str, list[str]]) -> None:
    """Injectors on the named channels of ctx.sim, seeded from the campaign's seed."""
    for i, (channel, rules) in enumerate(specs.items()):
        injector = TimedInjector([parse_fault(r) for r in rules], seed=ctx.seed * 31 + i)
        ctx.state.setdefault("injectors", []).append(injector)
        ctx.state.setdefault("strikers", []).append(injector)
        ctx.sim.network.medium(channel).faults = injector


def remove(ctx, specs: dict[str, list[str]]) -> None:
    for channel in specs:
        ctx.sim.network.medium(channel).faults = None
