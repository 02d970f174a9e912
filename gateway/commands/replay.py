"""`heavylift replay`: send a capture's raw frames back onto buses."""

from __future__ import annotations

import argparse
import signal
import sys
import threading

from heavylift.gateway.capture.bus_spec import parse_bus_arg
from heavylift.gateway.cli_args import CommandError, InputFile, Number


def register(subparsers) -> None:
    p = subparsers.add_parser("replay", help="play a capture's raw frames back onto CAN buses",
                              description="Send the raw frames of FILE.mcap with their recorded inter-frame timing "
                                          "(scaled by --speed), or as fast as the bus takes them (--fast). A bus "
                                          "given as NAME=INTERFACE:CHANNEL receives recorded bus NAME; one given "
                                          "without a name receives every other bus.")
    p.add_argument("file", type=InputFile("capture file (.mcap)"), help="capture file (.mcap)")
    p.add_argument("--bus", action="append", type=parse_bus_arg, default=[], required=True,
                   metavar="[NAME=]INTERFACE:CHANNEL", help="target bus; repeatable")
    pace = p.add_mutually_exclusive_group()
    pace.add_argument("--speed", type=Number("", 0.0, 1e6, above=True, kind="a time scale"), default=1.0,
                      help="time scale, 2 = twice as fast (default 1)")
    pace.add_argument("--fast", action="store_true", help="no pacing: as fast as the bus accepts frames")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import can

    from heavylift.gateway.capture.reader import CaptureReader
    from heavylift.gateway.capture.replay import replay

    unnamed = [b for b in args.bus if b.name is None]
    if len(unnamed) > 1:
        raise CommandError(f"{len(unnamed)} --bus without a NAME=; expected at most one (it takes every unmapped bus)")
    with CaptureReader(args.file) as reader:
        recorded = reader.buses
    for b in args.bus:
        # a name the capture does not have would replay nothing to that bus (every frame "unmapped")
        if b.name is not None and b.name not in recorded:
            raise CommandError(f"--bus {b.name}={b.source}: {args.file} has no bus {b.name!r}; expected one of "
                               f"{', '.join(recorded) or '(none: it holds no raw frames)'}, or INTERFACE:CHANNEL "
                               "without a name for every bus")
    opened: dict[str, can.BusABC] = {}

    def open_bus(spec):
        if spec.source not in opened:
            opened[spec.source] = can.Bus(interface=spec.interface, channel=spec.channel, fd=True)
        return opened[spec.source]

    stop = threading.Event()
    previous = {s: signal.signal(s, lambda *_: stop.set()) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        targets = {b.name: open_bus(b) for b in args.bus if b.name is not None}
        default = open_bus(unnamed[0]) if unnamed else None
        report = replay(args.file, targets, default=default, speed=None if args.fast else args.speed, stop=stop)
    except (can.CanError, OSError, ValueError) as exc:
        print(f"heavylift replay: {exc}", file=sys.stderr)
        return 1
    finally:
        for bus in opened.values():
            bus.shutdown()
        for s, h in previous.items():
            signal.signal(s, h)
    print(report.summary())
    return 1 if report.send_failures else 0
