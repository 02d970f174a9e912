"""`heavylift capture`: record CAN buses to MCAP, or recover a killed capture."""

from __future__ import annotations

import argparse
import logging
import os
import signal
import sys
import threading
from pathlib import Path

from heavylift.gateway.capture.bus_spec import parse_bus_arg
from heavylift.gateway.cli_args import CommandError, InputFile, Number, OutputFile, seconds
from heavylift.gateway.config import _RANGES

log = logging.getLogger("heavylift.capture")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "capture", help="record CAN buses to an MCAP file (raw frames, decoded DBC signals)",
        description="Record one or more buses from any python-can interface until SIGINT/SIGTERM or --duration. "
                    "With --recover, rewrite a capture whose writer was killed into a finalised file.")
    p.add_argument("--bus", action="append", type=parse_bus_arg, default=[], metavar="[NAME=]INTERFACE:CHANNEL",
                   help="a bus to record, e.g. base=socketcan:vcan0 (NAME defaults to CHANNEL); repeatable")
    p.add_argument("-o", "--output", type=OutputFile("capture file (.mcap)"),
                   help="output file (.mcap; an existing one is kept, moved aside to FILE.1.mcap, FILE.2.mcap, ...); "
                        "with --recover, the recovered copy")
    p.add_argument("--duration", type=seconds(), help="stop after this many seconds")
    rotate = p.add_mutually_exclusive_group()
    # the ranges of the gateway's [capture] keys: the writer needs at least four chunks per file
    rotate.add_argument("--max-size", type=Number("MB", *_RANGES["capture.max_size_mb"]), metavar="MB",
                        help="files FILE-0001.mcap, FILE-0002.mcap, ..., a new one at this size; numbered on after "
                             "any FILE-NNNN.mcap already there")
    rotate.add_argument("--rotate-seconds", type=Number("seconds", *_RANGES["capture.rotate_seconds"]), metavar="S",
                        help="files FILE-0001.mcap, ... as with --max-size, a new one every S seconds")
    p.add_argument("--no-decode", action="store_true", help="raw frames only, no decoded DBC channels")
    p.add_argument("--recover", type=InputFile("capture file (.mcap)"), metavar="FILE",
                   help="recover a truncated capture (no bus is opened)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    if args.recover is not None:
        return _recover(args)
    if not args.bus:
        raise CommandError("no bus to record; expected at least one --bus [NAME=]INTERFACE:CHANNEL (or --recover FILE)")
    if args.output is None:
        raise CommandError("no output file; expected -o FILE.mcap")
    names = [b.name or b.channel for b in args.bus]
    if len(set(names)) != len(names):
        raise CommandError(f"bus names {names} repeat; expected unique names: give them as NAME=INTERFACE:CHANNEL")
    return _capture(args, names)


def _recover(args: argparse.Namespace) -> int:
    from heavylift.gateway.capture.recover import recover_file

    from heavylift.gateway.capture.recover import recovered_path
    from heavylift.gateway.capture.segment import set_aside

    output = args.output if args.output is not None else recovered_path(args.recover)
    if output.resolve() == args.recover.resolve():
        raise CommandError(f"-o {output} is the file to recover; expected another path for the recovered copy")
    if output.is_dir():
        raise CommandError(f"-o {output} is a directory; expected a path for the recovered copy")
    report = recover_file(args.recover, output.with_name(output.name + ".new"), write_empty=False)
    if report.empty:
        raise CommandError(f"nothing recoverable in {args.recover} ({report.reason or 'no records'}); expected a "
                           "capture with at least one intact record; nothing was written")
    aside = set_aside(output)  # as a capture's -o: an earlier file of that name is kept
    os.replace(report.output, output)
    report.output = str(output)
    print(report.summary() + (f"; the earlier {output.name} kept as {aside}" if aside else ""))
    return 0


def _receive(name: str, bus, writer, stop: threading.Event, errors: list) -> None:
    import can

    try:
        while not stop.is_set():
            msg = bus.recv(0.1)
            if msg is not None:
                writer.write_frame(name, msg)
    except can.CanError as exc:
        errors.append(f"bus {name}: {exc}")
        log.error("bus %s stopped receiving: %s", name, exc)
        stop.set()


def _capture(args: argparse.Namespace, names: list[str]) -> int:
    import can

    from heavylift.gateway.capture.writer import CaptureWriter

    stop = threading.Event()
    previous = {s: signal.signal(s, lambda *_: stop.set()) for s in (signal.SIGINT, signal.SIGTERM)}
    buses = []
    try:
        for name, spec in zip(names, args.bus):
            try:
                buses.append(can.Bus(interface=spec.interface, channel=spec.channel, fd=True))
            except (can.CanError, ValueError, OSError, ImportError) as exc:
                print(f"heavylift capture: cannot open bus {name} ({spec.source}): {exc}", file=sys.stderr)
                return 1
        try:
            writer = CaptureWriter(
                args.output, names, decode=not args.no_decode,
                config={"command": "capture", "buses": {n: s.source for n, s in zip(names, args.bus)},
                        "duration": args.duration, "max_size_mb": args.max_size, "rotate_seconds": args.rotate_seconds},
                sources={n: s.source for n, s in zip(names, args.bus)},
                max_bytes=int(args.max_size * 1e6) if args.max_size else None, rotate_seconds=args.rotate_seconds)
        except OSError as exc:  # a directory in the way, no permission, ...: nothing was replaced
            print(f"heavylift capture: cannot write {args.output}: {exc}", file=sys.stderr)
            return 1
        errors: list[str] = []
        threads = [threading.Thread(target=_receive, args=(n, b, writer, stop, errors), name=f"recv {n}", daemon=True)
                   for n, b in zip(names, buses)]
        for t in threads:
            t.start()
        log.info("capturing %s to %s; Ctrl-C to stop", ", ".join(f"{n}={s.source}" for n, s in zip(names, args.bus)),
                 writer.stats.files[0])
        stop.wait(args.duration)
        stop.set()
        for t in threads:
            t.join()
        stats = writer.close()
    finally:
        for b in buses:
            b.shutdown()
        for s, h in previous.items():
            signal.signal(s, h)
    print(stats.report())
    if errors:
        print("\n".join(errors), file=sys.stderr)
        return 1
    if stats.dropped:
        print(f"heavylift capture: {stats.dropped} records were dropped (writer queue full)", file=sys.stderr)
        return 1
    return 0
