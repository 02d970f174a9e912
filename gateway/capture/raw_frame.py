"""One raw CAN / CAN FD frame as an MCAP message, losslessly.

Encoding: ROS 1 (message encoding `ros1`, schema `heavylift/CanFrame`, schema
encoding `ros1msg`; see `ros1`), a fixed 16-byte head then the data bytes:

    uint32 id; bool extended, fd, brs, esi, error, remote, rx; uint8 dlc; uint8[] data
    = struct "<I7BBI" (id, the seven flags as 0/1, dlc, data length) + data

Why this one: it is a format Foxglove and the mcap tools decode from the schema
in the file, it is a third the size of the JSON it replaces (16 + n bytes
against about 140), so the chunk compression has a third of the work, and it is
written without formatting anything. Captures written before it (JSON, schema
`heavylift.CanFrame`) are still read: `decode_payload` takes either.

- The bus timestamp is the MCAP message's `log_time` (integer nanoseconds); it is
  not repeated in the payload. A python-can float timestamp comes back bit exact
  whenever its float spacing is at least 1 ns, i.e. for every epoch timestamp
  (t > 2**23 s); small relative timestamps keep 1 ns resolution.
- `dlc` is the 4-bit data length code as on the wire: for FD frames the code of
  the length (64 bytes -> 15), for classic frames 0..8 (9..15 only with 8 data
  bytes: Linux `len8_dlc`), for remote frames the requested length.
- An FD frame whose length is not one of the FD lengths (10 bytes, say: python-can's
  virtual bus, vcan or a bug in the sender can produce one) is kept as it came, with
  its real `data`, and `dlc` the code a controller sends it with (the next FD length
  up: 10 bytes -> 9, i.e. 12 bytes on the wire, padded). Nothing is lost, and the
  capture counts it (`CaptureStats.irregular_by_reason`, reason "fd_length").
- A frame the format cannot represent truthfully is not written but counted by
  reason (`normalize`; `CaptureStats.unwritable_by_reason`): an ID outside its
  format's range, a classic frame of more than 8 data bytes, an FD frame of more
  than 64, a classic DLC outside 0..15, a flag that is not a boolean, a timestamp
  outside 0..2**64 ns, data that is not bytes. Such a frame still takes its
  sequence number, so the file shows the gap (`heavylift inspect`). The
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

A frame reaches the capture as fields (`CaptureWriter.write_raw`): the flags are
one bitmask, heavylift.dbc.frame_flags' FLAG_*, the bits the bus and the gateway use.
"""

from __future__ import annotations

import binascii
import json
import operator
import struct

import can

from heavylift.dbc.frame_flags import FLAG_BRS, FLAG_ERROR, FLAG_ESI, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE
from heavylift.gateway.capture import ros1

SCHEMA_NAME = "heavylift/CanFrame"
SCHEMA_ENCODING = ros1.SCHEMA_ENCODING
MESSAGE_ENCODING = ros1.MESSAGE_ENCODING
LEGACY_SCHEMA_NAME = "heavylift.CanFrame"  # the JSON encoding of captures before this one

FLAGS_MASK = (1 << 6) - 1
# the flags in the payload's order, and their names in the fields() view
FLAG_ORDER = (FLAG_EXTENDED, FLAG_FD, FLAG_BRS, FLAG_ESI, FLAG_ERROR, FLAG_REMOTE)
FLAG_NAMES = ("extended", "fd", "brs", "esi", "error", "remote")

HEAD = struct.Struct("<I7BBI")  # id, extended, fd, brs, esi, error, remote, rx, dlc, data length
HEAD_SIZE = HEAD.size  # 16
MAX_DATA = 64

FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)
_LEN_TO_DLC = {n: i for i, n in enumerate(FD_LENGTHS)}
# the DLC an FD frame of n bytes (0..64) goes on the wire with: the next FD length up
FD_DLC_OF_LEN = tuple(next(i for i, length in enumerate(FD_LENGTHS) if length >= n) for n in range(65))
MAX_ID = {False: 0x7FF, True: 0x1FFFFFFF}  # by is_extended_id (error frames: 0x1FFFFFFF, the error class bits)
MAX_TIMESTAMP_NS = (1 << 64) - 1  # MCAP log_time is a uint64

