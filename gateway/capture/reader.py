"""Reading capture files back: raw frames per bus, metadata, the DBC attachment.

Finalised files are read through mcap's indexed reader. A file whose writer was
killed has no summary or footer; `scan_records` reads such a file front to back
and stops cleanly at the first incomplete or corrupt record (see `recover.py`).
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

from gateway.capture import raw_frame, topics


class NotFinalisedError(ValueError):
    pass


@dataclass(frozen=True)
class RawRecord:
    bus: str
    log_time: int  # ns
    sequence: int
    payload: bytes  # the JSON of raw_frame

    def fields(self) -> dict:
        return json.loads(self.payload)

    def message(self) -> can.Message:
        return raw_frame.decode_frame(self.payload, self.log_time, channel=self.bus)


def is_raw_channel(channel: Channel) -> bool:
    return channel.metadata.get(topics.KIND_KEY) == topics.RAW_KIND


class CaptureReader:
    """A finalised capture file. Use as a context manager or call `close()`."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._file = open(self.path, "rb")
        try:
            self._reader = make_reader(self._file)
            self._summary = self._reader.get_summary()
        except McapError as exc:
            self._file.close()
            raise NotFinalisedError(
                f"{self.path} has no readable MCAP summary ({exc}); it was probably not closed cleanly: "
                f"run `heavylift capture --recover {self.path}` first") from None
        if self._summary is None:
            self._file.close()
            raise NotFinalisedError(f"{self.path} has no summary section; run `heavylift capture --recover` on it")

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
        return {m.name: dict(m.metadata) for m in self._reader.iter_metadata()}

    def attachments(self) -> dict[str, bytes]:
        return {a.name: a.data for a in self._reader.iter_attachments()}

    def iter_messages(self, topics_=None, *, log_time_order: bool = True) -> Iterator[tuple[Schema, Channel, Message]]:
        return self._reader.iter_messages(topics=topics_, log_time_order=log_time_order)

    def iter_raw(self, buses=None, *, log_time_order: bool = True) -> Iterator[RawRecord]:
        """Raw frames of all (or the named) buses; `log_time_order=False` keeps file
        order, which is the order the frames were recorded in."""
        raw = self.raw_channels
        wanted = {i: c.metadata[topics.BUS_KEY] for i, c in raw.items()
                  if buses is None or c.metadata[topics.BUS_KEY] in buses}
        if not wanted:
            return
        topic_names = [raw[i].topic for i in wanted]
        for _schema, channel, message in self._reader.iter_messages(topics=topic_names, log_time_order=log_time_order):
            bus = wanted.get(channel.id)
            if bus is not None:
                yield RawRecord(bus, message.log_time, message.sequence, message.data)

    def iter_frames(self, buses=None, *, log_time_order: bool = True) -> Iterator[tuple[str, can.Message]]:
        for rec in self.iter_raw(buses, log_time_order=log_time_order):
            yield rec.bus, rec.message()


def read_frames(path: str | Path, buses=None) -> list[tuple[str, can.Message]]:
    with CaptureReader(path) as reader:
        return list(reader.iter_frames(buses))
