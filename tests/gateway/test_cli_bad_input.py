"""Every `heavylift` command, fed bad input: bad paths, bad numbers (0, negative, nan, inf, huge), bad names.

The rule (gateway/cli_args.py): exit code 2, one line on stderr, `heavylift <command>: <what was wrong>`
naming what was expected, no traceback, and nothing written or changed (an existing output keeps its
bytes). The commands are enumerated from the `heavylift.commands` entry points and the parsers they
register, so a new command, sub-command or option is covered at once or fails here asking for cases:

- every numeric option must be a `cli_args.Number` (then it is probed below its minimum, above its
  maximum, with nan, inf and a non-number) or be listed in HANDLER_CHECKED with cases;
- every path option is probed by its type (`InputFile`: missing, a directory; `OutputFile`: a missing
  folder, a file as the folder; `OutputDir`: a file, a file as the folder);
- every option with choices gets a name it does not know;
- every command needs its own cases in CASES (bad files, bad combinations, names found wrong only when
  the command runs).

In process (`main([...])` with capsys) except one subprocess check of the installed entry point.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import re
import socket
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import can
import pytest

from heavylift.gateway.cli import COMMAND_GROUP, build_parser, main, subcommand_parsers
from heavylift.gateway.cli_args import InputFile, Number, OutputDir, OutputFile

PARSER = build_parser()
PARSERS = {p.prog: p for p in subcommand_parsers(PARSER)}
GOLDEN = Path(__file__).parents[1] / "capture" / "data" / "golden_candump.log"
# an error line names what was expected (argparse's own say it as "choose from", "required", ...)
NAMES_EXPECTED = re.compile(r"expected|choose from|are required|unrecognized arguments|valid kinds: |use auto, none or a list")


def _has_subcommands(parser) -> bool:
    return any(isinstance(a, argparse._SubParsersAction) for a in parser._actions)


def _words(prog: str) -> list[str]:
    return prog.split()[1:]


def _options(parser):
    """(option string or None for a positional, action) of every argument but --help."""
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        yield (action.option_strings[-1] if action.option_strings else None), action


class Files:
    """The inputs the cases point at, made once per test in its tmp_path."""

    def __init__(self, root: Path):
        from heavylift.gateway.capture import CaptureWriter

        self.root = root
        self.missing = root / "missing.mcap"
        self.dir = root / "adir"
        self.dir.mkdir()
        self.file = root / "afile.txt"
        self.file.write_text("a file, not a folder\n")
        self.under_file = self.file / "out.mcap"  # its folder is a regular file
        self.in_missing_dir = root / "no" / "such" / "out.mcap"
        self.random = root / "random.mcap"
        self.random.write_bytes(bytes((i * 7919 + 13) % 256 for i in range(4096)))
        self.empty = root / "empty.mcap"
        self.empty.write_bytes(b"")
        self.capture = root / "cap.mcap"
        with CaptureWriter(self.capture, ["base", "end"], decode=False, chunk_size=4096) as w:
            for i in range(400):
                w.write_frame_ns("base" if i % 2 else "end", 10**9 + i * 10**6,
                                 can.Message(arbitration_id=0x100 + i % 3, is_extended_id=False, data=bytes(8)))
        data = self.capture.read_bytes()
        self.truncated = root / "truncated.mcap"
        self.truncated.write_bytes(data[: len(data) // 2])
        from mcap.reader import make_reader

        with open(self.capture, "rb") as f:
            chunk = min(make_reader(f).get_summary().chunk_indexes, key=lambda c: c.chunk_start_offset)
        flipped = bytearray(data)
        flipped[chunk.chunk_start_offset + chunk.chunk_length - 10] ^= 0x20  # in its compressed data: the CRC fails
        self.flipped = root / "flipped.mcap"
        self.flipped.write_bytes(bytes(flipped))
        self.binary_log = root / "binary.log"
        self.binary_log.write_bytes(bytes(range(256)) * 4)
        self.latin1_log = root / "latin1.log"
        self.latin1_log.write_bytes(b"(1436509052.249713) vcan\xe9 123#00\n")
        self.comments_log = root / "comments.log"
        self.comments_log.write_text("# nothing recorded\n\n")
        self.bad_log = root / "bad.log"
        self.bad_log.write_text("(1.000000) vcan0 123#00\n(1.000100) vcan0 12#00\n(1.000200) vcan0 124#0\n")
        self.existing_log = root / "existing.log"
        self.existing_log.write_text("(1.000000) vcan0 7FF#01\n")  # an export that fails must leave it be
        self.existing_mcap = root / "existing.mcap"
        self.existing_mcap.write_bytes(b"yesterday's capture")
        self.bad_dbc = root / "bad.dbc"
        self.bad_dbc.write_bytes(b"\x00\x01 not a dbc\n")
        # a port something already listens on: --live there is bad input
        self.busy = socket.socket()
        self.busy.bind(("127.0.0.1", 0))
        self.busy.listen()
        self.busy_port = self.busy.getsockname()[1]
        self.toml = {}
        for name, text in {"bad": "[controller\npayload=", "interface": '[buses]\nbase = "nosuch:can0"\n',
                           "shared": '[buses]\nbase = "heavylift:x"\nend = "heavylift:x"\n',
                           "key": "[controller]\npayload = \"medium\"\n"}.items():
            self.toml[name] = root / f"{name}.toml"
            self.toml[name].write_text(text)

    def snapshot(self) -> dict:
        return {str(p.relative_to(self.root)): (hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "dir")
                for p in sorted(self.root.rglob("*"))}


# --plant-friction / --plant-variation (virtual_bus/commands add_plant_options): every command that has them,
# after the arguments it needs first
def plant_cases(*first: str) -> list[tuple[str, object, str]]:
    return [
        ("plant-friction-not-toml", lambda f: [*first, "--plant-friction", str(f.toml["bad"])], "not valid TOML"),
        ("plant-friction-not-a-friction-file", lambda f: [*first, "--plant-friction", str(f.toml["key"])],
         "controller: unknown table; expected [drives.<name>] or [plant]"),
        ("plant-variation-not-a-number", lambda f: [*first, "--plant-variation", "three"],
         "'three' is not a variation; expected 'nominal' or a seed in [0, 4294967295]"),
        ("plant-variation-negative", lambda f: [*first, "--plant-variation", "-3"], "expected 'nominal' or a seed"),
    ]


# --friction-file (virtual_bus/commands add_friction_file): the gateway's commissioned friction
def friction_file_cases(*first: str) -> list[tuple[str, object, str]]:
    return [
        ("friction-file-not-toml", lambda f: [*first, "--friction-file", str(f.toml["bad"])], "not valid TOML"),
        ("friction-file-not-a-friction-file", lambda f: [*first, "--friction-file", str(f.toml["key"])],
         "controller: unknown table; expected [drives.<name>] or [plant]"),
    ]


V = "virtual:cli-bad"  # a python-can virtual bus: opens in process, no server
GW_BUSES = ["--bus", "base=virtual:gw-a", "--bus", "end=virtual:gw-b", "--bus", "tool=virtual:gw-c"]


def _live_cases(before) -> list:
    """--live of a command, bad: `before(f)` the command's other arguments."""
    return [
        ("live-nonsense", lambda f: [*before(f), "--live", "nonsense"], "'nonsense' has no port 'nonsense' in 1..65535; "
                                                                       "expected [HOST:]PORT"),
        ("live-port-0", lambda f: [*before(f), "--live", "127.0.0.1:0"], "no port '0' in 1..65535"),
        ("live-port-out-of-range", lambda f: [*before(f), "--live", "70000"], "no port '70000' in 1..65535"),
        ("live-no-host", lambda f: [*before(f), "--live", ":8765"], "has no host before ':'"),
        ("live-port-in-use", lambda f: [*before(f), "--live", f"127.0.0.1:{f.busy_port}"],
         "cannot listen there"),
    ]


