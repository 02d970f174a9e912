"""Reading capture files back: raw frames per bus, decoded messages and telemetry, metadata, the DBC.

Finalised files are read through mcap's indexed reader. A file whose writer was
killed has no summary or footer; `scan_records` reads such a file front to back
and stops cleanly at the first incomplete or corrupt record (see `recover.py`).
Raw frames are read in either encoding (ROS 1, and the JSON of older captures);
`CaptureReader.values` turns any message of a ROS 1 or JSON channel into a dict.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import can
from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Message, Schema

from heavylift.gateway.capture import raw_frame, ros1, topics


class NotFinalisedError(ValueError):
    pass


class CorruptCaptureError(NotFinalisedError):
    """A record of the file cannot be read (bad CRC, bad compression, garbled
    record or payload). A NotFinalisedError, so callers that offer `--recover`
    for a torn file offer it here too: recovery keeps the intact chunks."""


class NotMcapError(NotFinalisedError):
    """The file is not MCAP at all (empty, or no MCAP magic): there is nothing to recover from it."""


_MAGIC = b"\x89MCAP0\r\n"
_RECOVER_HINT = "expected an intact capture: `heavylift capture --recover` on it keeps the intact chunks"


@dataclass(frozen=True)
class RawRecord:
    bus: str
    log_time: int  # ns
    sequence: int
    payload: bytes  # raw_frame's encoding
    encoding: str = raw_frame.MESSAGE_ENCODING  # the channel's message encoding ("ros1"; "json" in older captures)

    def fields(self) -> dict:
        """The frame's checked fields: id, extended, fd, brs, esi, error, remote, dlc, direction, data (base64)."""
        try:
            return raw_frame.decode_payload(self.payload, self.encoding)
        except ValueError as exc:  # JSONDecodeError and UnicodeDecodeError are ValueErrors
            raise CorruptCaptureError(
                f"raw frame {self.sequence} on bus {self.bus!r} at {self.log_time} ns is garbled: {exc}") from None

    def message(self) -> can.Message:
        fields = self.fields()
        try:
            return raw_frame.message_from_fields(fields, self.log_time, channel=self.bus)
        except (ValueError, IndexError) as exc:  # bad base64; FD dlc with no length
            raise CorruptCaptureError(
                f"raw frame {self.sequence} on bus {self.bus!r} at {self.log_time} ns is garbled: {exc}") from None


def is_raw_channel(channel: Channel) -> bool:
    return channel.metadata.get(topics.KIND_KEY) == topics.RAW_KIND


