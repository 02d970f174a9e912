"""The timed medium of one CAN bus: arbitration, frame durations, delivery, statistics.

The medium is pure: it never reads a clock. Frames are submitted with a time, and
`run_until(t)` plays the bus forward to `t`. Given the same submissions (and fault
seed) it produces the same deliveries, to the nanosecond, every run.

Model
-----
- Each port (a node's socket) has a transmit FIFO, like SocketCAN's qdisc: only
  its head frame takes part in arbitration.
- When the bus is idle, the heads submitted by then arbitrate; the lowest
  arbitration field wins, compared bit by bit as on the wire (see `_priority`):
  lower ID first; with the same base ID standard beats extended; data beats remote.
  Error frames (sent or injected) win outright.
- A frame occupies the bus for `dbc.frame_time.frame_seconds` (worst-case stuffing
  unless `stuffing=False`). The 3-bit interframe space is part of that time.
- Arbitration at time T is decided among the frames submitted by the time
  `run_until(T)` is called; a frame submitted at T afterwards waits for the next
  idle bus (it "arrived just too late").
- At end of frame the frame reaches every other port (and the sender only if it
  asked for its own messages), timestamped with the end-of-frame time.
- Receive queues are bounded (`rx_limit`); overflow is counted per port
  (`rx_dropped`), never silent. A full transmit FIFO raises `TransmitQueueFull`
  like SocketCAN's ENOBUFS.

The fault path (`faults.FaultInjector`) is consulted once per transmission start;
`_fail_transmission` is the single place a transmission fails (error frame, then
the frame is retried), where CAN error confinement will hook in.
"""

from __future__ import annotations

import heapq
import math
from collections import deque
from collections.abc import Callable
from typing import NamedTuple

from can import Message

from dbc.frame_time import FD_LENGTHS, error_frame_bits, frame_seconds
from virtual_bus.faults import CORRUPT, DELAY, DROP, ERROR, FaultInjector
from virtual_bus.socketcan_frame import (
    CAN_EFF_FLAG,
    CAN_EFF_MASK,
    CAN_ERR_BUSERROR,
    CAN_ERR_FLAG,
    CAN_ERR_MASK,
    CAN_ERR_PROT,
    CAN_RTR_FLAG,
    CAN_SFF_MASK,
    CANFD_BRS,
    CANFD_ESI,
    CANFD_FDF,
    FrameFormatError,
)
from virtual_bus.statistics import BusStatistics, IdStatistics, PortStatistics

DEFAULT_BITRATE = 1_000_000
DEFAULT_DATA_BITRATE = 5_000_000
DEFAULT_RX_LIMIT = 65_536  # frames a port's receive queue holds before it counts drops
DEFAULT_TX_LIMIT = 1_024  # frames a port's transmit FIFO holds before send fails
_FD_LENGTH_SET = frozenset(FD_LENGTHS)
_ERROR_PRIORITY = -1  # an error frame needs no arbitration
_EXTENDED_KEY = 1 << 29  # filter keys: identifier | (extended << 29)
_INJECTED_ERROR_DATA = bytes(8)


class TransmitQueueFull(Exception):
    """The port's transmit FIFO is full (SocketCAN's ENOBUFS)."""


def _priority(arbitration_id: int, extended: bool, remote: bool) -> int:
    """The arbitration field as one integer; lower wins, as dominant 0 bits do on the wire.

    Field order: 11 base-ID bits, RTR (standard) or SRR (extended, always 1), IDE,
    18 ID-extension bits, RTR (extended).
    """
    if extended:
        return ((arbitration_id >> 18) << 21) | (1 << 20) | (1 << 19) | ((arbitration_id & 0x3FFFF) << 1) | remote
    return (arbitration_id << 21) | (remote << 20)


