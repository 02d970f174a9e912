"""`CaptureWriter`: records CAN traffic and controller telemetry to MCAP without
blocking the caller.

The public calls (`write_frame`, `write_frames`, `add_telemetry`) only append a
tuple to a bounded deque (about 0.2 us; a per-cycle batch costs the same as one
frame). A writer thread owns the MCAP file and does everything else: JSON
encoding, decoding against the DBC, chunk compression, rotation, flushing. When
the deque is full the record is refused and counted (`stats.dropped_*`), never
silently lost and never waited for.

Throughput: the file is written by `mcap_file.McapFileWriter`, not mcap's Writer
(whose per-message `add_message` alone capped the raw path below 200 000 frames/s).
A batch of raw frames (a `write_frames` call, or consecutive `write_frame`s of one
bus, coalesced) goes into the open chunk in one tight loop: one cached `struct`
pack per frame for the record header and its JSON payload
(`benchmarks/bench_capture.py` measures it against a bare mcap Writer). With
`decode=True` the batch's decoded messages follow its raw frames in the chunk.

Malformed frames (the project rule: counted and dropped, never crash the
daemon) never stop the writer thread: a frame the raw encoding cannot represent
(an ID out of range for its format, a classic frame of more than 8 bytes, a DLC
outside 0..15, a timestamp that is no time, ...) is left out and counted by
reason in `stats.unwritable_by_reason`, and its sequence number is skipped so the
file itself shows the gap; an FD frame whose length is no FD length is written as
it came (nothing lost) and counted in `stats.irregular_by_reason`. A telemetry
record that cannot be encoded is counted in `stats.unwritable_telemetry`. See
`raw_frame` for the reasons. Only a failure of the file itself (a full disk)
stops the thread.

Crash safety: chunks are small (128 KiB by default) and the writer thread
finishes the chunk in progress and fsyncs every `flush_interval` seconds (0.5 s),
so a SIGKILL or power cut loses at most that much; `recover_file` rewrites such a
truncated file into a finalised one.

No data lost to a restart either: the writer never replaces a file (`segment`'s
naming). A rotating capture continues the numbering of the files already there,
so a gateway restarted after a crash writes NAME-0008.mcap after the previous
run's NAME-0001..0007.mcap (the last one, torn by the crash, is left for
`recover_file`); a single-file capture moves an earlier NAME.mcap aside to
NAME.1.mcap (NAME.2.mcap, ...) and writes NAME.mcap afresh. Either way the start
goes on recording: a daemon that refused to start would leave the vessel with
no capture, and a controller that will not come up.
"""

from __future__ import annotations

import errno
import logging
import os
import struct
import threading
import time
from collections import deque
from dataclasses import dataclass, field, replace
from pathlib import Path

import can

from heavylift.dbc.frame_flags import message_of
from heavylift.gateway.capture import raw_frame, topics
from heavylift.gateway.capture.metadata import CONFIG_RECORD, PRODUCT_RECORD, RUN_RECORD, as_record, heavylift_version, product_record
from heavylift.gateway.capture.segment import (Attachment, ChannelSpec, Segment, next_rotated_index, rotated_path,
                                     set_aside)
from heavylift.gateway.capture.signal_schema import DecodedEncoder, message_schema, schema_bytes
from heavylift.gateway.capture.telemetry_schema import TelemetryEncoder, infer_schema

log = logging.getLogger(__name__)

_FRAME, _FRAMES, _TELEMETRY = 0, 1, 2
_CHECK_EVERY = 512  # items between clock reads on the writer thread
_COALESCE = 256  # single frames of one bus taken off the queue as one batch at most
_IDLE_SLEEP = 0.001
_CREATE_ATTEMPTS = 100  # names tried for a new file when others keep appearing under the writer's hands
BAD_BUS = "bad_bus"  # unwritable: frames handed over with a bus name that is not a non-empty string


class CaptureError(RuntimeError):
    """The writer thread failed; `stats` says what was written before it did."""

    def __init__(self, message: str, stats: "CaptureStats"):
        super().__init__(message)
        self.stats = stats


