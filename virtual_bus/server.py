"""`heavylift bus serve`: one bus medium shared by processes over a local Unix socket.

Clients are HeavyliftBus instances without `network=` (see client.py; wire format
in wire.py). One thread, one selector; every client is a port on the medium.

Clocks:
- sim:  frames are carried as fast as possible; the bus clock advances by each
        frame's duration (idle time takes no time), timestamps are that clock.
- real: the bus is paced by the wall clock: a frame submitted at t starts when
        the bus is free and reaches receivers at its end-of-frame time.

Nothing is dropped silently. A client that leaves (BYE, or its socket closes)
stays on the bus until the frames it queued have been sent, for at most
`drain_seconds`; what is still queued then is discarded and counted
(`tx_discarded` in the statistics) and logged. A client whose output backlog passes `high_water`
pauses reading from every sender (backpressure reaches them as a blocking
send). A client that takes nothing for `stall_seconds` is declared stalled, no
longer holds the others back, and frames beyond `max_buffer` for it are
dropped and counted in its port's rx_dropped (see `heavylift bus stats`).
"""

from __future__ import annotations

import fcntl
import logging
import math
import selectors
import socket
import struct
import termios
import time
from collections.abc import Callable

from heavylift.virtual_bus import wire
from heavylift.virtual_bus.clock import RealTimeClock
from heavylift.virtual_bus.can_controller import BusOffError
from heavylift.virtual_bus.fault_injection import BABBLE, FaultInjector
from heavylift.virtual_bus.medium import (
    DEFAULT_BITRATE,
    DEFAULT_DATA_BITRATE,
    Medium,
    TEMPLATE_IS_REMOTE,
    TransmitQueueFull,
    frame_from_template,
)
from heavylift.virtual_bus.port import Port
from heavylift.virtual_bus.socketcan_frame import CANFD_BRS, CANFD_ESI, CANFD_FDF, FrameFormatError, split_can_id
from heavylift.virtual_bus.statistics import PortStatistics

LOG = logging.getLogger(__name__)

CLOCKS = ("sim", "real")
_READ_CHUNK = 1 << 18
_SOCKET_BUFFER = 1 << 20
_SERVER_TX_LIMIT = 1 << 16  # frames queued per client; reading pauses long before
_TX_BACKLOG_PAUSE = 512  # stop reading a sender whose frames wait for the bus (real clock)
_EPOLL_RESOLUTION = 0.002  # selectors round timeouts up to milliseconds; sleep below this


def running_channels() -> list[str]:
    """Channels with a listening heavylift bus server on this host (from /proc/net/unix)."""
    prefix = wire.address_text("")
    channels = []
    try:
        with open("/proc/net/unix") as table:
            next(table)
            for line in table:
                fields = line.split()
                # Flags has __SO_ACCEPTCON (0x10000) on listening sockets
                if len(fields) >= 8 and fields[7].startswith(prefix) and int(fields[3], 16) & 0x10000:
                    channels.append(fields[7][len(prefix) :])
    except OSError:
        return []
    return sorted(set(channels))


class _Connection:
    """One client socket, its buffers, and (after HELLO) its port."""

    def __init__(self, sock: socket.socket):
        self.sock = sock
        self.inbox = bytearray()
        self.outbox = bytearray()
        self.port: _SocketPort | None = None
        self.events = selectors.EVENT_READ
        self.last_progress = time.monotonic()
        self.stalled = False
        self.closed = False
        self.leaving_by = math.inf  # after BYE: monotonic deadline of the drain (then reading stops)
        self.bye_sent = False  # the BYE answer is in the outbox: drop the connection once it is flushed


