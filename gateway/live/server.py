"""The live view's Foxglove server: the capture's records, encoded as the capture encodes them, to WebSocket clients (see the package's docstring)."""

from __future__ import annotations

import logging
import threading
import time
from pathlib import Path

from heavylift.gateway.capture import channels, topics
from heavylift.gateway.capture.chunk import RECORD_HEAD, ChunkBuffer
from heavylift.gateway.capture.inbox import Inbox
from heavylift.gateway.capture.recorder import TELEMETRY, Recorder
from heavylift.gateway.capture.telemetry_schema import TelemetryEncoder
from heavylift.gateway.cli_args import CommandError
from heavylift.gateway.live import LiveAddress

log = logging.getLogger(__name__)

# The server's thread holds the GIL while it encodes and logs: in short bursts, so the cycle's thread never
# waits long for it. A burst is _BATCH records (about 0.1 ms), then _YIELD_S asleep (the GIL released):
# up to ~50k records/s, 2.5x the gateway's traffic (frames and telemetry, ~20k/s).
_BATCH = 32
_YIELD_S = 0.0005
_IDLE_SLEEP = 0.02  # the thread's sleep when nothing is queued: how late a record may reach a client
_FORWARD_BYTES = 1 << 16  # encoded bytes gathered before they go to the channels (then the buffer is reused)
# per client: messages the SDK queues before it drops that client's oldest (0.1 s of every channel's traffic)
BACKLOG_MESSAGES = 4096
QUEUE_CAPACITY = 65_536  # records waiting for the server's thread: about 3 s of the gateway's traffic


class _Subscriptions:
    """The SDK's ServerListener: how many (client, channel) subscriptions there are (its own threads call)."""

    def __init__(self):
        self._lock = threading.Lock()
        self._active: set[tuple[int, int]] = set()
        self.channels: frozenset[int] = frozenset()  # the SDK's ids of the channels someone subscribes to

    def on_subscribe(self, client, channel) -> None:
        with self._lock:
            self._active.add((client.id, channel.id))
            self.channels = frozenset(c for _, c in self._active)

    def on_unsubscribe(self, client, channel) -> None:
        with self._lock:
            self._active.discard((client.id, channel.id))
            self.channels = frozenset(c for _, c in self._active)

    @property
    def count(self) -> int:
        return len(self._active)


