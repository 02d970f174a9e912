"""One raw CAN / CAN FD frame as an MCAP JSON message, losslessly.

Encoding (schema `heavylift.CanFrame`, message encoding `json`):

    {"id": 401, "extended": false, "fd": true, "brs": true, "esi": false,
     "error": false, "remote": false, "dlc": 10, "direction": "rx",
     "data": "AAECAwQFBgcICQoLDA0ODw=="}

- The bus timestamp is the MCAP message's `log_time` (integer nanoseconds); it is
  not repeated in the payload. A python-can float timestamp comes back bit exact
  whenever its float spacing is at least 1 ns, i.e. for every epoch timestamp
  (t > 2**23 s); small relative timestamps keep 1 ns resolution.
- `data` is base64 (`contentEncoding: base64`, which Foxglove decodes to bytes):
  exact for any byte string, 0 to 64 bytes, and a third of the size of an int array.
- `dlc` is the 4-bit data length code as on the wire: for FD frames the code of
  the length (64 bytes -> 15), for classic frames 0..8 (9..15 only with 8 data
  bytes: Linux `len8_dlc`), for remote frames the requested length.
- An FD frame whose length is not one of the FD lengths (10 bytes, say: python-can's
  virtual bus, vcan or a bug in the sender can produce one) is kept as it came, with
  its real `data`, and `dlc` the code a controller sends it with (the next FD length
  up: 10 bytes -> 9, i.e. 12 bytes on the wire, padded). Nothing is lost, and the
  capture counts it (`CaptureStats.irregular_by_reason`, reason "fd_length").
- A frame the format cannot represent truthfully is not written but counted by
  reason (`unwritable_reason`; `CaptureStats.unwritable_by_reason`): an ID outside
  its format's range, a classic frame of more than 8 data bytes, an FD frame of
  more than 64, a classic DLC outside 0..15, a flag that is not a boolean, a
  timestamp outside 0..2**64 ns, data that is not bytes. Such a frame still takes
  its sequence number, so the file shows the gap (`heavylift inspect`). The
  difference: an FD frame of 10 bytes means something on the wire (it is padded to
  12), so its record is the truth; an 11-bit ID of 0x800 or a classic frame of 9
  bytes does not (which bits, which bytes?), and any record of it would be made up.
- Error frames (SocketCAN CAN_ERR_FLAG) keep their error class bits in `id` and
  the 8 error detail bytes in `data`.
- The MCAP `sequence` field counts the bus's frames from 1, so a reader can tell
  a gap in the recording from a quiet bus. It is a uint32 and wraps modulo 2**32
  (after 0xFFFFFFFF comes 0; 3.6 days of a bus at full load): the MCAP
  specification calls it an "optional message counter" and puts no constraint on
  its values, so any value is valid; readers compare consecutive numbers modulo
  2**32 (`sequence_step`).

`encode_frame` is a format string, not `json.dumps` (four times cheaper). The
capture writer's hot path does not even format: it caches `payload_prefix` per
frame layout (ID, flags, DLC, length) and appends only the base64 of the data.
"""

from __future__ import annotations

import binascii
import json
import operator

import can

SCHEMA_NAME = "heavylift.CanFrame"
MESSAGE_ENCODING = "json"

FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)
_LEN_TO_DLC = {n: i for i, n in enumerate(FD_LENGTHS)}
# the DLC an FD frame of n bytes (0..64) goes on the wire with: the next FD length up
_FD_DLC_OF_LEN = tuple(next(i for i, length in enumerate(FD_LENGTHS) if length >= n) for n in range(65))
MAX_ID = {False: 0x7FF, True: 0x1FFFFFFF}  # by is_extended_id (error frames: 0x1FFFFFFF, the error class bits)
MAX_TIMESTAMP_NS = (1 << 64) - 1  # MCAP log_time is a uint64

# The MCAP Message record's `sequence` is a uint32; ours count each bus's frames and
# wrap modulo 2**32. The specification (https://mcap.dev/spec#message-op0x05: "Optional
# message counter assigned by publisher") puts no constraint on its values, so any
# sequence, a wrapped counter included, makes a valid file.
SEQUENCE_MODULUS = 1 << 32
SEQUENCE_MASK = SEQUENCE_MODULUS - 1

# reasons a frame is not written (unwritable_reason) or written but irregular (irregularity)
NOT_A_FRAME = "not_a_frame"
BAD_FLAGS = "bad_flags"
ID_OUT_OF_RANGE = "id_out_of_range"
FD_TOO_LONG = "fd_too_long"
CLASSIC_TOO_LONG = "classic_too_long"
BAD_DLC = "bad_dlc"
BAD_TIMESTAMP = "bad_timestamp"
BAD_DATA = "bad_data"
UNENCODABLE = "unencodable"
FD_LENGTH = "fd_length"  # irregular, written losslessly