class _SocketPort(Port):
    """A port that packs received frames straight into its client's output buffer."""

    def __init__(self, medium: Medium, node: str, connection: _Connection, *, receive: bool, max_buffer: int, **options):
        super().__init__(medium, node, tx_limit=_SERVER_TX_LIMIT, **options)
        self.connection = connection
        self.receive = receive
        self.max_buffer = max_buffer

    def deliver(self, frame, timestamp, data, own) -> int:
        if not self.receive or (not self._accepts_everything and not self.accepts(frame)):
            return 0
        outbox = self.connection.outbox
        if len(outbox) > self.max_buffer:
            self.rx_dropped += 1  # only a stalled client gets here; counted, see stats
            return 0
        outbox += wire.FRAME_RECORD.pack(
            wire.FRAME_BODY_SIZE, wire.ECHO if own else wire.FRAME, timestamp, frame.can_id, frame.dlc, frame.fd_flags, 0, 0, data
        )
        self.rx_frames += 1
        return 1

    def unread_bytes(self) -> int:
        """Bytes for this client not yet read by it: our buffer plus the socket's send
        queue (SIOCOUTQ: a Unix socket's bytes stay charged until the peer reads them)."""
        queued = len(self.connection.outbox)
        try:
            queued += struct.unpack("i", fcntl.ioctl(self.connection.sock.fileno(), termios.TIOCOUTQ, b"\0" * 4))[0]
        except OSError:
            pass
        return queued

    def statistics(self) -> PortStatistics:
        # rx_pending: frames sent to this client that it has not read yet
        c = self.controller
        return PortStatistics(
            self.node, self.tx_frames, self.rx_frames, len(self.tx), self.unread_bytes() // wire.FRAME_RECORD_SIZE,
            self.rx_dropped, self.tx_errors, c.tec, c.rec, c.state.value, c.bus_off_count,
        )


