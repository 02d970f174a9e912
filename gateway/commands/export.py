"""`heavylift export`: a capture's raw frames as a candump log."""

from __future__ import annotations

import argparse

from heavylift.gateway.capture.bus_spec import mapping_arg, merge
from heavylift.gateway.cli_args import InputFile, OutputFile
from heavylift.gateway.progress import Progress, add_progress


def register(subparsers) -> None:
    p = subparsers.add_parser("export", help="write a capture's raw frames as a candump -L log",
                              description="Write the raw frames of FILE.mcap, in recording order, in can-utils' "
                                          "candump log format (replayable with canplayer).")
    p.add_argument("file", type=InputFile("capture file (.mcap)"), help="capture file (.mcap)")
    p.add_argument("--candump", type=OutputFile("candump log"), required=True, metavar="OUT.log",
                   help="the log to write (replaced only once the whole log is written)")
    p.add_argument("--bus-map", action="append", type=mapping_arg, metavar="BUS=DEVICE",
                   help="device name for a bus, e.g. base=vcan0 (default: the device it was imported from, "
                        "else the bus name); repeatable or comma separated")
    p.add_argument("--legacy-fd-flags", action="store_true",
                   help="write FD flags without CANFD_FDF (##1 for BRS, as can-utils before 2023)")
    add_progress(p)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from heavylift.gateway.capture.candump import LogStyle, METADATA_RECORD
    from heavylift.gateway.capture.candump_convert import export_candump
    from heavylift.gateway.capture.reader import CaptureReader

    style = None
    if args.legacy_fd_flags:
        with CaptureReader(args.file) as reader:
            style = LogStyle.from_record(reader.metadata().get(METADATA_RECORD))
        style.fd_flags_fdf = False
    with Progress(0, mode=args.progress, desc="heavylift export", unit="frames") as progress:
        progress.update(0.0)

        def on_frames(done: int, total: int) -> None:
            progress.total = float(total)  # from the capture's summary, known once it is open
            progress.update(float(done))

        n = export_candump(args.file, args.candump, bus_map=merge(args.bus_map), style=style, on_frames=on_frames)
    print(f"wrote {n} frames to {args.candump}")
    return 0
