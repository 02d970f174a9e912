"""Recovering a capture whose writer died (SIGKILL, power cut, full disk).

Such a file has a header and complete chunks, then at most one partial record,
and no summary or footer, so mcap's indexed reader refuses it (verified with
mcap 1.6: `make_reader(f).iter_messages()` raises RecordLengthLimitExceeded or
EndOfFile on the torn tail). `scan_records` walks the records front to back with
mcap's StreamReader, checks each chunk's CRC, and stops at the first record that
is incomplete or corrupt; `recover_file` writes what it found to a new,
finalised file with the same schemas, channels, metadata and attachments.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path

from mcap.exceptions import McapError
from mcap.records import Attachment, Channel, Chunk, Footer, Message, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer

from heavylift.gateway.capture.metadata import heavylift_version

log = logging.getLogger(__name__)


@dataclass
class RecoveryReport:
    source: str
    output: str
    chunks: int = 0
    messages: int = 0
    metadata: int = 0
    attachments: int = 0
    finalised: bool = False  # the source already had a footer
    stopped_at: int | None = None  # byte offset of the first unreadable record
    reason: str | None = None
    source_bytes: int = 0

    def summary(self) -> str:
        if self.finalised:
            tail = "the file was already finalised"
        else:
            lost = self.source_bytes - (self.stopped_at or self.source_bytes)
            tail = f"stopped at byte {self.stopped_at} of {self.source_bytes} ({lost} bytes discarded: {self.reason})"
        return (f"recovered {self.messages} messages in {self.chunks} chunks, {self.metadata} metadata records, "
                f"{self.attachments} attachments from {self.source} into {self.output}; {tail}")


def scan_records(path: str | Path, report: RecoveryReport | None = None):
    """Yield the intact records of a possibly truncated MCAP file, chunks opened."""
    with open(path, "rb") as f:
        reader = StreamReader(f, emit_chunks=True, record_size_limit=1 << 30)
        records = reader.records
        while True:
            offset = f.tell()
            try:
                record = next(records)
                if isinstance(record, Chunk):
                    inner = breakup_chunk(record, validate_crc=True)
                else:
                    inner = None
            except StopIteration:
                return
            except (McapError, ValueError, EOFError, OSError, Exception) as exc:  # noqa: BLE001 - any tear ends the scan
                if report is not None:
                    report.stopped_at = offset
                    report.reason = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
                return
            if inner is None:
                yield record
            else:
                if report is not None:
                    report.chunks += 1
                yield from inner
            if isinstance(record, Footer):
                if report is not None:
                    report.finalised = True
                return


def recovered_path(path: str | Path) -> Path:
    path = Path(path)
    return path.with_name(f"{path.stem}-recovered{path.suffix or '.mcap'}")


def recover_file(path: str | Path, output: str | Path | None = None, *, chunk_size: int = 1 << 20) -> RecoveryReport:
    """Copy every intact record of `path` into a finalised MCAP at `output`."""
    path = Path(path)
    output = Path(output) if output is not None else recovered_path(path)
    if output.resolve() == path.resolve():
        raise ValueError(f"recovery output {output} would overwrite its source; choose another path")
    report = RecoveryReport(str(path), str(output), source_bytes=path.stat().st_size)
    schema_ids: dict[int, int] = {}
    channel_ids: dict[int, int] = {}
    tmp = output.with_name(output.name + ".part")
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
                        record.topic, record.message_encoding, schema_ids.get(record.schema_id, 0), dict(record.metadata))
            elif isinstance(record, Message):
                cid = channel_ids.get(record.channel_id)
                if cid is None:
                    log.warning("message on channel %d before its channel record; skipped", record.channel_id)
                    continue
                writer.add_message(cid, record.log_time, record.data, record.publish_time, record.sequence)
                report.messages += 1
            elif isinstance(record, Metadata):
                writer.add_metadata(record.name, dict(record.metadata))
                report.metadata += 1
            elif isinstance(record, Attachment):
                writer.add_attachment(record.create_time, record.log_time, record.name, record.media_type, record.data)
                report.attachments += 1
        writer.finish()
        out.flush()
        os.fsync(out.fileno())
    os.replace(tmp, output)
    return report
