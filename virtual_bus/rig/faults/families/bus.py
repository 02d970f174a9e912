"""Bus-off of the gateway and of a drive, and recovery."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.common import GATEWAY_TX, STALE_S, bus_fault
from heavylift.virtual_bus.rig.faults.rules import GATEWAY, WATCHDOG, Fault, Rule


def bus_faults(short: bool, payload: str = "light") -> list[Fault]:
    """Bus-off: every transmission of one node fails (CAN error frames). With CAN error
    confinement in the medium the node goes error-passive, then bus-off; recovery follows
    (128 x 11 recessive bits, automatic). The check holds the medium to it: the node was
    seen bus-off during the fault and is error-active again at the end.

    In the simulation every plant-side node shares one port per bus, so "LA_J3 bus-off"
    takes the whole plant side of the base bus off: harsher than one drive, same rule."""
    del payload  # these stated times do not depend on the arm's dynamics
    out = []
    specs = {"end": [f"error:ids={GATEWAY_TX['end']}:p=1"]}
    inject, clear = bus_fault(specs)
    out.append(Fault("bus-off-gateway", "bus", _watching(inject, "gateway", "end"), clear=clear, duration_s=0.2,
                     description="the gateway's transmissions on the end bus all fail (transceiver fault)",
                     rule=Rule(STALE_S, (WATCHDOG, GATEWAY)), check=_bus_off_and_back))
    inject, clear = bus_fault({"base": ["error:ids=0x193,0x713:p=1"]})
    out.append(Fault("bus-off-drive", "bus", _watching(inject, "plant", "base"), clear=clear, duration_s=0.2,
                     description="LA_J3's transmissions all fail",
                     rule=Rule(STALE_S, (GATEWAY,)), check=_bus_off_and_back))
    return out


class _ErrorStateWatch:
    """Samples one node's CAN error state every cycle."""

    def __init__(self, bus):
        self.bus, self.states = bus, []

    def __call__(self, sim) -> None:
        state = self.bus.error_state.value
        if not self.states or self.states[-1] != state:
            self.states.append(state)


def _watching(inject, node: str, channel: str):
    def wrapped(ctx):
        buses = ctx.sim.gateway.buses if node == "gateway" else ctx.sim.plant_buses
        ctx.state["error_watch"] = watch = _ErrorStateWatch(buses[channel])
        ctx.actors.append(watch)
        inject(ctx)
    return wrapped


def _bus_off_and_back(ctx) -> tuple[list[str], list[str]]:
    states = ctx.state["error_watch"].states
    failures = []
    if "bus-off" not in states:
        failures.append("the node never went bus-off")
    if states and states[-1] != "error-active":
        failures.append(f"the node ended {states[-1]}, not error-active")
    episodes = states.count("bus-off")
    return failures, [f"bus-off {episodes} times during the fault, recovering automatically after each; "
                      f"{states[-1] if states else '?'} at the end"]
