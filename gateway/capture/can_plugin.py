"""python-can file format plugin for `.mcap` (entry points `can.io.message_writer`
and `can.io.message_reader`), so `python -m can.logger -f out.mcap`,
`can.Logger("out.mcap")` and `can.LogReader("in.mcap")` use heavylift captures.

A message's `channel` becomes its bus name (`default_bus` when it has none), and
reading gives it back as `channel`. Frames are decoded against the heavylift DBC
too unless `decode=False`.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import can
from can.io.generic import MessageReader, SizedMessageWriter

from heavylift.gateway.capture.reader import CaptureReader
from heavylift.gateway.capture.writer import CaptureWriter


class MCAPWriter(SizedMessageWriter):
    def __init__(self, file: Any, *, default_bus: str = "can0", decode: bool = True, **kwargs: Any) -> None:
        if not isinstance(file, (str, Path)):
            raise TypeError(f"the MCAP writer needs a file path, not {type(file).__name__} (MCAP files are seekable binary)")
        self._default_bus = default_bus
        self._writer = CaptureWriter(file, decode=decode)

    def on_message_received(self, msg: can.Message) -> None:
        channel = msg.channel
        self._writer.write_frame(str(channel) if channel is not None else self._default_bus, msg)

    def file_size(self) -> int:
        return self._writer.stats.bytes

    def stop(self) -> None:
        self._writer.close()


class MCAPReader(MessageReader):
    def __init__(self, file: Any, **kwargs: Any) -> None:
        if not isinstance(file, (str, Path)):
            raise TypeError(f"the MCAP reader needs a file path, not {type(file).__name__}")
        self._reader = CaptureReader(file)

    def __iter__(self) -> Iterator[can.Message]:
        for _bus, msg in self._reader.iter_frames():
            yield msg

    def stop(self) -> None:
        self._reader.close()