class Frame:
    """A submitted frame: an immutable snapshot of the Message plus its bus facts."""

    __slots__ = (
        "priority",
        "filter_key",
        "can_id",  # SocketCAN can_id word (flags included), for the wire
        "fd_flags",  # SocketCAN canfd_frame flags
        "arbitration_id",
        "is_extended_id",
        "is_remote_frame",
        "is_error_frame",
        "is_fd",
        "bitrate_switch",
        "error_state_indicator",
        "data",  # bytes: a sender mutating its Message later changes nothing here
        "dlc",
        "duration",
        "submit_time",
        "port",
    )

    def __init__(self, priority, filter_key, can_id, fd_flags, arbitration_id, extended, remote, error, fd, brs, esi, data, dlc, duration, submit_time):
        self.priority = priority
        self.filter_key = filter_key
        self.can_id = can_id
        self.fd_flags = fd_flags
        self.arbitration_id = arbitration_id
        self.is_extended_id = extended
        self.is_remote_frame = remote
        self.is_error_frame = error
        self.is_fd = fd
        self.bitrate_switch = brs
        self.error_state_indicator = esi
        self.data = data
        self.dlc = dlc
        self.duration = duration
        self.submit_time = submit_time
        self.port = None


class TransmissionRecord(NamedTuple):
    """One transmission as a monitor sees it (see `Medium.add_monitor`)."""

    channel: str
    sender: str
    arbitration_id: int
    is_extended_id: bool
    is_error_frame: bool
    dlc: int
    submit_time: float
    start_time: float
    end_time: float
    fault: str | None  # None, or the faults.* kind that struck


_new_message = Message.__new__


def _received_message(frame: Frame, timestamp: float, data: bytes, channel, own: bool) -> Message:
    """A fresh Message per receiver (no sharing of mutable data between nodes).

    Fills the slots directly: a third the cost of Message(...) with keywords, and
    this runs once per frame per receiver. tests/bus pin it against Message(...).
    """
    msg = _new_message(Message)
    msg.timestamp = timestamp
    msg.arbitration_id = frame.arbitration_id
    msg.is_extended_id = frame.is_extended_id
    msg.is_remote_frame = frame.is_remote_frame
    msg.is_error_frame = frame.is_error_frame
    msg.channel = channel
    msg.dlc = frame.dlc
    msg.data = bytearray(data)
    msg.is_fd = frame.is_fd
    msg.is_rx = not own
    msg.bitrate_switch = frame.bitrate_switch
    msg.error_state_indicator = frame.error_state_indicator
    return msg


