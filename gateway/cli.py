"""The `heavylift` command: its subcommands are the `heavylift.commands` entry points.

Each entry point names a module with `register(subparsers)`, which adds the
command's parser and sets `handler=` to a function of the parsed arguments that
returns an exit code. The gateway's own commands and the simulated vessel's plug
in the same way, so the daemon's package never imports the simulation.

Bad input is one line on stderr and exit code 2, never a traceback (see cli_args):
argparse's errors through `CommandParser`, a handler's through `cli_args.report`.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Iterator, Sequence
from importlib.metadata import entry_points

from heavylift.gateway.cli_args import EXIT_BAD_INPUT, CommandParser, printable, report

COMMAND_GROUP = "heavylift.commands"


def build_parser() -> argparse.ArgumentParser:
    parser = CommandParser(
        prog="heavylift",
        description="Fieldbus gateway, drive firmware host and simulator for a six-joint heavy-lift manipulator.",
    )
    parser.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for entry in sorted(entry_points(group=COMMAND_GROUP), key=lambda e: e.name):
        entry.load().register(subparsers)
    for sub in subcommand_parsers(parser):
        sub.set_defaults(command_prog=sub.prog)  # the deepest parser's wins: "heavylift bus serve"
    return parser


def subcommand_parsers(parser: argparse.ArgumentParser) -> Iterator[argparse.ArgumentParser]:
    """Every parser below `parser`, depth first (`heavylift bus`, `heavylift bus serve`, ...)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in dict.fromkeys(action.choices.values()):  # aliases map to the same parser
                yield sub
                yield from subcommand_parsers(sub)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as done:  # --help (0), or a bad argument (2) whose one line CommandParser printed
        return done.code if isinstance(done.code, int) else EXIT_BAD_INPUT
    if args.command is None:
        parser.print_help()
        return EXIT_BAD_INPUT
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2) if args.verbose else logging.INFO,
        format="%(asctime)s %(levelname)-7s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    prog = getattr(args, "command_prog", "heavylift")
    try:
        return int(args.handler(args) or 0)
    except SystemExit as done:  # a handler's SystemExit("heavylift x: ..."): the same one line
        if isinstance(done.code, int) or done.code is None:
            raise
        text = str(done.code)
        print(printable(text if text.startswith("heavylift") else f"{prog}: {text}"), file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as error:  # noqa: BLE001 - known bad-input errors become one line; the rest propagate
        code = report(prog, error)
        if code is None:
            raise
        return code


if __name__ == "__main__":
    sys.exit(main())
