"""One MCAP output file of a capture: header, metadata, DBC attachment, channels.

Owned by the capture's writer thread only (the mcap Writer is not thread safe and
finishes chunks synchronously inside add_message). Channels are registered
lazily per file from a catalogue, so a rotated file is self-contained.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from mcap.writer import CompressionType, Writer

COMPRESSION = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}


@dataclass(frozen=True)
class ChannelSpec:
    topic: str
    schema_name: str
    schema_data: bytes
    metadata: dict = field(default_factory=dict)
    message_encoding: str = "json"
    schema_encoding: str = "jsonschema"


@dataclass(frozen=True)
class Attachment:
    name: str
    media_type: str
    data: bytes


class Segment:
    """An open MCAP file; `channel(key, spec)` gives the file's channel ID for a key.

    `channel_ids` is the key -> ID map of channels registered so far in this file.
    """

    def __init__(self, path: Path, *, chunk_size: int, compression: str, library: str,
                 metadata: dict[str, dict[str, str]], attachments: tuple[Attachment, ...]):
        if compression not in COMPRESSION:
            raise ValueError(f"compression must be one of {sorted(COMPRESSION)}, not {compression!r}")
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._stream = open(path, "wb")
        self._mcap = Writer(self._stream, chunk_size=chunk_size, compression=COMPRESSION[compression])
        self._mcap.start(profile="", library=library)
        now = time.time_ns()
        for name, record in metadata.items():
            self._mcap.add_metadata(name, record)
        for a in attachments:
            self._mcap.add_attachment(create_time=now, log_time=now, name=a.name, media_type=a.media_type, data=a.data)
        self._schemas: dict[tuple[str, bytes], int] = {}
        self.channel_ids: dict[object, int] = {}
        self.add_message = self._mcap.add_message
        self.opened_at = time.monotonic()
        self.messages = 0

    def channel(self, key, spec: ChannelSpec) -> int:
        cid = self.channel_ids.get(key)
        if cid is None:
            sid = self._schemas.get((spec.schema_name, spec.schema_data))
            if sid is None:
                sid = self._mcap.register_schema(spec.schema_name, spec.schema_encoding, spec.schema_data)
                self._schemas[(spec.schema_name, spec.schema_data)] = sid
            cid = self._mcap.register_channel(spec.topic, spec.message_encoding, sid, dict(spec.metadata))
            self.channel_ids[key] = cid
        return cid

    def size(self) -> int:
        return self._stream.tell()

    def flush(self, durable: bool) -> None:
        """Finish the chunk in progress and hand it to the OS (and the disk if `durable`)."""
        self._mcap.flush()
        if durable:
            os.fsync(self._stream.fileno())

    def close(self) -> None:
        self._mcap.finish()
        self._stream.flush()
        os.fsync(self._stream.fileno())
        self._stream.close()