# (id, argv after the command words, text the error line must hold); argv is a function of Files
CASES: dict[str, list[tuple[str, object, str]]] = {
    "heavylift bus": [("unknown-action", lambda f: ["melt"], "invalid choice: 'melt'")],
    "heavylift bus serve": [
        ("channel-empty", lambda f: ["--channel", ""], "bad channel name ''"),
        ("channel-200-characters", lambda f: ["--channel", "c" * 200], "expected at most 93 bytes"),
        ("channel-slash", lambda f: ["--channel", "a/b"], "without white space or '/'"),
        ("channel-space", lambda f: ["--channel", "a b"], "without white space or '/'"),
        ("bitrate-0", lambda f: ["--channel", "x", "--bitrate", "0"], "expected a whole number of bit/s"),
        ("bitrate--5", lambda f: ["--channel", "x", "--bitrate", "-5"], "expected a whole number of bit/s"),
        ("fault-unknown", lambda f: ["--channel", "x", "--fault", "melt:p=1"], "drop, delay, corrupt, error"),
        ("fault-option", lambda f: ["--channel", "x", "--fault", "drop:q=1"], "expected key=value"),
        ("endless-babble-on-sim-clock", lambda f: ["--channel", "x", "--fault", "babble"], "expected end= on it"),
    ],
    "heavylift bus stats": [("channel-empty", lambda f: ["--channel", ""], "bad channel name ''")],
    "heavylift bus list": [("extra-argument", lambda f: ["x"], "unrecognized arguments: x")],
    "heavylift busload": [
        ("dbc-missing", lambda f: ["--dbc", str(f.missing)], "no such file"),
        ("dbc-directory", lambda f: ["--dbc", str(f.dir)], "is a directory"),
        ("dbc-garbage", lambda f: ["--dbc", str(f.bad_dbc)], "not a DBC this protocol can use"),
    ],
    "heavylift capture": [
        ("nothing-to-do", lambda f: [], "expected at least one --bus"),
        ("no-output", lambda f: ["--bus", V], "expected -o FILE.mcap"),
        ("bus-syntax", lambda f: ["--bus", "nocolon", "-o", str(f.root / "c.mcap")], "expected [NAME=]INTERFACE:CHANNEL"),
        ("bus-interface", lambda f: ["--bus", "base=nosuch:x", "-o", str(f.root / "c.mcap")],
         "unknown python-can interface 'nosuch'"),
        ("bus-names-repeat", lambda f: ["--bus", f"a={V}", "--bus", "a=virtual:other", "-o", str(f.root / "c.mcap")],
         "expected unique names"),
        ("output-folder-missing", lambda f: ["--bus", V, "-o", str(f.in_missing_dir)], "does not exist"),
        ("output-folder-is-a-file", lambda f: ["--bus", V, "-o", str(f.under_file)], "is not a directory"),
        ("recover-missing", lambda f: ["--recover", str(f.missing)], "no such file"),
        ("recover-directory", lambda f: ["--recover", str(f.dir)], "is a directory"),
        ("recover-random", lambda f: ["--recover", str(f.random)], "nothing recoverable"),
        ("recover-empty", lambda f: ["--recover", str(f.empty)], "nothing recoverable"),
        ("recover-onto-itself", lambda f: ["--recover", str(f.capture), "-o", str(f.capture)], "expected another path"),
        ("recover-onto-a-directory", lambda f: ["--recover", str(f.capture), "-o", str(f.dir)], "is a directory"),
    ],
    "heavylift export": [
        ("missing", lambda f: [str(f.missing), "--candump", str(f.existing_log)], "no such file"),
        ("directory", lambda f: [str(f.dir), "--candump", str(f.existing_log)], "is a directory"),
        ("random", lambda f: [str(f.random), "--candump", str(f.existing_log)], "is not an MCAP file"),
        ("empty", lambda f: [str(f.empty), "--candump", str(f.existing_log)], "is empty"),
        ("truncated", lambda f: [str(f.truncated), "--candump", str(f.existing_log)], "--recover"),
        ("bit-flipped", lambda f: [str(f.flipped), "--candump", str(f.existing_log)], "cannot read its messages"),
        ("candump-folder-is-a-file", lambda f: [str(f.capture), "--candump", str(f.file / "o.log")], "is not a directory"),
        ("candump-folder-missing", lambda f: [str(f.capture), "--candump", str(f.in_missing_dir)], "does not exist"),
        ("candump-is-a-directory", lambda f: [str(f.capture), "--candump", str(f.dir)], "Is a directory"),
        ("bus-map", lambda f: [str(f.capture), "--candump", str(f.existing_log), "--bus-map", "bad"],
         "expected FROM=TO pairs"),
    ],
    "heavylift import": [
        ("missing", lambda f: [str(f.missing), "-o", str(f.root / "x.mcap")], "no such file"),
        ("directory", lambda f: [str(f.dir), "-o", str(f.root / "x.mcap")], "is a directory"),
        ("binary", lambda f: [str(f.binary_log), "-o", str(f.root / "x.mcap")], "no frame lines"),
        ("not-ascii", lambda f: [str(f.latin1_log), "-o", str(f.root / "x.mcap")], "byte 0xE9 at column 25 is not ASCII"),
        ("only-comments", lambda f: [str(f.comments_log), "-o", str(f.root / "x.mcap")], "2 lines skipped"),
        ("invalid-lines", lambda f: [str(f.bad_log), "-o", str(f.root / "x.mcap")],
         "2 invalid lines (line 2: expected 3 or 8 hex digits then '#', got '12#00'; line 3: odd number"),
        ("bus-map", lambda f: [str(GOLDEN), "-o", str(f.root / "x.mcap"), "--bus-map", "bad"], "expected FROM=TO pairs"),
        ("output-folder-is-a-file", lambda f: [str(GOLDEN), "-o", str(f.under_file)], "is not a directory"),
    ],
    "heavylift inspect": [
        ("missing", lambda f: [str(f.missing)], "no such file"),
        ("directory", lambda f: [str(f.dir)], "is a directory"),
        ("random", lambda f: [str(f.random)], "is not an MCAP file (it does not start with the MCAP magic bytes)"),
        ("empty", lambda f: [str(f.empty)], "is empty"),
        ("truncated", lambda f: [str(f.truncated)], "heavylift capture --recover"),
        ("bit-flipped", lambda f: [str(f.flipped)], "cannot read its messages"),
    ],
    "heavylift replay": [
        ("missing", lambda f: [str(f.missing), "--bus", V], "no such file"),
        ("random", lambda f: [str(f.random), "--bus", V], "is not an MCAP file"),
        ("unknown-bus", lambda f: [str(f.capture), "--bus", "bogus=heavylift:X"],
         "has no bus 'bogus'; expected one of base, end"),
        ("two-defaults", lambda f: [str(f.capture), "--bus", V, "--bus", "virtual:b"], "expected at most one"),
        ("bus-interface", lambda f: [str(f.capture), "--bus", "nosuch:x"], "unknown python-can interface 'nosuch'"),
    ],
    "heavylift gateway": [
        ("config-missing", lambda f: ["--check-config", str(f.missing)], "no such file"),
        ("config-not-toml", lambda f: ["--check-config", str(f.toml["bad"])], "is not valid TOML"),
        ("config-interface", lambda f: ["--check-config", str(f.toml["interface"])],
         "buses.base: unknown python-can interface 'nosuch'"),
        ("config-shared-channel", lambda f: ["--check-config", str(f.toml["shared"])],
         "buses.end: 'heavylift:x' is also the channel of buses.base; expected each of base, end, tool"),
        ("config-key", lambda f: ["--config", str(f.toml["key"])], "controller.payload: expected one of"),
        ("bus-interface", lambda f: ["--bus", "nosuch:x"], "unknown python-can interface 'nosuch'"),
        ("bus-shared-channel", lambda f: ["--bus", "base=virtual:x", "--bus", "end=virtual:x"],
         "is also the channel of buses.base"),
        ("capture-folder-is-a-file", lambda f: ["--capture", str(f.under_file)], "is not a directory"),
        # the buses open before the capture: they are shut down again (no "not properly shut down" lines)
        ("capture-is-a-directory", lambda f: ["--bus", "base=virtual:gw-a", "--bus", "end=virtual:gw-b",
                                              "--bus", "tool=virtual:gw-c", "--capture", str(f.dir)],
         "a directory, not a capture file"),
        ("capture-max-size-nan", lambda f: ["--capture", str(f.root / "g.mcap"), "--capture-max-size", "nan"],
         "--capture-max-size: nan is outside [1.0, 1000000.0]"),
        ("capture-rotate-seconds-inf", lambda f: ["--capture", str(f.root / "g.mcap"), "--capture-rotate-seconds", "inf"],
         "--capture-rotate-seconds: inf is outside"),
        ("capture-options-without-capture", lambda f: ["--capture-max-size", "100"], "need a capture file"),
        ("stats-folder-missing", lambda f: ["--stats", str(f.in_missing_dir)], "does not exist"),
        # the capture file is not created: the live server starts first
        *_live_cases(lambda f: [*GW_BUSES, "--capture", str(f.root / "live.mcap")]),
    ],
    "heavylift plant": [
        ("bus-syntax", lambda f: ["--bus", "nocolon"], "expected 'INTERFACE:CHANNEL'"),
        ("bus-interface", lambda f: ["--bus", "nosuch:x"], "unknown python-can interface 'nosuch'"),
        ("bus-name", lambda f: ["--bus", "arm=virtual:x", "--bus", "end=virtual:y"], "unknown bus 'arm'"),
        ("stats-folder-is-a-file", lambda f: ["--bus", V, "--stats", str(f.under_file)], "is not a directory"),
        *plant_cases("--bus", V),
        *_live_cases(lambda f: ["--bus", V, "--duration", "0.01"]),
    ],
    "heavylift sim": [
        ("out-is-a-file", lambda f: ["--out", str(f.file)], "is not a directory"),
        # nothing written: the live server starts before the run's folder is made
        *_live_cases(lambda f: ["--duration", "0.01", "--out", str(f.root / "sim-out")]),
        ("out-under-a-file", lambda f: ["--out", str(f.under_file)], "is not a directory"),
        ("seed-negative", lambda f: ["--seed", "-1"], "expected a seed in [0, 4294967295]"),
        *plant_cases(),
        *friction_file_cases(),
    ],
    "heavylift commission": [
        ("what-unknown", lambda f: ["brakes", "--out", str(f.root / "f.toml")], "invalid choice: 'brakes'"),
        ("out-missing", lambda f: ["friction"], "the following arguments are required: --out"),
        ("out-under-a-file", lambda f: ["friction", "--out", str(f.under_file)], "is not a directory"),
        ("joints-unknown", lambda f: ["friction", "--joints", "J4,J7", "--out", str(f.root / "f.toml")],
         "expected a comma-separated list of J4, J5, J6, each once"),
        ("passes-zero", lambda f: ["friction", "--passes", "0", "--out", str(f.root / "f.toml")],
         "expected a whole number of passes in [1, 10]"),
        *plant_cases("friction", "--out", "f.toml"),
    ],
    "heavylift experiment": [
        ("out-under-a-file", lambda f: ["tracking", "--out", str(f.under_file)], "is not a directory"),
        *plant_cases("tracking"),
    ],
    "heavylift faults": [
        ("only-matches-nothing", lambda f: ["--campaign", "estop", "--short", "--only", "nomatch"],
         "--only 'nomatch' matches no fault of campaign estop"),
        ("out-under-a-file", lambda f: ["--out", str(f.under_file)], "is not a directory"),
    ],
    "heavylift campaign": [
        ("out-is-a-file", lambda f: ["--out", str(f.file)], "is not a directory"),
        ("seed-range-reversed", lambda f: ["--seed", "9-3"], "expected A-B, seeds 0 <= A <= B"),
        ("seeds-and-seed", lambda f: ["--seeds", "2", "--seed", "0-1", "--out", str(f.root / "c")],
         "--seeds and --seed both given; expected one of them"),
        ("payload-unknown", lambda f: ["--payload", "heavy,medium"], "unknown name 'medium'; expected a comma"),
        ("sea-state-twice", lambda f: ["--sea-state", "calm,calm"], "names one twice"),
        ("friction-empty", lambda f: ["--friction", ""], "expected a comma-separated list of none, uncompensated"),
        ("scheduler-syntax", lambda f: ["--scheduler", "127.0.0.1:8786"], "expected tcp://HOST:PORT"),
        ("scheduler-port", lambda f: ["--scheduler", "tcp://127.0.0.1:99999"], "expected tcp://HOST:PORT"),
        *friction_file_cases(),
        *plant_cases()[:2],  # --plant-friction; --plant-variation is an axis there, a list:
        ("plant-variation-not-a-number", lambda f: ["--plant-variation", "0-3,three"],
         "'three' is not a variation; expected a comma-separated list of nominal, seeds N and ranges A-B"),
        ("plant-variation-twice", lambda f: ["--plant-variation", "0-3,2"], "names one twice"),
    ],
    "heavylift soak": [("unknown-kind", lambda f: ["melt"], "invalid choice: 'melt'")],
    "heavylift soak bus": [("out-is-a-file", lambda f: ["--out", str(f.file)], "is not a directory")],
    "heavylift soak gateway": [
        ("sched", lambda f: ["--gateway-sched", "bogus"], "scheduling 'bogus': expected fifo:PRIORITY"),
        ("bus-sched", lambda f: ["--bus-sched", "fifo:high"], "scheduling 'fifo:high': expected fifo:PRIORITY"),
        ("cpus", lambda f: ["--gateway-cpus", "x"], "use auto, none or a list like 3 or 2-3"),
        ("out-under-a-file", lambda f: ["--out", str(f.under_file)], "is not a directory"),
    ],
}
# numeric options checked by the command itself (with the configuration's rules): their cases are above
HANDLER_CHECKED = {("heavylift gateway", "--capture-max-size"), ("heavylift gateway", "--capture-rotate-seconds")}


