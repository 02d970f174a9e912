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

Round trip: everything a line holds is kept per frame except the layout choices
that are per file (padding of the seconds and device name, FDF in the flags
digit, the direction suffix), which `import` records in the "candump" metadata
record and `export` reuses, so an imported log exports to the identical text.
"""

from __future__ import annotations

import re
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

# ASCII only: str.isdigit / int() accept other scripts' digits, candump writes none
_LINE = re.compile(r"^\((\d+)\.(\d+)\)( +)(\S+) (\S+?)( [RT])?$", re.ASCII)
_HEX = re.compile(r"[0-9A-Fa-f]*", re.ASCII)
_HEX_DIGIT = re.compile(r"[0-9A-Fa-f]", re.ASCII)
_MAX_TIMESTAMP_NS = (1 << 64) - 1  # MCAP log_time is a u64


class CandumpFormatError(ValueError):
    pass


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
    _seen_fd: bool = field(default=False, repr=False)

    def as_record(self) -> dict[str, str]:
        return {"seconds_width": str(self.seconds_width), "fraction_digits": str(self.fraction_digits),
                "device_width": str(self.device_width), "fd_flags_fdf": str(self.fd_flags_fdf).lower(),
                "direction_suffix": str(self.direction_suffix).lower()}

    @classmethod
    def from_record(cls, record: dict[str, str] | None) -> "LogStyle":
        if not record:
            return cls()
        return cls(seconds_width=int(record.get("seconds_width", 10)),
                   fraction_digits=int(record.get("fraction_digits", 6)),
                   device_width=int(record.get("device_width", 0)),
                   fd_flags_fdf=record.get("fd_flags_fdf", "true") == "true",
                   direction_suffix=record.get("direction_suffix", "false") == "true")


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


def parse_log(lines, style: LogStyle | None = None):
    """Yield `Frame`s from candump log lines; fills `style` from what it sees."""
    style = style if style is not None else LogStyle()
    first = True
    for number, line in enumerate(lines, 1):
        line = line.rstrip("\r\n")
        if not line.strip():
            continue
        where = f"line {number}"
        m = _LINE.match(line)
        if m is None:
            raise CandumpFormatError(f"{where}: expected '(seconds.fraction) device frame', got {line!r}")
        sec_text, frac_text, gap, device, frame_text, suffix = m.groups()
        if len(frac_text) > 9:
            raise CandumpFormatError(f"{where}: timestamp has more than nanosecond resolution: {frac_text!r}")
        # bounded before int(): Python refuses > 4300 digits with a bare ValueError
        if len(sec_text) > 20 or int(sec_text) * 1_000_000_000 + int(frac_text.ljust(9, "0")) > _MAX_TIMESTAMP_NS:
            raise CandumpFormatError(f"{where}: timestamp {sec_text}.{frac_text} s is beyond 2**64 ns")
        fields = parse_frame(frame_text, where)
        flags = fields.pop("_flags", None)
        if first:
            style.fraction_digits = len(frac_text)
            style.seconds_width = 10 if len(sec_text) == 10 else 0
            style.direction_suffix = suffix is not None
            first = False
        if len(sec_text) > 1 and sec_text[0] == "0":
            style.seconds_width = max(style.seconds_width, len(sec_text))
        style.device_width = max(style.device_width, len(gap) - 1 + len(device))
        if flags is not None and not style._seen_fd:
            style.fd_flags_fdf = bool(flags & CANFD_FDF)
            style._seen_fd = True
        ns = int(sec_text) * 1_000_000_000 + int(frac_text.ljust(9, "0"))
        yield Frame(timestamp_ns=ns, device=device, direction="tx" if suffix == " T" else "rx", **fields)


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


def format_line(timestamp_ns: int, device: str, f: dict, style: LogStyle) -> str:
    sec, frac_ns = divmod(timestamp_ns, 1_000_000_000)
    digits = style.fraction_digits
    frac = frac_ns // 10 ** (9 - digits)
    stamp = f"({sec:0{style.seconds_width}d}.{frac:0{digits}d})" if style.seconds_width else f"({sec}.{frac:0{digits}d})"
    line = f"{stamp} {device:>{style.device_width}} {format_frame(f, style)}"
    if style.direction_suffix:
        line += " T" if f["direction"] == "tx" else " R"
    return line
