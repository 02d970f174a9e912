"""CAN fault confinement (ISO 11898-1 clause 12 / "fault confinement"): error counters,
error states, bus-off and its recovery, and the SocketCAN error frames that report them.

Every port of a medium has one `Controller` (its CAN controller): a transmit error
counter (TEC), a receive error counter (REC) and a state. A port may also host
extra controllers (`Medium.add_controller`): the plant process puts every drive
of a bus on one port, and a sub-controller owning some transmit IDs lets one
drive go bus-off while the others carry on.

Rules (the numbers of ISO 11898-1; what is simplified is said so):

- transmitter detects an error (bit error, or any error while it transmits):
  TEC += 8; every other on-line controller is then a receiver that saw the error
  flag: REC += 1. (The standard's "+8 for a receiver that sees a dominant bit
  right after its own error flag" is applied only on a stuck-dominant bus, where
  it is what happens; a single error counts +1 for receivers.)
- ACK error (nobody acknowledged: the node is unplugged): TEC += 8, except that an
  error-passive transmitter with an ACK error does not increase TEC (the
  standard's exception): an unplugged node stays error-passive, never bus-off.
- successful transmission: TEC -= 1 (not below 0); successful reception:
  REC -= 1 (not below 0), and a REC above 127 is set to 127 (the standard
  allows 119..127).
- REC is held at 255 (SocketCAN reports it in a byte); TEC above 255 is bus-off.
- error-warning at 96 (SocketCAN's CAN_ERROR_WARNING_THRESHOLD; reported, no
  effect on the bus), error-passive when TEC > 127 or REC > 127, back to
  error-active when both are <= 127, bus-off when TEC > 255.
- error-passive: passive error flags, and after its own failed transmission the
  node waits 8 more bit times ("suspend transmission") before it contends again.
- bus-off: the controller neither sends, receives nor acknowledges; its transmit
  queue is discarded and `send` fails (SocketCAN: ENETDOWN). Recovery: 128
  occurrences of 11 consecutive recessive bits. On an idle bus that is exactly
  128 * 11 bit times; each frame on the bus ends with 11 recessive bits (ACK
  delimiter, EOF, intermission) and so counts one occurrence, and an idle gap
  counts one per 11 bit times. Automatic (`recovery="auto"`, the ISO default,
  like SocketCAN's restart-ms) or commanded (`recovery="manual"`: stays bus-off
  until `restart()`, which starts the same 128 x 11 sequence; `restart(immediate=True)`
  is a forced controller reset, like `ip link set canX type can restart`).

Error frames to listeners (python-can `Message(is_error_frame=True)`, SocketCAN
layout, so the same code reads them from a real socketcan bus): `arbitration_id`
holds the CAN_ERR_* class bits, data[1] the controller state (CAN_ERR_CRTL_*),
data[2]/data[3] the protocol error type and location, data[6]/data[7] this
node's TEC and REC (with CAN_ERR_CNT set). See `describe_error_frame`.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable
from typing import NamedTuple

from can import BusState

from heavylift.virtual_bus.socketcan_frame import (
    CAN_ERR_ACK,
    CAN_ERR_BUSERROR,
    CAN_ERR_BUSOFF,
    CAN_ERR_CRTL,
    CAN_ERR_PROT,
    CAN_ERR_RESTARTED,
)

# -- SocketCAN error frame constants not in socketcan_frame (linux/can/error.h) ------------
CAN_ERR_CNT = 0x00000200  # data[6] / data[7] hold the TX / RX error counters
CAN_ERR_CRTL_RX_WARNING = 0x04
CAN_ERR_CRTL_TX_WARNING = 0x08
CAN_ERR_CRTL_RX_PASSIVE = 0x10
CAN_ERR_CRTL_TX_PASSIVE = 0x20
CAN_ERR_CRTL_ACTIVE = 0x40
CAN_ERR_PROT_UNSPEC = 0x00
CAN_ERR_PROT_BIT = 0x01
CAN_ERR_PROT_FORM = 0x02
CAN_ERR_PROT_STUFF = 0x04
CAN_ERR_PROT_BIT0 = 0x08  # unable to send a dominant bit
CAN_ERR_PROT_BIT1 = 0x10  # unable to send a recessive bit (stuck dominant)
CAN_ERR_PROT_ACTIVE = 0x40
CAN_ERR_PROT_TX = 0x80  # the error occurred on this node's transmission
CAN_ERR_PROT_LOC_UNSPEC = 0x00
CAN_ERR_PROT_LOC_ACK = 0x19

# -- thresholds ------------------------------------------------------------------------------
WARNING_LIMIT = 96  # SocketCAN CAN_ERROR_WARNING_THRESHOLD
PASSIVE_LIMIT = 128  # TEC or REC >= 128: error-passive
BUS_OFF_LIMIT = 256  # TEC >= 256: bus-off
REC_MAX = 255
REC_AFTER_PASSIVE = 127  # successful reception with REC > 127 sets it here (ISO: 119..127)
TX_ERROR_INCREMENT = 8
RX_ERROR_INCREMENT = 1
STUCK_ERROR_INCREMENT = 8  # per 8 dominant bits after an error flag (ISO 11898-1)
SUSPEND_BITS = 8  # error-passive "suspend transmission"
RECOVERY_OCCURRENCES = 128
RECOVERY_RUN_BITS = 11
BUS_OFF_RECOVERY_BITS = RECOVERY_OCCURRENCES * RECOVERY_RUN_BITS  # 1408 bit times on an idle bus

AUTO = "auto"
MANUAL = "manual"
RECOVERY_MODES = (AUTO, MANUAL)


class ErrorState(enum.Enum):
    """A CAN controller's fault-confinement state (SocketCAN's CAN_STATE_* names)."""

    ERROR_ACTIVE = "error-active"
    ERROR_WARNING = "error-warning"  # still error-active on the bus; TEC or REC >= 96
    ERROR_PASSIVE = "error-passive"
    BUS_OFF = "bus-off"

    @property
    def bus_state(self) -> BusState:
        """python-can's BusState: ACTIVE (active or warning), PASSIVE, ERROR (bus-off:
        python-can has no bus-off member; ERROR is the nearest, documented here)."""
        if self is ErrorState.BUS_OFF:
            return BusState.ERROR
        if self is ErrorState.ERROR_PASSIVE:
            return BusState.PASSIVE
        return BusState.ACTIVE


class ErrorCounters(NamedTuple):
    tec: int
    rec: int


class BusOffError(Exception):
    """The controller is bus-off: it may not transmit (SocketCAN: ENETDOWN)."""


class StateChange(NamedTuple):
    time: float
    controller: str
    old: ErrorState
    new: ErrorState
    tec: int
    rec: int


def state_for(tec: int, rec: int) -> ErrorState:
    if tec >= BUS_OFF_LIMIT:
        return ErrorState.BUS_OFF
    if tec >= PASSIVE_LIMIT or rec >= PASSIVE_LIMIT:
        return ErrorState.ERROR_PASSIVE
    if tec >= WARNING_LIMIT or rec >= WARNING_LIMIT:
        return ErrorState.ERROR_WARNING
    return ErrorState.ERROR_ACTIVE


class Controller:
    """The fault-confinement state of one CAN controller on a medium.

    Counters change only through the medium (`Medium._fail_transmission`, the
    success path, stuck-dominant and unplugged timelines); read them here.
    """

    __slots__ = (
        "name", "port", "tx_keys", "rx_keys", "recovery", "tec", "rec", "state", "history",
        "bus_off_count", "dropped", "recovering", "_occurrences", "_run_from", "_run_bits", "_token",
    )

    def __init__(self, name: str, port, *, tx_keys: frozenset[int] | None = None,
                 rx_keys: frozenset[int] = frozenset(), recovery: str = AUTO):
        if recovery not in RECOVERY_MODES:
            raise ValueError(f"recovery must be one of {', '.join(RECOVERY_MODES)}, got {recovery!r}")
        self.name = name
        self.port = port
        self.tx_keys = tx_keys  # filter keys this controller transmits (None: the port's own controller)
        self.rx_keys = rx_keys  # filter keys it receives: blocked at the port while it is bus-off
        self.recovery = recovery
        self.tec = 0
        self.rec = 0
        self.state = ErrorState.ERROR_ACTIVE
        self.history: list[StateChange] = []
        self.bus_off_count = 0
        self.dropped = 0  # frames discarded because this controller was bus-off
        self.recovering = False  # bus-off and counting 11-recessive-bit occurrences
        self._occurrences = 0
        self._run_from = 0.0
        self._run_bits = 0.0
        self._token = 0

    @property
    def counters(self) -> ErrorCounters:
        return ErrorCounters(self.tec, self.rec)

    @property
    def bus_off(self) -> bool:
        return self.state is ErrorState.BUS_OFF

    @property
    def pristine(self) -> bool:
        return not (self.tec or self.rec) and self.state is ErrorState.ERROR_ACTIVE

    def __repr__(self) -> str:
        return f"Controller({self.name!r}, {self.state.value}, tec={self.tec}, rec={self.rec})"


# -- error frames ------------------------------------------------------------------------------


def crtl_bits(old: ErrorState, new: ErrorState, tec: int, rec: int) -> int:
    """data[1] (CAN_ERR_CRTL_*) for a state change, 0 if none is reported."""
    if new is ErrorState.ERROR_PASSIVE and old is not ErrorState.ERROR_PASSIVE:
        return (CAN_ERR_CRTL_TX_PASSIVE if tec >= PASSIVE_LIMIT else 0) | (CAN_ERR_CRTL_RX_PASSIVE if rec >= PASSIVE_LIMIT else 0)
    if new is ErrorState.ERROR_WARNING and old is ErrorState.ERROR_ACTIVE:
        return (CAN_ERR_CRTL_TX_WARNING if tec >= WARNING_LIMIT else 0) | (CAN_ERR_CRTL_RX_WARNING if rec >= WARNING_LIMIT else 0)
    if new is ErrorState.ERROR_ACTIVE and old is not ErrorState.ERROR_ACTIVE and old is not ErrorState.BUS_OFF:
        return CAN_ERR_CRTL_ACTIVE
    return 0


def error_frame_payload(error_class: int, *, crtl: int = 0, prot_type: int = 0, prot_location: int = 0,
                        tec: int = 0, rec: int = 0) -> tuple[int, bytes]:
    """(can_id error class, 8 data bytes) of a SocketCAN error frame."""
    cls = error_class | CAN_ERR_CNT
    if crtl:
        cls |= CAN_ERR_CRTL
    data = bytes((0, crtl, prot_type, prot_location, 0, 0, min(tec, 255), min(rec, 255)))
    return cls, data


class ErrorFrameInfo(NamedTuple):
    """A decoded SocketCAN error frame (from this bus or a real socketcan one)."""

    bus_error: bool
    protocol: bool
    ack: bool
    bus_off: bool
    restarted: bool
    controller: int  # data[1] CAN_ERR_CRTL_* bits, 0 if no controller-state class
    prot_type: int
    prot_location: int
    tec: int | None  # None unless CAN_ERR_CNT is set
    rec: int | None

    @property
    def error_passive(self) -> bool:
        return bool(self.controller & (CAN_ERR_CRTL_TX_PASSIVE | CAN_ERR_CRTL_RX_PASSIVE))


def describe_error_frame(msg) -> ErrorFrameInfo:
    """Decode a python-can error frame the way SocketCAN defines it."""
    if not msg.is_error_frame:
        raise ValueError("not an error frame (is_error_frame is False)")
    cls = msg.arbitration_id
    data = bytes(msg.data) + bytes(8 - len(msg.data)) if len(msg.data) < 8 else bytes(msg.data)
    counted = bool(cls & CAN_ERR_CNT)
    return ErrorFrameInfo(
        bus_error=bool(cls & CAN_ERR_BUSERROR), protocol=bool(cls & CAN_ERR_PROT), ack=bool(cls & CAN_ERR_ACK),
        bus_off=bool(cls & CAN_ERR_BUSOFF), restarted=bool(cls & CAN_ERR_RESTARTED),
        controller=data[1] if cls & CAN_ERR_CRTL else 0, prot_type=data[2], prot_location=data[3],
        tec=data[6] if counted else None, rec=data[7] if counted else None,
    )


def keys_of(ids: Iterable[int], extended: bool = False) -> frozenset[int]:
    from heavylift.virtual_bus.frame import EXTENDED_KEY

    return frozenset(int(i) | (EXTENDED_KEY if extended else 0) for i in ids)