def _run(argv, capsys) -> tuple[int, list[str], str]:
    capsys.readouterr()
    code = main(argv)
    out, err = capsys.readouterr()
    return code, err.splitlines(), out


def _assert_one_line_error(prog, argv, code, lines, out, *, names: str | None = None):
    assert code == 2, (argv, code, lines)
    assert len(lines) == 1, f"{argv}: expected one line on stderr, got {lines}"
    line = lines[0]
    assert line.startswith(f"{prog}: "), line
    assert "Traceback" not in line and "not properly shut down" not in line
    assert NAMES_EXPECTED.search(line), f"the error does not say what was expected: {line}"
    if names is not None:
        assert names in line, line
    assert out == "", f"{argv} printed {out!r} before failing"


# -- every command has cases ---------------------------------------------------------------------

def test_every_command_and_sub_command_has_bad_input_cases():
    commands = sorted(e.name for e in entry_points(group=COMMAND_GROUP))
    assert commands and all(f"heavylift {c}" in PARSERS for c in commands)
    missing = sorted(set(PARSERS) - set(CASES))
    assert not missing, f"no bad-input cases for {missing}: add them to CASES in {__file__}"
    assert not set(CASES) - set(PARSERS), f"cases for commands that do not exist: {sorted(set(CASES) - set(PARSERS))}"


