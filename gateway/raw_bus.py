"""The gateway's buses as raw frames: `(timestamp, arbitration_id, flags, data)` in, `(arbitration_id, data, flags)` out.

A python-can bus that carries raw frames natively (heavylift's in-process bus:
`recv_raw`, `send_raw`) is used as it is; any other goes through `RawBus`, which
converts at its `recv`/`send`. Flags: heavylift.dbc.frame_flags.
"""

from __future__ import annotations

import can

from heavylift.dbc.frame_flags import message_flags, message_of


class RawBus:
    """recv_raw/send_raw over a python-can bus's recv/send."""

    def __init__(self, bus: can.BusABC):
        self.bus = bus

    def recv_raw(self, timeout: float | None = None) -> tuple | None:
        msg = self.bus.recv(timeout)
        return None if msg is None else (msg.timestamp, msg.arbitration_id, message_flags(msg), bytes(msg.data))

    def send_raw(self, arbitration_id: int, data, flags: int) -> None:
        self.bus.send(message_of(0.0, arbitration_id, flags, data, is_rx=False))


def raw_view(bus: can.BusABC):
    """`bus` itself if it has recv_raw and send_raw, else a RawBus around it."""
    if callable(getattr(bus, "recv_raw", None)) and callable(getattr(bus, "send_raw", None)):
        return bus
    return RawBus(bus)