RAW_FRAME_SCHEMA: dict = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": SCHEMA_NAME,
    "description": "One raw CAN or CAN FD frame as seen on the bus; the bus timestamp is the message log_time (ns).",
    "type": "object",
    "properties": {
        "id": {"type": "integer", "minimum": 0, "maximum": 0x1FFFFFFF,
               "description": "arbitration ID (11 or 29 bit); for error frames the error class bits"},
        "extended": {"type": "boolean", "description": "29-bit identifier"},
        "fd": {"type": "boolean", "description": "CAN FD frame"},
        "brs": {"type": "boolean", "description": "CAN FD bit rate switch"},
        "esi": {"type": "boolean", "description": "CAN FD error state indicator (sender error passive)"},
        "error": {"type": "boolean", "description": "error frame (SocketCAN CAN_ERR_FLAG)"},
        "remote": {"type": "boolean", "description": "remote transmission request"},
        "dlc": {"type": "integer", "minimum": 0, "maximum": 15, "description": "data length code as on the wire"},
        "direction": {"type": "string", "enum": ["rx", "tx"], "description": "received, or sent by this node"},
        "data": {"type": "string", "contentEncoding": "base64", "description": "data bytes, 0..64"},
    },
    "required": ["id", "extended", "fd", "brs", "esi", "error", "remote", "dlc", "direction", "data"],
    "additionalProperties": False,
}
RAW_FRAME_SCHEMA_BYTES = json.dumps(RAW_FRAME_SCHEMA, indent=1).encode()

# bytes formatting end to end: no str round trip on the hot path. The payload is
# PREFIX (every field but the data) + base64(data) + SUFFIX; the capture writer's
# chunk builder caches the prefix per frame layout (mcap_file.py), so both paths
# are built from these same two constants and give the same bytes.
PREFIX_FORMAT = (b'{"id":%d,"extended":%s,"fd":%s,"brs":%s,"esi":%s,"error":%s,"remote":%s,'
                 b'"dlc":%d,"direction":"%s","data":"')
SUFFIX = b'"}'
_FORMAT = PREFIX_FORMAT + b"%s" + SUFFIX
_BOOL = (b"false", b"true")
_DIRECTION = (b"tx", b"rx")
_b64encode = binascii.b2a_base64
_b64decode = binascii.a2b_base64


class UnwritableFrame(ValueError):
    """A frame the raw encoding cannot represent; `reason` is one of the reasons above."""

    def __init__(self, reason: str, message: str):
        super().__init__(message)
        self.reason = reason


def wire_dlc(msg: can.Message) -> int:
    """The data length code of a python-can message (an FD frame of no FD length:
    the code of the next FD length up, which is what goes on the wire)."""
    if msg.is_fd:
        n = len(msg.data)
        if n > 64:
            raise UnwritableFrame(FD_TOO_LONG, f"CAN FD frame 0x{msg.arbitration_id:X} has {n} data bytes; "
                                               f"FD frames carry at most 64")
        return _FD_DLC_OF_LEN[n]
    return msg.dlc


def _is_int(value) -> bool:
    """An integer value that `%d` formats exactly (int, numpy integer, integral float)."""
    if isinstance(value, float):
        return value.is_integer()
    try:
        operator.index(value)
    except TypeError:
        return False
    return True


def unwritable_reason(msg) -> str | None:
    """Why the raw encoding cannot represent `msg` truthfully (its timestamp aside:
    see `timestamp_ok`), or None. Everything written passes the reader's checks
    (`reader._checked_fields`), so one bad frame cannot make a file unreadable."""
    try:
        flags = (msg.is_extended_id, msg.is_fd, msg.bitrate_switch, msg.error_state_indicator, msg.is_error_frame,
                 msg.is_remote_frame, msg.is_rx)
        ident, dlc, data = msg.arbitration_id, msg.dlc, msg.data
    except AttributeError:
        return NOT_A_FRAME
    if not all(f is True or f is False or (isinstance(f, int) and f in (0, 1)) for f in flags):
        return BAD_FLAGS
    try:
        n = len(data)
        if memoryview(data).nbytes != n:  # not a byte string (an array('H'), say)
            return BAD_DATA
    except TypeError:
        return BAD_DATA
    if not _is_int(ident) or not 0 <= ident <= MAX_ID[bool(msg.is_extended_id or msg.is_error_frame)]:
        return ID_OUT_OF_RANGE
    if msg.is_fd:
        if n > 64:
            return FD_TOO_LONG
    else:
        if n > 8:
            return CLASSIC_TOO_LONG
        if not _is_int(dlc) or not 0 <= dlc <= 15:
            return BAD_DLC
    return None


def irregularity(msg) -> str | None:
    """Why a representable frame is not one a CAN controller sends as it is, or None
    (it is written anyway, losslessly)."""
    if msg.is_fd and len(msg.data) not in _LEN_TO_DLC:
        return FD_LENGTH
    return None


