"""`heavylift bus`: serve a virtual CAN bus to other processes, inspect running ones.

    heavylift bus serve --channel base [--bitrate 1000000] [--data-bitrate 5000000]
                        [--clock sim|real] [--fault SPEC ...] [--seed N] [--no-stuffing]
    heavylift bus stats --channel base
    heavylift bus list

Processes join a served bus with python-can: can.Bus(interface="heavylift", channel="base").
"""

from __future__ import annotations

import argparse
import json
import signal
import sys

import can

from heavylift.gateway.cli_args import SEED, Number

BITRATE = Number("bit/s", 1_000, 100_000_000, integer=True)


def channel_name(text: str) -> str:
    """An argparse type: a name a served bus can have (wire.check_channel says what one must be)."""
    from heavylift.virtual_bus.wire import check_channel

    try:
        return check_channel(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("bus", help="serve or inspect a virtual CAN bus shared between processes")
    actions = parser.add_subparsers(dest="bus_command", metavar="ACTION")
    parser.set_defaults(handler=lambda args: (parser.print_help(), 2)[1])

    serve = actions.add_parser("serve", help="run a bus that processes join with can.Bus(interface='heavylift')")
    serve.add_argument("--channel", type=channel_name, required=True, help="bus name, e.g. base")
    serve.add_argument("--bitrate", type=BITRATE, default=1_000_000, help="nominal bitrate in bit/s (default 1000000)")
    serve.add_argument("--data-bitrate", type=BITRATE, default=5_000_000,
                       help="CAN FD data bitrate in bit/s (default 5000000)")
    serve.add_argument(
        "--clock",
        choices=("sim", "real"),
        default="sim",
        help="sim: carry frames as fast as possible on a simulated bus clock; real: pace the bus to the wall clock",
    )
    serve.add_argument(
        "--fault",
        action="append",
        default=[],
        metavar="SPEC",
        help="inject faults, e.g. drop:ids=0x180-0x1FF:p=0.1, delay:ids=0x201:seconds=0.002, corrupt:p=0.01:bits=2, error:p=0.05",
    )
    serve.add_argument("--seed", type=SEED, default=0, help="seed of the fault injection (default 0)")
    serve.add_argument("--no-stuffing", action="store_true", help="frame times without stuff bits (default: worst case)")
    serve.set_defaults(handler=_serve)

    stats = actions.add_parser("stats", help="load and per-ID statistics of a running bus")
    stats.add_argument("--channel", type=channel_name, required=True)
    stats.add_argument("--json", action="store_true", help="print the statistics as JSON")
    stats.set_defaults(handler=_stats)

    listing = actions.add_parser("list", help="buses running on this host")
    listing.set_defaults(handler=_list)


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def _serve(args: argparse.Namespace) -> int:
    from heavylift.virtual_bus.fault_injection import FaultInjector, parse_fault
    from heavylift.virtual_bus.server import BusServer

    try:
        rules = [parse_fault(spec) for spec in args.fault]
        server = BusServer(
            args.channel,
            bitrate=args.bitrate,
            data_bitrate=args.data_bitrate,
            clock=args.clock,
            faults=FaultInjector(rules, seed=args.seed) if rules else None,
            stuffing=not args.no_stuffing,
        )
    except ValueError as error:  # a fault spec, or faults that do not fit the clock
        print(f"heavylift bus serve: {error}", file=sys.stderr)
        return 2
    try:
        server.open()
    except RuntimeError as error:
        print(f"heavylift bus serve: {error}", file=sys.stderr)
        return 1
    signal.signal(signal.SIGTERM, _interrupt)
    # one line on stdout when ready: scripts and tests wait for it instead of sleeping
    print(
        f"heavylift bus {args.channel!r} serving on {server.address.replace(chr(0), '@')} "
        f"({args.clock} clock, {args.bitrate} bit/s, data {args.data_bitrate} bit/s)",
        flush=True,
    )
    try:
        server.serve()
    except KeyboardInterrupt:
        pass
    finally:
        server.close()
    return 0


def _stats(args: argparse.Namespace) -> int:
    from heavylift.virtual_bus.client import RemoteLink

    try:
        link = RemoteLink(args.channel, node="heavylift-bus-stats", receive=False)
    except can.CanInitializationError as error:
        print(f"heavylift bus stats: {error}", file=sys.stderr)
        return 1
    try:
        statistics = link.statistics()
    finally:
        link.close()
    print(json.dumps(statistics.to_dict(), indent=2) if args.json else statistics.format_table())
    return 0


def _list(args: argparse.Namespace) -> int:
    from heavylift.virtual_bus.server import running_channels

    channels = running_channels()
    if not channels:
        print("no heavylift buses running (start one with: heavylift bus serve --channel NAME)")
    for channel in channels:
        print(channel)
    return 0
