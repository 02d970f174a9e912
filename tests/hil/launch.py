"""Start one `heavylift` subcommand with only that command's imports.

`python tests/hil/launch.py gateway --bus ...` is `heavylift gateway --bus ...`
with the same `register`/`run` code and the same logging setup as
`heavylift.gateway.cli.main`, minus importing every other subcommand (simulation,
experiments, plotting), which costs minutes inside the software-emulated
guest. Set HIL_LAUNCH=cli to run the installed `heavylift` entry point instead.

`launch.py --start-when FILE COMMAND ...` imports and parses first, then waits
until FILE exists before running the command: the expensive start-up of two
processes overlaps, and the bus traffic still starts only when the test says so.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
from importlib.metadata import entry_points


def main(argv: list[str]) -> int:
    gate = None
    if argv[:1] == ["--start-when"]:
        gate, argv = argv[1], argv[2:]
    if not argv:
        print("usage: launch.py [--start-when FILE] COMMAND [ARGS...]", file=sys.stderr)
        return 2
    command = argv[0]
    (entry,) = entry_points(group="heavylift.commands", name=command)
    module = entry.load()
    parser = argparse.ArgumentParser(prog="heavylift")
    parser.add_argument("-v", "--verbose", action="count", default=0)
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    module.register(subparsers)
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2) if args.verbose else logging.INFO,
        format="%(asctime)s %(levelname)-7s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    logging.getLogger("heavylift.launch").info("%s imported and ready", command)
    while gate is not None and not os.path.exists(gate):
        time.sleep(0.1)
    return int(args.handler(args) or 0)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
