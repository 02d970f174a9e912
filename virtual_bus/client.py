"""What a HeavyliftBus talks to across processes: a connection to `heavylift bus serve`.

Lossless by construction: the socket is a stream, the server applies
backpressure instead of dropping, and while a send waits for the server to take
more, this side keeps reading what the server sends (into memory) so that two
busy peers can never block each other.
"""

from __future__ import annotations

import errno
import os
import selectors
import socket
import time
from collections import deque

import can
from can import Message

from heavylift.virtual_bus import wire
from heavylift.virtual_bus.socketcan_frame import CANFD_BRS, CANFD_ESI, CANFD_FDF, pack_canfd_frame, split_can_id
from heavylift.virtual_bus.statistics import BusStatistics

_READ_CHUNK = 1 << 18
_SOCKET_BUFFER = 1 << 20
_TIMESTAMP = wire.struct.Struct("=IBd")  # header + timestamp, in front of a packed canfd_frame
_new_message = Message.__new__


def not_running_error(channel: str) -> can.CanInitializationError:
    return can.CanInitializationError(
        f"no heavylift bus {channel!r} is running; start one with: heavylift bus serve --channel {channel}"
    )


def connect(channel: str) -> socket.socket:
    """A connected socket to the server of `channel`, or CanInitializationError at once."""
    try:
        address = wire.socket_address(channel)
    except ValueError as error:
        raise can.CanInitializationError(str(error)) from None
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(address)
    except (ConnectionRefusedError, FileNotFoundError):
        sock.close()
        raise not_running_error(channel) from None
    except OSError as error:
        sock.close()
        raise can.CanInitializationError(f"cannot reach heavylift bus {channel!r}: {error}") from error
    for option in (socket.SO_SNDBUF, socket.SO_RCVBUF):
        sock.setsockopt(socket.SOL_SOCKET, option, _SOCKET_BUFFER)
    sock.setblocking(False)
    return sock