@dataclass
class CaptureStats:
    """Totals of one capture. A snapshot: later writes do not change it."""

    frames: int = 0  # raw frames written
    frames_by_bus: dict[str, int] = field(default_factory=dict)
    decoded: int = 0  # frames also written to a decoded channel
    undecoded: int = 0  # frames written raw only: unknown ID, wrong length, CRC, ...
    undecoded_by_status: dict[str, int] = field(default_factory=dict)
    telemetry: int = 0
    dropped_frames: int = 0  # refused because the queue was full (or the writer had failed)
    dropped_telemetry: int = 0
    # malformed frames the raw encoding cannot represent: not written (their sequence numbers are skipped)
    unwritable_frames: int = 0
    unwritable_by_reason: dict[str, int] = field(default_factory=dict)  # raw_frame reasons, "id_out_of_range", ...
    # malformed frames written losslessly anyway (counted in `frames` too): an FD frame of no FD length
    irregular_frames: int = 0
    irregular_by_reason: dict[str, int] = field(default_factory=dict)
    unwritable_telemetry: int = 0  # telemetry records that could not be encoded (not written)
    queue_capacity: int = 0
    queue_high_water: int = 0
    files: list[str] = field(default_factory=list)
    set_aside: list[str] = field(default_factory=list)  # where earlier files of the single-file name were moved
    bytes: int = 0  # bytes in finished files plus the open one
    flushes: int = 0
    error: str | None = None

    @property
    def dropped(self) -> int:
        return self.dropped_frames + self.dropped_telemetry

    def report(self) -> str:
        buses = ", ".join(f"{b} {n}" for b, n in sorted(self.frames_by_bus.items())) or "none"
        lines = [
            f"frames written   {self.frames} ({buses})",
            f"decoded          {self.decoded}, raw only {self.undecoded}"
            + (f" {dict(sorted(self.undecoded_by_status.items()))}" if self.undecoded else ""),
            f"telemetry        {self.telemetry}",
            f"dropped          {self.dropped} (frames {self.dropped_frames}, telemetry {self.dropped_telemetry};"
            f" queue peak {self.queue_high_water} of {self.queue_capacity})",
            f"malformed        {self.unwritable_frames} frames not written"
            + (f" {dict(sorted(self.unwritable_by_reason.items()))}" if self.unwritable_frames else "")
            + f", {self.irregular_frames} written as received"
            + (f" {dict(sorted(self.irregular_by_reason.items()))}" if self.irregular_frames else "")
            + (f"; {self.unwritable_telemetry} telemetry records not written" if self.unwritable_telemetry else ""),
            f"files            {len(self.files)}, {self.bytes / 1e6:.1f} MB: " + ", ".join(self.files),
        ]
        if self.set_aside:
            lines.append("earlier file     kept as " + ", ".join(self.set_aside))
        if self.error:
            lines.append(f"ERROR            {self.error}")
        return "\n".join(lines)