class Port:
    """One node's attachment: a transmit FIFO and a receive queue of Messages.

    Subclasses may override `deliver` (the bus server packs frames for its socket
    there instead of making Messages).
    """

    def __init__(
        self,
        medium: Medium,
        node: str,
        *,
        receive_own_messages: bool = False,
        receive_error_frames: bool = True,
        fd: bool = True,
        rx_limit: int = DEFAULT_RX_LIMIT,
        tx_limit: int = DEFAULT_TX_LIMIT,
    ):
        self.medium = medium
        self.node = node
        self.channel = medium.channel
        self.receive_own_messages = receive_own_messages
        self.receive_error_frames = receive_error_frames
        self.fd = fd
        self.rx_limit = rx_limit
        self.tx_limit = tx_limit
        self.tx: deque[Frame] = deque()
        self.rx: deque[Message] = deque()
        self.tx_frames = 0
        self.rx_frames = 0
        self.rx_dropped = 0
        self.tx_errors = 0
        self.attached = True
        self._exact_keys: frozenset[int] | None = None  # None: no filters, accept all
        self._masked: tuple[tuple[int, int, bool], ...] = ()
        self._update_fast_path()

    def set_filters(self, filters) -> None:
        """python-can filters ([{"can_id", "can_mask", "extended"?}], or None for all),
        compiled so exact-ID filters cost one set lookup per frame."""
        if not filters:
            self._exact_keys, self._masked = None, ()
            self._update_fast_path()
            return
        exact: set[int] = set()
        masked: list[tuple[int, int, bool]] = []
        for entry in filters:
            try:
                can_id, mask = int(entry["can_id"]), int(entry["can_mask"])
            except (KeyError, TypeError) as error:
                raise ValueError(f"a filter needs 'can_id' and 'can_mask' (and optionally 'extended'), got {entry!r}") from error
            kinds = (entry["extended"],) if "extended" in entry else (False, True)
            for extended in kinds:
                width = CAN_EFF_MASK if extended else CAN_SFF_MASK
                if mask & width == width:
                    # the mask pins every identifier bit: one exact ID, or none at all
                    if not can_id & mask & ~width:
                        exact.add((can_id & width) | (_EXTENDED_KEY if extended else 0))
                else:
                    masked.append((can_id, mask, bool(extended)))
        self._exact_keys, self._masked = frozenset(exact), tuple(masked)
        self._update_fast_path()

    def _update_fast_path(self) -> None:
        # most ports take every frame: one flag test instead of the full check
        self._accepts_everything = self._exact_keys is None and self.fd and self.receive_error_frames

    def accepts(self, frame: Frame) -> bool:
        if frame.is_error_frame:
            return self.receive_error_frames  # SocketCAN: the error filter, not the ID filters
        if frame.is_fd and not self.fd:
            return False  # a socket without CAN_RAW_FD_FRAMES never sees FD frames
        exact = self._exact_keys
        if exact is None or frame.filter_key in exact:
            return True
        arbitration_id, extended = frame.arbitration_id, frame.is_extended_id
        for can_id, mask, filter_extended in self._masked:
            if filter_extended == extended and not (can_id ^ arbitration_id) & mask:
                return True
        return False

    def deliver(self, frame: Frame, timestamp: float, data: bytes, own: bool) -> int:
        """Queue one received frame; returns 1 if queued, 0 if filtered or dropped."""
        if not self._accepts_everything and not self.accepts(frame):
            return 0
        rx = self.rx
        if len(rx) >= self.rx_limit:
            self.rx_dropped += 1
            return 0
        rx.append(_received_message(frame, timestamp, data, self.channel, own))
        self.rx_frames += 1
        return 1

    def submit(self, msg: Message, t: float) -> None:
        self.medium.submit(self, msg, t)

    def detach(self) -> None:
        self.medium.detach(self)

    def statistics(self) -> PortStatistics:
        return PortStatistics(self.node, self.tx_frames, self.rx_frames, len(self.tx), len(self.rx), self.rx_dropped, self.tx_errors)


