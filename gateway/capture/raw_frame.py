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
- Error frames (SocketCAN CAN_ERR_FLAG) keep their error class bits in `id` and
  the 8 error detail bytes in `data`.
- The MCAP `sequence` field counts the bus's frames from 1, so a reader can tell
  a gap in the recording from a quiet bus.

The hot path (`encode_frame`) is a format string, not `json.dumps`: it runs for
every frame on the writer thread, and this is four times cheaper.
"""

from __future__ import annotations

import binascii
import json

import can

SCHEMA_NAME = "heavylift.CanFrame"
MESSAGE_ENCODING = "json"

FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)
_LEN_TO_DLC = {n: i for i, n in enumerate(FD_LENGTHS)}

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

# bytes formatting end to end: no str round trip on the hot path
_FORMAT = (b'{"id":%d,"extended":%s,"fd":%s,"brs":%s,"esi":%s,"error":%s,"remote":%s,'
           b'"dlc":%d,"direction":"%s","data":"%s"}')
_BOOL = (b"false", b"true")
_DIRECTION = (b"tx", b"rx")
_b64encode = binascii.b2a_base64
_b64decode = binascii.a2b_base64


def wire_dlc(msg: can.Message) -> int:
    """The data length code of a python-can message."""
    if msg.is_fd:
        try:
            return _LEN_TO_DLC[len(msg.data)]
        except KeyError:
            raise ValueError(f"CAN FD frame 0x{msg.arbitration_id:X} has {len(msg.data)} data bytes; "
                             f"FD lengths are {FD_LENGTHS}") from None
    return msg.dlc


def encode_frame(msg: can.Message) -> bytes:
    """The JSON payload of one frame (the timestamp goes in the MCAP log_time)."""
    B = _BOOL
    if msg.is_fd:
        dlc = _LEN_TO_DLC.get(len(msg.data))
        if dlc is None:
            dlc = wire_dlc(msg)  # raises, naming the frame
    else:
        dlc = msg.dlc
    return _FORMAT % (
        msg.arbitration_id, B[msg.is_extended_id], B[msg.is_fd], B[msg.bitrate_switch],
        B[msg.error_state_indicator], B[msg.is_error_frame], B[msg.is_remote_frame], dlc,
        _DIRECTION[msg.is_rx], _b64encode(msg.data, newline=False),
    )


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
    # python-can's dlc is the length for FD frames and the DLC itself for classic ones
    dlc = FD_LENGTHS[f["dlc"]] if fd else f["dlc"]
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