def test_every_numeric_option_is_checked_where_it_is_parsed():
    raw = sorted((prog, option) for prog, parser in PARSERS.items() for option, action in _options(parser)
                 if action.type in (int, float) and (prog, option) not in HANDLER_CHECKED)
    assert not raw, f"plain int/float options {raw}: give them a cli_args.Number (finite, with a range)"
    for prog, option in HANDLER_CHECKED:
        assert any(option in case[1](_DummyFiles()) for case in CASES[prog]), (prog, option)


class _DummyFiles:
    """Enough of Files for a case's argv to be built without making them."""

    toml = {name: Path(f"/dummy/{name}.toml") for name in ("bad", "interface", "shared", "key")}

    def __getattr__(self, name):
        return Path("/dummy") / name


# -- the cases -----------------------------------------------------------------------------------

@pytest.mark.parametrize("prog, case", [(prog, case) for prog, cases in CASES.items() for case in cases],
                         ids=[f"{prog[10:]}-{case[0]}" for prog, cases in CASES.items() for case in cases])
def test_bad_input_is_one_line_and_changes_nothing(prog, case, tmp_path, capsys):
    files = Files(tmp_path)
    before = files.snapshot()
    argv = [*_words(prog), *case[1](files)]
    code, lines, out = _run(argv, capsys)
    _assert_one_line_error(prog, argv, code, lines, out, names=case[2])
    assert files.snapshot() == before, "a failed run must not write, replace or truncate anything"


