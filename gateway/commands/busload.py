"""`heavylift busload`: worst-case load of every bus from the DBC and the schedule."""

from __future__ import annotations

import json

from heavylift.dbc import load_protocol
from heavylift.dbc.busload import DESIGN_LIMIT, bus_loads, format_table
from heavylift.dbc.cycle_deadline import bus_deadlines, format_deadlines


def register(subparsers) -> None:
    p = subparsers.add_parser("busload", help="worst-case bus load per bus from the DBC and the cyclic schedule")
    p.add_argument("--rate", type=float, default=1000.0, metavar="HZ", help="control cycle rate (default 1000)")
    p.add_argument("--dbc", default=None, help="DBC file (default: the packaged dbc/heavylift.dbc)")
    p.add_argument("--limit", type=float, default=DESIGN_LIMIT, help="design limit as a fraction (default 0.60)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(handler=run)


def run(args) -> int:
    protocol = load_protocol(args.dbc)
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