class Medium:
    """One CAN bus. Time is passed in; see the module docstring for the model."""

    def __init__(
        self,
        channel: str = "can0",
        *,
        bitrate: float = DEFAULT_BITRATE,
        data_bitrate: float = DEFAULT_DATA_BITRATE,
        stuffing: bool = True,
        faults: FaultInjector | None = None,
        start_time: float = 0.0,
        load_window: float = 0.1,
    ):
        if bitrate <= 0 or data_bitrate <= 0:
            raise ValueError(f"bitrates must be > 0 bit/s, got bitrate={bitrate!r}, data_bitrate={data_bitrate!r}")
        if load_window <= 0:
            raise ValueError(f"load_window must be > 0 s, got {load_window!r}")
        self.channel = channel
        self.bitrate = float(bitrate)
        self.data_bitrate = float(data_bitrate)
        self.stuffing = stuffing
        self.faults = faults
        self.start_time = start_time
        self.now = start_time
        self.load_window = load_window
        self.ports: list[Port] = []
        self._durations: dict[int, float] = {}
        self._error_frame_seconds = error_frame_bits().seconds(self.bitrate, self.bitrate)
        # the frame on the wire, if any
        self._current: Frame | None = None
        self._current_start = 0.0
        self._current_end = 0.0
        self._current_fault = None
        self._bus_free_at = start_time
        self._delayed: list[tuple[float, int, Frame, bytes]] = []  # heap of delayed deliveries
        self._delayed_seq = 0
        self._monitors: list[Callable[[TransmissionRecord], None]] = []
        # statistics, in the cheapest shape to update per frame
        self.frames = 0
        self.error_frames = 0
        self.busy_time = 0.0
        self._recent: deque[tuple[float, float]] = deque()  # (start, end) inside the load window
        self._per_id: dict[int, list] = {}  # filter_key -> [count, bytes, last_end, min_iv, max_iv, max_lat, sum_lat]

    # -- ports -------------------------------------------------------------------------

    def attach(self, node: str, **options) -> Port:
        """A new port for `node`; options as for `Port`."""
        return self.attach_port(Port(self, node, **options))

    def attach_port(self, port: Port) -> Port:
        self.ports.append(port)
        return port

    def detach(self, port: Port) -> None:
        """Remove a port; its unsent frames are discarded (as closing a socket does)."""
        if port in self.ports:
            self.ports.remove(port)
        port.tx.clear()
        port.attached = False

    # -- submitting ----------------------------------------------------------------------

    def _duration(self, length: int, fd: bool, brs: bool, extended: bool, remote: bool) -> float:
        code = length | (fd << 7) | (brs << 8) | (extended << 9) | (remote << 10)
        seconds = self._durations.get(code)
        if seconds is None:
            seconds = frame_seconds(
                length,
                bitrate=self.bitrate,
                data_bitrate=self.data_bitrate,
                fd=fd,
                brs=brs,
                extended=extended,
                remote=remote,
                stuffing=self.stuffing,
            )
            self._durations[code] = seconds
        return seconds

    def make_frame(
        self,
        arbitration_id: int,
        extended: bool,
        remote: bool,
        error: bool,
        fd: bool,
        brs: bool,
        esi: bool,
        data: bytes,
        dlc: int,
        submit_time: float,
    ) -> Frame:
        """A validated Frame; raises FrameFormatError naming the bad field."""
        if error:
            if not 0 <= arbitration_id <= CAN_ERR_MASK:
                raise FrameFormatError("arbitration_id", f"error class 0x{arbitration_id:X} exceeds 0x{CAN_ERR_MASK:X}")
            return Frame(
                _ERROR_PRIORITY, arbitration_id, CAN_ERR_FLAG | arbitration_id, 0, arbitration_id,
                False, False, True, False, False, False, data, len(data), self._error_frame_seconds, submit_time,
            )
        if extended:
            if not 0 <= arbitration_id <= CAN_EFF_MASK:
                raise FrameFormatError("arbitration_id", f"0x{arbitration_id:X} is not a 29-bit identifier (0..0x{CAN_EFF_MASK:X})")
            can_id = CAN_EFF_FLAG | arbitration_id
        else:
            if not 0 <= arbitration_id <= CAN_SFF_MASK:
                raise FrameFormatError(
                    "arbitration_id",
                    f"0x{arbitration_id:X} is not an 11-bit identifier (0..0x7FF); set is_extended_id=True for 29-bit IDs",
                )
            can_id = arbitration_id
        length = len(data)
        if fd:
            if remote:
                raise FrameFormatError("is_remote_frame", "CAN FD has no remote frames")
            if length not in _FD_LENGTH_SET:
                raise FrameFormatError("data", f"a CAN FD frame carries one of {FD_LENGTHS} bytes, got {length}")
            flags = CANFD_FDF | (CANFD_BRS if brs else 0) | (CANFD_ESI if esi else 0)
        else:
            if brs or esi:
                raise FrameFormatError("bitrate_switch" if brs else "error_state_indicator", "exists only in CAN FD frames; set is_fd=True")
            if remote:
                if length:
                    raise FrameFormatError("data", f"a remote frame carries no data, got {length} bytes")
                if not 0 <= dlc <= 8:
                    raise FrameFormatError("dlc", f"a remote frame requests 0..8 bytes, not {dlc}")
                length = dlc
                can_id |= CAN_RTR_FLAG
            elif length > 8:
                raise FrameFormatError("data", f"a classic CAN frame carries 0..8 bytes, got {length} (set is_fd=True for more)")
            flags = 0
        return Frame(
            _priority(arbitration_id, extended, remote),
            arbitration_id | (_EXTENDED_KEY if extended else 0),
            can_id, flags, arbitration_id, extended, remote, False, fd, brs, esi, data,
            length, self._duration(length, fd, brs, extended, remote), submit_time,
        )

    def submit(self, port: Port, msg: Message, t: float) -> None:
        """Queue `msg` (snapshotted now) in `port`'s transmit FIFO, submitted at time `t`."""
        data = bytes(msg.data) if msg.data else b""
        frame = self.make_frame(
            msg.arbitration_id, msg.is_extended_id, msg.is_remote_frame, msg.is_error_frame,
            msg.is_fd, msg.bitrate_switch, msg.error_state_indicator, data, msg.dlc, t,
        )
        self.submit_frame(port, frame)

    def submit_frame(self, port: Port, frame: Frame) -> None:
        if frame.submit_time < self.now:
            raise ValueError(
                f"bus {self.channel!r} is already at t={self.now!r} s; cannot submit a frame at t={frame.submit_time!r} s"
            )
        if not port.attached:
            raise ValueError(f"port {port.node!r} is detached from bus {self.channel!r}")
        tx = port.tx
        if len(tx) >= port.tx_limit:
            raise TransmitQueueFull(
                f"transmit queue of {port.node!r} on bus {self.channel!r} is full ({port.tx_limit} frames); "
                "the bus is overloaded or the node sends faster than it can carry"
            )
        if tx and tx[-1].submit_time > frame.submit_time:
            raise ValueError(f"submit times on port {port.node!r} must not decrease ({tx[-1].submit_time!r} > {frame.submit_time!r})")
        frame.port = port
        tx.append(frame)

    def inject_error_frame(self, t: float, *, node: str = "fault-injector") -> None:
        """An error frame on the bus at time `t` (or as soon as the current frame ends)."""
        port = self._injector_port(node)
        self.submit_frame(
            port,
            self.make_frame(CAN_ERR_PROT | CAN_ERR_BUSERROR, False, False, True, False, False, False, _INJECTED_ERROR_DATA, 8, t),
        )

    def _injector_port(self, node: str) -> Port:
        for port in self.ports:
            if port.node == node:
                return port
        return self.attach(node, receive_error_frames=False)

    # -- playing the bus forward ---------------------------------------------------------

    def _arbitrate(self) -> Frame | None:
        """The head frame that wins the next idle bus, given what is queued now."""
        free_at = self._bus_free_at
        best = None
        best_priority = 0
        earliest = math.inf  # earliest submit among heads, if none is ready when the bus frees
        early_best = None
        early_priority = 0
        for port in self.ports:
            tx = port.tx
            if not tx:
                continue
            head = tx[0]
            submitted = head.submit_time
            if submitted <= free_at:
                if best is None or head.priority < best_priority:
                    best, best_priority = head, head.priority
            elif best is None:
                if submitted < earliest:
                    earliest, early_best, early_priority = submitted, head, head.priority
                elif submitted == earliest and head.priority < early_priority:
                    early_best, early_priority = head, head.priority
        return best if best is not None else early_best

    def next_event_time(self) -> float | None:
        """When the next frame reaches receivers, given what is queued now (None: nothing will).

        Exact as long as nothing more is submitted before that time; submissions
        change it, so ask again after every round of node activity.
        """
        if self._current is not None:
            t = self._current_end
        else:
            winner = self._arbitrate()
            t = None if winner is None else max(self._bus_free_at, winner.submit_time) + winner.duration
        if self._delayed:
            first = self._delayed[0][0]
            if t is None or first < t:
                t = first
        return t

    def run_until(self, t: float) -> int:
        """Play the bus forward to time `t`: start every transmission due by `t`, deliver
        every frame whose end of frame (or delayed delivery) is at or before `t`.
        Returns the number of frames queued at receiving ports."""
        if t < self.now:
            raise ValueError(f"bus {self.channel!r} is at t={self.now!r} s; run_until({t!r}) would go back in time")
        delivered = 0
        while True:
            if self._delayed and self._delayed[0][0] <= t and (self._current is None or self._delayed[0][0] <= self._current_end):
                due, _, frame, data = heapq.heappop(self._delayed)
                delivered += self._deliver(frame, due, data, include_sender=False)
                continue
            if self._current is not None:
                if self._current_end > t:
                    break
                delivered += self._finish()
                continue
            winner = self._arbitrate()
            if winner is None:
                break
            start = max(self._bus_free_at, winner.submit_time)
            if start > t:
                break
            self._start(winner, start)
        self.now = t
        return delivered

    def _start(self, frame: Frame, start: float) -> None:
        frame.port.tx.popleft()
        fault = None
        faults = self.faults
        if faults is not None and not frame.is_error_frame:
            fault = faults.decide(frame.arbitration_id)
        self._current = frame
        self._current_start = start
        self._current_fault = fault
        if fault is not None and fault.kind == ERROR:
            self._current_end = start + frame.duration + self._error_frame_seconds
        else:
            self._current_end = start + frame.duration

    def _finish(self) -> int:
        frame = self._current
        start, end, fault = self._current_start, self._current_end, self._current_fault
        self._current = None
        self._bus_free_at = end
        self.busy_time += end - start
        recent = self._recent
        recent.append((start, end))
        horizon = end - self.load_window
        while recent[0][1] < horizon:
            recent.popleft()
        if self._monitors:
            record = TransmissionRecord(
                self.channel, frame.port.node, frame.arbitration_id, frame.is_extended_id, frame.is_error_frame,
                frame.dlc, frame.submit_time, start, end, None if fault is None else fault.kind,
            )
            for monitor in self._monitors:
                monitor(record)
        if frame.is_error_frame:
            self.error_frames += 1
            frame.port.tx_frames += 1
            return self._deliver(frame, end, frame.data, include_sender=True)
        if fault is not None and fault.kind == ERROR:
            return self._fail_transmission(frame, end)
        self.frames += 1
        frame.port.tx_frames += 1
        self._count(frame, start, end)
        if fault is None:
            # the common case, inlined: every other port, and the sender if it asked
            delivered = 0
            data = frame.data
            sender = frame.port
            for port in self.ports:
                if port is not sender or port.receive_own_messages:
                    delivered += port.deliver(frame, end, data, port is sender)
            return delivered
        # the sender saw a good transmission whatever befalls the receivers
        delivered = self._deliver_own(frame, end)
        kind = fault.kind
        if kind == DROP:
            return delivered
        if kind == DELAY:
            self._delayed_seq += 1
            heapq.heappush(self._delayed, (end + fault.seconds, self._delayed_seq, frame, frame.data))
            return delivered
        if kind == CORRUPT:
            return delivered + self._deliver_others(frame, end, self.faults.corrupt(frame.data, fault.bits))
        raise AssertionError(f"unhandled fault kind {kind!r}")

    def _fail_transmission(self, frame: Frame, end: float) -> int:
        """The transmission of `frame` failed: every node sees an error frame and the
        sender retries the frame at the head of its FIFO (automatic retransmission).
        Error confinement (TEC/REC, error passive, bus-off) belongs here."""
        port = frame.port
        port.tx_errors += 1
        self.error_frames += 1
        if port.attached:
            port.tx.appendleft(frame)
        error_frame = self.make_frame(
            CAN_ERR_PROT | CAN_ERR_BUSERROR, False, False, True, False, False, False, _INJECTED_ERROR_DATA, 8, end
        )
        error_frame.port = port
        return self._deliver(error_frame, end, error_frame.data, include_sender=True)

    def _deliver(self, frame: Frame, timestamp: float, data: bytes, *, include_sender: bool) -> int:
        sender = frame.port
        delivered = 0
        for port in self.ports:
            if port is sender:
                if include_sender or port.receive_own_messages:
                    delivered += port.deliver(frame, timestamp, data, not include_sender)
            else:
                delivered += port.deliver(frame, timestamp, data, False)
        return delivered

    def _deliver_own(self, frame: Frame, timestamp: float) -> int:
        port = frame.port
        if port.receive_own_messages and port.attached:
            return port.deliver(frame, timestamp, frame.data, True)
        return 0

    def _deliver_others(self, frame: Frame, timestamp: float, data: bytes) -> int:
        sender = frame.port
        return sum(port.deliver(frame, timestamp, data, False) for port in self.ports if port is not sender)

    def _count(self, frame: Frame, start: float, end: float) -> None:
        latency = start - frame.submit_time
        entry = self._per_id.get(frame.filter_key)
        if entry is None:
            self._per_id[frame.filter_key] = [1, frame.dlc if not frame.is_remote_frame else 0, end, None, None, latency, latency]
            return
        interval = end - entry[2]
        entry[0] += 1
        if not frame.is_remote_frame:
            entry[1] += frame.dlc
        entry[2] = end
        if entry[3] is None or interval < entry[3]:
            entry[3] = interval
        if entry[4] is None or interval > entry[4]:
            entry[4] = interval
        if latency > entry[5]:
            entry[5] = latency
        entry[6] += latency

    # -- observing -----------------------------------------------------------------------

    def add_monitor(self, monitor: Callable[[TransmissionRecord], None]) -> None:
        """Call `monitor(record)` at the end of every transmission (costs nothing when none)."""
        self._monitors.append(monitor)

    def remove_monitor(self, monitor: Callable[[TransmissionRecord], None]) -> None:
        self._monitors.remove(monitor)

    def _busy_between(self, since: float, until: float) -> float:
        busy = 0.0
        for start, end in self._recent:
            if end > since and start < until:
                busy += min(end, until) - max(start, since)
        if self._current is not None and self._current_start < until:
            busy += min(self._current_end, until) - max(self._current_start, since)
        return busy

    def load(self, window: float | None = None) -> float:
        """Fraction of time the bus was busy: since start (window None), or over the last
        `window` seconds (at most the medium's load_window, which bounds what is kept)."""
        now = self.now
        elapsed = now - self.start_time
        if elapsed <= 0:
            return 0.0
        if window is None:
            in_flight = 0.0
            if self._current is not None and self._current_start < now:
                in_flight = min(self._current_end, now) - self._current_start
            return (self.busy_time + in_flight) / elapsed
        if not 0 < window <= self.load_window:
            raise ValueError(f"window must be in (0, {self.load_window}] s (the medium's load_window), got {window!r}")
        span = min(window, elapsed)
        return self._busy_between(now - span, now) / span

    def statistics(self) -> BusStatistics:
        per_id = []
        for key in sorted(self._per_id):
            count, nbytes, _, min_iv, max_iv, max_lat, sum_lat = self._per_id[key]
            per_id.append(
                IdStatistics(key & CAN_EFF_MASK, bool(key & _EXTENDED_KEY), count, nbytes, min_iv, max_iv, max_lat, sum_lat / count)
            )
        return BusStatistics(
            channel=self.channel,
            now=self.now,
            bitrate=self.bitrate,
            data_bitrate=self.data_bitrate,
            load=self.load(),
            window_load=self.load(self.load_window),
            window=self.load_window,
            frames=self.frames,
            error_frames=self.error_frames,
            busy_time=self.busy_time,
            faults=dict(self.faults.counts) if self.faults is not None else {},
            per_id=tuple(per_id),
            ports=tuple(port.statistics() for port in self.ports),
        )
