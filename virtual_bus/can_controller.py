"""One CAN controller's fault-confinement state (ISO 11898-1 clause 12): its error
counters, the thresholds between error states, and the state itself.

Every port of a medium has one `Controller` (its CAN controller): a transmit error
counter (TEC), a receive error counter (REC) and a state. A port may also host
extra controllers (`ErrorConfinement.add_controller`): the plant process puts
every drive of a bus on one port, and a sub-controller owning some transmit IDs
lets one drive go bus-off while the others carry on.

The rules that move the counters are applied by confinement.py (`ErrorConfinement`);
the SocketCAN error frames that report them are in error_frames.py.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable
from typing import NamedTuple

from can import BusState

from heavylift.virtual_bus.frame import EXTENDED_KEY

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

    Counters and states change only through the bus's `ErrorConfinement` (failed and
    successful transmissions, stuck-dominant periods, ACK errors, recovery); read
    them here. The recovery bookkeeping (occurrences, run_from, run_bits, token) is
    the confinement's too.
    """

    __slots__ = (
        "name", "port", "tx_keys", "rx_keys", "recovery", "tec", "rec", "state", "history",
        "bus_off_count", "dropped", "recovering", "occurrences", "run_from", "run_bits", "token",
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
        self.occurrences = 0  # 11-recessive-bit runs banked towards the 128 of recovery
        self.run_from: float | None = 0.0  # start of the recessive run being counted (None: none, bus stuck)
        self.run_bits = 0.0  # recessive bits that run had already when it started
        self.token = 0  # the pending recovery event's token: a stale one is ignored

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


def keys_of(ids: Iterable[int], extended: bool = False) -> frozenset[int]:
    return frozenset(int(i) | (EXTENDED_KEY if extended else 0) for i in ids)


def has_pending(controller: Controller, by: float) -> bool:
    """Whether `controller` has a frame in its port's FIFO submitted by time `by`."""
    port = controller.port
    if controller is port.controller and not port.owners:
        return bool(port.tx) and port.tx[0].submit_time <= by
    return any(f.submit_time <= by and port.owner(f) is controller for f in port.tx)