# -- the options, probed by their types ----------------------------------------------------------

def _number_probes(number: Number) -> list[str]:
    probes = ["nan", "inf", "-inf", "x", ""]
    if number.minimum is not None:
        below = number.minimum if number.above else number.minimum - (1 if number.integer else max(1e-6, abs(number.minimum) * 1e-3))
        probes.append(str(int(below)) if number.integer else repr(float(below)))
        probes.append("-1e400" if not number.integer else "-" + "9" * 30)
    if number.maximum is not None:
        above = number.maximum + 1 if number.integer else number.maximum * 2 + 1
        probes.append(str(int(above)) if number.integer else repr(float(above)))
        probes.append("1e400" if not number.integer else "9" * 30)
    return probes


NUMBER_PROBES = [(prog, option, value) for prog, parser in PARSERS.items() for option, action in _options(parser)
                 if isinstance(action.type, Number) for value in _number_probes(action.type)]


@pytest.mark.parametrize("prog, option, value", NUMBER_PROBES,
                         ids=[f"{p[10:]}{o}={v}" for p, o, v in NUMBER_PROBES])
def test_every_number_refuses_what_is_outside_its_range(prog, option, value, capsys):
    argv = [*_words(prog), f"{option}={value}"]
    code, lines, out = _run(argv, capsys)
    _assert_one_line_error(prog, argv, code, lines, out, names=f"argument {option}: ")
    assert "expected " in lines[0]


