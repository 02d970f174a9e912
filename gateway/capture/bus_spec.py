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
    from heavylift.gateway.config import unknown_interface

    name, sep, rest = text.partition("=")
    if not sep:
        name, rest = None, text
    interface, colon, channel = rest.partition(":")
    if not colon or not interface or not channel or (name is not None and not name):
        raise argparse.ArgumentTypeError(
            f"bus {text!r}: expected [NAME=]INTERFACE:CHANNEL, e.g. base=socketcan:vcan0 or virtual:0")
    problem = unknown_interface(interface)
    if problem:
        raise argparse.ArgumentTypeError(f"bus {text!r}: {problem}")
    return BusArg(name, interface, channel)


def mapping_arg(text: str) -> dict[str, str]:
    """An argparse type: `A=B` pairs, comma separated, to a dict (merge repeats with `merge`)."""
    out: dict[str, str] = {}
    for pair in text.split(","):
        key, sep, value = pair.partition("=")
        if not sep or not key or not value:
            raise argparse.ArgumentTypeError(f"{pair!r}: expected FROM=TO pairs, e.g. vcan0=base")
        out[key] = value
    return out


def merge(mappings) -> dict[str, str]:
    """The dicts of a repeated `mapping_arg` option, later ones winning; {} for None."""
    out: dict[str, str] = {}
    for mapping in mappings or ():
        out.update(mapping)
    return out


def parse_mapping(items, what: str) -> dict[str, str]:
    """`A=B` pairs (repeated or comma separated) to a dict."""
    try:
        return merge(mapping_arg(item) for item in items or ())
    except argparse.ArgumentTypeError as error:
        raise argparse.ArgumentTypeError(f"{what} {error}") from None
