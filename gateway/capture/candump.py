"""candump's log format (`candump -L`, `candump -l`), exactly as can-utils writes it.

One line per frame (can-utils candump.c + lib.c `snprintf_canframe`):

    (1436509052.249713) vcan0 123#DEADBEEF
    (%010lu.%06lu) %*s <frame>[ R| T]

- timestamp: seconds zero-padded to 10 digits, 6 decimals;
- the device name is right-aligned to the longest name candump was given;
- ` R`/` T` (received / sent by this host) only with `candump -x`;
- frame: `123#` (3 hex digits, standard) or `12345678#` (8 digits, extended, or
  an error frame when the CAN_ERR_FLAG bit 0x20000000 is set), then
  - classic data: hex bytes, upper case, and `_X` when an 8-byte frame has a raw
    DLC of 9..F (Linux len8_dlc);
  - remote: `R`, then the DLC digit if it is not zero (and `_X` as above);
  - CAN FD: `#`, one hex digit of canfd_frame.flags (BRS 0x1, ESI 0x2, and FDF
    0x4 which can-utils since 2023 sets on every FD frame; older versions print
    without it: `##1` then, `##5` now, for a BRS frame), then the data: 0..64
    bytes, usually an FD length, but candump prints whatever `len` the kernel
    delivered (vcan passes a 10-byte frame through) and parse_canframe reads it.

Reading, as canplayer reads (can-utils canplayer.c): a line that does not start
with `(` is skipped (comments, blank lines); the fields may be separated by any
run of spaces and tabs. Every other line is a frame or invalid: `parse_log`
raises on the first invalid line, or, given an `invalid` list, collects
(line number, reason) for each and goes on.

Round trip: everything a line holds is kept per frame. The layout choices are
per file (padding of the seconds, the device names' right alignment, FDF in the
flags digit, the direction suffix); `import` records them in the "candump"
metadata record, with the few lines that differ from them (a file mixing `##4`
and `##0`, tab-separated fields, ...) as exceptions, and `export` reuses them,
so an imported log exports to the identical text, comment and blank lines
aside. Device alignment: candump right-aligns every name to the longest name it
was given (`candump -L any` was given "any", so names longer than that come out
unpadded): the width is the one the padded lines show, 0 when none is padded.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

CAN_EFF_FLAG = 0x80000000
CAN_RTR_FLAG = 0x40000000
CAN_ERR_FLAG = 0x20000000
CAN_EFF_MASK = 0x1FFFFFFF
CANFD_BRS = 0x01
CANFD_ESI = 0x02
CANFD_FDF = 0x04

FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)
_FD_DLC_OF_LEN = tuple(next(i for i, length in enumerate(FD_LENGTHS) if length >= n) for n in range(65))

METADATA_RECORD = "candump"

# ASCII only: str.isdigit / int() accept other scripts' digits, candump writes none. White space between
# the fields as canplayer's sscanf("(%llu.%llu) %s %s") takes it: any run of spaces and tabs
_LINE = re.compile(r"^\((\d+)\.(\d+)\)([ \t]+)(\S+)([ \t]+)(\S+?)(?:([ \t]+)([RT]))?([ \t]*)$", re.ASCII)
_FD_FLAGS = CANFD_BRS | CANFD_ESI | CANFD_FDF  # the only CAN FD flags (linux/can.h); 0x8 is none
_HEX = re.compile(r"[0-9A-Fa-f]*", re.ASCII)
_HEX_DIGIT = re.compile(r"[0-9A-Fa-f]", re.ASCII)
_MAX_TIMESTAMP_NS = (1 << 64) - 1  # MCAP log_time is a u64


class CandumpFormatError(ValueError):
    pass


class InvalidLinesError(CandumpFormatError):
    """A log with invalid lines: every one of them, (line number, reason)."""

    SHOWN = 20  # in the message; `lines` has them all

    def __init__(self, source: str, lines: list[tuple[int, str]]):
        self.source = source
        self.lines = lines
        shown = "; ".join(reason for _, reason in lines[: self.SHOWN])
        more = f"; and {len(lines) - self.SHOWN} more" if len(lines) > self.SHOWN else ""
        super().__init__(f"{source}: {len(lines)} invalid line{'s' if len(lines) != 1 else ''} ({shown}{more}); "
                         f"expected '(seconds.fraction) device frame' lines as candump -L writes them; nothing was "
                         f"written (--skip-invalid writes the valid frames and counts the rest)")


@dataclass(frozen=True)
class Layout:
    """How one line is laid out beyond its frame, device and timestamp."""

    seconds_width: int  # zero padding of the seconds (0: none)
    fraction_digits: int
    before_device: str  # the white space after ')': candump writes ' ' plus the device's right alignment
    before_frame: str
    fdf: bool | None  # CANFD_FDF in an FD frame's flags digit (None: not an FD frame)
    before_suffix: str | None  # None: no direction suffix (candump -x writes ' R' / ' T')
    end: str = ""  # trailing white space

    _KEYS = {"seconds_width": "s", "fraction_digits": "f", "before_device": "d", "before_frame": "x", "fdf": "F",
             "before_suffix": "t", "end": "e"}

    def differences(self, other: "Layout") -> dict:
        """The fields of `self` that differ from `other`, under their short record keys."""
        return {key: getattr(self, name) for name, key in self._KEYS.items() if getattr(self, name) != getattr(other, name)}

    def updated(self, differences: dict) -> "Layout":
        names = {key: name for name, key in self._KEYS.items()}
        return Layout(**{**self.__dict__, **{names[k]: v for k, v in differences.items() if k in names}})


def _seconds_width(sec_text: str) -> int:
    """A zero-padding width that reproduces `sec_text` (candump's %010lu shows as 10 digits)."""
    if len(sec_text) > 1 and sec_text[0] == "0":
        return len(sec_text)
    return 10 if len(sec_text) == 10 else 0


@dataclass(frozen=True)
class Frame:
    """One candump line's frame, as the raw_frame fields plus the device name."""

    timestamp_ns: int
    device: str
    id: int
    extended: bool = False
    fd: bool = False
    brs: bool = False
    esi: bool = False
    error: bool = False
    remote: bool = False
    dlc: int = 0
    data: bytes = b""
    direction: str = "rx"

    def fields(self) -> dict:
        return {"id": self.id, "extended": self.extended, "fd": self.fd, "brs": self.brs, "esi": self.esi,
                "error": self.error, "remote": self.remote, "dlc": self.dlc, "direction": self.direction,
                "data": self.data}


@dataclass
class LogStyle:
    """The per-file layout choices of a candump log."""

    seconds_width: int = 10  # %010lu; 0 = not padded (can-utils before 2020 wrote %ld)
    fraction_digits: int = 6
    device_width: int = 0  # right-align device names to this width (max name length if 0)
    fd_flags_fdf: bool = True  # FD flags digit includes CANFD_FDF (can-utils >= 2023)
    direction_suffix: bool = False  # candump -x: " R" / " T"
    # lines laid out otherwise, "<bus>/<sequence>" -> Layout.differences (see import_candump)
    exceptions: dict[str, dict] = field(default_factory=dict)
    _seen_fd: bool = field(default=False, repr=False)
    _seen_line: bool = field(default=False, repr=False)

    def as_record(self) -> dict[str, str]:
        record = {"seconds_width": str(self.seconds_width), "fraction_digits": str(self.fraction_digits),
                  "device_width": str(self.device_width), "fd_flags_fdf": str(self.fd_flags_fdf).lower(),
                  "direction_suffix": str(self.direction_suffix).lower()}
        if self.exceptions:
            record["exceptions"] = json.dumps(self.exceptions, separators=(",", ":"), sort_keys=True)
        return record

    @classmethod
    def from_record(cls, record: dict[str, str] | None) -> "LogStyle":
        if not record:
            return cls()
        try:
            exceptions = json.loads(record.get("exceptions", "{}"))
        except ValueError:
            exceptions = {}
        return cls(seconds_width=int(record.get("seconds_width", 10)),
                   fraction_digits=int(record.get("fraction_digits", 6)),
                   device_width=int(record.get("device_width", 0)),
                   fd_flags_fdf=record.get("fd_flags_fdf", "true") == "true",
                   direction_suffix=record.get("direction_suffix", "false") == "true",
                   exceptions=exceptions if isinstance(exceptions, dict) else {})

    def layout(self, device: str, fd: bool) -> Layout:
        """The layout this style gives a line of `device` (an FD frame if `fd`)."""
        return Layout(self.seconds_width, self.fraction_digits, " " * (1 + max(0, self.device_width - len(device))),
                      " ", self.fd_flags_fdf if fd else None, " " if self.direction_suffix else None)

    def learn(self, layout: Layout, device: str) -> None:
        """Take the file's layout choices from its lines: the first line's, the first FD frame's FDF,
        the device width the padded lines show."""
        if not self._seen_line:
            self.seconds_width, self.fraction_digits = layout.seconds_width, layout.fraction_digits
            self.direction_suffix = layout.before_suffix is not None
            self._seen_line = True
        if layout.fdf is not None and not self._seen_fd:
            self.fd_flags_fdf = layout.fdf
            self._seen_fd = True
        pad = layout.before_device
        if len(pad) > 1 and pad.strip(" ") == "":  # right-aligned: the width candump was given
            self.device_width = max(self.device_width, len(pad) - 1 + len(device))


def _hex_bytes(text: str, where: str) -> bytes:
    if len(text) % 2:
        raise CandumpFormatError(f"{where}: odd number of hex digits in data {text!r}")
    if not _HEX.fullmatch(text):  # bytes.fromhex would skip whitespace
        raise CandumpFormatError(f"{where}: data {text!r} is not hex")
    return bytes.fromhex(text)


def _hex_digit(text: str, what: str, where: str, frame: str) -> int:
    """One hex digit (int(x, 16) alone accepts '+', '-', '_', '0x' and non-ASCII digits)."""
    if not _HEX_DIGIT.fullmatch(text):
        raise CandumpFormatError(f"{where}: {what} must be one hex digit, got {text!r} in {frame!r}")
    return int(text, 16)


def _raw_dlc(text: str, where: str, frame: str) -> int:
    """The `_X` raw DLC of an 8-byte frame: one hex digit 9..F (Linux len8_dlc)."""
    dlc = _hex_digit(text, "a raw DLC after '_'", where, frame)
    if not 9 <= dlc <= 15:
        raise CandumpFormatError(f"{where}: a raw DLC '_{text}' must be 9..F, in {frame!r}")
    return dlc


def parse_frame(text: str, where: str = "frame") -> dict:
    """The fields of a `<id>#<data>` frame string (lib.c parse_canframe)."""
    if len(text) >= 4 and text[3] == "#":
        id_text, rest = text[:3], text[4:]
        eight = False
    elif len(text) >= 9 and text[8] == "#":
        id_text, rest = text[:8], text[9:]
        eight = True
    else:
        raise CandumpFormatError(f"{where}: expected 3 or 8 hex digits then '#', got {text!r}")
    if not _HEX.fullmatch(id_text):
        raise CandumpFormatError(f"{where}: CAN ID {id_text!r} is not hex")
    can_id = int(id_text, 16)
    if not eight and can_id > 0x7FF:
        raise CandumpFormatError(f"{where}: standard CAN ID {id_text!r} is above 7FF (11 bits); "
                                 f"29-bit IDs are written with 8 digits")
    error = eight and bool(can_id & CAN_ERR_FLAG)
    out = {"id": can_id & CAN_EFF_MASK, "extended": eight and not error, "fd": False, "brs": False, "esi": False,
           "error": error, "remote": False, "dlc": 0, "data": b""}
    if rest[:1] in ("R", "r"):
        out["remote"] = True
        dlc_text = rest[1:]
        if dlc_text:
            dlc, sep, raw = dlc_text.partition("_")
            out["dlc"] = _hex_digit(dlc, "the DLC of a remote frame", where, text)
            if out["dlc"] > 8:
                raise CandumpFormatError(f"{where}: a remote frame requests 0..8 bytes, got {dlc!r} in {text!r}")
            if sep:
                if out["dlc"] != 8:
                    raise CandumpFormatError(f"{where}: a raw DLC '_{raw}' is only valid on 8-byte frames")
                out["dlc"] = _raw_dlc(raw, where, text)
        return out
    if rest[:1] == "#":
        if len(rest) < 2:
            raise CandumpFormatError(f"{where}: CAN FD frame without its flags digit: {text!r}")
        flags = _hex_digit(rest[1], "the CAN FD flags", where, text)
        if flags & ~_FD_FLAGS:  # parse_canframe would keep it in canfd_frame.flags; the raw record cannot
            raise CandumpFormatError(f"{where}: CAN FD flags digit {rest[1]!r} sets 0x{flags & ~_FD_FLAGS:X}, which is "
                                     f"no CAN FD flag; expected a digit of BRS 0x1, ESI 0x2, FDF 0x4 in {text!r}")
        data = _hex_bytes(rest[2:], where)
        if len(data) > 64:
            raise CandumpFormatError(f"{where}: a CAN FD frame carries at most 64 bytes, not {len(data)}")
        # a length that is no FD length (10 bytes, say) is kept as it is, as parse_canframe keeps it
        # (candump prints such a frame from vcan as it came); its DLC is the next FD length up's
        out.update(fd=True, brs=bool(flags & CANFD_BRS), esi=bool(flags & CANFD_ESI), data=data,
                   dlc=_FD_DLC_OF_LEN[len(data)], _flags=flags)
        return out
    data_text, sep, raw = rest.partition("_")
    data = _hex_bytes(data_text, where)
    if len(data) > 8:
        raise CandumpFormatError(f"{where}: a classic CAN frame carries at most 8 bytes, got {len(data)}; "
                                 f"CAN FD frames are written <id>##<flags><data>")
    out["data"] = data
    out["dlc"] = len(data)
    if sep:
        if len(data) != 8:
            raise CandumpFormatError(f"{where}: a raw DLC '_{raw}' is only valid on 8-byte frames")
        out["dlc"] = _raw_dlc(raw, where, text)
    return out


def _parse_line(line: str, where: str) -> tuple[Frame, Layout]:
    m = _LINE.match(line)
    if m is None:
        raise CandumpFormatError(f"{where}: expected '(seconds.fraction) device frame', got {line[:200]!r}")
    sec_text, frac_text, before_device, device, before_frame, frame_text, before_suffix, suffix, end = m.groups()
    if len(frac_text) > 9:
        raise CandumpFormatError(f"{where}: timestamp has more than nanosecond resolution: {frac_text!r}")
    # bounded before int(): Python refuses > 4300 digits with a bare ValueError
    if len(sec_text) > 20 or int(sec_text) * 1_000_000_000 + int(frac_text.ljust(9, "0")) > _MAX_TIMESTAMP_NS:
        raise CandumpFormatError(f"{where}: timestamp {sec_text}.{frac_text} s is beyond 2**64 ns")
    fields = parse_frame(frame_text, where)
    flags = fields.pop("_flags", None)
    ns = int(sec_text) * 1_000_000_000 + int(frac_text.ljust(9, "0"))
    layout = Layout(_seconds_width(sec_text), len(frac_text), before_device, before_frame,
                    None if flags is None else bool(flags & CANFD_FDF), before_suffix, end)
    return Frame(timestamp_ns=ns, device=device, direction="tx" if suffix == "T" else "rx", **fields), layout


def parse_lines(lines: Iterable[str | bytes], invalid: list[tuple[int, str]] | None = None,
                skipped: list[int] | None = None) -> Iterator[tuple[Frame, Layout]]:
    """(frame, layout) of every frame line. Lines not starting with '(' are skipped as canplayer skips
    them (their numbers appended to `skipped`, if given). An invalid line raises CandumpFormatError
    naming it, or, with an `invalid` list, is appended to it as (line number, reason) and skipped."""
    for number, raw in enumerate(lines, 1):
        if isinstance(raw, bytes):  # a log is ASCII; a comment line need not be
            if not raw.startswith(b"("):
                if skipped is not None:
                    skipped.append(number)
                continue
            try:
                raw = raw.decode("ascii")
            except UnicodeDecodeError as error:
                problem = CandumpFormatError(f"line {number}: byte 0x{raw[error.start]:02X} at column {error.start + 1} "
                                             "is not ASCII; expected a candump line")
                if invalid is None:
                    raise problem from None
                invalid.append((number, str(problem)))
                continue
        line = raw.rstrip("\r\n")
        if not line.startswith("("):
            if skipped is not None:
                skipped.append(number)
            continue
        try:
            yield _parse_line(line, f"line {number}")
        except CandumpFormatError as error:
            if invalid is None:
                raise
            invalid.append((number, str(error)))


def parse_log(lines, style: LogStyle | None = None, invalid: list[tuple[int, str]] | None = None):
    """Yield `Frame`s from candump log lines; fills `style` from what it sees (see parse_lines for
    skipped and invalid lines)."""
    style = style if style is not None else LogStyle()
    for frame, layout in parse_lines(lines, invalid):
        style.learn(layout, frame.device)
        yield frame


def format_frame(f: dict, style: LogStyle) -> str:
    """The `<id>#<data>` text of one frame's fields (lib.c snprintf_canframe)."""
    can_id = f["id"]
    if f["error"]:
        head = f"{(can_id & CAN_EFF_MASK) | CAN_ERR_FLAG:08X}#"
    elif f["extended"]:
        head = f"{can_id & CAN_EFF_MASK:08X}#"
    else:
        head = f"{can_id & 0x7FF:03X}#"
    data: bytes = f["data"]
    if f["fd"]:
        flags = (CANFD_BRS if f["brs"] else 0) | (CANFD_ESI if f["esi"] else 0) | (CANFD_FDF if style.fd_flags_fdf else 0)
        return f"{head}#{flags:X}{data.hex().upper()}"
    dlc = f["dlc"]
    if f["remote"]:
        length = min(dlc, 8)
        text = f"{head}R"
        if length:
            text += f"{length:X}"
            if length == 8 and 8 < dlc <= 15:
                text += f"_{dlc:X}"
        return text
    text = head + data.hex().upper()
    if len(data) == 8 and 8 < dlc <= 15:
        text += f"_{dlc:X}"
    return text


def format_line(timestamp_ns: int, device: str, f: dict, style: LogStyle, layout: Layout | None = None) -> str:
    """One log line; `layout` (default: the style's) lays it out."""
    layout = layout if layout is not None else style.layout(device, f["fd"])
    sec, frac_ns = divmod(timestamp_ns, 1_000_000_000)
    digits = layout.fraction_digits
    frac = frac_ns // 10 ** (9 - digits)
    stamp = f"({sec:0{layout.seconds_width}d}.{frac:0{digits}d})" if layout.seconds_width else f"({sec}.{frac:0{digits}d})"
    if f["fd"] and layout.fdf is not None and layout.fdf != style.fd_flags_fdf:
        style = LogStyle(fd_flags_fdf=layout.fdf)  # this line's FDF digit: format_frame reads only that
    line = f"{stamp}{layout.before_device}{device}{layout.before_frame}{format_frame(f, style)}"
    if layout.before_suffix is not None:
        line += layout.before_suffix + ("T" if f["direction"] == "tx" else "R")
    return line + layout.end