def timestamp_ok(ns) -> bool:
    """Whether `ns` can be a log time: an integer in 0..2**64 - 1."""
    return isinstance(ns, int) and 0 <= ns <= MAX_TIMESTAMP_NS


def failure_reason(msg, ns) -> str:
    """The reason for a frame that failed to encode (log time `ns`)."""
    return unwritable_reason(msg) or (None if timestamp_ok(ns) else BAD_TIMESTAMP) or UNENCODABLE


def sequence_step(previous: int, sequence: int) -> int:
    """How far `sequence` is past `previous` modulo 2**32, as a signed step in
    -2**31 .. 2**31 - 1 (serial number arithmetic, RFC 1982): 1 for the next frame,
    k > 1 after a gap of k - 1 frames, 0 or negative for a repeat or a step back."""
    step = (sequence - previous) & SEQUENCE_MASK
    return step - SEQUENCE_MODULUS if step >= SEQUENCE_MODULUS // 2 else step


def encode_frame(msg: can.Message) -> bytes:
    """The JSON payload of one frame (the timestamp goes in the MCAP log_time).
    Raises `UnwritableFrame` (a ValueError) for an FD frame of more than 64 bytes;
    it does not check the other fields (`unwritable_reason` does)."""
    B = _BOOL
    if msg.is_fd:
        n = len(msg.data)
        dlc = _FD_DLC_OF_LEN[n] if n <= 64 else wire_dlc(msg)  # raises, naming the frame
    else:
        dlc = msg.dlc
    return _FORMAT % (
        msg.arbitration_id, B[msg.is_extended_id], B[msg.is_fd], B[msg.bitrate_switch],
        B[msg.error_state_indicator], B[msg.is_error_frame], B[msg.is_remote_frame], dlc,
        _DIRECTION[msg.is_rx], _b64encode(msg.data, newline=False),
    )


def payload_prefix(msg: can.Message) -> bytes:
    """`encode_frame(msg)` up to and including `"data":"` (everything but the data)."""
    B = _BOOL
    return PREFIX_FORMAT % (
        msg.arbitration_id, B[msg.is_extended_id], B[msg.is_fd], B[msg.bitrate_switch],
        B[msg.error_state_indicator], B[msg.is_error_frame], B[msg.is_remote_frame], wire_dlc(msg),
        _DIRECTION[msg.is_rx],
    )


def base64_length(n: int) -> int:
    """Length of the base64 text of n bytes (no newline)."""
    return (n + 2) // 3 * 4


def timestamps_ns(msgs) -> list:
    """`timestamp_ns` of each message's timestamp; None where there is none (NaN,
    infinite, not a number: the frame is then counted as unwritable, not written)."""
    try:
        return [timestamp_ns(m.timestamp) for m in msgs]
    except Exception:  # noqa: BLE001 - the slow path finds which ones
        return [_timestamp_or_none(m) for m in msgs]


def _timestamp_or_none(m):
    try:
        return timestamp_ns(m.timestamp)
    except Exception:  # noqa: BLE001 - NaN (ValueError), inf (OverflowError), None (TypeError), no attribute
        return None


def timestamp_ns(seconds: float) -> int:
    """Float seconds to integer nanoseconds, exact to the nanosecond.

    Splitting off the integer part first keeps the fraction's full precision
    (t * 1e9 alone rounds to 256 ns at epoch magnitudes).
    """
    whole = int(seconds)
    return whole * 1_000_000_000 + round((seconds - whole) * 1e9)


def seconds_from_ns(ns: int) -> float:
    """Inverse of `timestamp_ns`: the float nearest to ns / 1e9 for epoch times."""
    whole, frac = divmod(ns, 1_000_000_000)
    return whole + frac / 1e9


def decode_frame(payload: bytes, log_time_ns: int, channel: str | None = None) -> can.Message:
    """A python-can message back from a payload written by `encode_frame`."""
    f = json.loads(payload)
    return message_from_fields(f, log_time_ns, channel)


def message_from_fields(f: dict, log_time_ns: int, channel: str | None = None) -> can.Message:
    data = _b64decode(f["data"])
    fd = f["fd"]
    # python-can's dlc is the length for FD frames (the real one, also for a frame of
    # no FD length: see the module docstring) and the DLC itself for classic ones
    dlc = len(data) if fd else f["dlc"]
    return can.Message(
        timestamp=seconds_from_ns(log_time_ns),
        arbitration_id=f["id"],
        is_extended_id=f["extended"],
        is_remote_frame=f["remote"],
        is_error_frame=f["error"],
        is_fd=fd,
        bitrate_switch=f["brs"],
        error_state_indicator=f["esi"],
        is_rx=f["direction"] == "rx",
        dlc=dlc,
        data=data,
        channel=channel,
        check=False,
    )
