"""Recovering a capture whose writer died (SIGKILL, power cut, full disk), or whose bytes were damaged.

A killed writer's file has a header and complete chunks, then at most one partial record,
and no summary or footer, so mcap's indexed reader refuses it (verified with mcap 1.6:
`make_reader(f).iter_messages()` raises RecordLengthLimitExceeded or EndOfFile on the
torn tail). A damaged file (a flipped byte mid-file) has one unreadable record among
intact ones.

`scan_records` walks the records front to back, opens each chunk and checks its CRC. A
record that cannot be read (a torn tail, a bad CRC, a garbled length or opcode) does not
end the scan: it resynchronises on the next chunk that checks out (its header's lengths
agree with each other and with the file, its data decompresses, its CRC matches) and goes
on from there, so every intact chunk after a damaged one is kept; the damaged byte ranges
are listed in the report. `recover_file` writes what it found to a new, finalised file
with the same schemas, channels, metadata and attachments.
"""

from __future__ import annotations

import io
import logging
import mmap
import os
import re
import struct
from dataclasses import dataclass, field
from pathlib import Path

from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import (Attachment, Channel, Chunk, DataEnd, Footer, Header, Message, Metadata, Schema)
from mcap.stream_reader import breakup_chunk
from mcap.writer import CompressionType, Writer

from heavylift.gateway.capture.metadata import heavylift_version

log = logging.getLogger(__name__)

MAGIC = b"\x89MCAP0\r\n"
_U64 = struct.Struct("<Q")
# what a chunk record starts with: opcode, record length, three u64 and a u32 (times, size, CRC), then the
# compression name as a u32-prefixed string; a damaged stretch is searched for the next one (C speed)
_CHUNK_START = re.compile(rb"\x06.{36}(?:\x04\x00\x00\x00zstd|\x03\x00\x00\x00lz4|\x00\x00\x00\x00)", re.DOTALL)
# records read outside chunks (the rest, indexes and statistics, are rebuilt by the writer)
_READERS = {Opcode.HEADER: Header.read, Opcode.FOOTER: Footer.read, Opcode.SCHEMA: Schema.read,
            Opcode.CHANNEL: Channel.read, Opcode.METADATA: Metadata.read, Opcode.ATTACHMENT: Attachment.read,
            Opcode.DATA_END: DataEnd.read, Opcode.CHUNK: Chunk.read}
_KNOWN = frozenset(int(o) for o in Opcode)


@dataclass
class RecoveryReport:
    source: str
    output: str
    chunks: int = 0
    messages: int = 0
    metadata: int = 0
    attachments: int = 0
    finalised: bool = False  # the source had a footer, and nothing was damaged
    stopped_at: int | None = None  # byte offset of the first unreadable record
    reason: str | None = None  # why it was unreadable
    source_bytes: int = 0
    damaged: list[tuple[int, int, str]] = field(default_factory=list)  # [start, end) skipped, and why
    orphaned: int = 0  # messages whose channel record was in a damaged stretch: not written
    written: bool = False

    @property
    def empty(self) -> bool:
        """Nothing worth a file: no message, metadata record or attachment."""
        return not (self.messages or self.metadata or self.attachments)

    @property
    def damaged_bytes(self) -> int:
        return sum(end - start for start, end, _ in self.damaged)

    def summary(self) -> str:
        head = (f"recovered {self.messages} messages in {self.chunks} chunks, {self.metadata} metadata records, "
                f"{self.attachments} attachments from {self.source}" + (f" into {self.output}" if self.written else ""))
        if self.finalised:
            return f"{head}; the file was already finalised"
        if not self.damaged:
            return f"{head}; nothing was damaged, but the file had no footer"
        where = "; ".join(f"bytes {s}-{e} ({reason})" for s, e, reason in self.damaged[:5])
        more = f" and {len(self.damaged) - 5} more" if len(self.damaged) > 5 else ""
        orphans = f"; {self.orphaned} messages of channels defined in a damaged stretch left out" if self.orphaned else ""
        return (f"{head}; skipped {self.damaged_bytes} of {self.source_bytes} bytes in {len(self.damaged)} damaged "
                f"stretch{'es' if len(self.damaged) != 1 else ''}: {where}{more}{orphans}")


