"""The open chunk of an MCAP file: Message records built in place, and their index.

Records are written straight into one growable byte buffer: `begin` writes a
Message record's header (opcode 0x05, record length, channel id, sequence, log
time, publish time = log time) and returns where its payload goes; the caller
fills the payload with the `put_*` calls (little-endian, as MCAP and ROS 1 are).
Each record is noted in the index (channel, log time, offset), from which
`message_indexes` builds the Message Index records that follow the chunk in the
file. `mcap_file.McapFileWriter` compresses and writes the chunk.

Compiled (chunk.pxd): the writes are C stores into a typed view of the buffer;
the same code runs as plain Python with HEAVYLIFT_PURE=1.
"""

from __future__ import annotations

import sys
from array import array

RECORD_HEAD = 1 + 8 + 2 + 4 + 8 + 8  # opcode, record length, channel id, sequence, log time, publish time
_MESSAGE_OVERHEAD = RECORD_HEAD - 9  # record content before the payload
_OP_MESSAGE = 0x05
_OP_MESSAGE_INDEX = 0x07
_INDEX_HEAD = 1 + 8 + 2 + 4  # opcode, record length, channel id, byte length of the entries
_SEQUENCE_MASK = 0xFFFFFFFF
_LITTLE_ENDIAN = sys.byteorder == "little"  # a C double's bytes are already in the order MCAP wants


