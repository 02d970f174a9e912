"""A lean MCAP writer for captures: mcap's record classes for everything rare,
a bytearray chunk builder for the messages.

mcap's `Writer.add_message` builds a `Message` dataclass and writes it field by
field through a `BytesIO` (about 3.5 us per message); at full load on three buses
that alone is most of the capture thread's budget. Here a message is one
precompiled `struct` call appended to the open chunk's `bytearray`, and its
message-index entry two list appends; raw CAN frames (`add_raw_frames`) skip JSON
formatting too: their payload is a cached per-layout prefix (`raw_frame.
payload_prefix`) plus the base64 of the data, packed with the record header in
one `struct` call per frame layout.

The file is what the MCAP specification (https://mcap.dev/spec) describes and
what mcap's own Writer produces, record for record where it matters:

- Magic, Header; Metadata and Attachment records in the data section (indexed by
  Metadata Index / Attachment Index records in the summary).
- Schema and Channel records in the data section when registered, outside
  chunks, so always before the first chunk that references them (mcap's Writer
  puts them into the chunk in progress; the specification allows both), and
  repeated in the summary.
- Chunk records (op 0x06) holding Message records (op 0x05): message_start_time
  and message_end_time are the earliest and latest log_time in the chunk,
  uncompressed_size and uncompressed_crc (CRC32) are of the uncompressed records,
  compression "zstd", "lz4" or "" exactly as mcap's Writer compresses them. A
  chunk is finished once it holds more than `chunk_size` uncompressed bytes (as
  mcap's Writer does) and on `flush()`.
- After each chunk, one Message Index record (op 0x07) per channel with messages
  in it: (log_time, offset into the uncompressed records) per message, in file
  order. The chunk and its message indexes go to the stream in one write.
- Data End (data_section_crc 0: not computed, as mcap's Writer by default); then
  the summary: Schemas, Channels, Statistics (message count,
  schema/channel/attachment/metadata/chunk counts, message start and end time,
  per-channel message counts), Chunk Indexes (with message_index_offsets and
  message_index_length), Attachment Indexes, Metadata Indexes, one Summary Offset
  per group, the Footer with the summary CRC, and the closing magic.

Malformed frames never raise out of `add_raw_frames`: a frame the raw encoding
cannot represent is left out (it still takes its sequence number, so the gap
shows) and an FD frame of no FD length is written as it came; both are noted in
`frame_notes` for the caller to count (see `raw_frame`). The `sequence` field
wraps modulo 2**32 (`raw_frame.SEQUENCE_MODULUS`; the specification allows any
value).

Single-threaded: the capture's writer thread owns it.
"""

from __future__ import annotations

import binascii
import struct
import sys
import zlib
from array import array

from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (
    Attachment,
    AttachmentIndex,
    Channel,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)

from heavylift.gateway.capture import raw_frame
from heavylift.gateway.capture.raw_frame import SEQUENCE_MASK, timestamps_ns

COMPRESSIONS = ("zstd", "lz4", "none")
MAGIC = b"\x89MCAP0\r\n"  # 0x89 M C A P 0 \r \n, at the start and the end of the file

# opcode, record length, channel id, sequence, log time, publish time (+ data)
_MESSAGE = struct.Struct("<BQHIQQ")
_MESSAGE_OVERHEAD = 2 + 4 + 8 + 8  # record content before the data
# opcode, record length, message start, message end, uncompressed size, uncompressed crc
_CHUNK_HEAD = struct.Struct("<BQQQQI")
# opcode, record length, channel id, byte length of the records array
_MESSAGE_INDEX_HEAD = struct.Struct("<BQHI")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")
_LITTLE_ENDIAN = sys.byteorder == "little"
_MAX_LAYOUTS = 1 << 16  # cached raw frame layouts before the cache starts over
_SUFFIX = raw_frame.SUFFIX
_b64 = binascii.b2a_base64
_OP_MESSAGE = int(Opcode.MESSAGE)


def _compressor(compression: str):
    """(name in the Chunk record, function) as mcap's Writer compresses."""
    if compression == "zstd":
        import zstandard

        return "zstd", zstandard.ZstdCompressor(level=3).compress  # = zstandard.compress, reused
    if compression == "lz4":
        import lz4.frame

        return "lz4", lz4.frame.compress
    if compression == "none":
        return "", None
    raise ValueError(f"compression must be one of {sorted(COMPRESSIONS)}, not {compression!r}")


def _record_bytes(record) -> bytes:
    builder = RecordBuilder()
    record.write(builder)
    return builder.end()