class BusServer:
    """Serves one channel. `open()`, then `serve(should_stop)`; `close()` when done."""

    def __init__(
        self,
        channel: str,
        *,
        bitrate: float = DEFAULT_BITRATE,
        data_bitrate: float = DEFAULT_DATA_BITRATE,
        clock: str = "sim",
        faults: FaultInjector | None = None,
        stuffing: bool = True,
        high_water: int = 1 << 20,
        max_buffer: int = 64 << 20,
        stall_seconds: float = 2.0,
        drain_seconds: float = 5.0,
    ):
        if clock not in CLOCKS:
            raise ValueError(f"unknown clock {clock!r}; valid clocks: {', '.join(CLOCKS)}")
        if clock == "sim" and faults is not None and any(r.kind == BABBLE and r.end == math.inf for r in faults.window_rules):
            raise ValueError("a babble fault without end= never lets a sim-clock bus go idle; expected end= on it, "
                             "or --clock real")
        self.channel = channel
        self.address = wire.socket_address(channel)
        self.clock_name = clock
        self._real_clock = RealTimeClock() if clock == "real" else None
        start = self._real_clock.now() if self._real_clock else 0.0
        self.medium = Medium(channel, bitrate=bitrate, data_bitrate=data_bitrate, stuffing=stuffing, faults=faults, start_time=start)
        self.high_water = high_water
        self.low_water = high_water // 4
        self.max_buffer = max_buffer
        self.stall_seconds = stall_seconds
        self.drain_seconds = drain_seconds
        self._leaving: list[tuple[_SocketPort, float]] = []  # ports of closed sockets still sending, deadline
        self._listener: socket.socket | None = None
        self._selector = selectors.DefaultSelector()
        self._connections: list[_Connection] = []
        self._reading_paused = False
        self.protocol_errors = 0

    # -- lifecycle -----------------------------------------------------------------------

    def open(self) -> BusServer:
        listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            listener.bind(self.address)
        except OSError as error:
            listener.close()
            if error.errno == 98:  # EADDRINUSE
                raise RuntimeError(
                    f"a heavylift bus {self.channel!r} is already running (see: heavylift bus list)"
                ) from None
            raise
        listener.listen(64)
        listener.setblocking(False)
        self._listener = listener
        self._selector.register(listener, selectors.EVENT_READ, None)
        return self

    def close(self) -> None:
        for connection in list(self._connections):
            self._drop_connection(connection)
        for port, _ in self._leaving:  # the bus itself goes away: what is queued now is lost, and counted
            self._detach(port)
        self._leaving.clear()
        if self._listener is not None:
            self._selector.unregister(self._listener)
            self._listener.close()
            self._listener = None
        self._selector.close()

    def __enter__(self) -> BusServer:
        return self.open() if self._listener is None else self

    def __exit__(self, *exc) -> None:
        self.close()

    def serve(self, should_stop: Callable[[], bool] = lambda: False) -> None:
        """Run until `should_stop()` is true (checked at least every 0.2 s) or interrupted."""
        while not should_stop():
            self.step(0.2)

    # -- one turn of the loop ------------------------------------------------------------

    def step(self, max_wait: float) -> None:
        """Wait for sockets or the next bus event (at most `max_wait` s), then do the work."""
        timeout = self._timeout(max_wait)
        if timeout is not None and 0 < timeout < _EPOLL_RESOLUTION:
            events = self._selector.select(0)
            if not events:
                time.sleep(timeout)
        else:
            events = self._selector.select(timeout)
        for key, mask in events:
            connection = key.data
            if connection is None:
                self._accept()
                continue
            if mask & selectors.EVENT_WRITE and not connection.closed:
                self._flush(connection)
            if mask & selectors.EVENT_READ and not connection.closed:
                self._read(connection)
        self._carry()
        self._settle_leavers()
        for connection in list(self._connections):
            if connection.outbox:
                self._flush(connection)
            if connection.bye_sent and not connection.outbox and not connection.closed:
                self._drop_connection(connection)
        self._apply_backpressure()

    def _timeout(self, max_wait: float) -> float | None:
        if self._real_clock is None:
            return max_wait
        t = self.medium.next_event_time()
        if t is None:
            return max_wait
        return min(max_wait, max(0.0, t - self._real_clock.now()))

    def _carry(self) -> None:
        medium = self.medium
        if self._real_clock is not None:
            medium.run_until(max(medium.now, self._real_clock.now()))
            return
        # sim clock: play the bus until everything queued has been carried
        medium.run_until_idle()

    # -- sockets -------------------------------------------------------------------------

    def _accept(self) -> None:
        while True:
            try:
                sock, _ = self._listener.accept()
            except BlockingIOError:
                return
            for option in (socket.SO_SNDBUF, socket.SO_RCVBUF):
                sock.setsockopt(socket.SOL_SOCKET, option, _SOCKET_BUFFER)
            sock.setblocking(False)
            connection = _Connection(sock)
            self._connections.append(connection)
            self._selector.register(sock, selectors.EVENT_READ, connection)

    def _drop_connection(self, connection: _Connection) -> None:
        """Close the socket. Its port stays on the bus while it still has frames to send (a frame
        accepted from a client is transmitted, or its loss counted): see _settle_leavers."""
        if connection.closed:
            return
        connection.closed = True
        port = connection.port
        if port is not None:
            port.receive = False
            if port.tx and time.monotonic() < connection.leaving_by:
                deadline = min(connection.leaving_by, time.monotonic() + self.drain_seconds)
                self._leaving.append((port, deadline))
            else:
                self._detach(port)
        self._connections.remove(connection)
        if connection.events:
            self._selector.unregister(connection.sock)
        connection.sock.close()

    def _detach(self, port: _SocketPort) -> None:
        discarded = port.detach()
        if discarded:
            LOG.warning("node %s left bus %r with %d frames not yet sent: discarded (tx_discarded in the statistics)",
                        port.node, self.channel, discarded)

    def _leave(self, connection: _Connection, bye: object) -> None:
        """BYE: read nothing more, deliver nothing more to it, answer once its queue is sent."""
        timeout = bye.get("timeout") if isinstance(bye, dict) else None
        if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not timeout >= 0:
            timeout = self.drain_seconds
        connection.leaving_by = time.monotonic() + min(float(timeout), self.drain_seconds)
        if connection.port is not None:
            connection.port.receive = False

    def _settle_leavers(self) -> None:
        """Answer the BYE of clients whose frames are all sent (or whose drain ran out of time); detach
        the ports of closed sockets once they are done."""
        now = time.monotonic()
        for connection in self._connections:
            if connection.leaving_by == math.inf or connection.bye_sent:
                continue
            port = connection.port
            pending = len(port.tx) if port is not None else 0
            if pending and now < connection.leaving_by:
                continue
            connection.outbox += wire.json_record(wire.BYE, {"discarded": pending})
            connection.bye_sent = True  # step() drops the connection (and detaches the port) once flushed
        if self._leaving:
            still = []
            for port, deadline in self._leaving:
                if port.tx and now < deadline:
                    still.append((port, deadline))
                else:
                    self._detach(port)
            self._leaving = still

    def _read(self, connection: _Connection) -> None:
        try:
            chunk = connection.sock.recv(_READ_CHUNK)
        except BlockingIOError:
            return
        except OSError:
            chunk = b""
        if not chunk:
            LOG.info("node %s left bus %r", connection.port.node if connection.port else "?", self.channel)
            self._drop_connection(connection)
            return
        connection.inbox += chunk
        try:
            self._handle_records(connection)
        except wire.ProtocolError as error:
            self.protocol_errors += 1
            LOG.warning("dropping a client of bus %r: %s", self.channel, error)
            self._send_error(connection, str(error))
            self._drop_connection(connection)

    def _flush(self, connection: _Connection) -> None:
        outbox = connection.outbox
        try:
            sent = connection.sock.send(outbox)
        except BlockingIOError:
            sent = 0
        except OSError:
            self._drop_connection(connection)
            return
        if sent:
            del outbox[:sent]
            connection.last_progress = time.monotonic()

    def _send_error(self, connection: _Connection, message: str) -> None:
        try:
            connection.sock.send(bytes(connection.outbox) + wire.json_record(wire.ERROR, {"message": message}))
        except OSError:
            pass

    # -- records -------------------------------------------------------------------------

    def _handle_records(self, connection: _Connection) -> None:
        inbox = connection.inbox
        consumed = 0
        unpack = wire.FRAME_RECORD.unpack_from
        medium = self.medium
        real_clock = self._real_clock
        for kind, offset, length in wire.split_records(inbox):
            consumed = offset + wire.HEADER.size + length
            if kind == wire.FRAME:
                port = connection.port
                if port is None:
                    raise wire.ProtocolError("FRAME before HELLO")
                _, _, _, can_id, dlc, flags, res0, res1, data = unpack(inbox, offset)
                # read per frame: a STATS_REQUEST in the same batch moves the bus on
                submit_time = medium.now if real_clock is None else max(medium.now, real_clock.now())
                try:
                    shape = (can_id, dlc, flags, res0, res1)
                    template = medium.template(shape)
                    if template is None:  # first of its shape: validate in full
                        frame = self._frame_from_wire(can_id, dlc, flags, res0, res1, data, submit_time)
                        medium.remember_shape(shape, frame)
                    else:
                        remote = template[TEMPLATE_IS_REMOTE]
                        frame = frame_from_template(template, b"" if remote else data[:dlc], submit_time)
                    medium.submit_frame(port, frame)
                except (FrameFormatError, ValueError, TransmitQueueFull, BusOffError) as error:
                    self.protocol_errors += 1
                    connection.outbox += wire.json_record(wire.ERROR, {"message": f"frame rejected: {error}"})
            elif kind == wire.HELLO:
                self._hello(connection, wire.json_body(inbox, offset, length))
            elif kind == wire.FILTERS:
                if connection.port is not None:
                    connection.port.set_filters(wire.json_body(inbox, offset, length))
            elif kind == wire.STATS_REQUEST:
                connection.outbox += wire.json_record(wire.STATS, self.statistics())
            elif kind == wire.BYE:
                self._leave(connection, wire.json_body(inbox, offset, length))
                consumed = len(inbox)  # nothing after BYE is read
                break
            else:
                raise wire.ProtocolError(f"unexpected {wire.KIND_NAMES[kind]} record from a client")
        if consumed:
            del inbox[:consumed]

    def _frame_from_wire(self, can_id, dlc, flags, res0, res1, data, submit_time):
        if res0 or res1:
            raise FrameFormatError("__res0" if res0 else "__res1", "reserved byte must be 0")
        if flags & ~(CANFD_BRS | CANFD_ESI | CANFD_FDF):
            raise FrameFormatError("flags", f"unknown bits 0x{flags:02X}; valid: BRS 0x01, ESI 0x02, FDF 0x04")
        arbitration_id, extended, remote, error = split_can_id(can_id)
        fd = bool(flags & CANFD_FDF)
        if remote:
            payload = b""
        else:
            if dlc > 64:
                raise FrameFormatError("len", f"at most 64 data bytes, got {dlc}")
            payload = data[:dlc]
        return self.medium.make_frame(
            arbitration_id, extended, remote, error, fd, bool(flags & CANFD_BRS), bool(flags & CANFD_ESI), payload, dlc, submit_time
        )

    def _hello(self, connection: _Connection, hello: dict) -> None:
        if connection.port is not None:
            raise wire.ProtocolError("second HELLO on one connection")
        if hello.get("protocol") != wire.PROTOCOL_VERSION:
            raise wire.ProtocolError(f"protocol version {hello.get('protocol')!r}, this server speaks {wire.PROTOCOL_VERSION}")
        port = _SocketPort(
            self.medium,
            str(hello.get("node", "?")),
            connection,
            receive=bool(hello.get("receive", True)),
            max_buffer=self.max_buffer,
            receive_own_messages=bool(hello.get("receive_own_messages", False)),
            receive_error_frames=bool(hello.get("receive_error_frames", True)),
            fd=bool(hello.get("fd", True)),
        )
        self.medium.attach_port(port)
        connection.port = port
        LOG.info("node %s joined bus %r", port.node, self.channel)
        connection.outbox += wire.json_record(
            wire.WELCOME,
            {"channel": self.channel, "bitrate": self.medium.bitrate, "data_bitrate": self.medium.data_bitrate, "clock": self.clock_name},
        )

    def statistics(self) -> dict:
        # bring the bus up to date first: with the sim clock everything a client sent
        # before asking has then been carried
        self._carry()
        return {"bus": self.medium.statistics().to_dict(), "clock": self.clock_name, "protocol_errors": self.protocol_errors}

    # -- backpressure --------------------------------------------------------------------

    def _apply_backpressure(self) -> None:
        now = time.monotonic()
        blocking = False
        for connection in self._connections:
            backlog = len(connection.outbox)
            if connection.stalled:
                if backlog <= self.low_water:
                    connection.stalled = False
                    LOG.warning("node on bus %r is reading again", self.channel)
            elif backlog > self.high_water:
                if now - connection.last_progress > self.stall_seconds:
                    connection.stalled = True
                    LOG.warning(
                        "a node on bus %r took nothing for %.1f s; it no longer holds the bus back, "
                        "frames beyond %d buffered bytes for it are dropped and counted",
                        self.channel, self.stall_seconds, self.max_buffer,
                    )
                else:
                    blocking = True
            elif self._reading_paused and backlog > self.low_water:
                blocking = True
        self._reading_paused = blocking
        for connection in self._connections:
            want = 0
            port = connection.port
            leaving = connection.leaving_by != math.inf
            if not blocking and not leaving and (port is None or len(port.tx) < _TX_BACKLOG_PAUSE):
                want |= selectors.EVENT_READ
            if connection.outbox:
                want |= selectors.EVENT_WRITE
                # an idle connection has nothing in flight: progress is measured from now
                if connection.events & selectors.EVENT_WRITE == 0:
                    connection.last_progress = now
            if want != connection.events:
                if want:
                    if connection.events:
                        self._selector.modify(connection.sock, want, connection)
                    else:
                        self._selector.register(connection.sock, want, connection)
                else:
                    self._selector.unregister(connection.sock)
                connection.events = want