class CaptureWriter:
    """Records raw frames per bus, decoded DBC messages and telemetry to MCAP.

    `path`: the output file; with rotation (`max_bytes` or `rotate_seconds`)
    the files are `<stem>-0001.mcap`, `<stem>-0002.mcap`, ..., numbered on after
    the highest such file already there. No file is ever replaced: an existing
    `path` of a single-file capture is moved aside to `<stem>.1.mcap` first
    (`stats.files` and `stats.set_aside` say where everything went).
    `buses`: bus names to create channels for up front; frames of other bus
    names are accepted too and get their channel on first sight.
    `protocol`: a `dbc.Protocol` (default: `dbc.load_protocol()`); its DBC file is
    attached to every file, and with `decode=True` each decodable frame is also
    written to `/can/<bus>/<MESSAGE>` as JSON with a schema generated from the DBC.
    `config` and `run` (payload, seed, ...) become the "config" and "run"
    metadata records; `extra_metadata` adds further named records.
    `sources` maps a bus name to where it was recorded from ("socketcan:vcan0").
    """

    def __init__(
        self,
        path: str | Path,
        buses: tuple[str, ...] | list[str] = (),
        *,
        protocol=None,
        decode: bool = True,
        config: dict | None = None,
        run: dict | None = None,
        extra_metadata: dict[str, dict[str, str]] | None = None,
        sources: dict[str, str] | None = None,
        chunk_size: int = 128 * 1024,
        compression: str = "zstd",
        flush_interval: float = 0.5,
        durable: bool = True,
        max_bytes: int | None = None,
        rotate_seconds: float | None = None,
        queue_capacity: int = 262_144,
    ):
        if queue_capacity < 1:
            raise ValueError(f"queue_capacity must be at least 1, not {queue_capacity}")
        if flush_interval <= 0:
            raise ValueError(f"flush_interval must be positive seconds, not {flush_interval}")
        if max_bytes is not None and max_bytes < 4 * chunk_size:
            raise ValueError(f"max_bytes ({max_bytes}) must be at least four chunks ({4 * chunk_size} bytes)")
        if rotate_seconds is not None and rotate_seconds <= 0:
            raise ValueError(f"rotate_seconds must be positive, not {rotate_seconds}")
        self.path = Path(path)
        if protocol is None:
            from heavylift.dbc import load_protocol

            protocol = load_protocol()
        self.protocol = protocol
        self._decode = decode
        self._rotating = max_bytes is not None or rotate_seconds is not None
        self._max_bytes = max_bytes
        self._rotate_seconds = rotate_seconds
        self._chunk_size = chunk_size
        self._compression = compression
        self._flush_interval = flush_interval
        self._durable = durable
        self._sources = dict(sources or {})
        self._declared_buses = tuple(buses)

        dbc_path = Path(protocol.path)
        dbc_bytes = dbc_path.read_bytes()
        self._attachments = (Attachment(dbc_path.name, "application/x-dbc", dbc_bytes),)
        self._dbc_name = dbc_path.name
        self._dbc_bytes = dbc_bytes
        self._fixed_metadata: dict[str, dict[str, str]] = {}
        if config is not None:
            self._fixed_metadata[CONFIG_RECORD] = as_record(config)
        if run is not None:
            self._fixed_metadata[RUN_RECORD] = as_record(run)
        for name, record in (extra_metadata or {}).items():
            self._fixed_metadata[name] = {str(k): str(v) for k, v in record.items()}

        self._catalogue: dict[object, ChannelSpec] = {}
        self._encoders: dict[str, DecodedEncoder] = {}
        self._telemetry_encoders: dict[str, TelemetryEncoder] = {}
        self._sequence: dict[str, int] = {}

        self._queue: deque = deque()
        self._capacity = queue_capacity
        self._drop_lock = threading.Lock()
        self._dropped_frames = 0
        self._dropped_telemetry = 0
        self._open = True
        self._stopping = False
        self._failure: BaseException | None = None
        self._stats = CaptureStats(queue_capacity=queue_capacity)
        self._stats_lock = threading.Lock()
        self._finished_bytes = 0

        self._segment_index = 0  # files of this capture so far: the product record's `segment`
        self._file_index = 0  # the last rotated file's number in its name (the series may predate this capture)
        self._segment = self._open_segment()  # here, so a bad path fails in the caller
        self._thread = threading.Thread(target=self._run, name=f"capture {self.path.name}", daemon=True)
        self._thread.start()

    # ---- producer side: any thread, never blocks -----------------------------
    def write_frame(self, bus: str, msg: can.Message) -> None:
        """Queue one frame seen on `bus`. Do not mutate `msg` afterwards."""
        q = self._queue
        if len(q) < self._capacity and self._open:
            q.append((_FRAME, bus, msg))
        else:
            self._refuse(frames=1)

    def write_raw(self, bus: str, timestamp: float, frame_id: int, data, flags: int, rx: bool) -> None:
        """Queue one raw frame (flags: heavylift.dbc.frame_flags; timestamp in seconds, as
        msg.timestamp; rx: received rather than sent). For now a Message made here, queued
        as `write_frame` queues it."""
        self.write_frame(bus, message_of(timestamp, frame_id, flags, data, is_rx=rx))

    def write_frame_ns(self, bus: str, timestamp_ns: int, msg: can.Message) -> None:
        """Like `write_frame`, with an integer-nanosecond bus timestamp that
        overrides `msg.timestamp` (exact where a float is not: clocks in ns, imports)."""
        q = self._queue
        if len(q) < self._capacity and self._open:
            q.append((_FRAMES, bus, (msg,), (timestamp_ns,)))
        else:
            self._refuse(frames=1)

    def write_frames(self, bus: str, msgs) -> None:
        """Queue a batch of frames (one cycle's worth) at the cost of one."""
        q = self._queue
        if len(q) < self._capacity and self._open:
            q.append((_FRAMES, bus, msgs, None))
        else:
            self._refuse(frames=len(msgs))

    def write_frames_ns(self, bus: str, timestamps_ns, msgs) -> None:
        """A batch with integer-nanosecond timestamps, one per frame."""
        if len(timestamps_ns) != len(msgs):
            raise ValueError(f"write_frames_ns: {len(timestamps_ns)} timestamps for {len(msgs)} frames")
        q = self._queue
        if len(q) < self._capacity and self._open:
            q.append((_FRAMES, bus, msgs, timestamps_ns))
        else:
            self._refuse(frames=len(msgs))

    def add_telemetry(self, topic: str, timestamp_ns: int, values: dict, schema: dict | None = None) -> None:
        """Queue one telemetry record on `topic` (JSON). `schema` is the channel's
        JSON schema, used the first time the topic is seen (inferred from `values`
        if None). `values` is copied shallowly; do not mutate arrays inside it."""
        q = self._queue
        if len(q) < self._capacity and self._open:
            q.append((_TELEMETRY, topic, timestamp_ns, dict(values), schema))
        else:
            self._refuse(telemetry=1)

    def _refuse(self, frames: int = 0, telemetry: int = 0) -> None:
        with self._drop_lock:
            self._dropped_frames += frames
            self._dropped_telemetry += telemetry

    @property
    def stats(self) -> CaptureStats:
        with self._stats_lock:
            snap = replace(self._stats, frames_by_bus=dict(self._stats.frames_by_bus),
                           undecoded_by_status=dict(self._stats.undecoded_by_status), files=list(self._stats.files),
                           set_aside=list(self._stats.set_aside),
                           unwritable_by_reason=dict(self._stats.unwritable_by_reason),
                           irregular_by_reason=dict(self._stats.irregular_by_reason))
        snap.dropped_frames, snap.dropped_telemetry = self._dropped_frames, self._dropped_telemetry
        return snap

    @property
    def backlog(self) -> int:
        """Items queued and not yet written."""
        return len(self._queue)

    def close(self, timeout: float | None = None) -> CaptureStats:
        """Write everything queued, finalise the file and return the totals.

        Raises `CaptureError` if the writer thread failed (the file written so far
        is left for `recover_file`).
        """
        if self._open:
            self._open = False
            self._stopping = True
            self._thread.join(timeout)
            if self._thread.is_alive():
                raise CaptureError(f"capture writer still busy after {timeout} s with {len(self._queue)} items queued",
                                   self.stats)
        stats = self.stats
        if stats.dropped:
            log.warning("capture %s: %d records were dropped because the queue (%d) was full",
                        self.path, stats.dropped, self._capacity)
        if stats.unwritable_frames or stats.unwritable_telemetry:
            log.warning("capture %s: %d malformed frames %s and %d telemetry records could not be written",
                        self.path, stats.unwritable_frames, dict(sorted(stats.unwritable_by_reason.items())),
                        stats.unwritable_telemetry)
        if self._failure is not None:
            raise CaptureError(f"capture writer failed: {self._failure!r}", stats) from self._failure
        return stats

    def __enter__(self) -> "CaptureWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ---- writer thread ---------------------------------------------------------
    def _new_file(self, metadata: dict[str, dict[str, str]]) -> Segment:
        """The next segment's file, created and never replacing one (see the module's note)."""
        for _ in range(_CREATE_ATTEMPTS):
            if self._rotating:  # the directory again each time: files may have appeared since
                self._file_index = max(self._file_index + 1, next_rotated_index(self.path))
                path = rotated_path(self.path, self._file_index)
                if self._segment_index == 1 and self._file_index > 1:
                    log.info("capture: %s exists already: continuing that series at %s",
                             rotated_path(self.path, self._file_index - 1), path.name)
            else:
                path = self.path
                aside = set_aside(path)
                if aside is not None:
                    log.warning("capture: %s existed: kept as %s; recording to a new %s", path, aside.name, path.name)
                    with self._stats_lock:
                        self._stats.set_aside.append(str(aside))
            try:
                return Segment(path, chunk_size=self._chunk_size, compression=self._compression,
                               library=f"heavylift {heavylift_version()} capture", metadata=metadata,
                               attachments=self._attachments)
            except FileExistsError:
                if not os.path.lexists(path):  # not the file itself: a file where its directory should be, ...
                    raise
                log.warning("capture: %s appeared before the writer could create it; trying the next name", path)
        raise FileExistsError(errno.EEXIST, f"capture: no new file name after {_CREATE_ATTEMPTS} attempts", str(path))

    def _open_segment(self) -> Segment:
        self._segment_index += 1
        metadata = {PRODUCT_RECORD: product_record(buses=self._declared_buses, dbc_name=self._dbc_name,
                                                   dbc_bytes=self._dbc_bytes, decode=self._decode,
                                                   segment=self._segment_index)}
        metadata.update(self._fixed_metadata)
        segment = self._new_file(metadata)
        with self._stats_lock:
            self._stats.files.append(str(segment.path))
        for bus in self._declared_buses:  # channels first, so every file lists every bus
            self._raw_channel(segment, bus)
            if self._decode and bus in getattr(self.protocol, "buses", {}):
                for codec in self.protocol.on_bus(bus):
                    self._decoded_channel(segment, bus, codec)
        return segment

    def _raw_channel(self, segment: Segment, bus: str) -> int:
        key = (topics.RAW_KIND, bus)
        spec = self._catalogue.get(key)
        if spec is None:
            if not isinstance(bus, str) or not bus:
                raise ValueError(f"bus names are non-empty strings, got {bus!r}")
            meta = {topics.KIND_KEY: topics.RAW_KIND, topics.BUS_KEY: bus}
            if bus in self._sources:
                meta[topics.SOURCE_KEY] = self._sources[bus]
            spec = ChannelSpec(topics.raw_topic(bus), raw_frame.SCHEMA_NAME, raw_frame.RAW_FRAME_SCHEMA_BYTES, meta)
            self._catalogue[key] = spec
            self._sequence.setdefault(bus, 0)
        return segment.channel(key, spec)

    def _decoded_channel(self, segment: Segment, bus: str, codec) -> int:
        key = (topics.DECODED_KIND, bus, codec.name)
        spec = self._catalogue.get(key)
        if spec is None:
            schema = message_schema(codec, self._dbc_name)
            meta = {topics.KIND_KEY: topics.DECODED_KIND, topics.BUS_KEY: bus, topics.MESSAGE_KEY: codec.name,
                    "frame_id": str(codec.frame_id)}
            spec = ChannelSpec(topics.decoded_topic(bus, codec.name), schema["title"], schema_bytes(schema), meta)
            self._catalogue[key] = spec
            self._encoders.setdefault(codec.name, DecodedEncoder(codec))
        return segment.channel(key, spec)

    def _telemetry_channel(self, segment: Segment, topic: str, values: dict, schema: dict | None) -> int:
        key = (topics.TELEMETRY_KIND, topic)
        spec = self._catalogue.get(key)
        if spec is None:
            if schema is None:
                schema = infer_schema(topic, values)
            name = schema.get("title") or f"heavylift.telemetry{topic.replace('/', '.')}"
            spec = ChannelSpec(topic, name, schema_bytes(schema), {topics.KIND_KEY: topics.TELEMETRY_KIND})
            self._catalogue[key] = spec
            self._telemetry_encoders[topic] = TelemetryEncoder()
        return segment.channel(key, spec)

    def _run(self) -> None:
        try:
            self._drain()
        except BaseException as exc:  # noqa: BLE001 - reported at close, and logged now
            self._failure = exc
            with self._stats_lock:
                self._stats.error = repr(exc)
            log.exception("capture writer for %s failed; further records are counted as dropped", self.path)
            self._discard_forever()

    def _discard_forever(self) -> None:
        q = self._queue
        while True:
            try:
                item = q.popleft()
            except IndexError:
                if self._stopping:
                    return
                time.sleep(0.01)
                continue
            if item[0] == _TELEMETRY:
                self._refuse(telemetry=1)
            else:
                self._refuse(frames=1 if item[0] == _FRAME else len(item[2]))

    def _drain(self) -> None:
        q = self._queue
        pop = q.popleft
        last_flush = time.monotonic()
        warned_drops = 0
        warned_unwritable = 0
        countdown = _CHECK_EVERY
        while True:
            try:
                item = pop()
            except IndexError:
                item = None
            if item is not None:
                kind = item[0]
                if kind == _FRAME:
                    # consecutive single frames of one bus go in as one batch
                    bus = item[1]
                    batch = [item[2]]
                    while q and len(batch) < _COALESCE:
                        nxt = q[0]
                        if nxt[0] != _FRAME or nxt[1] != bus:
                            break
                        batch.append(pop()[2])
                    self._write_frames(bus, batch, None)
                    countdown -= len(batch) - 1
                elif kind == _FRAMES:
                    self._write_frames(item[1], item[2], item[3])
                else:
                    self._write_telemetry(*item[1:])
                countdown -= 1
                if countdown > 0:
                    continue
            countdown = _CHECK_EVERY
            backlog = len(q)
            now = time.monotonic()
            with self._stats_lock:
                if backlog > self._stats.queue_high_water:
                    self._stats.queue_high_water = backlog
                self._stats.bytes = self._finished_bytes + self._segment.size()
            if self._dropped_frames + self._dropped_telemetry > warned_drops:
                warned_drops = self._dropped_frames + self._dropped_telemetry
                log.warning("capture %s: %d records dropped so far (queue full at %d)", self.path, warned_drops,
                            self._capacity)
            if self._stats.unwritable_frames > warned_unwritable:
                warned_unwritable = self._stats.unwritable_frames
                log.warning("capture %s: %d malformed frames not written so far %s", self.path, warned_unwritable,
                            dict(sorted(self._stats.unwritable_by_reason.items())))
            if self._should_rotate(now):
                self._rotate()
                last_flush = now
            elif now - last_flush >= self._flush_interval:
                self._segment.flush(self._durable)
                last_flush = now
                with self._stats_lock:
                    self._stats.flushes += 1
            if item is None:
                if self._stopping and not q:
                    break
                time.sleep(_IDLE_SLEEP)
        self._segment.close()
        with self._stats_lock:
            self._finished_bytes += self._segment.path.stat().st_size
            self._stats.bytes = self._finished_bytes

    def _should_rotate(self, now: float) -> bool:
        seg = self._segment
        if seg.messages == 0:
            return False
        if self._max_bytes is not None and seg.size() >= self._max_bytes - self._chunk_size:
            return True
        return self._rotate_seconds is not None and now - seg.opened_at >= self._rotate_seconds

    def _rotate(self) -> None:
        old = self._segment
        old.close()
        self._finished_bytes += old.path.stat().st_size
        self._segment = self._open_segment()
        log.info("capture: finished %s, writing %s", old.path, self._segment.path)

    def _write_frames(self, bus: str, msgs, stamps) -> None:
        seg = self._segment
        try:
            cid = seg.channel_ids[(topics.RAW_KIND, bus)]
        except (KeyError, TypeError):  # TypeError: a bus "name" that is not even hashable
            if not isinstance(bus, str) or not bus:  # no channel to put them on
                with self._stats_lock:
                    counts = self._stats.unwritable_by_reason
                    counts[BAD_BUS] = counts.get(BAD_BUS, 0) + len(msgs)
                    self._stats.unwritable_frames += len(msgs)
                return
            cid = self._raw_channel(seg, bus)
        first = self._sequence[bus]
        notes = seg.frame_notes  # malformed frames of the batch, filled by add_frames
        n_decoded = 0
        failures: dict[str, int] | None = None
        if not self._decode:
            self._sequence[bus] = seg.add_frames(cid, msgs, stamps, first)
        else:
            if stamps is None:
                stamps = raw_frame.timestamps_ns(msgs)
            self._sequence[bus] = seg.add_frames(cid, msgs, stamps, first)
            # the decoded messages of the batch follow its raw frames, each with its raw frame's
            # log time and sequence number (modulo 2**32: add_message wraps it)
            skip = {i for i, _reason, written in notes if not written} if notes else ()
            add = seg.add_message
            decode_frame = self.protocol.decode_frame
            encoders = self._encoders
            decoded_ids = seg.channel_ids
            for i, (msg, ns) in enumerate(zip(msgs, stamps)):
                if i in skip or msg.is_error_frame or msg.is_remote_frame:
                    continue
                d = decode_frame(msg.arbitration_id, msg.data, extended=msg.is_extended_id, is_fd=msg.is_fd)
                if d.values is not None:
                    codec = d.codec
                    dcid = decoded_ids.get((topics.DECODED_KIND, bus, codec.name))
                    if dcid is None:
                        dcid = self._decoded_channel(seg, bus, codec)
                    add(dcid, ns, encoders[codec.name].encode(d.values), ns, first + 1 + i)
                    n_decoded += 1
                else:
                    if failures is None:
                        failures = {}
                    key = getattr(d.status, "value", str(d.status))
                    failures[key] = failures.get(key, 0) + 1
        n = len(msgs)
        unwritable: dict[str, int] | None = None
        irregular: dict[str, int] | None = None
        if notes:
            unwritable, irregular = {}, {}
            for _i, reason, written in notes:
                counts = irregular if written else unwritable
                counts[reason] = counts.get(reason, 0) + 1
            n -= sum(unwritable.values())
        seg.messages += n
        with self._stats_lock:
            st = self._stats
            st.frames += n
            st.frames_by_bus[bus] = st.frames_by_bus.get(bus, 0) + n
            st.decoded += n_decoded
            if failures:
                for key, count in failures.items():
                    st.undecoded += count
                    st.undecoded_by_status[key] = st.undecoded_by_status.get(key, 0) + count
            if unwritable:
                for key, count in unwritable.items():
                    st.unwritable_frames += count
                    st.unwritable_by_reason[key] = st.unwritable_by_reason.get(key, 0) + count
            if irregular:
                for key, count in irregular.items():
                    st.irregular_frames += count
                    st.irregular_by_reason[key] = st.irregular_by_reason.get(key, 0) + count

    def _write_telemetry(self, topic: str, timestamp_ns: int, values: dict, schema: dict | None) -> None:
        seg = self._segment
        try:  # a record that cannot be encoded (a value JSON has no form for, a time that is no time) is counted
            cid = seg.channel_ids.get((topics.TELEMETRY_KIND, topic))
            if cid is None:
                cid = self._telemetry_channel(seg, topic, values, schema)
            data = self._telemetry_encoders[topic].encode(values)
            seg.add_message(cid, int(timestamp_ns), data, int(timestamp_ns), 0)
        except (TypeError, ValueError, OverflowError, AttributeError, struct.error) as exc:
            with self._stats_lock:
                self._stats.unwritable_telemetry += 1
            if self._stats.unwritable_telemetry == 1:
                log.warning("capture %s: telemetry on %s could not be written (%r); counting such records",
                            self.path, topic, exc)
            return
        seg.messages += 1
        with self._stats_lock:
            self._stats.telemetry += 1


__all__ = ["CaptureError", "CaptureStats", "CaptureWriter"]
