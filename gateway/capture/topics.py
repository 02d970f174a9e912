"""Topic names and channel metadata keys, shared by the writer and every reader."""

from __future__ import annotations

RAW_KIND = "raw"
DECODED_KIND = "decoded"
TELEMETRY_KIND = "telemetry"

KIND_KEY = "heavylift.kind"
BUS_KEY = "heavylift.bus"
MESSAGE_KEY = "heavylift.message"
SOURCE_KEY = "heavylift.source"  # e.g. "socketcan:vcan0", or the candump device name


def raw_topic(bus: str) -> str:
    return f"/can/{bus}/raw"


def decoded_topic(bus: str, message: str) -> str:
    return f"/can/{bus}/{message}"
