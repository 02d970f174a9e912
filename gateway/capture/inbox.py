"""The capture's producer side: what any thread hands over, queued for the writer thread.

A call appends one tuple of fields to a bounded FIFO and returns: no check, no
formatting, no decoding (the writer thread does all of that, `recorder`), no
lock. The FIFO is a deque, whose append is atomic, so any number of threads may
write at once (the capture command has one receiving thread per bus); the
writer thread takes what has accumulated in batches (`take`). When the FIFO is
full, or the capture closed, a record is refused and counted, never waited for.

`write_raw` is the entry point of code that has a frame's fields (the daemon,
the lockstep simulation); `write_frame` takes a python-can message and hands
over its fields, the data copied (python-can's is a bytearray its owner may
reuse). Compiled (inbox.pxd): about 0.1 us a call.
"""

from __future__ import annotations

import threading
from collections import deque

from heavylift.gateway.capture.raw_frame import NOT_A_FRAME, flags_of, snapshot
from heavylift.gateway.capture.recorder import FRAME, FRAME_NS, TELEMETRY, UNWRITABLE

_FRAME, _FRAME_NS, _TELEMETRY, _UNWRITABLE = FRAME, FRAME_NS, TELEMETRY, UNWRITABLE  # typed copies


def frame_item(bus, msg, timestamp_ns=None) -> tuple:
    """The item `write_frame` (`timestamp_ns` None) or `write_frame_ns` queues for a python-can
    message: its fields, the data copied; for something that is no message, an item that still
    takes its sequence number and is counted as not_a_frame."""
    try:
        dlc = msg.dlc
        return (_FRAME if timestamp_ns is None else _FRAME_NS, bus,
                msg.timestamp if timestamp_ns is None else timestamp_ns, msg.arbitration_id, snapshot(msg.data),
                flags_of(msg), msg.is_rx, -1 if dlc is None else dlc)
    except AttributeError:
        return (_UNWRITABLE, bus, NOT_A_FRAME)


class Inbox:
    """A bounded FIFO of frames and telemetry records (see the module docstring)."""

    def __init__(self, capacity: int):
        if capacity < 1:
            raise ValueError(f"queue_capacity must be at least 1, not {capacity}")
        self._queue = deque()
        self._append = self._queue.append
        self.capacity = capacity
        self._accepting = True
        self._refused_lock = threading.Lock()
        self.refused_frames = 0
        self.refused_telemetry = 0

    # ---- any thread ---------------------------------------------------------------------------
    def write_raw(self, bus: str, timestamp: float, frame_id: int, data: bytes, flags: int, rx: bool,
                  dlc: int | None = None) -> None:
        """Queue one frame seen on `bus` at `timestamp` (seconds, as python-can's), with its ID, data,
        flags (heavylift.dbc.frame_flags) and direction (rx: received, not sent by this node). `dlc`: the DLC of
        a classic frame whose DLC is not its length (a remote frame's requested length, Linux
        len8_dlc); None for every other frame. `data` must not change afterwards (bytes do not)."""
        if len(self._queue) < self.capacity and self._accepting:
            self._append((_FRAME, bus, timestamp, frame_id, data, flags, rx, dlc))
        else:
            self.count_refused(1, 0)

    def write_frame(self, bus: str, msg) -> None:
        """Queue one python-can message seen on `bus` (its fields, the data copied)."""
        self._put(frame_item(bus, msg))

    def write_frame_ns(self, bus: str, timestamp_ns: int, msg) -> None:
        """Like `write_frame`, with an integer-nanosecond bus timestamp that overrides
        `msg.timestamp` (exact where a float is not: clocks in ns, imports)."""
        self._put(frame_item(bus, msg, timestamp_ns))

    def write_frames(self, bus: str, msgs) -> None:
        """Queue a batch of python-can messages, in order."""
        for msg in msgs:
            self._put(frame_item(bus, msg))

    def write_frames_ns(self, bus: str, timestamps_ns, msgs) -> None:
        """A batch with integer-nanosecond timestamps, one per frame."""
        if len(timestamps_ns) != len(msgs):
            raise ValueError(f"write_frames_ns: {len(timestamps_ns)} timestamps for {len(msgs)} frames")
        for ns, msg in zip(timestamps_ns, msgs):
            self._put(frame_item(bus, msg, ns))

    def add_telemetry(self, topic: str, timestamp_ns: int, values, schema=None) -> None:
        """Queue one telemetry record on `topic` at `timestamp_ns`: a dict written as JSON (`schema`
        its JSON schema, used the first time the topic is seen; inferred from `values` if None), or
        bytes already in the encoding of `schema` (a ros1.MessageSchema). A dict is copied
        shallowly; do not mutate arrays inside it."""
        if len(self._queue) < self.capacity and self._accepting:
            self._append((_TELEMETRY, topic, timestamp_ns, values if type(values) is bytes else dict(values), schema))
        else:
            self.count_refused(0, 1)

    def _put(self, item: tuple) -> None:
        if len(self._queue) < self.capacity and self._accepting:
            self._append(item)
        else:
            self.count_refused(1, 0)

    def count_refused(self, frames: int, telemetry: int) -> None:
        """Count records refused (the FIFO full or closed), or lost to a failed writer."""
        with self._refused_lock:
            self.refused_frames += frames
            self.refused_telemetry += telemetry

    @property
    def backlog(self) -> int:
        """Items queued and not yet taken by the writer."""
        return len(self._queue)

    # ---- the writer thread --------------------------------------------------------------------
    def take(self, limit: int) -> list:
        """Up to `limit` of the oldest items, in order (an empty list when there are none)."""
        q = self._queue
        n = min(limit, len(q))
        pop = q.popleft
        return [pop() for _ in range(n)]

    def stop_accepting(self) -> None:
        """Refuse (and count) everything handed over from now on."""
        self._accepting = False


__all__ = ["Inbox"]