class CaptureReader:
    """A finalised capture file. Use as a context manager or call `close()`."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._file = open(self.path, "rb")
        start = self._file.read(len(_MAGIC))
        if start != _MAGIC:  # no point offering --recover for a file that is not MCAP at all
            self._file.close()
            what = "is empty" if not start else "is not an MCAP file (it does not start with the MCAP magic bytes)"
            raise NotMcapError(f"{self.path} {what}; expected a capture file (.mcap) written by heavylift")
        self._file.seek(0)
        try:
            # chunk CRCs checked: a flipped bit is a clear error, not a garbled frame
            self._reader = make_reader(self._file, validate_crcs=True)
            self._summary = self._reader.get_summary()
        except McapError as exc:
            self._file.close()
            raise NotFinalisedError(
                f"{self.path} has no readable MCAP summary ({exc}): it was probably not closed cleanly; expected a "
                f"finalised capture: `heavylift capture --recover {self.path}` makes one") from None
        except Exception as exc:  # noqa: BLE001 - a garbled summary fails in struct, utf-8, zstd, ...
            self._file.close()
            raise CorruptCaptureError(
                f"{self.path} has a corrupt MCAP summary ({type(exc).__name__}: {exc}); {_RECOVER_HINT}") from None
        if self._summary is None:
            self._file.close()
            raise NotFinalisedError(f"{self.path} has no summary section; expected a finalised capture: "
                                    f"`heavylift capture --recover {self.path}` makes one")
        self._layouts: dict[int, ros1.Layout] = {}
        if any(topics.BUS_KEY not in c.metadata for c in self.raw_channels.values()):
            self._file.close()
            raise CorruptCaptureError(f"{self.path}: a raw channel has no {topics.BUS_KEY!r} metadata; {_RECOVER_HINT}")

    def _guard(self, what: str, records):
        """Re-raise any failure while reading records as a CorruptCaptureError naming the file."""
        try:
            yield from records
        except CorruptCaptureError:
            raise
        except Exception as exc:  # noqa: BLE001 - McapError, struct.error, ZstdError, lz4 RuntimeError, ...
            raise CorruptCaptureError(
                f"{self.path}: cannot read its {what} ({type(exc).__name__}: {exc}); {_RECOVER_HINT}") from None

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> "CaptureReader":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def channels(self) -> dict[int, Channel]:
        return dict(self._summary.channels)

    @property
    def raw_channels(self) -> dict[int, Channel]:
        return {i: c for i, c in self._summary.channels.items() if is_raw_channel(c)}

    @property
    def buses(self) -> list[str]:
        return [c.metadata[topics.BUS_KEY] for c in self.raw_channels.values()]

    def message_counts(self) -> dict[str, int]:
        """Messages per topic, from the summary statistics (no data read)."""
        counts = self._summary.statistics.channel_message_counts if self._summary.statistics else {}
        return {c.topic: counts.get(i, 0) for i, c in self._summary.channels.items()}

    def metadata(self) -> dict[str, dict[str, str]]:
        return {m.name: dict(m.metadata) for m in self._guard("metadata", self._reader.iter_metadata())}

    def attachments(self) -> dict[str, bytes]:
        return {a.name: a.data for a in self._guard("attachments", self._reader.iter_attachments())}

    def iter_messages(self, topics_=None, *, log_time_order: bool = True) -> Iterator[tuple[Schema, Channel, Message]]:
        return self._guard("messages", self._reader.iter_messages(topics=topics_, log_time_order=log_time_order))

    def iter_raw(self, buses=None, *, log_time_order: bool = True) -> Iterator[RawRecord]:
        """Raw frames of all (or the named) buses; `log_time_order=False` keeps file
        order, which is the order the frames were recorded in."""
        raw = self.raw_channels
        wanted = {i: c.metadata[topics.BUS_KEY] for i, c in raw.items()
                  if buses is None or c.metadata[topics.BUS_KEY] in buses}
        if not wanted:
            return
        topic_names = [raw[i].topic for i in wanted]
        for _schema, channel, message in self.iter_messages(topic_names, log_time_order=log_time_order):
            bus = wanted.get(channel.id)
            if bus is not None:
                yield RawRecord(bus, message.log_time, message.sequence, message.data, channel.message_encoding)

    def iter_frames(self, buses=None, *, log_time_order: bool = True) -> Iterator[tuple[str, can.Message]]:
        for rec in self.iter_raw(buses, log_time_order=log_time_order):
            yield rec.bus, rec.message()

    def values(self, schema: Schema | None, channel: Channel, message: Message) -> dict:
        """The fields of a message of a ROS 1 or JSON channel as a dict (uint8[] as bytes)."""
        try:
            if channel.message_encoding == ros1.MESSAGE_ENCODING and schema is not None:
                layout = self._layouts.get(schema.id)
                if layout is None:
                    layout = self._layouts[schema.id] = ros1.Layout(schema.data.decode())
                return layout.decode(message.data)
            if channel.message_encoding == "json":
                return json.loads(message.data)
        except ValueError as exc:
            raise CorruptCaptureError(f"{self.path}: message {message.sequence} on {channel.topic} at "
                                      f"{message.log_time} ns is garbled: {exc}") from None
        raise ValueError(f"{channel.topic}: cannot read {channel.message_encoding!r} messages")


def read_frames(path: str | Path, buses=None) -> list[tuple[str, can.Message]]:
    with CaptureReader(path) as reader:
        return list(reader.iter_frames(buses))
