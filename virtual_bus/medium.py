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

The fault path (`fault_injection.FaultInjector`) is consulted once per transmission
start; a failed transmission (error frame, then the frame is retried) is handed
to the medium's `ErrorConfinement` (confinement.py), which counts it (TEC, REC,
error-passive, bus-off) and is told of every success while some counter is not
zero. Window faults (stuck bus, unplugged node, babbler) are `WindowFaults`
(window_faults.py).

Timeline: things that happen at a time rather than per frame (a window opens or
closes, a stuck-bus error period, an unplugged node's next attempt, the end of
an error-passive node's suspend-transmission, a bus-off recovery) are events on
the medium's `_timeline`, a heap of (time, seq, kind, payload, owner) that the
confinement and the window faults fill through `schedule`; each is handed back to
its owner's `on_event`. While it is non-empty the medium plays the bus with
`_play_timed`, which interleaves them with frames; once empty the fast loop
takes over again. Ordering at equal times: frames ending at T, then timeline
events at T (in the order they were scheduled), then frames starting at T.

Costs: with no failing fault rule and every counter at zero, the only additions
to the frame path are one attribute test per frame (`_counting`) and three per
`run_until` (`_timeline`, `_babblers`, `faults.can_fail`). The timed loop is used
only while an event is pending or a rule that fails transmissions (error,
biterror) is installed.

Frames come in as python-can Messages (`submit`) or as raw fields (`submit_raw`:
arbitration ID, data, heavylift.dbc.frame_flags bits); either way a frame's shape
is validated once and later frames of it copy the validated prototype.
"""

from __future__ import annotations

import heapq
import math
from array import array
from collections.abc import Callable
from typing import NamedTuple

from can import Message

from heavylift.dbc.frame_flags import FLAG_BRS, FLAG_ERROR, FLAG_ESI, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE, message_flags
from heavylift.dbc.frame_time import FD_LENGTHS, error_frame_bits, frame_seconds
from heavylift.virtual_bus.confinement import ErrorConfinement
from heavylift.virtual_bus.fault_injection import CORRUPT, DELAY, DROP, FAILING_KINDS, FaultInjector
from heavylift.virtual_bus.frame import (
    EXTENDED_KEY,
    TEMPLATE_IS_REMOTE,
    Frame,
    error_frame,
    frame_from_template,
    priority_of,
    template_of,
)
from heavylift.virtual_bus.port import DEFAULT_RX_LIMIT, DEFAULT_TX_LIMIT, Port, SilentPort
from heavylift.virtual_bus.socketcan_frame import (
    CAN_EFF_FLAG,
    CAN_EFF_MASK,
    CAN_ERR_BUSERROR,
    CAN_ERR_MASK,
    CAN_ERR_PROT,
    CAN_RTR_FLAG,
    CAN_SFF_MASK,
    CANFD_BRS,
    CANFD_ESI,
    CANFD_FDF,
    FrameFormatError,
)
from heavylift.virtual_bus.statistics import BusStatistics, IdStatistics
from heavylift.virtual_bus.window_faults import WindowFaults

# re-exported: the medium is where callers look for a bus's building blocks (the Frame and
# Port classes come from frame and port: a compiled module does not re-export the types it cimports)
__all__ = [
    "DEFAULT_BITRATE", "DEFAULT_DATA_BITRATE", "DEFAULT_RX_LIMIT", "DEFAULT_TX_LIMIT", "TEMPLATE_IS_REMOTE",
    "Medium", "TransmissionRecord", "TransmitQueueFull", "frame_from_template",
]

DEFAULT_BITRATE = 1_000_000
DEFAULT_DATA_BITRATE = 5_000_000
_FD_LENGTH_SET = frozenset(FD_LENGTHS)
_TEMPLATE_LIMIT = 16_384  # distinct frame shapes (ID x flags x length) or IDs remembered
_INJECTED_ERROR_DATA = bytes(8)
_KNOWN_FLAGS = FLAG_EXTENDED | FLAG_FD | FLAG_BRS | FLAG_ESI | FLAG_ERROR | FLAG_REMOTE


class TransmitQueueFull(Exception):
    """The port's transmit FIFO is full (SocketCAN's ENOBUFS)."""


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
    fault: str | None  # None, or the fault_injection.* kind that struck


class IdCounter:
    """The per-ID statistics of one filter key, updated per frame (statistics() reads them)."""

    def __init__(self, nbytes: int, end: float, latency: float):
        self.count = 1
        self.nbytes = nbytes
        self.last_end = end
        self.min_interval = math.inf  # inf/-inf: no interval yet (one frame)
        self.max_interval = -math.inf
        self.max_latency = latency
        self.sum_latency = latency

    def add(self, nbytes: int, end: float, latency: float) -> None:
        interval = end - self.last_end
        self.count += 1
        self.nbytes += nbytes
        self.last_end = end
        if interval < self.min_interval:
            self.min_interval = interval
        if interval > self.max_interval:
            self.max_interval = interval
        if latency > self.max_latency:
            self.max_latency = latency
        self.sum_latency += latency


class Spans:
    """(start, end) of the transmissions inside the load window, oldest first: a ring of
    two float arrays that grows when full."""

    def __init__(self, capacity: int = 256):
        self._start = array("d", bytes(8 * capacity))
        self._end = array("d", bytes(8 * capacity))
        self._first = 0
        self._count = 0

    def __len__(self) -> int:
        return self._count

    def append(self, start: float, end: float) -> None:
        capacity = len(self._start)
        if self._count == capacity:
            self._grow()
            capacity = len(self._start)
        i = self._first + self._count
        if i >= capacity:
            i -= capacity
        self._start[i] = start
        self._end[i] = end
        self._count += 1

    def drop_ended_before(self, horizon: float) -> None:
        """Forget the oldest spans while they end before `horizon`."""
        capacity = len(self._start)
        while self._count and self._end[self._first] < horizon:
            self._first += 1
            if self._first == capacity:
                self._first = 0
            self._count -= 1

    def busy_between(self, since: float, until: float) -> float:
        """Busy time inside [since, until], summed oldest first."""
        busy = 0.0
        capacity = len(self._start)
        i = self._first
        for _ in range(self._count):
            start, end = self._start[i], self._end[i]
            if end > since and start < until:
                busy += min(end, until) - max(start, since)
            i += 1
            if i == capacity:
                i = 0
        return busy

    def _grow(self) -> None:
        capacity = len(self._start)
        starts, ends = array("d", bytes(16 * capacity)), array("d", bytes(16 * capacity))
        i = self._first
        for k in range(self._count):
            starts[k], ends[k] = self._start[i], self._end[i]
            i += 1
            if i == capacity:
                i = 0
        self._start, self._end, self._first = starts, ends, 0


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
        self._faults = None
        self.start_time = float(start_time)
        self.now = self.start_time
        self.load_window = load_window
        self.ports: list[Port] = []
        self._durations: dict[int, float] = {}
        self._shapes: dict[int, Frame] = {}  # arbitration ID -> its last validated frame: submit copies it
        self._templates: dict[tuple, tuple] = {}  # the bus server's validated wire shapes (template, remember_shape)
        self._error_frame_seconds = error_frame_bits().seconds(self.bitrate, self.bitrate)
        # the frame on the wire, if any
        self._current: Frame | None = None
        self._current_start = 0.0
        self._current_end = 0.0
        self._current_fault = None
        self._bus_free_at = self.start_time
        self._delayed: list[tuple[float, int, Frame, bytes]] = []  # heap of delayed deliveries
        self._delayed_seq = 0
        self._last_delayed_delivery = self.start_time
        self._monitors: list[Callable[[TransmissionRecord], None]] = []
        # statistics, in the cheapest shape to update per frame
        self.frames = 0
        self.error_frames = 0
        self.tx_discarded = 0  # frames still queued when their port was detached
        self.busy_time = 0.0
        self._recent = Spans()  # (start, end) inside the load window
        self._per_id: dict[int, IdCounter] = {}  # filter_key -> its counters
        self._contenders: list[Port] = []  # ports whose FIFO heads arbitrate (not unplugged, not suspended)
        self._timeline: list[tuple] = []  # heap: (time, seq, kind, payload, owner); see the module docstring
        self._timeline_seq = 0
        self.confinement = ErrorConfinement(self, bitrate=self.bitrate, error_frame_seconds=self._error_frame_seconds)
        self._counting = self.confinement.counting  # never rebound: the per-frame test reads it directly
        self._windows = WindowFaults(self, self.confinement, bitrate=self.bitrate,
                                     error_frame_seconds=self._error_frame_seconds)
        self._babblers = self._windows.babblers  # never rebound: the per-run test reads it directly
        self.faults = faults  # binds window faults (see the faults property)

    @property
    def faults(self) -> FaultInjector | None:
        """The fault injector. Assigning one (also mid-run) binds its window rules to this
        bus from `now` on; replacing it ends the old one's open windows at `now`."""
        return self._faults

    @faults.setter
    def faults(self, injector: FaultInjector | None) -> None:
        old = self._faults
        if old is injector:
            return
        if old is not None:
            self._windows.unbind(old, self.now)
        self._faults = injector
        if injector is not None:
            self._windows.bind(injector, self.now)

    # -- ports -------------------------------------------------------------------------

    def attach(self, node: str, **options) -> Port:
        """A new port for `node`; options as for `Port`."""
        return self.attach_port(Port(self, node, **options))

    def attach_port(self, port: Port) -> Port:
        self.ports.append(port)
        self._contenders.append(port)
        return port

    def detach(self, port: Port) -> int:
        """Remove a port; its unsent frames are discarded (as closing a socket does), counted in
        `tx_discarded` and returned: a loss at shutdown is never silent (the bus server drains a
        leaving client's queue before it detaches it)."""
        if port in self.ports:
            self.ports.remove(port)
        if port in self._contenders:
            self._contenders.remove(port)
        discarded = len(port.tx)
        self.tx_discarded += discarded
        port.tx.clear()
        port.attached = False
        port.refresh_confinement()
        self.confinement.port_detached(port)
        self._windows.port_detached(port)
        return discarded

    def port_named(self, node: str) -> Port:
        for port in self.ports:
            if port.node == node:
                return port
        raise ValueError(f"no node {node!r} on bus {self.channel!r}; nodes: {', '.join(p.node for p in self.ports) or '(none)'}")

    def refresh_contention(self, port: Port) -> None:
        """Let `port`'s FIFO head arbitrate, or not, after it was (un)plugged or (un)suspended."""
        should = port.attached and not port.unplugged and port not in self.confinement.suspended
        present = port in self._contenders
        if should and not present:
            self._contenders.append(port)
        elif present and not should:
            self._contenders.remove(port)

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
            return error_frame(arbitration_id, data, self._error_frame_seconds, submit_time)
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
            priority_of(arbitration_id, extended, remote),
            arbitration_id | (EXTENDED_KEY if extended else 0),
            can_id, flags, arbitration_id, extended, remote, False, fd, brs, esi, data,
            length, self._duration(length, fd, brs, extended, remote), submit_time,
        )

    def submit(self, port: Port, msg: Message, t: float) -> None:
        """Queue `msg` (snapshotted now) in `port`'s transmit FIFO, submitted at time `t`."""
        self.submit_frame(port, self._snapshot(msg.arbitration_id, bytes(msg.data), message_flags(msg), msg.dlc, t))

    def submit_raw(self, port: Port, arbitration_id: int, data, flags: int, t: float) -> None:
        """Queue a raw frame (heavylift.dbc.frame_flags `flags`; a remote frame requests 0 bytes)."""
        self.submit_frame(port, self._snapshot(arbitration_id, bytes(data), flags, 0, t))

    def _snapshot(self, arbitration_id: int, data: bytes, flags: int, dlc: int, t: float) -> Frame:
        # the last validated shape of this ID, if the frame has it (an ID sent in several shapes is
        # validated again at each change: correct, only slower)
        length = len(data)
        remote = flags & FLAG_REMOTE
        prototype = self._shapes.get(arbitration_id)
        if (prototype is not None and prototype.flags == flags and prototype.dlc == (dlc if remote else length)
                and not (remote and length)):
            return prototype.with_data(data, t)
        if flags & ~_KNOWN_FLAGS:
            raise FrameFormatError("flags", f"unknown flag bits 0x{flags & ~_KNOWN_FLAGS:X} (see heavylift.dbc.frame_flags)")
        frame = self.make_frame(arbitration_id, bool(flags & FLAG_EXTENDED), bool(remote), bool(flags & FLAG_ERROR),
                                bool(flags & FLAG_FD), bool(flags & FLAG_BRS), bool(flags & FLAG_ESI), data, dlc, t)
        if prototype is not None or len(self._shapes) < _TEMPLATE_LIMIT:
            self._shapes[arbitration_id] = frame.with_data(data, t)
        return frame

    def remember_shape(self, shape: tuple, frame: Frame) -> None:
        """Cache the fields `frame`'s shape determines, for frame_from_template."""
        if len(self._templates) < _TEMPLATE_LIMIT:
            self._templates[shape] = template_of(frame)

    def template(self, shape: tuple) -> tuple | None:
        """The cached template of a shape (any hashable key the caller uses consistently)."""
        return self._templates.get(shape)

    def submit_frame(self, port: Port, frame: Frame) -> None:
        if frame.submit_time < self.now:
            raise ValueError(
                f"bus {self.channel!r} is already at t={self.now!r} s; cannot submit a frame at t={frame.submit_time!r} s"
            )
        if not port.accepting:
            if not port.attached:
                raise ValueError(f"port {port.node!r} is detached from bus {self.channel!r}")
            if not self.confinement.admit(port, frame):
                return  # a bus-off sub-controller's frame: discarded and counted
        tx = port.tx
        if len(tx) >= port.tx_limit:
            raise TransmitQueueFull(
                f"transmit queue of {port.node!r} on bus {self.channel!r} is full ({port.tx_limit} frames); "
                "the bus is overloaded or the node sends faster than it can carry"
            )
        last = tx[len(tx) - 1] if tx else None  # (no negative index: compiled without wraparound)
        if last is not None and last.submit_time > frame.submit_time:
            raise ValueError(f"submit times on port {port.node!r} must not decrease ({last.submit_time!r} > {frame.submit_time!r})")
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

    # -- the wire and the timeline, for the confinement and the window faults -------------

    def wire(self) -> tuple[Frame | None, float]:
        """The frame on the wire (None: the wire is idle) and when it ends."""
        return self._current, self._current_end

    @property
    def bus_free_at(self) -> float:
        """When the last frame on the wire ended (or the stuck bus was released)."""
        return self._bus_free_at

    def abort_transmission(self, t: float) -> None:
        """The frame on the wire since before `t` cannot finish (the bus is stuck): it goes
        back to the head of its FIFO and is retried later."""
        frame = self._current
        if frame is not None and self._current_start < t:
            self._current = None
            self.busy_time += t - self._current_start
            self._bus_free_at = t
            frame.port.tx.appendleft(frame)

    def release_wire(self, t: float) -> None:
        """Nothing may start on the wire before `t` (the end of a stuck-dominant window)."""
        self._bus_free_at = max(self._bus_free_at, t)

    def schedule(self, time: float, owner, kind: str, payload) -> None:
        """`owner.on_event(kind, payload, time)` when the bus reaches `time`."""
        self._timeline_seq += 1
        heapq.heappush(self._timeline, (time, self._timeline_seq, kind, payload, owner))

    def unschedule(self, drop: Callable[[str, object], bool]) -> None:
        """Remove the pending events for which `drop(kind, payload)` is true."""
        kept = [event for event in self._timeline if not drop(event[2], event[3])]
        heapq.heapify(kept)
        self._timeline[:] = kept

    # -- playing the bus forward ---------------------------------------------------------

    def _arbitrate(self) -> Frame | None:
        """The head frame that wins the next idle bus, given what is queued now."""
        free_at = self._bus_free_at
        best = None
        best_priority = 0
        earliest = math.inf  # earliest submit among heads, if none is ready when the bus frees
        early_best = None
        early_priority = 0
        for port in self._contenders:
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
        elif self._timeline and self._windows.stuck is not None:  # an open stuck window has its end scheduled
            t = None  # nothing starts on a stuck-dominant bus
        else:
            winner = self._arbitrate()
            t = None if winner is None else max(self._bus_free_at, winner.submit_time) + winner.duration
        if self._timeline:
            self._windows.poll(self.now)
            if self._timeline:
                first = self._timeline[0][0]
                if first != math.inf and (t is None or first < t):
                    t = first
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
        delivered = self._play(t)
        self.now = t
        return delivered

    def run_until_idle(self) -> int:
        """Play the bus until everything queued has been delivered; the clock stops at
        the last delivery (the bus server's sim clock: idle time takes no time).
        An endless babble fault never lets the bus go idle: it raises ValueError."""
        if self._windows.endless():
            raise ValueError(f"bus {self.channel!r} has an endless babble fault: it never goes idle; give the rule an end=")
        delivered = self._play(math.inf)
        self.now = max(self.now, self._bus_free_at, self._last_delayed_delivery)
        return delivered

    def _play(self, t: float) -> int:
        faults = self._faults
        if self._timeline or self._babblers or (faults is not None and faults.can_fail):
            # window faults, suspension, recovery, or failures that may start them: the timed loop
            return self._play_timed(t)
        return self._play_fast(t)

    def _play_timed(self, t: float) -> int:
        """The loop with timeline events, window faults and transmissions that may fail."""
        delivered = 0
        idle_run = t == math.inf  # run_until_idle: stop where only perpetual timeline activity remains
        windows, confinement = self._windows, self.confinement
        windows.poll(self.now)
        while True:
            timeline = self._timeline
            if windows.babblers:
                windows.prune_babblers(self._bus_free_at)
            if not timeline and windows.stuck is None and not windows.babblers and (self._faults is None or not self._faults.can_fail):
                return delivered + self._play_fast(t)  # back to the fast loop
            te = timeline[0][0] if timeline else math.inf
            delayed = self._delayed
            current = self._current
            if delayed and delayed[0][0] <= t and delayed[0][0] <= te and (current is None or delayed[0][0] <= self._current_end):
                due, _, frame, data = heapq.heappop(delayed)
                self._last_delayed_delivery = due
                delivered += self._deliver_others(frame, due, data)
                continue
            if current is not None:
                if self._current_end <= t and self._current_end <= te:
                    delivered += self._finish()
                    continue
                if te <= t and te < self._current_end:
                    delivered += self._handle_event(heapq.heappop(timeline))
                    continue
                break
            if windows.stuck is None:
                winner = self._arbitrate()
                if winner is not None and idle_run and isinstance(winner.port, SilentPort) and not self._others_pending(winner.port):
                    winner = None  # run_until_idle (the sim-clock server): a babbler alone does not keep the bus running
                if winner is not None:
                    start = max(self._bus_free_at, winner.submit_time)
                    if start <= t and start < te:
                        self._start(winner, start)
                        if confinement.recovering:
                            confinement.frame_on_bus(start, self._current_end)
                        continue
            if te <= t and te != math.inf:
                if idle_run and windows.only_retries_left(timeline) and not self._bus_pending():
                    break  # only an unplugged node's endless retries are left
                delivered += self._handle_event(heapq.heappop(timeline))
                continue
            break
        return delivered

    def _others_pending(self, babbler: Port) -> bool:
        return any(p.tx for p in self._contenders if p is not babbler) or bool(self._delayed)

    def _bus_pending(self) -> bool:
        return (any(p.tx for p in self.ports if not p.unplugged and not isinstance(p, SilentPort))
                or bool(self._delayed) or self._current is not None)

    @staticmethod
    def _handle_event(event: tuple) -> int:
        time, _, kind, payload, owner = event
        return owner.on_event(kind, payload, time)

    def _play_fast(self, t: float) -> int:
        """The loop without timeline events: nothing in it can fail a transmission."""
        delivered = 0
        while True:
            if self._delayed and self._delayed[0][0] <= t and (self._current is None or self._delayed[0][0] <= self._current_end):
                due, _, frame, data = heapq.heappop(self._delayed)
                self._last_delayed_delivery = due
                delivered += self._deliver_others(frame, due, data)  # the sender had its echo at end of frame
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
            if self._current_end <= t and not self._delayed:
                delivered += self._finish()  # the usual case, without another turn of the loop
        return delivered

    def _start(self, frame: Frame, start: float) -> None:
        sender = frame.port
        sender.tx.popleft()
        fault = None
        faults = self._faults
        if faults is not None and not frame.is_error_frame:
            fault = faults.decide(frame.arbitration_id, sender.node, start)
        self._current = frame
        self._current_start = start
        self._current_fault = fault
        if fault is not None and fault.kind in FAILING_KINDS:
            self._current_end = start + frame.duration + self._error_frame_seconds
        else:
            self._current_end = start + frame.duration

    def _finish(self) -> int:
        frame = self._current
        sender = frame.port
        start, end, fault = self._current_start, self._current_end, self._current_fault
        self._current = None
        self._bus_free_at = end
        self.busy_time += end - start
        self._recent.append(start, end)
        self._recent.drop_ended_before(end - self.load_window)
        if self._monitors:
            record = TransmissionRecord(
                self.channel, sender.node, frame.arbitration_id, frame.is_extended_id, frame.is_error_frame,
                frame.dlc, frame.submit_time, start, end, None if fault is None else fault.kind,
            )
            for monitor in self._monitors:
                monitor(record)
        if frame.is_error_frame:
            self.error_frames += 1
            sender.tx_frames += 1
            return self._deliver(frame, end, frame.data, True)
        if fault is not None and fault.kind in FAILING_KINDS:
            self.error_frames += 1
            return self.confinement.transmission_failed(frame, end, fault.kind)
        self.frames += 1
        sender.tx_frames += 1
        self._count(frame, start, end)
        if self._counting:  # some error counter is not zero: TEC/REC -1 per success
            self.confinement.transmission_succeeded(frame, end)
        if fault is None:
            # the common case, inlined: every other port, and the sender if it asked
            delivered = 0
            data = frame.data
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
            return delivered + self._deliver_others(frame, end, self._faults.corrupt(frame.data, fault.bits))
        raise AssertionError(f"unhandled fault kind {kind!r}")

    def _deliver(self, frame: Frame, timestamp: float, data: bytes, include_sender: bool) -> int:
        sender = frame.port
        delivered = 0
        for port in self.ports:
            if port.offline and port is not sender:
                continue  # a bus-off or unplugged node sees nothing of the bus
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
        delivered = 0
        for port in self.ports:
            if port is not sender:
                delivered += port.deliver(frame, timestamp, data, False)
        return delivered

    def _count(self, frame: Frame, start: float, end: float) -> None:
        latency = start - frame.submit_time
        nbytes = 0 if frame.is_remote_frame else frame.dlc
        counter = self._per_id.get(frame.filter_key)
        if counter is None:
            self._per_id[frame.filter_key] = IdCounter(nbytes, end, latency)
        else:
            counter.add(nbytes, end, latency)

    # -- observing -----------------------------------------------------------------------

    def add_monitor(self, monitor: Callable[[TransmissionRecord], None]) -> None:
        """Call `monitor(record)` at the end of every transmission (costs nothing when none)."""
        self._monitors.append(monitor)

    def remove_monitor(self, monitor: Callable[[TransmissionRecord], None]) -> None:
        self._monitors.remove(monitor)

    def _busy_between(self, since: float, until: float) -> float:
        busy = self._recent.busy_between(since, until)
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
            c = self._per_id[key]
            intervals = c.count > 1
            per_id.append(IdStatistics(
                key & CAN_EFF_MASK, bool(key & EXTENDED_KEY), c.count, c.nbytes, c.min_interval if intervals else None,
                c.max_interval if intervals else None, c.max_latency, c.sum_latency / c.count,
            ))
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
            tx_discarded=self.tx_discarded,
            faults=dict(self._faults.counts) if self._faults is not None else {},
            per_id=tuple(per_id),
            ports=tuple(port.statistics() for port in self.ports),
        )
