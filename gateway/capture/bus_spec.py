"""`[NAME=]INTERFACE:CHANNEL` bus arguments of the capture and replay commands."""

from __future__ import annotations

import argparse
from dataclasses import dataclass


@dataclass(frozen=True)
class BusArg:
    name: str | None  # None: not given
    interface: str
    channel: str

    @property
    def source(self) -> str:
        return f"{self.interface}:{self.channel}"


def parse_bus_arg(text: str) -> BusArg:
    name, sep, rest = text.partition("=")
    if not sep:
        name, rest = None, text
    interface, colon, channel = rest.partition(":")
    if not colon or not interface or not channel or (name is not None and not name):
        raise argparse.ArgumentTypeError(
            f"bus {text!r}: expected [NAME=]INTERFACE:CHANNEL, e.g. base=socketcan:vcan0 or virtual:0")
    return BusArg(name, interface, channel)


def parse_mapping(items, what: str) -> dict[str, str]:
    """`A=B` pairs (repeated or comma separated) to a dict."""
    out: dict[str, str] = {}
    for item in items or ():
        for pair in item.split(","):
            key, sep, value = pair.partition("=")
            if not sep or not key or not value:
                raise argparse.ArgumentTypeError(f"{what} {pair!r}: expected FROM=TO, e.g. vcan0=base")
            out[key] = value
    return out
