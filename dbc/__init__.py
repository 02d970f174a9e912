"""The heavylift protocol and the machine it connects.

    heavylift.dbc   every frame of the system; codecs generated from it at load (protocol.py, codec.py)
    machine.toml    the machine: joints, drives and their buses and signals, sensors, payloads (machine.py)
    model/          the robot model (MJCF) the control law and the simulated plant are built from
    enums.py        the DBC's value tables, generated (generate_enums.py)
    e2e.py          alive counters; busload.py, frame_time.py, cycle_deadline.py the bus budget

The protocol's names below load on first use (PEP 562): a module that needs only
the machine description does not import cantools.
"""

from importlib import import_module

from heavylift.dbc.native import select

select()  # compiled modules or their pure-Python sources, decided before any of this package's modules load

_EXPORTS = {
    "EncodeError": "codec", "LayoutError": "codec", "MessageCodec": "codec", "SignalSpec": "codec",
    "AliveCounter": "e2e", "E2EReceiver": "e2e", "E2EStatus": "e2e",
    "DEFAULT_DBC": "protocol", "BusSpec": "protocol", "Decoded": "protocol", "DecodeStatus": "protocol",
    "Protocol": "protocol", "load_protocol": "protocol",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
