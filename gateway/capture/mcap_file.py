"""A lean MCAP writer for captures: mcap's record classes for everything rare,
a chunk built in place for the messages.

mcap's `Writer.add_message` builds a `Message` dataclass and writes it field by
field through a `BytesIO` (about 3.5 us per message), and finishes a chunk
synchronously inside the call that fills it. Here the open chunk is a
`chunk.ChunkBuffer` that the capture's recorder writes records into directly
(compiled, a few C stores per field); `add_message` is the path for a payload
already encoded. Compression, CRC and the stream write release the GIL.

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

The `sequence` field wraps modulo 2**32 (`raw_frame.SEQUENCE_MODULUS`; the
specification allows any value).

Single-threaded: the capture's writer thread owns it.
"""

from __future__ import annotations

import struct
import zlib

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

from heavylift.gateway.capture.chunk import ChunkBuffer
from heavylift.gateway.capture.raw_frame import SEQUENCE_MASK

COMPRESSIONS = ("zstd", "lz4", "none")
MAGIC = b"\x89MCAP0\r\n"  # 0x89 M C A P 0 \r \n, at the start and the end of the file

# opcode, record length, message start, message end, uncompressed size, uncompressed crc
_CHUNK_HEAD = struct.Struct("<BQQQQI")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")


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

        # the open chunk: its capacity is the size a chunk is finished at plus room for the record past it
        self.chunk = ChunkBuffer(chunk_size + 4096 if chunk_size < (1 << 26) else 1 << 20)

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
        return channel_id

    @property
    def chunk_size(self) -> int:
        """The uncompressed size past which a chunk is finished."""
        return self._chunk_size

    # ---- messages ------------------------------------------------------------------
    def add_message(self, channel_id: int, log_time: int, data: bytes, publish_time: int, sequence: int = 0) -> None:
        """One Message record into the open chunk (any channel, any payload)."""
        if channel_id not in self._channels:
            raise KeyError(f"channel {channel_id} is not registered")
        self.chunk.add(channel_id, sequence & SEQUENCE_MASK, log_time, data, publish_time)
        if self.chunk.size > self._chunk_size:
            self.finish_chunk()

    @property
    def chunk_bytes(self) -> int:
        """Uncompressed bytes in the open chunk."""
        return self.chunk.size

    def finish_chunk(self) -> None:
        """Write the open chunk and its message indexes (nothing if it is empty)."""
        chunk = self.chunk
        if chunk.count == 0:
            return
        records = chunk.records()
        uncompressed_size = len(records)
        crc = zlib.crc32(records)
        data = self._compress(records) if self._compress is not None else bytes(records)
        del records  # the view must go before the buffer is written again
        indexes, placed = chunk.message_indexes()
        start, end, n_messages = chunk.start_time, chunk.end_time, chunk.count
        chunk.clear()

        name = self._compression.encode()
        content_length = 8 + 8 + 8 + 4 + 4 + len(name) + 8 + len(data)
        head = (_CHUNK_HEAD.pack(Opcode.CHUNK, content_length, start, end, uncompressed_size, crc)
                + _U32.pack(len(name)) + name + _U64.pack(len(data)))
        chunk_length = len(head) + len(data)
        chunk_offset = self._emit(b"".join([head, data, indexes]))  # one write: a tear loses this chunk only

        index_start = chunk_offset + chunk_length
        counts = self._channel_message_counts
        offsets = {}
        for channel_id, at, n in placed:
            offsets[channel_id] = index_start + at
            counts[channel_id] = counts.get(channel_id, 0) + n
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=start, message_end_time=end, chunk_start_offset=chunk_offset,
            chunk_length=chunk_length, message_index_offsets=offsets, message_index_length=len(indexes),
            compression=self._compression, compressed_size=len(data), uncompressed_size=uncompressed_size))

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