def _why(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__


def _read_record(opcode: int, body: bytes):
    reader = _READERS.get(opcode)
    if reader is None:
        return None  # an index, statistics or message outside a chunk: nothing the writer keeps
    return reader(ReadDataStream(io.BytesIO(body)))


def _chunk_at(buf, pos: int) -> tuple[Chunk, list] | None:
    """The chunk record at `pos` and its records, if it checks out; None otherwise."""
    if len(buf) - pos < 9:
        return None
    length = _U64.unpack_from(buf, pos + 1)[0]
    end = pos + 9 + length
    if end > len(buf) or length < 40:
        return None
    try:
        chunk = Chunk.read(ReadDataStream(io.BytesIO(buf[pos + 9:end])))
        if 8 + 8 + 8 + 4 + 4 + len(chunk.compression) + 8 + len(chunk.data) != length:
            return None
        return chunk, breakup_chunk(chunk, validate_crc=True)
    except Exception:  # noqa: BLE001 - anything a garbled chunk does in zstd, lz4, struct or utf-8
        return None


def _next_chunk(buf, start: int) -> int | None:
    """Offset of the next chunk at or after `start` that checks out."""
    for match in _CHUNK_START.finditer(buf, start):
        if _chunk_at(buf, match.start()) is not None:
            return match.start()
    return None


def _damage(report, start: int, end: int, reason: str) -> None:
    if report is not None:
        report.damaged.append((start, end, reason))
        if report.stopped_at is None:
            report.stopped_at, report.reason = start, reason


def _walk(buf, report: RecoveryReport | None):
    size = len(buf)
    pos = len(MAGIC)
    if bytes(buf[:len(MAGIC)]) != MAGIC:
        found = _next_chunk(buf, 0)
        _damage(report, 0, found if found is not None else size, "not an MCAP file: no MCAP magic at the start")
        if found is None:
            return
        pos = found
    while pos < size:
        problem = None
        if size - pos < 9:
            problem = "a torn record at the end"
        else:
            opcode, length = buf[pos], _U64.unpack_from(buf, pos + 1)[0]
            end = pos + 9 + length
            if opcode not in _KNOWN:
                problem = f"unknown record opcode 0x{opcode:02X}"
            elif end > size:
                problem = f"a record of {length} bytes runs past the end of the file"
        if problem is None and opcode == Opcode.CHUNK:
            checked = _chunk_at(buf, pos)
            if checked is None:
                problem = "a chunk that does not check out (its CRC, compression or lengths)"
            else:
                record, inner = checked
        elif problem is None:
            try:
                record, inner = _read_record(opcode, bytes(buf[pos + 9:end])), None
            except Exception as exc:  # noqa: BLE001 - any garbled record: skip to the next good chunk
                problem = _why(exc)
        if problem is not None:
            found = _next_chunk(buf, pos + 1)
            _damage(report, pos, found if found is not None else size, problem)
            if found is None:
                return
            pos = found
            continue
        if inner is not None:
            if report is not None:
                report.chunks += 1
            yield from inner
        elif record is not None:
            yield record
            if isinstance(record, Footer):
                if report is not None and not report.damaged:
                    report.finalised = True
                return
        pos = end


def scan_records(path: str | Path, report: RecoveryReport | None = None):
    """Yield the intact records of a possibly truncated or damaged MCAP file, chunks opened."""
    with open(path, "rb") as f:
        if os.fstat(f.fileno()).st_size == 0:
            _damage(report, 0, 0, "an empty file")
            return
        with mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as buf:
            yield from _walk(buf, report)


def recovered_path(path: str | Path) -> Path:
    path = Path(path)
    return path.with_name(f"{path.stem}-recovered{path.suffix or '.mcap'}")


def recover_file(path: str | Path, output: str | Path | None = None, *, chunk_size: int = 1 << 20,
                 write_empty: bool = True) -> RecoveryReport:
    """Copy every intact record of `path` into a finalised MCAP at `output` (written beside it, renamed into
    place when complete). With write_empty=False, a source with nothing recoverable writes nothing."""
    path = Path(path)
    output = Path(output) if output is not None else recovered_path(path)
    if output.resolve() == path.resolve():
        raise ValueError(f"recovery output {output} would overwrite its source; expected another path")
    report = RecoveryReport(str(path), str(output), source_bytes=path.stat().st_size)
    schema_ids: dict[int, int] = {}
    channel_ids: dict[int, int] = {}
    tmp = output.with_name(output.name + ".part")
    try:
        with open(tmp, "wb") as out:
            writer = Writer(out, chunk_size=chunk_size, compression=CompressionType.ZSTD)
            writer.start(profile="", library=f"heavylift {heavylift_version()} recover")
            for record in scan_records(path, report):
                if isinstance(record, Schema):
                    if record.id not in schema_ids:
                        schema_ids[record.id] = writer.register_schema(record.name, record.encoding, record.data)
                elif isinstance(record, Channel):
                    if record.id not in channel_ids:
                        channel_ids[record.id] = writer.register_channel(
                            record.topic, record.message_encoding, schema_ids.get(record.schema_id, 0),
                            dict(record.metadata))
                elif isinstance(record, Message):
                    cid = channel_ids.get(record.channel_id)
                    if cid is None:
                        report.orphaned += 1
                        continue
                    writer.add_message(cid, record.log_time, record.data, record.publish_time, record.sequence)
                    report.messages += 1
                elif isinstance(record, Metadata):
                    writer.add_metadata(record.name, dict(record.metadata))
                    report.metadata += 1
                elif isinstance(record, Attachment):
                    writer.add_attachment(record.create_time, record.log_time, record.name, record.media_type,
                                          record.data)
                    report.attachments += 1
            writer.finish()
            out.flush()
            os.fsync(out.fileno())
        if report.orphaned:
            log.warning("%s: %d messages on channels whose channel record was damaged: left out", path, report.orphaned)
        if report.empty and not write_empty:
            return report
        os.replace(tmp, output)
        report.written = True
    finally:
        if tmp.exists():
            tmp.unlink()
    return report
