"""A node's attachment to a bus: its transmit FIFO, receive queue and filters."""

from __future__ import annotations

from collections import deque
from typing import Protocol

from can import Message

from heavylift.dbc.frame_flags import message_of
from heavylift.virtual_bus.can_controller import AUTO, Controller
from heavylift.virtual_bus.frame import EXTENDED_KEY, Frame
from heavylift.virtual_bus.socketcan_frame import CAN_EFF_MASK, CAN_SFF_MASK
from heavylift.virtual_bus.statistics import PortStatistics

DEFAULT_RX_LIMIT = 65_536  # frames a port's receive queue holds before it counts drops
DEFAULT_TX_LIMIT = 1_024  # frames a port's transmit FIFO holds before send fails
_COMPACT_AT = 1_024  # entries already read that a receive queue keeps before it drops them


class ReceiveQueue:
    """A port's received frames, oldest first, as raw frames.

    Each entry is `(timestamp, arbitration_id, flags, data)` (heavylift.dbc.frame_flags),
    with `(dlc, own)` appended where they are not implied: a remote frame's requested
    length, a sender's own frame (python-can's is_rx=False). Raw readers take the
    4-tuples (`pop_raw`), python-can readers Messages (`popleft`, iteration): a
    Message is made only for a reader that asks for one.
    """

    def __init__(self, channel):
        self.channel = channel
        self._entries: list[tuple] = []
        self._head = 0  # entries before it were read (a list read from the front, compacted now and then)

    def __len__(self) -> int:
        return len(self._entries) - self._head

    def __bool__(self) -> bool:
        return len(self._entries) > self._head

    def __iter__(self):
        """Messages of the frames waiting, oldest first (reads nothing)."""
        return iter([self._message(entry) for entry in self._entries[self._head:]])

    def push(self, entry: tuple) -> None:
        self._entries.append(entry)

    def clear(self) -> None:
        self._entries.clear()
        self._head = 0

    def pop_raw(self):
        """The oldest frame as `(timestamp, arbitration_id, flags, data)`, or None."""
        entries = self._entries
        head = self._head
        if head == len(entries):
            return None
        entry = entries[head]
        self._advance(head)
        return entry if len(entry) == 4 else entry[:4]

    def popleft(self) -> Message:
        """The oldest frame as a fresh python-can Message; IndexError when empty (as deque's)."""
        entries = self._entries
        head = self._head
        if head == len(entries):
            raise IndexError("pop from an empty receive queue")
        entry = entries[head]
        self._advance(head)
        return self._message(entry)

    def _advance(self, head: int) -> None:
        head += 1
        entries = self._entries
        if head == len(entries):
            entries.clear()
            head = 0
        elif head >= _COMPACT_AT and 2 * head >= len(entries):
            del entries[:head]
            head = 0
        self._head = head

    def _message(self, entry: tuple) -> Message:
        if len(entry) == 4:
            return message_of(entry[0], entry[1], entry[2], entry[3], channel=self.channel)
        return message_of(entry[0], entry[1], entry[2], entry[3], dlc=entry[4], channel=self.channel,
                          is_rx=not entry[5])


class Bus(Protocol):
    """What a port needs of its medium (medium.Medium)."""

    channel: str

    def submit(self, port: Port, msg: Message, t: float) -> None: ...

    def detach(self, port: Port) -> None: ...


class Port:
    """One node's attachment: a transmit FIFO of Frames and a `ReceiveQueue`.

    Subclasses may override `deliver` (the bus server packs frames for its socket
    there instead of queueing them).
    """

    def __init__(
        self,
        medium: Bus,
        node: str,
        *,
        receive_own_messages: bool = False,
        receive_error_frames: bool = True,
        fd: bool = True,
        rx_limit: int = DEFAULT_RX_LIMIT,
        tx_limit: int = DEFAULT_TX_LIMIT,
        recovery: str = AUTO,
        bus_error_reporting: bool = True,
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
        self.rx = ReceiveQueue(self.channel)
        self.tx_frames = 0
        self.rx_frames = 0
        self.rx_dropped = 0
        self.tx_errors = 0
        self.attached = True
        # error confinement (confinement.py): this port's CAN controller, and any
        # sub-controllers owning some of its transmit IDs (ErrorConfinement.add_controller)
        self.controller = Controller(node, self, recovery=recovery)
        self.controllers: tuple[Controller, ...] = (self.controller,)
        self.owners: dict[int, Controller] = {}  # filter key -> sub-controller transmitting it
        self.bus_error_reporting = bus_error_reporting  # deliver CAN_ERR_BUSERROR frames (SocketCAN berr-reporting)
        self.offline = False  # bus-off or unplugged: receives no frames from the bus
        self.unplugged = False
        self.accepting = True  # submit_frame's one check: False when detached or a controller is bus-off
        self._rx_blocked: frozenset[int] = frozenset()  # keys of bus-off sub-controllers' receptions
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
                        exact.add((can_id & width) | (EXTENDED_KEY if extended else 0))
                else:
                    masked.append((can_id, mask, bool(extended)))
        self._exact_keys, self._masked = frozenset(exact), tuple(masked)
        self._update_fast_path()

    def _update_fast_path(self) -> None:
        # most ports take every frame: one flag test instead of the full check
        self._accepts_everything = (
            self._exact_keys is None and self.fd and self.receive_error_frames and not self.offline and not self._rx_blocked
        )

    def refresh_confinement(self) -> None:
        """Recompute the flags the hot paths read, after an error-state change, an
        unplugging or a detach."""
        self.offline = self.unplugged or self.controller.bus_off
        blocked = set()
        for controller in self.controllers[1:]:
            if controller.bus_off:
                blocked |= controller.rx_keys
        self._rx_blocked = frozenset(blocked)
        self.accepting = self.attached and not any(c.bus_off for c in self.controllers)
        self._update_fast_path()

    def accepts(self, frame: Frame) -> bool:
        if frame.is_error_frame:
            return self.receive_error_frames  # SocketCAN: the error filter, not the ID filters
        if self.offline or frame.filter_key in self._rx_blocked:
            return False  # bus-off or unplugged: nothing reaches this controller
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
        # received frames are immutable tuples: receivers never share mutable data
        if own or frame.dlc != len(data):
            rx.push((timestamp, frame.arbitration_id, frame.flags, data, frame.dlc, own))
        else:
            rx.push((timestamp, frame.arbitration_id, frame.flags, data))
        self.rx_frames += 1
        return 1

    def submit(self, msg: Message, t: float) -> None:
        self.medium.submit(self, msg, t)

    def detach(self) -> int:
        return self.medium.detach(self)

    def owner(self, frame: Frame) -> Controller:
        """The controller that transmits `frame` (a sub-controller's ID, or the port's own)."""
        owners = self.owners
        return owners.get(frame.filter_key, self.controller) if owners else self.controller

    def statistics(self) -> PortStatistics:
        c = self.controller
        return PortStatistics(
            self.node, self.tx_frames, self.rx_frames, len(self.tx), len(self.rx), self.rx_dropped, self.tx_errors,
            c.tec, c.rec, c.state.value, c.bus_off_count,
        )


class SilentPort(Port):
    """A port that receives nothing: a babbling node (window_faults.py) that only sends.
    Error confinement leaves it out of the receivers' counting."""

    def deliver(self, frame: Frame, timestamp: float, data: bytes, own: bool) -> int:
        return 0
