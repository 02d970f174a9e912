"""Checked arguments for the `heavylift` commands, and the one place a bad input becomes one line.

The rule for every command: bad input gets one line on stderr, `heavylift <command>: <what was
wrong>; expected <what>`, exit code 2, no traceback, and no output touched. So:

- every number a command takes is a `Number` (finite, in a stated range) and every path an
  `InputFile`, `OutputFile` or `OutputDir`: argparse rejects a bad value before any work starts,
  through `CommandParser.error`, which prints that one line (not argparse's usage block);
- what can only be found later is raised as `CommandError` (or one of the library errors that
  already name the problem: `one_line` knows them) and `heavylift.gateway.cli.main` prints it.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path

EXIT_BAD_INPUT = 2


class CommandError(Exception):
    """Bad input found after parsing; the message is 'what was wrong; expected what'."""


class CommandParser(argparse.ArgumentParser):
    """argparse with one-line errors: `heavylift busload: argument --rate: ...` and exit 2."""

    def error(self, message: str):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: {message}\n")

    def parse_args(self, args=None, namespace=None):
        # left-over arguments are found by the top parser: name the command they were given to
        parsed, extras = self.parse_known_args(args, namespace)
        if extras:
            prog = getattr(parsed, "command_prog", self.prog)
            self.exit(EXIT_BAD_INPUT, f"{prog}: unrecognized arguments: {' '.join(extras)}; expected none "
                                      f"(see {prog} --help)\n")
        return parsed


def _number_text(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else f"{x:g}"


@dataclass(frozen=True)
class Number:
    """A finite number (an integer with `integer=True`) in [minimum, maximum]; `above=True` makes the
    minimum exclusive. The bounds are attributes, so tests can probe every option at its edges."""

    unit: str  # what it counts, for the message: "seconds", "Hz", "bit/s", ...
    minimum: float | None = None
    maximum: float | None = None
    above: bool = False
    integer: bool = False
    kind: str | None = None  # the message's noun instead of "a number of <unit>"

    @property
    def __name__(self) -> str:  # argparse names a type by it
        return "integer" if self.integer else "number"

    @property
    def expected(self) -> str:
        kind = self.kind or f"{'a whole number' if self.integer else 'a number'} of {self.unit}"
        low, high = self.minimum, self.maximum
        if low is not None and high is not None:
            return f"{kind} in {'(' if self.above else '['}{_number_text(low)}, {_number_text(high)}]"
        if low is not None:
            return f"{kind} {'>' if self.above else '>='} {_number_text(low)}"
        return kind if high is None else f"{kind} <= {_number_text(high)}"

    def __call__(self, text: str):
        try:
            value = int(text, 10) if self.integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if self.integer else 'a number'}; "
                                             f"expected {self.expected}") from None
        if not self.integer and not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{text} is not a finite number; expected {self.expected}")
        low_ok = (self.minimum is None or value > self.minimum if self.above
                  else self.minimum is None or value >= self.minimum)
        if not low_ok or (self.maximum is not None and value > self.maximum):
            shown = text if len(text) <= 30 else text[:27] + "..."
            raise argparse.ArgumentTypeError(f"{shown} is out of range; expected {self.expected}")
        return value


def seconds(maximum: float = 1e7, *, zero: bool = False) -> Number:
    """A duration: > 0 s (>= 0 with zero=True), at most `maximum` (default 1e7 s, 115 days)."""
    return Number("seconds", 0.0, maximum, above=not zero)


SEED = Number("", 0, 2**32 - 1, integer=True, kind="a seed")  # numpy's generators take non-negative seeds


def _check_text(text: str, what: str) -> Path:
    if not text:
        raise argparse.ArgumentTypeError(f"an empty path; expected {what}")
    if "\0" in text:
        raise argparse.ArgumentTypeError(f"{text!r} holds a NUL byte; expected {what}")
    return Path(text)


@dataclass(frozen=True)
class InputFile:
    """An existing, readable regular file (or device/pipe: anything but a directory)."""

    what: str  # "capture file (.mcap)"

    @property
    def __name__(self) -> str:
        return "path"

    def __call__(self, text: str) -> Path:
        path = _check_text(text, f"a {self.what}")
        if not path.exists():
            raise argparse.ArgumentTypeError(f"{text}: no such file; expected an existing {self.what}")
        if path.is_dir():
            raise argparse.ArgumentTypeError(f"{text} is a directory; expected a {self.what}")
        if not os.access(path, os.R_OK):
            raise argparse.ArgumentTypeError(f"{text} is not readable; expected a readable {self.what}")
        return path


def _writable_folder(folder: Path, text: str, what: str) -> None:
    """The nearest existing ancestor of `folder` must be a writable directory."""
    probe = folder
    while not probe.exists():
        if probe.parent == probe:
            break
        probe = probe.parent
    if not probe.is_dir():
        raise argparse.ArgumentTypeError(f"{text}: {probe} is not a directory; expected {what}")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{text}: {probe} is not writable; expected {what}")


@dataclass(frozen=True)
class OutputFile:
    """A file to write, in an existing writable folder. Whether the file itself may be replaced is the
    writer's business (captures are never replaced: the old one is moved aside). `text=True` gives the
    argument back as given (a str) instead of a Path."""

    what: str
    text: bool = False

    @property
    def __name__(self) -> str:
        return "path"

    def __call__(self, text: str) -> Path | str:
        path = _check_text(text, f"a path for the {self.what}")
        parent = path.parent
        if not parent.is_dir():
            expected = f"a path for the {self.what} in an existing folder"
            if parent.exists():
                raise argparse.ArgumentTypeError(f"{text}: {parent} is not a directory; expected {expected}")
            raise argparse.ArgumentTypeError(f"{text}: folder {parent} does not exist; expected {expected}")
        _writable_folder(parent, text, f"a path for the {self.what} in a writable folder")
        return text if self.text else path


@dataclass(frozen=True)
class OutputDir:
    """A folder to write into: an existing directory, or one that can be created."""

    what: str

    @property
    def __name__(self) -> str:
        return "path"

    def __call__(self, text: str) -> Path:
        path = _check_text(text, f"a folder for the {self.what}")
        if path.exists() and not path.is_dir():
            raise argparse.ArgumentTypeError(f"{text} is not a directory; expected a folder for the {self.what}")
        _writable_folder(path, text, f"a writable folder for the {self.what}")
        return path


def one_line(exc: BaseException) -> str | None:
    """The one-line message of a known bad-input error, None for anything else (a bug: let it show)."""
    if isinstance(exc, CommandError):
        return str(exc)
    if isinstance(exc, OSError) and exc.strerror:
        where = f"{exc.filename}: " if exc.filename else ""
        return f"{where}{exc.strerror}; expected a path this command can read or write"
    import can  # the known library errors; imported late: `heavylift --help` stays quick

    from heavylift.gateway.capture.candump import CandumpFormatError
    from heavylift.gateway.capture.reader import NotFinalisedError
    from heavylift.gateway.config import ConfigError
    from heavylift.gateway.friction_file import FrictionFileError

    if isinstance(exc, (ConfigError, CandumpFormatError, NotFinalisedError, FrictionFileError,
                        can.CanInitializationError)):
        return str(exc)
    return None


def printable(text: str) -> str:
    """`text` on one line of printable characters (a garbled file's bytes can end up in a message)."""
    return "".join(c if c.isprintable() else ("\\x%02x" % ord(c) if ord(c) < 256 else "?") for c in
                   " ".join(text.splitlines()))


def report(prog: str, exc: BaseException) -> int | None:
    """Print `exc` as the command's one error line and return the exit code; None if it is not known."""
    text = one_line(exc)
    if text is None:
        return None
    print(f"{prog}: {printable(text)}", file=sys.stderr)
    return EXIT_BAD_INPUT