class McapFileWriter:
    """Writes one MCAP file to a binary stream (see the module docstring).

    `start()` must be called first and `finish()` last; `position` is the number
    of bytes handed to the stream so far.
    """

    def __init__(self, stream, *, chunk_size: int = 1024 * 1024, compression: str = "zstd"):
        if chunk_size < 1:
            raise ValueError(f"chunk_size must be at least 1 byte, not {chunk_size}")
        self._stream = stream
        self._chunk_size = chunk_size
        self._compression, self._compress = _compressor(compression)
        self.position = 0

        self._buf = bytearray()  # the open chunk's uncompressed records
        # channel id -> flat [log_time, offset, log_time, offset, ...] of the open chunk;
        # lists are cleared, never replaced, so the hot loops may hold on to them
        self._index: dict[int, list[int]] = {}
        self._layouts: dict[tuple, tuple] = {}
        self._irregular_layouts: dict[tuple, tuple] = {}  # (layout, reason): never in _layouts, so they are noted
        # (index in the batch, reason, written) per malformed frame of the last add_raw_frames call;
        # cleared, never replaced
        self.frame_notes: list[tuple[int, str, bool]] = []

        self._schemas: dict[int, Schema] = {}
        self._channels: dict[int, Channel] = {}
        self._chunk_indexes: list[ChunkIndex] = []
        self._attachment_indexes: list[AttachmentIndex] = []
        self._metadata_indexes: list[MetadataIndex] = []
        self._channel_message_counts: dict[int, int] = {}
        self.message_count = 0
        self._message_start_time = 0
        self._message_end_time = 0
        self._finished = False

    # ---- plumbing ------------------------------------------------------------------
    def _emit(self, data) -> int:
        """Write `data`; return the offset it starts at."""
        offset = self.position
        self._stream.write(data)
        self.position = offset + len(data)
        return offset

    def _emit_record(self, record) -> tuple[int, int]:
        data = _record_bytes(record)
        return self._emit(data), len(data)

    # ---- records outside chunks ----------------------------------------------------
    def start(self, profile: str = "", library: str = "") -> None:
        self._emit(MAGIC)
        self._emit_record(Header(profile=profile, library=library))

    def add_metadata(self, name: str, data: dict[str, str]) -> None:
        offset, length = self._emit_record(Metadata(name=name, metadata=dict(data)))
        self._metadata_indexes.append(MetadataIndex(offset=offset, length=length, name=name))

    def add_attachment(self, create_time: int, log_time: int, name: str, media_type: str, data: bytes) -> None:
        offset, length = self._emit_record(Attachment(create_time=create_time, log_time=log_time, name=name,
                                                      media_type=media_type, data=data))
        self._attachment_indexes.append(AttachmentIndex(offset=offset, length=length, log_time=log_time,
                                                        create_time=create_time, data_size=len(data), name=name,
                                                        media_type=media_type))

    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        schema_id = len(self._schemas) + 1
        schema = Schema(id=schema_id, name=name, encoding=encoding, data=data)
        self._emit_record(schema)
        self._schemas[schema_id] = schema
        return schema_id

    def register_channel(self, topic: str, message_encoding: str, schema_id: int,
                         metadata: dict[str, str] | None = None) -> int:
        if schema_id != 0 and schema_id not in self._schemas:
            raise ValueError(f"channel {topic!r}: schema {schema_id} is not registered")
        channel_id = len(self._channels) + 1
        channel = Channel(id=channel_id, topic=topic, message_encoding=message_encoding, schema_id=schema_id,
                          metadata=dict(metadata or {}))
        self._emit_record(channel)  # before any chunk holding its messages
        self._channels[channel_id] = channel
        self._index[channel_id] = []
        return channel_id

    # ---- messages ------------------------------------------------------------------
    def add_message(self, channel_id: int, log_time: int, data: bytes, publish_time: int, sequence: int = 0) -> None:
        """One Message record into the open chunk (any channel, any payload)."""
        buf = self._buf
        idx = self._index[channel_id]  # KeyError: not a registered channel
        offset = len(buf)
        buf += _MESSAGE.pack(_OP_MESSAGE, _MESSAGE_OVERHEAD + len(data), channel_id, sequence & SEQUENCE_MASK,
                             log_time, publish_time)
        buf += data
        idx.append(log_time)
        idx.append(offset)
        if len(buf) > self._chunk_size:
            self.finish_chunk()

    def _layout(self, m, key: tuple, index: int) -> tuple:
        """(pack, record length, prefix) for frames shaped like `m`: the Message
        record header, the JSON prefix, the base64 data and the JSON suffix in one
        struct (whose fixed-size fields make a wrong cache entry impossible to write).
        Raises `raw_frame.UnwritableFrame` for a frame the encoding cannot represent;
        notes an irregular one (frame `index` of the batch), whose layout is kept apart."""
        lay = self._irregular_layouts.get(key)
        if lay is not None:
            self.frame_notes.append((index, lay[1], True))
            return lay[0]
        reason = raw_frame.unwritable_reason(m)
        if reason is not None:
            raise raw_frame.UnwritableFrame(reason, reason)
        prefix = raw_frame.payload_prefix(m)
        n64 = raw_frame.base64_length(key[-1])
        layout = (struct.Struct(f"<BQHIQQ{len(prefix)}s{n64}s{len(_SUFFIX)}s").pack,
                  _MESSAGE_OVERHEAD + len(prefix) + n64 + len(_SUFFIX), prefix)
        irregular = raw_frame.irregularity(m)
        cache = self._layouts if irregular is None else self._irregular_layouts
        if len(cache) >= _MAX_LAYOUTS:
            cache.clear()
        if irregular is None:
            cache[key] = layout
        else:
            cache[key] = (layout, irregular)
            self.frame_notes.append((index, irregular, True))
        return layout

    def add_raw_frames(self, channel_id: int, msgs, stamps, sequence: int) -> int:
        """python-can messages as raw frame records (`raw_frame.encode_frame`'s
        payload) on one channel, sequence numbers from `sequence + 1` modulo 2**32;
        `stamps` are their log times in ns (None: from `msg.timestamp`). Returns the
        last sequence number given out.

        Never raises for a malformed frame: one the raw encoding cannot represent
        (`raw_frame.unwritable_reason`, or a log time outside 0..2**64 ns) is not
        written but takes its sequence number; an FD frame of no FD length is
        written as it came. Either is noted in `frame_notes` as (index in `msgs`,
        reason, written), which this call clears first."""
        notes = self.frame_notes
        if notes:
            notes.clear()
        if stamps is None:
            stamps = timestamps_ns(msgs)  # None for a timestamp that is no time: that frame is not written
        sequence &= SEQUENCE_MASK
        room = SEQUENCE_MASK - sequence  # frames numbered before the counter wraps
        if len(msgs) <= room:
            return self._raw_frames(channel_id, msgs, stamps, sequence, 0)
        msgs, stamps = list(msgs), list(stamps)  # the rare batch across the wrap: 0xFFFFFFFF, then 0, 1, ...
        self._raw_frames(channel_id, msgs[:room], stamps[:room], sequence, 0)
        return self._raw_frames(channel_id, msgs[room:], stamps[room:], -1, room)

    def _raw_frames(self, channel_id: int, msgs, stamps, sequence: int, offset: int) -> int:
        """add_raw_frames without the wrap: sequence + len(msgs) <= 0xFFFFFFFF; frame k
        of `msgs` is frame offset + k of the caller's batch."""
        buf = self._buf
        idx = self._index[channel_id]
        add_index = idx.append
        layouts = self._layouts
        layout_of = layouts.get
        limit = self._chunk_size
        b64 = _b64
        suffix = _SUFFIX
        op = _OP_MESSAGE
        seq = sequence
        base = offset - sequence - 1  # + seq: the frame's index in the caller's batch
        for m, ns in zip(msgs, stamps, strict=True):
            seq += 1
            try:  # free in CPython 3.11+ until something raises
                data = m.data
                key = (m.arbitration_id, m.is_extended_id, m.is_fd, m.bitrate_switch, m.error_state_indicator,
                       m.is_error_frame, m.is_remote_frame, m.is_rx, m.dlc, len(data))
                lay = layout_of(key)
                if lay is None:
                    lay = self._layout(m, key, base + seq)
                record = lay[0](op, lay[1], channel_id, seq, ns, ns, lay[2], b64(data, newline=False), suffix)
            except Exception as exc:  # noqa: BLE001 - a malformed frame is noted and left out, never raised
                self._unwritable(m, ns, base + seq, exc)
                continue
            add_index(ns)
            add_index(len(buf))
            buf += record
            if len(buf) > limit:
                self.finish_chunk()
        return seq

    def _unwritable(self, m, ns, index: int, exc: Exception) -> None:
        notes = self.frame_notes
        if notes and notes[-1][0] == index:  # noted irregular, then failed after all (its timestamp)
            notes.pop()
        reason = exc.reason if isinstance(exc, raw_frame.UnwritableFrame) else raw_frame.failure_reason(m, ns)
        notes.append((index, reason, False))

    @property
    def chunk_bytes(self) -> int:
        """Uncompressed bytes in the open chunk."""
        return len(self._buf)

    def finish_chunk(self) -> None:
        """Write the open chunk and its message indexes (nothing if it is empty)."""
        buf = self._buf
        if not buf:
            return
        uncompressed_size = len(buf)
        crc = zlib.crc32(buf)
        data = self._compress(buf) if self._compress is not None else bytes(buf)
        buf.clear()

        start = end = None
        indexes: list[bytes] = []
        index_channels: list[int] = []
        counts = self._channel_message_counts
        n_messages = 0
        for channel_id, entries in self._index.items():
            if not entries:
                continue
            n = len(entries) // 2
            times = entries[0::2]
            lo, hi = min(times), max(times)
            start = lo if start is None or lo < start else start
            end = hi if end is None or hi > end else end
            packed = array("Q", entries)
            if not _LITTLE_ENDIAN:
                packed.byteswap()
            indexes.append(_MESSAGE_INDEX_HEAD.pack(Opcode.MESSAGE_INDEX, 2 + 4 + 16 * n, channel_id, 16 * n)
                           + packed.tobytes())
            index_channels.append(channel_id)
            counts[channel_id] = counts.get(channel_id, 0) + n
            n_messages += n
            entries.clear()

        name = self._compression.encode()
        content_length = 8 + 8 + 8 + 4 + 4 + len(name) + 8 + len(data)
        head = (_CHUNK_HEAD.pack(Opcode.CHUNK, content_length, start, end, uncompressed_size, crc)
                + _U32.pack(len(name)) + name + _U64.pack(len(data)))
        chunk_length = len(head) + len(data)
        chunk_offset = self._emit(b"".join([head, data, *indexes]))  # one write: a tear loses this chunk only

        offsets = {}
        pos = chunk_offset + chunk_length
        for channel_id, record in zip(index_channels, indexes):
            offsets[channel_id] = pos
            pos += len(record)
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=start, message_end_time=end, chunk_start_offset=chunk_offset,
            chunk_length=chunk_length, message_index_offsets=offsets,
            message_index_length=pos - chunk_offset - chunk_length, compression=self._compression,
            compressed_size=len(data), uncompressed_size=uncompressed_size))

        if self.message_count == 0:
            self._message_start_time, self._message_end_time = start, end
        else:
            self._message_start_time = min(self._message_start_time, start)
            self._message_end_time = max(self._message_end_time, end)
        self.message_count += n_messages

    def flush(self) -> None:
        """Finish the open chunk and flush the stream (no fsync)."""
        self.finish_chunk()
        self._stream.flush()

    # ---- the end -------------------------------------------------------------------
    def statistics(self) -> Statistics:
        """The Statistics record as of the last finished chunk."""
        return Statistics(
            message_count=self.message_count, schema_count=len(self._schemas), channel_count=len(self._channels),
            attachment_count=len(self._attachment_indexes), metadata_count=len(self._metadata_indexes),
            chunk_count=len(self._chunk_indexes), message_start_time=self._message_start_time,
            message_end_time=self._message_end_time, channel_message_counts=dict(self._channel_message_counts))

    def finish(self) -> None:
        """Write the last chunk, Data End, the summary, the summary offsets, the
        footer and the closing magic. Does not close the stream."""
        if self._finished:
            return
        self.finish_chunk()
        self._emit_record(DataEnd(data_section_crc=0))  # 0: not computed (as mcap's Writer by default)

        summary_start = self.position
        summary = RecordBuilder()
        offsets: list[SummaryOffset] = []

        def group(opcode: Opcode, records) -> None:
            begin = summary.count
            for record in records:
                record.write(summary)
            offsets.append(SummaryOffset(group_opcode=opcode, group_start=summary_start + begin,
                                         group_length=summary.count - begin))

        group(Opcode.SCHEMA, self._schemas.values())
        group(Opcode.CHANNEL, self._channels.values())
        group(Opcode.STATISTICS, [self.statistics()])
        group(Opcode.CHUNK_INDEX, self._chunk_indexes)
        group(Opcode.ATTACHMENT_INDEX, self._attachment_indexes)
        group(Opcode.METADATA_INDEX, self._metadata_indexes)
        summary_offset_start = summary_start + summary.count
        for offset in offsets:
            offset.write(summary)
        summary_data = summary.end()

        crc = zlib.crc32(summary_data)
        crc = zlib.crc32(struct.pack("<BQQQ", Opcode.FOOTER, 8 + 8 + 4, summary_start, summary_offset_start), crc)
        self._emit(summary_data)
        self._emit_record(Footer(summary_start=summary_start, summary_offset_start=summary_offset_start,
                                 summary_crc=crc))
        self._emit(MAGIC)
        self._finished = True


__all__ = ["COMPRESSIONS", "McapFileWriter"]
