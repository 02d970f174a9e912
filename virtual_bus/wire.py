"""Wire format between `heavylift bus serve` and its clients, and where they meet.

Every record is length-prefixed:

    u32 body_length | u8 kind | body

Frame records (FRAME: to or from the bus, ECHO: the receiver's own frame coming
back) have an 80-byte body: f64 timestamp, then the frame as a SocketCAN
`struct canfd_frame` (72 bytes, host byte order; CANFD_FDF clear = classic frame,
see socketcan_frame). Control records (HELLO, WELCOME, FILTERS, STATS_REQUEST,
STATS, ERROR, BYE) carry UTF-8 JSON.

Leaving: a client's shutdown() sends BYE and waits for the server's BYE, which
comes once the frames this client queued have been sent (or the drain's time
bound ran out) and says how many were discarded; a client that just closes its
socket has its queued frames sent all the same, the loss counted either way.

The server listens on a Unix socket in Linux's abstract namespace,
"\\0heavylift-bus-<channel>": nothing leaves the host, and the name disappears
with the process, so there are no stale socket files to clean up.
"""

from __future__ import annotations

import json
import struct
from collections.abc import Iterator

HELLO = 1  # client -> server: {"node", "receive_own_messages", "receive_error_frames", "fd", "receive"}
WELCOME = 2  # server -> client: {"channel", "bitrate", "data_bitrate", "clock"}
FRAME = 3  # both ways: a frame (to the bus, or received from it)
ECHO = 4  # server -> client: the client's own frame, after transmission
FILTERS = 5  # client -> server: python-can filters list, or null
STATS_REQUEST = 6  # client -> server: {}
STATS = 7  # server -> client: BusStatistics.to_dict() plus server facts
ERROR = 8  # server -> client: {"message"}
BYE = 9  # client -> server: {"timeout"} (seconds the drain may take); server -> client: {"discarded"}
KIND_NAMES = {HELLO: "HELLO", WELCOME: "WELCOME", FRAME: "FRAME", ECHO: "ECHO", FILTERS: "FILTERS",
              STATS_REQUEST: "STATS_REQUEST", STATS: "STATS", ERROR: "ERROR", BYE: "BYE"}

PROTOCOL_VERSION = 2  # 2: BYE
HEADER = struct.Struct("=IB")
FRAME_BODY_SIZE = 8 + 72
# header, timestamp and canfd_frame in one struct: one pack/unpack per frame
FRAME_RECORD = struct.Struct("=IBdIBBBB64s")
FRAME_RECORD_SIZE = FRAME_RECORD.size
MAX_BODY = 16 * 1024 * 1024  # a record larger than this is a protocol error, not a big stats table

ABSTRACT_PREFIX = "heavylift-bus-"


class ProtocolError(Exception):
    """The peer sent something that is not this wire format."""


_SUN_PATH = 108  # bytes of sockaddr_un.sun_path, the leading NUL of an abstract name included
MAX_CHANNEL_BYTES = _SUN_PATH - 1 - len(ABSTRACT_PREFIX)


def check_channel(channel: str) -> str:
    """`channel` if it can name a served bus, else ValueError saying what a name must be: it becomes
    part of a socket name (at most 108 bytes) and a field of /proc/net/unix (no white space)."""
    if not isinstance(channel, str) or not channel or any(c.isspace() or not c.isprintable() or c == "/"
                                                          for c in channel):
        raise ValueError(f"bad channel name {channel!r}: expected a non-empty name of printable "
                         "characters without white space or '/'")
    size = len(channel.encode())
    if size > MAX_CHANNEL_BYTES:
        raise ValueError(f"bad channel name {channel[:20]!r}... ({size} bytes): expected at most "
                         f"{MAX_CHANNEL_BYTES} bytes (it becomes part of a Unix socket name)")
    return channel


def socket_address(channel: str) -> str:
    return "\0" + ABSTRACT_PREFIX + check_channel(channel)


def address_text(channel: str) -> str:
    """How the address shows in /proc/net/unix and ss: '@' for the leading NUL."""
    return "@" + ABSTRACT_PREFIX + channel


def frame_record(kind: int, timestamp: float, can_id: int, length: int, flags: int, data: bytes) -> bytes:
    return FRAME_RECORD.pack(FRAME_BODY_SIZE, kind, timestamp, can_id, length, flags, 0, 0, data)


def json_record(kind: int, payload: object) -> bytes:
    body = json.dumps(payload, separators=(",", ":")).encode()
    return HEADER.pack(len(body), kind) + body


def split_records(buffer: bytearray) -> Iterator[tuple[int, int, int]]:
    """(kind, offset of the record, body length) of each complete record in `buffer`.

    The caller deletes the consumed prefix (up to the end of the last record
    yielded) when done; incomplete tails stay for the next read.
    """
    offset = 0
    end = len(buffer)
    header_size = HEADER.size
    unpack = HEADER.unpack_from
    while end - offset >= header_size:
        length, kind = unpack(buffer, offset)
        if length > MAX_BODY or kind not in KIND_NAMES:
            raise ProtocolError(f"bad record header at byte {offset}: kind {kind}, length {length}")
        if kind in (FRAME, ECHO) and length != FRAME_BODY_SIZE:
            raise ProtocolError(f"{KIND_NAMES[kind]} record must have a {FRAME_BODY_SIZE}-byte body, got {length}")
        if end - offset < header_size + length:
            return
        yield kind, offset, length
        offset += header_size + length


def json_body(buffer: bytearray, offset: int, length: int) -> object:
    start = offset + HEADER.size
    try:
        return json.loads(bytes(buffer[start : start + length]))
    except ValueError as error:
        raise ProtocolError(f"bad JSON in control record: {error}") from None