def test_the_probes_are_outside_and_the_bounds_inside():
    for prog, option, value in NUMBER_PROBES:
        number = next(a.type for o, a in _options(PARSERS[prog]) if o == option)
        with pytest.raises(argparse.ArgumentTypeError):
            number(value)
    for parser in PARSERS.values():
        for _option, action in _options(parser):
            number = action.type
            if isinstance(number, Number):
                for bound in (number.minimum, number.maximum):
                    if bound is not None and not (bound == number.minimum and number.above):
                        text = str(int(bound)) if number.integer else repr(float(bound))
                        assert math.isclose(number(text), bound)
                if action.default is not None:  # every default is a value its own type accepts
                    assert number(str(action.default)) == action.default


def _path_probes(kind, files: Files) -> list[tuple[str, str]]:
    if isinstance(kind, InputFile):
        return [(str(files.missing), "no such file"), (str(files.dir), "is a directory"), ("", "an empty path")]
    if isinstance(kind, OutputFile):
        return [(str(files.in_missing_dir), "does not exist"), (str(files.under_file), "is not a directory")]
    if isinstance(kind, OutputDir):
        return [(str(files.file), "is not a directory"), (str(files.under_file), "is not a directory")]
    return []


PATH_OPTIONS = [(prog, option) for prog, parser in PARSERS.items() for option, action in _options(parser)
                if isinstance(action.type, (InputFile, OutputFile, OutputDir))]


