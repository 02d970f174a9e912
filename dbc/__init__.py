"""The heavylift protocol: the DBC file and the codecs generated from it at load."""

from heavylift.dbc.codec import EncodeError, LayoutError, MessageCodec, SignalSpec
from heavylift.dbc.e2e import AliveCounter, E2EReceiver, E2EStatus
from heavylift.dbc.protocol import DEFAULT_DBC, BusSpec, Decoded, DecodeStatus, Protocol, load_protocol

__all__ = [
    "AliveCounter", "BusSpec", "DEFAULT_DBC", "Decoded", "DecodeStatus", "E2EReceiver", "E2EStatus",
    "EncodeError", "LayoutError", "MessageCodec", "Protocol", "SignalSpec", "load_protocol",
]
