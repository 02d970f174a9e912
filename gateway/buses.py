"""Open the logical buses ('base', 'end', 'tool') on python-can interfaces.

The one place that turns 'INTERFACE:CHANNEL' strings into `can.BusABC` objects,
so the gateway and the plant process never know which backend they run on.
Several logical buses may share one channel (bench tests at reduced rate): it
is opened once and shared.
"""

from __future__ import annotations

import can

from heavylift.gateway.config import ConfigError, parse_bus_spec


def open_buses(specs: dict[str, str], *, can_filters: dict[str, list[dict]] | None = None,
               receive_own_messages: bool = False) -> dict[str, can.BusABC]:
    opened: dict[str, can.BusABC] = {}
    buses: dict[str, can.BusABC] = {}
    try:
        for name, spec in specs.items():
            if spec in opened:
                buses[name] = opened[spec]
                continue
            interface, channel = parse_bus_spec(spec, key=f"bus {name}")
            shared = sum(1 for s in specs.values() if s == spec) > 1
            filters = None if shared or can_filters is None else can_filters.get(name)
            try:
                bus = can.Bus(interface=interface, channel=channel, fd=True, can_filters=filters,
                              receive_own_messages=receive_own_messages)
            except (can.CanError, OSError, ValueError, ImportError) as e:
                raise ConfigError(f"bus {name}", f"cannot open {spec}: {e}") from None
            opened[spec] = buses[name] = bus
    except BaseException:
        for bus in opened.values():
            bus.shutdown()
        raise
    return buses


def close_buses(buses: dict[str, can.BusABC]) -> None:
    for bus in {id(b): b for b in buses.values()}.values():
        bus.shutdown()


def exact_id_filters(ids: set[int]) -> list[dict]:
    """Kernel filters that pass exactly these standard IDs (SocketCAN applies them in the kernel)."""
    return [{"can_id": i, "can_mask": 0x7FF, "extended": False} for i in sorted(ids)]