@pytest.mark.parametrize("prog, option", PATH_OPTIONS, ids=[f"{p[10:]}-{o}" for p, o in PATH_OPTIONS])
def test_every_path_is_checked_before_the_command_runs(prog, option, tmp_path, capsys):
    files = Files(tmp_path)
    before = files.snapshot()
    action = next(a for o, a in _options(PARSERS[prog]) if o == option)
    for value, why in _path_probes(action.type, files):
        argv = [*_words(prog), *([f"{option}={value}"] if option else [value])]
        code, lines, out = _run(argv, capsys)
        _assert_one_line_error(prog, argv, code, lines, out, names=why)
    assert files.snapshot() == before


CHOICES = [(prog, option, action.dest) for prog, parser in PARSERS.items() for option, action in _options(parser)
           if action.choices]


@pytest.mark.parametrize("prog, option, dest", CHOICES, ids=[f"{p[10:]}-{o or d}" for p, o, d in CHOICES])
def test_every_choice_refuses_a_name_it_does_not_know(prog, option, dest, capsys):
    argv = [*_words(prog), *([f"{option}=bogus"] if option else ["bogus"])]
    code, lines, out = _run(argv, capsys)
    _assert_one_line_error(prog, argv, code, lines, out, names="invalid choice: 'bogus' (choose from")


def test_help_is_not_an_error(capsys):
    assert main(["--help"]) == 0
    assert main(["bus", "serve", "--help"]) == 0
    assert "--channel" in capsys.readouterr().out


def test_the_installed_command_prints_one_line_and_no_traceback(tmp_path):
    """The entry point itself (sys.exit(main())), in a process of its own: its log lines and python-can's
    "... was not properly shut down" (logged when a bus left open is collected) reach stderr there."""
    command = Path(sys.executable).with_name("heavylift")
    buses = ["--bus", "base=virtual:sub-a", "--bus", "end=virtual:sub-b", "--bus", "tool=virtual:sub-c"]
    for argv, names in ((["busload", "--rate", "nan"], "heavylift busload: argument --rate: nan is not a finite number"),
                        (["bus", "serve", "--channel", "c" * 200], "heavylift bus serve: argument --channel: bad channel"),
                        (["gateway", *buses, "--capture", str(tmp_path)],
                         f"heavylift gateway: {tmp_path}: a directory, not a capture file")):
        done = subprocess.run([str(command), *argv], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and done.stdout == ""
        assert done.stderr.splitlines() == [done.stderr.strip()] and done.stderr.startswith(names), done.stderr
