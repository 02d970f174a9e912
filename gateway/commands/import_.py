"""`heavylift import`: a candump log into a capture file."""

from __future__ import annotations

import argparse

from heavylift.gateway.capture.bus_spec import mapping_arg, merge
from heavylift.gateway.cli_args import InputFile, OutputFile
from heavylift.gateway.progress import Progress, add_progress


def register(subparsers) -> None:
    p = subparsers.add_parser("import", help="convert a candump -L log into an MCAP capture",
                              description="Read a can-utils candump log and write it as a capture: one raw channel "
                                          "per device (bus), plus decoded DBC channels. Lines that do not start "
                                          "with '(' (comments, blank lines) are skipped, as canplayer skips them.")
    p.add_argument("log", type=InputFile("candump log"), help="candump log (IN.log)")
    p.add_argument("-o", "--output", type=OutputFile("capture file (.mcap)"), required=True,
                   help="capture file to write (.mcap; an existing one is kept, moved aside to FILE.1.mcap, ...)")
    p.add_argument("--bus-map", action="append", type=mapping_arg, metavar="DEVICE=BUS",
                   help="bus name for a device, e.g. vcan0=base; repeatable or comma separated")
    p.add_argument("--no-decode", action="store_true", help="raw frames only")
    p.add_argument("--skip-invalid", action="store_true",
                   help="write the valid frames of a log with invalid lines, and count the rest (default: write "
                        "nothing, name every invalid line)")
    add_progress(p)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from heavylift.gateway.capture.candump_convert import import_candump

    # by the log's bytes: it is read twice (checked, then written), so the total is twice its size
    with Progress(2 * args.log.stat().st_size / 1e6, mode=args.progress, desc="heavylift import", unit="MB",
                  decimals=1) as progress:
        progress.update(0.0)
        stats = import_candump(args.log, args.output, bus_map=merge(args.bus_map), decode=not args.no_decode,
                               skip_invalid=args.skip_invalid, on_bytes=lambda n: progress.advance(n / 1e6))
    print(stats.report())
    return 0