class LiveServer(Inbox):
    """A Foxglove WebSocket server on `address` publishing the capture's channels (module docstring).

    `buses`: their raw and decoded channels are advertised at start; others on first sight.
    `protocol`: the `dbc.Protocol` whose messages are decoded. Raises CommandError when it cannot
    listen there (a port in use, a host that is not this machine's)."""

    def __init__(self, address: LiveAddress, buses=(), *, protocol=None, name: str = "heavylift",
                 queue_capacity: int = QUEUE_CAPACITY, backlog_messages: int = BACKLOG_MESSAGES):
        import foxglove

        from heavylift.gateway.capture.signal_plan import Plans

        super().__init__(queue_capacity)
        if protocol is None:
            from heavylift.dbc import load_protocol

            protocol = load_protocol()
        self._foxglove = foxglove
        self._context = foxglove.Context()  # this server's channels only (not the SDK's global context)
        self._subscriptions = _Subscriptions()
        try:
            self._server = foxglove.start_server(name=name, host=address.host, port=address.port,
                                                 context=self._context, server_listener=self._subscriptions,
                                                 message_backlog_size=backlog_messages)
        except Exception as error:  # noqa: BLE001 - the SDK raises its own error types for a bind that fails
            raise CommandError(f"--live {address}: cannot listen there ({error}); expected a free port on an "
                               f"address of this machine") from None
        self.address = LiveAddress(address.host, self._server.port)
        self._plans = Plans(protocol, Path(protocol.path).name)  # as the writer's: the DBC's name is in the schemas
        self._channels: list = [None]  # Foxglove channels by the recorder's channel id (0: none), kept open
        self._bases: list = [None]
        self._sdk_ids: list = [-1]
        self._by_key: dict[tuple, int] = {}
        self._encoders: dict[str, TelemetryEncoder] = {}
        self._chunk = ChunkBuffer()
        self._recorder = Recorder(self._plans, self._raw_channel, self._decoded_channel, self._telemetry)
        self._recorder.attach(self._chunk, self._forward, _FORWARD_BYTES)
        self.messages = 0  # logged to the channels
        self.skipped = 0  # taken while no client was subscribed: not encoded
        for bus in buses:  # advertised before the first frame, so a client sees every bus at once
            self._raw_channel(bus)
            for plan in self._plans.plans:
                if bus in plan.codec.buses:
                    self._decoded_channel(bus, plan)
        self._stopping = False
        self._closed = False
        self._thread = threading.Thread(target=self._run, name=f"live {self.address}", daemon=True)
        self._thread.start()
        log.info("live view on ws://%s (Foxglove: open connection, Foxglove WebSocket)", self.address)

    # ---- channels (the server's thread, and __init__) -------------------------------------------
    def _channel(self, key: tuple, spec) -> int:
        cid = self._by_key.get(key)
        if cid is None:
            schema = self._foxglove.Schema(name=spec.schema_name, encoding=spec.schema_encoding,
                                           data=spec.schema_data)
            channel = self._foxglove.Channel(spec.topic, schema=schema, message_encoding=spec.message_encoding,
                                             context=self._context, metadata=dict(spec.metadata))
            self._channels.append(channel)
            self._bases.append(channel.base)  # the SDK's own log(bytes, log_time, sink): no type checks a message
            self._sdk_ids.append(channel.id())
            cid = self._by_key[key] = len(self._channels) - 1
        return cid

    def _raw_channel(self, bus: str) -> int:
        return self._channel((topics.RAW_KIND, bus), channels.raw_spec(bus))

    def _decoded_channel(self, bus: str, plan) -> int:
        return self._channel((topics.DECODED_KIND, bus, plan.name), channels.decoded_spec(bus, plan))

    def _telemetry_channel(self, topic: str, values, schema) -> int:
        key = (topics.TELEMETRY_KIND, topic)
        cid = self._by_key.get(key)
        if cid is None:
            spec = channels.telemetry_spec(topic, values, schema)
            cid = self._channel(key, spec)
            if channels.is_json(spec):
                self._encoders[topic] = TelemetryEncoder()
        return cid

    def _advertise(self, items) -> None:
        """Channels for the topics and buses first seen in `items`, though nobody listens yet: a client
        subscribes to what is advertised."""
        known = self._by_key
        for item in items:
            try:
                if item[0] == TELEMETRY:
                    if (topics.TELEMETRY_KIND, item[1]) not in known:
                        self._telemetry_channel(item[1], item[3], item[4])
                elif (topics.RAW_KIND, item[1]) not in known:
                    self._raw_channel(item[1])
            except (TypeError, ValueError, AttributeError):
                continue  # a record the recorder will count as malformed when someone listens

    def _telemetry(self, item: tuple) -> bool:
        """The recorder's callback for a telemetry record (as the capture writer's): True when encoded."""
        _kind, topic, timestamp_ns, values, schema = item
        try:
            cid = self._telemetry_channel(topic, values, schema)
            encoder = self._encoders.get(topic)
            if type(values) is bytes:
                if encoder is not None:
                    return False
                self._recorder.set_topic_channel(topic, cid)
                data = values
            elif encoder is None:
                return False
            else:
                data = encoder.encode(values)
            self._chunk.add(cid, 0, int(timestamp_ns), data, int(timestamp_ns))
        except (TypeError, ValueError, OverflowError, AttributeError):
            return False
        return True

    # ---- the server's thread --------------------------------------------------------------------
    def _forward(self) -> None:
        """Every record encoded so far to its channel; the buffer is then reused."""
        chunk = self._chunk
        view = chunk.records()
        pos, end = 0, chunk.size
        bases, ids = self._bases, self._sdk_ids
        wanted = self._subscriptions.channels  # a message nobody subscribes to is not handed to the SDK
        logged = 0
        while pos < end:
            length = int.from_bytes(view[pos + 1:pos + 9], "little")
            cid = int.from_bytes(view[pos + 9:pos + 11], "little")
            if ids[cid] in wanted:
                log_time = int.from_bytes(view[pos + 15:pos + 23], "little")
                bases[cid].log(bytes(view[pos + RECORD_HEAD:pos + 9 + length]), log_time, None)
                logged += 1
            pos += 9 + length
        self.messages += logged
        view.release()
        chunk.clear()

    def _run(self) -> None:
        try:
            while True:
                items = self.take(_BATCH)
                if items:
                    if self._subscriptions.count:
                        self._recorder.write(items)
                        self._forward()
                        time.sleep(_YIELD_S)
                    else:  # nobody listens: the backlog is let go at once
                        items += self.take(self.backlog)
                        self._advertise(items)
                        self.skipped += len(items)
                        time.sleep(_IDLE_SLEEP)
                elif self._stopping:
                    return
                else:
                    time.sleep(_IDLE_SLEEP)
        except Exception:  # noqa: BLE001 - the live view failing must never stop the daemon: logged, then idle
            log.exception("live view on %s failed; records are refused from now on", self.address)
            self.stop_accepting()

    @property
    def dropped(self) -> int:
        """Records refused because the FIFO was full (the server's thread behind)."""
        return self.refused_frames + self.refused_telemetry

    def close(self, timeout: float = 5.0) -> None:
        """Publish what is queued (while clients listen), then stop the server."""
        if self._closed:
            return
        self._closed = True
        self.stop_accepting()
        self._stopping = True
        self._thread.join(timeout)
        self._server.stop()
        log.info("live view on %s stopped: %d messages published, %d records not encoded (no subscriber), "
                 "%d refused (queue full)", self.address, self.messages, self.skipped, self.dropped)

    def __enter__(self) -> "LiveServer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


__all__ = ["BACKLOG_MESSAGES", "LiveServer", "QUEUE_CAPACITY"]
