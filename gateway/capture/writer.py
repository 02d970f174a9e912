"""`CaptureWriter`: records CAN traffic and controller telemetry to MCAP without
blocking the caller.

The producer calls (`write_raw` with a frame's fields, `write_frame` and its
batch and nanosecond variants with python-can messages, `add_telemetry`) append
one tuple to a bounded FIFO and return (`inbox.Inbox`, which this class
extends; compiled, about 0.1 us a frame). A writer thread owns the MCAP file and
does everything else: it takes what accumulated in batches, and the recorder
(`recorder.Recorder`, compiled) checks and numbers each frame and writes its raw
record and, with `decode=True`, its decoded DBC record straight into the open
chunk (`chunk.ChunkBuffer`); full chunks are compressed and written with the GIL
released. When the FIFO is full the record is refused and counted
(`stats.dropped_*`), never silently lost and never waited for.

Encodings (see `raw_frame`, `signal_plan`, `ros1`): raw frames, decoded DBC
messages and records handed over as bytes with a ROS 1 schema
(`gateway.telemetry`'s /controller/state) are ROS 1 messages, compact and
opened by Foxglove from the schema in the file; telemetry handed over as a dict
is JSON.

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
from dataclasses import dataclass, field, replace
from pathlib import Path

from heavylift.gateway.capture import channels, topics
from heavylift.gateway.capture.inbox import Inbox
from heavylift.gateway.capture.metadata import CONFIG_RECORD, PRODUCT_RECORD, RUN_RECORD, as_record, heavylift_version, product_record
from heavylift.gateway.capture.recorder import BAD_BUS, TELEMETRY, Recorder
from heavylift.gateway.capture.segment import (Attachment, ChannelSpec, Segment, next_rotated_index, rotated_path,
                                     set_aside)
from heavylift.gateway.capture.signal_plan import Plans
from heavylift.gateway.capture.telemetry_schema import TelemetryEncoder

log = logging.getLogger(__name__)

_BATCH = 256  # items the recorder takes at a time: the GIL is held that long (tens of us compiled)
# the writer thread's sleep when nothing is queued: how late a record may reach the chunk (well inside
# the flush interval), and how often the idle thread wakes (each wake takes the GIL from the cycle)
_IDLE_SLEEP = 0.05
_CREATE_ATTEMPTS = 100  # names tried for a new file when others keep appearing under the writer's hands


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


class CaptureWriter(Inbox):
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
    written to `/can/<bus>/<MESSAGE>` with a schema generated from the DBC.
    `config` and `run` (payload, seed, ...) become the "config" and "run"
    metadata records; `extra_metadata` adds further named records.
    `sources` maps a bus name to where it was recorded from ("socketcan:vcan0").
    The producer calls are the `Inbox`'s: `write_raw`, `write_frame`, `write_frame_ns`,
    `write_frames`, `write_frames_ns`, `add_telemetry`.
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
        if flush_interval <= 0:
            raise ValueError(f"flush_interval must be positive seconds, not {flush_interval}")
        if max_bytes is not None and max_bytes < 4 * chunk_size:
            raise ValueError(f"max_bytes ({max_bytes}) must be at least four chunks ({4 * chunk_size} bytes)")
        if rotate_seconds is not None and rotate_seconds <= 0:
            raise ValueError(f"rotate_seconds must be positive, not {rotate_seconds}")
        super().__init__(queue_capacity)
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

        self._plans = Plans(protocol, self._dbc_name) if decode else None
        for name, why in (self._plans.unsupported.items() if self._plans is not None else ()):
            log.warning("capture: no decoded channel for %s: %s", name, why)
        self._catalogue: dict[object, ChannelSpec] = {}
        self._telemetry_encoders: dict[str, TelemetryEncoder] = {}
        self._recorder = Recorder(self._plans, self._register_raw, self._register_decoded, self._write_telemetry)

        self._closed = False
        self._stopping = False
        self._failure: BaseException | None = None
        self._stats = CaptureStats(queue_capacity=queue_capacity)
        self._stats_lock = threading.Lock()  # the recorder's counters and _stats, read by `stats` from any thread
        self._finished_bytes = 0

        self._segment_index = 0  # files of this capture so far: the product record's `segment`
        self._file_index = 0  # the last rotated file's number in its name (the series may predate this capture)
        self._segment = self._open_segment()  # here, so a bad path fails in the caller
        self._thread = threading.Thread(target=self._run, name=f"capture {self.path.name}", daemon=True)
        self._thread.start()

    @property
    def stats(self) -> CaptureStats:
        r = self._recorder
        with self._stats_lock:
            snap = replace(self._stats, files=list(self._stats.files), set_aside=list(self._stats.set_aside))
            snap.frames, snap.frames_by_bus = r.frames, r.frames_by_bus()
            snap.decoded, snap.undecoded = r.decoded, r.undecoded
            snap.undecoded_by_status = dict(r.undecoded_by_status)
            snap.telemetry, snap.unwritable_telemetry = r.telemetry, r.unwritable_telemetry
            snap.unwritable_by_reason = dict(r.unwritable_by_reason)
            snap.irregular_by_reason = dict(r.irregular_by_reason)
        snap.unwritable_frames = sum(snap.unwritable_by_reason.values())
        snap.irregular_frames = sum(snap.irregular_by_reason.values())
        snap.dropped_frames, snap.dropped_telemetry = self.refused_frames, self.refused_telemetry
        return snap

    def close(self, timeout: float | None = None) -> CaptureStats:
        """Write everything queued, finalise the file and return the totals.

        Raises `CaptureError` if the writer thread failed (the file written so far
        is left for `recover_file`).
        """
        if not self._closed:
            self._closed = True
            self.stop_accepting()
            self._stopping = True
            self._thread.join(timeout)
            if self._thread.is_alive():
                raise CaptureError(f"capture writer still busy after {timeout} s with {self.backlog} items queued",
                                   self.stats)
        stats = self.stats
        if stats.dropped:
            log.warning("capture %s: %d records were dropped because the queue (%d) was full",
                        self.path, stats.dropped, self.capacity)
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
        self._recorder.attach(segment.mcap.chunk, segment.mcap.finish_chunk, segment.mcap.chunk_size)
        for bus in self._declared_buses:  # channels first, so every file lists every bus
            self._raw_channel(segment, bus)
            if self._plans is not None and bus in getattr(self.protocol, "buses", {}):
                for plan in self._plans.plans:
                    if bus in plan.codec.buses:
                        self._decoded_channel(segment, bus, plan)
        return segment

    def _raw_channel(self, segment: Segment, bus: str) -> int:
        key = (topics.RAW_KIND, bus)
        spec = self._catalogue.get(key)
        if spec is None:
            spec = channels.raw_spec(bus, self._sources.get(bus) if isinstance(bus, str) else None)
            self._catalogue[key] = spec
        return segment.channel(key, spec)

    def _decoded_channel(self, segment: Segment, bus: str, plan) -> int:
        key = (topics.DECODED_KIND, bus, plan.name)
        spec = self._catalogue.get(key)
        if spec is None:
            spec = channels.decoded_spec(bus, plan)
            self._catalogue[key] = spec
        return segment.channel(key, spec)

    def _register_raw(self, bus: str) -> int:
        """The recorder's callback: bus's raw channel in the open file."""
        return self._raw_channel(self._segment, bus)

    def _register_decoded(self, bus: str, plan) -> int:
        """The recorder's callback: the decoded channel of (bus, plan) in the open file."""
        return self._decoded_channel(self._segment, bus, plan)

    def _telemetry_channel(self, segment: Segment, topic: str, values, schema) -> int:
        key = (topics.TELEMETRY_KIND, topic)
        spec = self._catalogue.get(key)
        if spec is None:
            spec = channels.telemetry_spec(topic, values, schema)
            if channels.is_json(spec):
                self._telemetry_encoders[topic] = TelemetryEncoder()
            self._catalogue[key] = spec
        return segment.channel(key, spec)

    def _write_telemetry(self, item: tuple) -> bool:
        """The recorder's callback for a telemetry record: written (True) or not (False, counted)."""
        _kind, topic, timestamp_ns, values, schema = item
        seg = self._segment
        try:  # a record that cannot be encoded (a value JSON has no form for, a time that is no time) is counted
            cid = seg.channel_ids.get((topics.TELEMETRY_KIND, topic))
            if cid is None:
                cid = self._telemetry_channel(seg, topic, values, schema)
            encoder = self._telemetry_encoders.get(topic)
            if type(values) is bytes:
                if encoder is not None:
                    raise TypeError(f"telemetry on {topic} is JSON: a record of bytes does not fit its channel")
                data = values
                self._recorder.set_topic_channel(topic, cid)  # the next ones go straight in
            else:
                if encoder is None:
                    raise TypeError(f"telemetry on {topic} is {self._catalogue[(topics.TELEMETRY_KIND, topic)].message_encoding}: "
                                    f"records must arrive encoded, as bytes")
                data = encoder.encode(values)
            seg.add_message(cid, int(timestamp_ns), data, int(timestamp_ns), 0)
        except (TypeError, ValueError, OverflowError, AttributeError, struct.error) as exc:
            if self._recorder.unwritable_telemetry == 0:
                log.warning("capture %s: telemetry on %s could not be written (%r); counting such records",
                            self.path, topic, exc)
            return False
        return True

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
        while True:
            items = self.take(_BATCH)
            if not items:
                if self._stopping:
                    return
                time.sleep(0.01)
                continue
            telemetry = sum(1 for item in items if item[0] == TELEMETRY)
            self.count_refused(len(items) - telemetry, telemetry)

    def _drain(self) -> None:
        recorder = self._recorder
        last_flush = time.monotonic()
        warned_drops = 0
        warned_unwritable = 0
        while True:
            queued = self.backlog
            items = self.take(_BATCH)
            if items:
                with self._stats_lock:
                    recorder.write(items)
                    if queued > self._stats.queue_high_water:
                        self._stats.queue_high_water = queued
                    self._stats.bytes = self._finished_bytes + self._segment.size()
            now = time.monotonic()
            dropped = self.refused_frames + self.refused_telemetry
            if dropped > warned_drops:
                warned_drops = dropped
                log.warning("capture %s: %d records dropped so far (queue full at %d)", self.path, warned_drops,
                            self.capacity)
            unwritable = sum(recorder.unwritable_by_reason.values())
            if unwritable > warned_unwritable:
                warned_unwritable = unwritable
                log.warning("capture %s: %d malformed frames not written so far %s", self.path, warned_unwritable,
                            dict(sorted(recorder.unwritable_by_reason.items())))
            if self._should_rotate(now):
                self._rotate()
                last_flush = now
            elif now - last_flush >= self._flush_interval:
                self._segment.flush(self._durable)
                last_flush = now
                with self._stats_lock:
                    self._stats.flushes += 1
            if not items:
                if self._stopping and not self.backlog:
                    break
                time.sleep(min(_IDLE_SLEEP, self._flush_interval / 4))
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


__all__ = ["BAD_BUS", "CaptureError", "CaptureStats", "CaptureWriter"]
