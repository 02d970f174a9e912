"""The live view: a Foxglove WebSocket server that publishes what the capture records, as it happens.

`heavylift gateway --live [HOST:]PORT` (and `heavylift sim` / `heavylift plant`) start a `LiveServer`
beside (or instead of) the capture: the same producer calls (`write_raw`, `add_telemetry`, from
`capture.inbox.Inbox`), the same channels (`capture.channels`: `/can/<bus>/raw`, `/can/<bus>/<MESSAGE>`,
`/controller/state`, `/tf`) with the same schemas and bytes, so a Foxglove layout works on a running
machine and on a file alike. The server is foxglove-sdk's (the `foxglove.websocket.v1` messages; 0.30
negotiates them under their new name, `foxglove.sdk.v1`).

Never blocking the cycle: a producer call appends to a bounded FIFO and returns (the capture's `Inbox`,
about 0.1 us); when the FIFO is full the record is refused and counted. A thread of the server's own
takes the records in batches and, only while some client is subscribed to something, encodes them with
the capture's recorder (`capture.recorder.Recorder` into a `ChunkBuffer`, the capture's exact bytes) and
logs each to its Foxglove channel. The SDK queues at most `message_backlog_size` messages per client and
drops a slow client's oldest ones (its control queue full, it disconnects the client): a client that
never reads makes nothing wait. What the live view costs in CPU: docs/live.md.

foxglove is imported only when a server starts: the daemon without --live stays light.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

DEFAULT_HOST = "127.0.0.1"  # the vessel's own computer: a remote viewer is an explicit choice (HOST:PORT)
DEFAULT_PORT = 8765  # Foxglove's default WebSocket port
DEFAULT_ADDRESS = f"{DEFAULT_HOST}:{DEFAULT_PORT}"


@dataclass(frozen=True)
class LiveAddress:
    host: str
    port: int

    def __str__(self) -> str:
        return f"{self.host}:{self.port}"


def live_address(text: str) -> LiveAddress:
    """`--live`'s value: PORT or HOST:PORT (argparse type: a bad one is the command's one error line)."""
    host, sep, port_text = text.rpartition(":")
    if not sep:
        host = DEFAULT_HOST
    host = host.strip("[]")  # [::1]:8765
    expected = "expected [HOST:]PORT with a port in 1..65535, like 8765 or 127.0.0.1:8765"
    if sep and not host:
        raise argparse.ArgumentTypeError(f"{text!r} has no host before ':'; {expected}")
    if not port_text.isdigit() or not 1 <= int(port_text) <= 65535:
        raise argparse.ArgumentTypeError(f"{text!r} has no port {port_text!r} in 1..65535; {expected}")
    return LiveAddress(host, int(port_text))


def add_live(parser) -> None:
    """The --live option of every command that can serve a live view."""
    parser.add_argument("--live", nargs="?", const=live_address(DEFAULT_ADDRESS), type=live_address, default=None,
                        metavar="[HOST:]PORT",
                        help="serve a live view to Foxglove (ws://HOST:PORT, foxglove.websocket.v1; default "
                             f"{DEFAULT_ADDRESS}): the capture's channels, as they happen")


class FanOut:
    """The producer calls of several sinks (a capture and a live server) as one."""

    def __init__(self, sinks):
        self._sinks = tuple(sinks)

    def write_raw(self, bus, timestamp, frame_id, data, flags, rx, dlc=None) -> None:
        for sink in self._sinks:
            sink.write_raw(bus, timestamp, frame_id, data, flags, rx, dlc)

    def add_telemetry(self, topic, timestamp_ns, values, schema=None) -> None:
        for sink in self._sinks:
            sink.add_telemetry(topic, timestamp_ns, values, schema)


def fan_out(*sinks):
    """One sink for the producer calls of every sink given (None: left out); None when there is none."""
    present = [s for s in sinks if s is not None]
    if not present:
        return None
    return present[0] if len(present) == 1 else FanOut(present)


def start_live(address: LiveAddress | None, buses=(), *, protocol=None):
    """The live server (`server.LiveServer`) of a command's --live; None without it. The server, the capture's
    encoders and foxglove are imported here: without --live a command loads none of them."""
    if address is None:
        return None
    from heavylift.gateway.live.server import LiveServer

    return LiveServer(address, buses, protocol=protocol)


__all__ = ["DEFAULT_ADDRESS", "FanOut", "LiveAddress", "add_live", "fan_out", "live_address", "start_live"]
