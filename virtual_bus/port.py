"""A node's attachment to a bus: its transmit FIFO, receive queue and filters."""

from __future__ import annotations

from collections import deque
from typing import Protocol

from can import Message

from heavylift.virtual_bus.can_controller import AUTO, Controller
from heavylift.virtual_bus.frame import EXTENDED_KEY, Frame
from heavylift.virtual_bus.socketcan_frame import CAN_EFF_MASK, CAN_SFF_MASK
from heavylift.virtual_bus.statistics import PortStatistics

DEFAULT_RX_LIMIT = 65_536  # frames a port's receive queue holds before it counts drops
DEFAULT_TX_LIMIT = 1_024  # frames a port's transmit FIFO holds before send fails

_new_message = Message.__new__  # Port.deliver fills the slots directly: a third of Message(...)'s cost


class Bus(Protocol):
    """What a port needs of its medium (medium.Medium)."""

    channel: str

    def submit(self, port: Port, msg: Message, t: float) -> None: ...

    def detach(self, port: Port) -> None: ...


class Port:
    """One node's attachment: a transmit FIFO and a receive queue of Messages.

    Subclasses may override `deliver` (the bus server packs frames for its socket
    there instead of making Messages).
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
        self.rx: deque[Message] = deque()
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
        # a fresh Message per receiver: nodes never share mutable data
        msg = _new_message(Message)
        msg.timestamp = timestamp
        msg.arbitration_id = frame.arbitration_id
        msg.is_extended_id = frame.is_extended_id
        msg.is_remote_frame = frame.is_remote_frame
        msg.is_error_frame = frame.is_error_frame
        msg.channel = self.channel
        msg.dlc = frame.dlc
        msg.data = bytearray(data)
        msg.is_fd = frame.is_fd
        msg.is_rx = not own
        msg.bitrate_switch = frame.bitrate_switch
        msg.error_state_indicator = frame.error_state_indicator
        rx.append(msg)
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
