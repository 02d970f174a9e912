"""`heavylift busload`: worst-case load of every bus from the DBC and the schedule."""

from __future__ import annotations

import json

from heavylift.dbc import load_protocol
from heavylift.dbc.busload import DESIGN_LIMIT, bus_loads, format_table
from heavylift.dbc.cycle_deadline import bus_deadlines, format_deadlines
from heavylift.gateway.cli_args import CommandError, InputFile, Number
from heavylift.gateway.config import _RANGES

RATE = Number("Hz", *_RANGES["controller.rate_hz"])  # the rates the gateway's configuration accepts


def register(subparsers) -> None:
    p = subparsers.add_parser("busload", help="worst-case bus load per bus from the DBC and the cyclic schedule")
    p.add_argument("--rate", type=RATE, default=1000.0, metavar="HZ", help="control cycle rate (default 1000)")
    p.add_argument("--dbc", type=InputFile("DBC file"), default=None,
                   help="DBC file (default: the packaged dbc/heavylift.dbc)")
    p.add_argument("--limit", type=Number("", 0.0, 1.0, above=True, kind="a fraction of the bus time"), default=DESIGN_LIMIT,
                   help="design limit as a fraction (default 0.60)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(handler=run)


def read_dbc(path):
    """The protocol of a DBC file; a file cantools cannot read is bad input, said in one line."""
    try:
        return load_protocol(path)
    except (OSError, UnicodeDecodeError) as error:
        raise CommandError(f"{path}: cannot read it ({error}); expected a DBC file") from None
    except Exception as error:  # noqa: BLE001 - cantools' parse errors, and the protocol's own checks
        detail = " ".join(str(error).split())[:120]
        raise CommandError(f"{path}: not a DBC this protocol can use ({type(error).__name__}: {detail}); "
                           "expected a DBC file like the packaged dbc/heavylift.dbc") from None


def run(args) -> int:
    protocol = read_dbc(args.dbc)
    loads = bus_loads(protocol, args.rate)
    deadlines = {d.bus: d for d in bus_deadlines(protocol, args.rate)}
    if args.json:
        print(json.dumps({b.bus: {"periodic_load": b.periodic_load, "worst_case_load": b.worst_case_load,
                                  "within_limit": b.within(args.limit),
                                  **({"compute_deadline_s": deadlines[b.bus].deadline_s} if b.bus in deadlines else {})}
                          for b in loads}, indent=2))
    else:
        print(format_table(loads, args.limit), end="")
        print("\n" + format_deadlines(list(deadlines.values())), end="")
    # a deadline at or below zero: the bus cannot carry SYNC and the setpoints' worst case in one period
    return 0 if all(b.within(args.limit) for b in loads) and all(d.deadline_s > 0 for d in deadlines.values()) else 1