# The MCAP Message record's `sequence` is a uint32; ours count each bus's frames and
# wrap modulo 2**32. The specification (https://mcap.dev/spec#message-op0x05: "Optional
# message counter assigned by publisher") puts no constraint on its values, so any
# sequence, a wrapped counter included, makes a valid file.
SEQUENCE_MODULUS = 1 << 32
SEQUENCE_MASK = SEQUENCE_MODULUS - 1

# reasons a frame is not written (normalize) or written but irregular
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

RAW_FRAME_FIELDS = (
    ros1.Field("uint32", "id", "arbitration ID (11 or 29 bit); for error frames the error class bits"),
    ros1.Field("bool", "extended", "29-bit identifier"),
    ros1.Field("bool", "fd", "CAN FD frame"),
    ros1.Field("bool", "brs", "CAN FD bit rate switch"),
    ros1.Field("bool", "esi", "CAN FD error state indicator (sender error passive)"),
    ros1.Field("bool", "error", "error frame (SocketCAN CAN_ERR_FLAG)"),
    ros1.Field("bool", "remote", "remote transmission request"),
    ros1.Field("bool", "rx", "received (true), or sent by this node (false)"),
    ros1.Field("uint8", "dlc", "data length code as on the wire, 0..15"),
    ros1.Field("uint8[]", "data", "data bytes, 0..64"),
)
RAW_FRAME_SCHEMA = ros1.MessageSchema(SCHEMA_NAME, ros1.definition(
    RAW_FRAME_FIELDS, "One raw CAN or CAN FD frame as seen on the bus; the bus time is the message log_time (ns)."))
RAW_FRAME_SCHEMA_BYTES = RAW_FRAME_SCHEMA.data
_b64encode = binascii.b2a_base64
_b64decode = binascii.a2b_base64


class UnwritableFrame(ValueError):
    """A frame the raw encoding cannot represent; `reason` is one of the reasons above."""

    def __init__(self, reason: str, message: str):
        super().__init__(message)
        self.reason = reason


def _is_int(value) -> bool:
    """An integer value (int, numpy integer, integral float; not a bool flag's True/False only by accident)."""
    if isinstance(value, float):
        return value.is_integer()
    try:
        operator.index(value)
    except TypeError:
        return False
    return True


def _bit(value) -> int:
    """0 or 1 of a flag that is a boolean (or the integer 0 or 1); UnwritableFrame otherwise."""
    if value is True or value is False or (isinstance(value, int) and value in (0, 1)):
        return int(value)
    raise UnwritableFrame(BAD_FLAGS, f"a frame flag must be a boolean, got {value!r:.40}")


def _flag_bit(value, bit: int) -> int:
    """`bit` for a flag that is true, 0 for one that is false, -1 for one that is no boolean (the
    integers 0 and 1 count as booleans)."""
    if value is True:
        return bit
    if value is False:
        return 0
    if isinstance(value, int) and (value == 0 or value == 1):
        return bit if value == 1 else 0
    return -1


def flags_of(msg) -> int:
    """The FLAG_* bitmask of a python-can message; -1 if one of its flags is not a boolean
    (a frame the writer counts as bad_flags). AttributeError for something that is no message."""
    extended = _flag_bit(msg.is_extended_id, FLAG_EXTENDED)
    fd = _flag_bit(msg.is_fd, FLAG_FD)
    brs = _flag_bit(msg.bitrate_switch, FLAG_BRS)
    esi = _flag_bit(msg.error_state_indicator, FLAG_ESI)
    error = _flag_bit(msg.is_error_frame, FLAG_ERROR)
    remote = _flag_bit(msg.is_remote_frame, FLAG_REMOTE)
    if extended < 0 or fd < 0 or brs < 0 or esi < 0 or error < 0 or remote < 0:
        return -1
    return extended | fd | brs | esi | error | remote


def snapshot(data):
    """The frame's data as immutable bytes (python-can's is a bytearray its owner may reuse); anything
    that is no byte string is returned as it is, for the writer to count as bad_data."""
    if type(data) is bytes:
        return data
    if type(data) is bytearray:
        return bytes(data)
    try:
        view = memoryview(data)
    except TypeError:
        return data
    if view.ndim != 1 or view.itemsize != 1:
        return data
    return view.tobytes()


