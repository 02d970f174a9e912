"""`heavylift import`: a candump log into a capture file."""

from __future__ import annotations

import argparse
from pathlib import Path

from heavylift.gateway.capture.bus_spec import parse_mapping


def register(subparsers) -> None:
    p = subparsers.add_parser("import", help="convert a candump -L log into an MCAP capture",
                              description="Read a can-utils candump log and write it as a capture: one raw channel "
                                          "per device (bus), plus decoded DBC channels.")
    p.add_argument("log", type=Path, help="candump log (IN.log)")
    p.add_argument("-o", "--output", type=Path, required=True, help="capture file to write (.mcap)")
    p.add_argument("--bus-map", action="append", metavar="DEVICE=BUS",
                   help="bus name for a device, e.g. vcan0=base; repeatable or comma separated")
    p.add_argument("--no-decode", action="store_true", help="raw frames only")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from heavylift.gateway.capture.candump import CandumpFormatError
    from heavylift.gateway.capture.candump_convert import import_candump

    try:
        stats = import_candump(args.log, args.output, bus_map=parse_mapping(args.bus_map, "--bus-map"),
                               decode=not args.no_decode)
    except CandumpFormatError as exc:
        print(f"heavylift import: {args.log}: {exc}")
        return 1
    print(stats.report())
    return 0