class ChunkBuffer:
    """Message records of the open chunk (see the module docstring). Single-threaded."""

    def __init__(self, capacity: int = 1 << 17):
        capacity = max(capacity, 4096)
        self._storage = bytearray(capacity)
        self._buf = self._storage
        self._capacity = capacity
        self._scratch = bytearray(8)
        self._scratch_bytes = self._scratch
        self._scratch_double = memoryview(self._scratch).cast("d")
        self.size = 0
        self.count = 0
        self.start_time = 0
        self.end_time = 0
        self.max_channel = 0
        self._index_capacity = 1024
        self._channels = array("H", bytes(2 * self._index_capacity))
        self._times = array("Q", bytes(8 * self._index_capacity))
        self._offsets = array("Q", bytes(8 * self._index_capacity))

    # ---- room -------------------------------------------------------------------------------
    def _grow(self, need: int) -> None:
        """Make room for `need` more bytes (the buffer doubles, its contents copied)."""
        capacity = max(2 * self._capacity, self.size + need)
        grown = bytearray(capacity)
        grown[:self.size] = self._storage[:self.size]
        self._storage = grown
        self._buf = grown
        self._capacity = capacity

    def _grow_index(self) -> None:
        n = 2 * self._index_capacity
        channels = array("H", bytes(2 * n))
        times = array("Q", bytes(8 * n))
        offsets = array("Q", bytes(8 * n))
        channels[:self.count] = self._channels[:self.count]
        times[:self.count] = self._times[:self.count]
        offsets[:self.count] = self._offsets[:self.count]
        self._channels, self._times, self._offsets = channels, times, offsets
        self._index_capacity = n

    # ---- records ----------------------------------------------------------------------------
    def begin(self, channel_id: int, sequence: int, log_time: int, length: int) -> int:
        """Append a Message record with a payload of `length` bytes, to be filled with put_*;
        returns the payload's position. `sequence` is taken modulo 2**32."""
        need = RECORD_HEAD + length
        if self.size + need > self._capacity:
            self._grow(need)
        if self.count == self._index_capacity:
            self._grow_index()
        pos = self.size
        self._buf[pos] = _OP_MESSAGE
        self.put_u64(pos + 1, _MESSAGE_OVERHEAD + length)
        self.put_u16(pos + 9, channel_id)
        self.put_u32(pos + 11, sequence & _SEQUENCE_MASK)
        self.put_u64(pos + 15, log_time)
        self.put_u64(pos + 23, log_time)
        i = self.count
        self._channels[i] = channel_id
        self._times[i] = log_time
        self._offsets[i] = pos
        if i == 0 or log_time < self.start_time:
            self.start_time = log_time
        if i == 0 or log_time > self.end_time:
            self.end_time = log_time
        if channel_id > self.max_channel:
            self.max_channel = channel_id
        self.count = i + 1
        self.size = pos + need
        return pos + RECORD_HEAD

    def add(self, channel_id: int, sequence: int, log_time: int, data, publish_time: int) -> None:
        """One Message record with the payload `data` (bytes-like)."""
        n = len(data)
        pos = self.begin(channel_id, sequence, log_time, n)
        if publish_time != log_time:
            self.put_u64(pos - 8, publish_time)
        self._storage[pos:pos + n] = data

    def put_u8(self, pos: int, value: int) -> None:
        self._buf[pos] = value & 0xFF

    def put_u16(self, pos: int, value: int) -> None:
        self._buf[pos] = value & 0xFF
        self._buf[pos + 1] = (value >> 8) & 0xFF

    def put_u32(self, pos: int, value: int) -> None:
        self._buf[pos] = value & 0xFF
        self._buf[pos + 1] = (value >> 8) & 0xFF
        self._buf[pos + 2] = (value >> 16) & 0xFF
        self._buf[pos + 3] = (value >> 24) & 0xFF

    def put_u64(self, pos: int, value: int) -> None:
        for k in range(8):
            self._buf[pos + k] = (value >> (8 * k)) & 0xFF

    def put_int(self, pos: int, value: int, size: int) -> None:
        """A signed or unsigned integer in `size` bytes, two's complement."""
        for k in range(size):
            self._buf[pos + k] = (value >> (8 * k)) & 0xFF

    def put_f64(self, pos: int, value: float) -> None:
        self._scratch_double[0] = value
        for k in range(8):
            self._buf[pos + k] = self._scratch_bytes[k if _LITTLE_ENDIAN else 7 - k]

    def put_bytes(self, pos: int, data: bytes) -> None:
        n = len(data)
        p = data
        for k in range(n):
            self._buf[pos + k] = p[k]

    # ---- the chunk --------------------------------------------------------------------------
    def records(self) -> memoryview:
        """The uncompressed records (a view, valid until the next write or `clear`)."""
        return memoryview(self._storage)[:self.size]

    def message_indexes(self) -> tuple[bytes, list]:
        """The Message Index records of the chunk, one per channel with messages in it (in channel
        order, entries in record order), and [(channel id, start in those bytes, message count)]."""
        n_channels = self.max_channel + 1
        counts = array("Q", bytes(8 * n_channels))
        for i in range(self.count):
            counts[self._channels[i]] += 1
        starts = array("Q", bytes(8 * n_channels))  # where each channel's next entry goes
        placed = []
        total = 0
        for c in range(n_channels):
            n = counts[c]
            if n:
                placed.append((c, total, n))
                starts[c] = total + _INDEX_HEAD
                total += _INDEX_HEAD + 16 * n
        out = bytearray(total)
        for c, at, n in placed:
            out[at] = _OP_MESSAGE_INDEX
            out[at + 1:at + 9] = (2 + 4 + 16 * n).to_bytes(8, "little")
            out[at + 9:at + 11] = c.to_bytes(2, "little")
            out[at + 11:at + 15] = (16 * n).to_bytes(4, "little")
        self._entries(out, starts)
        return bytes(out), placed

    def _entries(self, out: bytearray, starts) -> None:
        """Each record's (log time, offset) entry into its channel's index record in `out`."""
        for i in range(self.count):
            c = self._channels[i]
            at = starts[c]
            t = self._times[i]
            o = self._offsets[i]
            for k in range(8):
                out[at + k] = (t >> (8 * k)) & 0xFF
                out[at + 8 + k] = (o >> (8 * k)) & 0xFF
            starts[c] = at + 16

    def clear(self) -> None:
        self.size = 0
        self.count = 0
        self.max_channel = 0
        self.start_time = 0
        self.end_time = 0


__all__ = ["ChunkBuffer", "RECORD_HEAD"]