def normalize(frame_id, data, flags, rx, dlc) -> tuple[int, bytes, int, int, int, str | None]:
    """(id, data, flags, rx, dlc, irregularity) of a frame as it is written, or UnwritableFrame naming
    the reason, checked in this order: flags, data, ID, length, DLC. `dlc` None: that of the length.
    Everything written passes the reader's checks (`check_fields`), so one bad frame cannot make a
    file unreadable."""
    if type(flags) is not int or not 0 <= flags <= FLAGS_MASK:
        raise UnwritableFrame(BAD_FLAGS, f"flags must be a FLAG_* bitmask, got {flags!r:.40}")
    rx = _bit(rx)
    if type(data) is not bytes:
        raise UnwritableFrame(BAD_DATA, f"frame data must be bytes, got {type(data).__name__}")
    extended = bool(flags & (FLAG_EXTENDED | FLAG_ERROR))
    if not _is_int(frame_id) or not 0 <= frame_id <= MAX_ID[extended]:
        raise UnwritableFrame(ID_OUT_OF_RANGE, f"ID {frame_id!r:.40} is outside 0..0x{MAX_ID[extended]:X}")
    frame_id = int(frame_id)
    n = len(data)
    if flags & FLAG_FD:
        if n > MAX_DATA:
            raise UnwritableFrame(FD_TOO_LONG, f"CAN FD frame 0x{frame_id:X} has {n} data bytes; "
                                               f"FD frames carry at most 64")
        return frame_id, data, flags, rx, FD_DLC_OF_LEN[n], None if n in _LEN_TO_DLC else FD_LENGTH
    if n > 8:
        raise UnwritableFrame(CLASSIC_TOO_LONG, f"classic frame 0x{frame_id:X} has {n} data bytes; at most 8")
    if dlc is None:
        dlc = n
    elif not _is_int(dlc) or not 0 <= dlc <= 15:
        raise UnwritableFrame(BAD_DLC, f"classic DLC must be 0..15, got {dlc!r:.40}")
    return frame_id, data, flags, rx, int(dlc), None


def encode(frame_id: int, data: bytes, flags: int, rx: int, dlc: int) -> bytes:
    """The payload of a frame's normalized fields (`normalize`)."""
    return HEAD.pack(frame_id, *(1 if flags & bit else 0 for bit in FLAG_ORDER), rx, dlc, len(data)) + data


def fields_of(msg) -> tuple:
    """(id, data, flags, rx, dlc) of a python-can message, as `CaptureWriter.write_frame` hands them over.
    A message's dlc of None is no DLC (-1: bad_dlc for a classic frame), not "that of the length"."""
    dlc = msg.dlc
    return msg.arbitration_id, snapshot(msg.data), flags_of(msg), msg.is_rx, -1 if dlc is None else dlc


def encode_frame(msg: can.Message) -> bytes:
    """The payload of one frame (the timestamp goes in the MCAP log_time). Raises `UnwritableFrame`
    (a ValueError) for a frame the encoding cannot represent."""
    frame_id, data, flags, rx, dlc, _irregular = normalize(*fields_of(msg))
    return encode(frame_id, data, flags, rx, dlc)


def timestamp_ok(ns) -> bool:
    """Whether `ns` can be a log time: an integer in 0..2**64 - 1."""
    return isinstance(ns, int) and 0 <= ns <= MAX_TIMESTAMP_NS


def sequence_step(previous: int, sequence: int) -> int:
    """How far `sequence` is past `previous` modulo 2**32, as a signed step in
    -2**31 .. 2**31 - 1 (serial number arithmetic, RFC 1982): 1 for the next frame,
    k > 1 after a gap of k - 1 frames, 0 or negative for a repeat or a step back."""
    step = (sequence - previous) & SEQUENCE_MASK
    return step - SEQUENCE_MODULUS if step >= SEQUENCE_MODULUS // 2 else step