class RemoteLink:
    """One client connection: frames out, frames and control replies in."""

    # the server filters as SocketCAN does (Port.accepts), but frames already on their way when
    # set_filters() changes them are re-checked here by BusABC (HeavyliftBus._matches_filters)
    filters_applied = False

    def __init__(
        self,
        channel: str,
        *,
        node: str | None = None,
        receive_own_messages: bool = False,
        receive_error_frames: bool = True,
        fd: bool = True,
        receive: bool = True,
        connect_timeout: float = 5.0,
    ):
        self.channel = channel
        self.address_text = wire.address_text(channel)
        self._sock = connect(channel)
        self._selector = selectors.DefaultSelector()
        self._selector.register(self._sock, selectors.EVENT_READ)
        self._inbox = bytearray()
        self._messages: deque[Message] = deque()
        self._replies: dict[int, deque] = {wire.WELCOME: deque(), wire.STATS: deque(), wire.BYE: deque()}
        self._closed = False  # the connection is gone (closed here, or lost)
        self._send_all(
            wire.json_record(
                wire.HELLO,
                {
                    "protocol": wire.PROTOCOL_VERSION,
                    "node": node or f"pid{os.getpid()}",
                    "receive_own_messages": receive_own_messages,
                    "receive_error_frames": receive_error_frames,
                    "fd": fd,
                    "receive": receive,
                },
            ),
            connect_timeout,
        )
        welcome = self._await_reply(wire.WELCOME, connect_timeout)
        self.bitrate = welcome["bitrate"]
        self.data_bitrate = welcome["data_bitrate"]
        self.clock = welcome["clock"]

    # -- sending -----------------------------------------------------------------------

    def send(self, msg: Message, timeout: float | None = None) -> None:
        record = _TIMESTAMP.pack(wire.FRAME_BODY_SIZE, wire.FRAME, msg.timestamp) + pack_canfd_frame(msg)
        self._send_all(record, timeout)

    def _send_all(self, data: bytes, timeout: float | None) -> None:
        if self._closed:
            raise can.CanOperationError(f"connection to heavylift bus {self.channel!r} is closed")
        try:
            sent = self._sock.send(data)
        except BlockingIOError:
            sent = 0
        except OSError as error:
            raise self._lost(error) from error
        if sent == len(data):
            return
        # the server is applying backpressure: wait, but keep draining our inbox
        view = memoryview(data)[sent:]
        deadline = None if timeout is None else time.monotonic() + timeout
        self._selector.modify(self._sock, selectors.EVENT_READ | selectors.EVENT_WRITE)
        try:
            while view:
                wait = None if deadline is None else deadline - time.monotonic()
                if wait is not None and wait <= 0:
                    raise can.CanOperationError(
                        f"send to heavylift bus {self.channel!r} timed out after {timeout} s: the bus server is not taking frames"
                    )
                for _, events in self._selector.select(wait):
                    if events & selectors.EVENT_READ:
                        self._read_available()
                    if events & selectors.EVENT_WRITE:
                        try:
                            view = view[self._sock.send(view) :]
                        except BlockingIOError:
                            pass
                        except OSError as error:
                            raise self._lost(error) from error
        finally:
            self._selector.modify(self._sock, selectors.EVENT_READ)

    def set_filters(self, filters) -> None:
        self._send_all(wire.json_record(wire.FILTERS, list(filters) if filters else None), None)

    # -- receiving ---------------------------------------------------------------------

    def recv(self, timeout: float | None) -> Message | None:
        messages = self._messages
        if messages:
            return messages.popleft()
        if self._closed:  # as send says it; the socket is gone (reading it would be EBADF)
            raise can.CanOperationError(f"connection to heavylift bus {self.channel!r} is closed")
        self._read_available()
        if messages:
            return messages.popleft()
        deadline = None if timeout is None else time.monotonic() + timeout
        while not messages:
            wait = None if deadline is None else deadline - time.monotonic()
            if wait is not None and wait <= 0:
                return None
            if self._selector.select(wait):
                self._read_available()
        return messages.popleft()

    def fileno(self) -> int:
        """The connection's socket, for select(): readable when frames arrived that recv() has not
        read yet. recv(0) until None first: frames already read are buffered here, not in the socket."""
        return self._sock.fileno()

    @property
    def rx_pending(self) -> int:
        self._read_available()
        return len(self._messages)

    def _read_available(self) -> None:
        inbox = self._inbox
        sock = self._sock
        while True:
            try:
                chunk = sock.recv(_READ_CHUNK)
            except BlockingIOError:
                break
            except OSError as error:
                raise self._lost(error) from error
            if not chunk:
                self._closed = True
                raise can.CanOperationError(f"the server of heavylift bus {self.channel!r} closed the connection")
            inbox += chunk
            if len(chunk) < _READ_CHUNK:
                break
        self._parse()

    def _parse(self) -> None:
        inbox = self._inbox
        consumed = 0
        unpack = wire.FRAME_RECORD.unpack_from
        channel = self.channel
        append = self._messages.append
        server_errors = []
        for kind, offset, length in wire.split_records(inbox):
            consumed = offset + wire.HEADER.size + length
            if kind == wire.FRAME or kind == wire.ECHO:
                _, _, timestamp, can_id, dlc, flags, _, _, data = unpack(inbox, offset)
                arbitration_id, extended, remote, error = split_can_id(can_id)
                msg = _new_message(Message)
                msg.timestamp = timestamp
                msg.arbitration_id = arbitration_id
                msg.is_extended_id = extended
                msg.is_remote_frame = remote
                msg.is_error_frame = error
                msg.channel = channel
                msg.dlc = dlc
                msg.data = bytearray() if remote else bytearray(data[:dlc])
                msg.is_fd = bool(flags & CANFD_FDF)
                msg.is_rx = kind == wire.FRAME
                msg.bitrate_switch = bool(flags & CANFD_BRS)
                msg.error_state_indicator = bool(flags & CANFD_ESI)
                append(msg)
            elif kind == wire.ERROR:
                server_errors.append(wire.json_body(inbox, offset, length)["message"])
            elif kind in self._replies:
                self._replies[kind].append(wire.json_body(inbox, offset, length))
            else:
                raise wire.ProtocolError(f"unexpected {wire.KIND_NAMES[kind]} record from the server")
        if consumed:
            del inbox[:consumed]
        if server_errors:
            # raised once the records are consumed, so the frames around it are kept
            raise can.CanOperationError(f"heavylift bus {self.channel!r} server: {'; '.join(server_errors)}")

    def _await_reply(self, kind: int, timeout: float) -> dict:
        replies = self._replies[kind]
        deadline = time.monotonic() + timeout
        while not replies:
            wait = deadline - time.monotonic()
            if wait <= 0:
                raise can.CanOperationError(
                    f"heavylift bus {self.channel!r} server sent no {wire.KIND_NAMES[kind]} within {timeout} s"
                )
            if self._selector.select(wait):
                self._read_available()
        return replies.popleft()

    # -- the rest ----------------------------------------------------------------------

    def statistics(self, timeout: float = 5.0) -> BusStatistics:
        self._send_all(wire.json_record(wire.STATS_REQUEST, {}), timeout)
        reply = self._await_reply(wire.STATS, timeout)
        return BusStatistics.from_dict(reply["bus"])

    def _lost(self, error: OSError) -> can.CanOperationError:
        self._closed = True
        if error.errno in (errno.EPIPE, errno.ECONNRESET):
            return can.CanOperationError(f"the server of heavylift bus {self.channel!r} went away")
        return can.CanOperationError(f"connection to heavylift bus {self.channel!r} failed: {error}")

    def close(self, drain_timeout: float = 5.0) -> int | None:
        """Leave the bus: BYE, then the server sends what this node still has queued (for at most
        `drain_timeout` s) before it answers with how many frames it had to discard. Returns that
        number; None when the server did not answer in time (it drains and counts all the same)."""
        discarded = None
        try:
            if not self._closed:
                self._send_all(wire.json_record(wire.BYE, {"timeout": drain_timeout}), drain_timeout)
                discarded = int(self._await_reply(wire.BYE, drain_timeout + 1.0)["discarded"])
        except (can.CanError, wire.ProtocolError, KeyError, TypeError, ValueError):
            pass  # a lost or slow server: nothing more to learn here
        finally:
            self._closed = True
            try:
                self._selector.close()
            finally:
                self._sock.close()
        return discarded