def timestamp_ns(seconds: float) -> int:
    """Float seconds to integer nanoseconds, exact to the nanosecond.

    Splitting off the integer part first keeps the fraction's full precision
    (t * 1e9 alone rounds to 256 ns at epoch magnitudes).
    """
    whole = int(seconds)
    return whole * 1_000_000_000 + round((seconds - whole) * 1e9)


def log_time_of(seconds) -> int | None:
    """`timestamp_ns(seconds)` if that is a log time (`timestamp_ok`), else None (NaN, infinite,
    negative, past 2**64 ns, not a number)."""
    try:
        ns = timestamp_ns(seconds)
    except (TypeError, ValueError, OverflowError):
        return None
    return ns if timestamp_ok(ns) else None


def seconds_from_ns(ns: int) -> float:
    """Inverse of `timestamp_ns`: the float nearest to ns / 1e9 for epoch times."""
    whole, frac = divmod(ns, 1_000_000_000)
    return whole + frac / 1e9


# ---- reading -------------------------------------------------------------------------------------

def check_fields(f) -> dict:
    """The fields of a payload (the view `decode_payload` gives), type- and range-checked: a garbled
    record must not come back as a frame with an unchecked ID or length."""
    if not isinstance(f, dict):
        raise ValueError(f"payload is a {type(f).__name__}, not a JSON object")
    for key in FLAG_NAMES:
        if not isinstance(f.get(key), bool):
            raise ValueError(f"{key!r} must be true or false, got {f.get(key)!r}")
    for key, hi in (("id", 0x1FFFFFFF), ("dlc", 15)):
        v = f.get(key)
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v <= hi:
            raise ValueError(f"{key!r} must be an integer in 0..{hi}, got {v!r}")
    if f.get("direction") not in ("rx", "tx"):
        raise ValueError(f"'direction' must be 'rx' or 'tx', got {f.get('direction')!r}")
    if not isinstance(f.get("data"), str) or len(f["data"]) > 88:  # base64 of 64 bytes
        raise ValueError(f"'data' must be base64 of 0..64 bytes, got {f.get('data')!r:.100}")
    return f


def _ros1_fields(payload) -> dict:
    if len(payload) < HEAD_SIZE:
        raise ValueError(f"a raw frame payload is at least {HEAD_SIZE} bytes, got {len(payload)}")
    frame_id, *bits, dlc, n = HEAD.unpack_from(payload)
    if any(b > 1 for b in bits):
        raise ValueError(f"flags must be 0 or 1, got {bits}")
    if n > MAX_DATA or HEAD_SIZE + n != len(payload):
        raise ValueError(f"data length {n} does not match the payload's {len(payload) - HEAD_SIZE} bytes")
    f = {name: bool(b) for name, b in zip(FLAG_NAMES, bits)}
    f.update(id=frame_id, dlc=dlc, direction="rx" if bits[6] else "tx",
             data=_b64encode(payload[HEAD_SIZE:], newline=False).decode())
    return f


def decode_payload(payload: bytes, encoding: str = MESSAGE_ENCODING) -> dict:
    """The checked fields of a raw frame record in either encoding, as the JSON encoding spelled them:
    id, extended, fd, brs, esi, error, remote, dlc, direction ("rx"/"tx"), data (base64).
    ValueError for a garbled payload."""
    if encoding == MESSAGE_ENCODING:
        return check_fields(_ros1_fields(payload))
    if encoding == "json":
        return check_fields(json.loads(payload))
    raise ValueError(f"raw frames are {MESSAGE_ENCODING} or json, not {encoding!r}")


def is_rx(payload: bytes, encoding: str = MESSAGE_ENCODING) -> bool:
    """Whether a raw frame record is of a received frame, without decoding it (a quick count;
    `decode_payload` checks)."""
    if encoding == MESSAGE_ENCODING:
        return len(payload) > 10 and payload[10] == 1
    return b'"direction":"rx"' in payload or b'"direction": "rx"' in payload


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


def decode_frame(payload: bytes, log_time_ns: int, channel: str | None = None,
                 encoding: str = MESSAGE_ENCODING) -> can.Message:
    """A python-can message back from a raw frame payload."""
    return message_from_fields(decode_payload(payload, encoding), log_time_ns, channel)
