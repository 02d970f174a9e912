"""Drive state machine: DISABLED, ENABLED, HOLD, FAULT, TIMEOUT (DBC DriveState).

Table-driven so that every transition is visible in one place and tests can walk
the table. Rules (from the DBC comments and the brief):

* Only a DRIVE_CMD ENABLE powers a drive up (DISABLED -> ENABLED; from HOLD it
  resumes). The setpoint's StateRequest can only *lower* (HOLD, DISABLE); its
  OPERATE resumes HOLD -> ENABLED, because HOLD is a sub-state of an enabled drive,
  but it never leaves DISABLED.
* FAULT (ESTOP, sensor) and TIMEOUT (watchdog) latch: nothing but RESET_FAULT
  leaves them, and only to DISABLED, like moteus' "stop to clear a fault". ENABLE
  and DISABLE there are refused and counted. RESET is refused while the ESTOP is
  still active, so a reset cannot race the stop.
* ESTOP escalates TIMEOUT to FAULT: the stop is the stronger reason.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

from heavylift.dbc.enums import Command, DriveState, StateRequest


class Event(enum.Enum):
    CMD_ENABLE = "cmd_enable"
    CMD_DISABLE = "cmd_disable"
    CMD_RESET = "cmd_reset_fault"
    REQ_OPERATE = "req_operate"
    REQ_HOLD = "req_hold"
    REQ_DISABLE = "req_disable"
    ESTOP = "estop"
    WATCHDOG = "watchdog"
    SENSOR_FAULT = "sensor_fault"


COMMAND_EVENTS = {Command.ENABLE: Event.CMD_ENABLE, Command.DISABLE: Event.CMD_DISABLE,
                  Command.RESET_FAULT: Event.CMD_RESET}
REQUEST_EVENTS = {StateRequest.OPERATE: Event.REQ_OPERATE, StateRequest.HOLD: Event.REQ_HOLD,
                  StateRequest.DISABLE: Event.REQ_DISABLE}

S, E = DriveState, Event
REFUSED = "refused"  # counted: the sender asked for something this state forbids
# (state, event) -> next state, or REFUSED; pairs not listed leave the state unchanged
TRANSITIONS: dict[tuple[DriveState, Event], DriveState | str] = {
    (S.DISABLED, E.CMD_ENABLE): S.ENABLED,
    (S.DISABLED, E.ESTOP): S.FAULT,
    (S.DISABLED, E.SENSOR_FAULT): S.FAULT,
    (S.ENABLED, E.CMD_DISABLE): S.DISABLED,
    (S.ENABLED, E.REQ_DISABLE): S.DISABLED,
    (S.ENABLED, E.REQ_HOLD): S.HOLD,
    (S.ENABLED, E.ESTOP): S.FAULT,
    (S.ENABLED, E.WATCHDOG): S.TIMEOUT,
    (S.ENABLED, E.SENSOR_FAULT): S.FAULT,
    (S.HOLD, E.CMD_ENABLE): S.ENABLED,
    (S.HOLD, E.REQ_OPERATE): S.ENABLED,
    (S.HOLD, E.CMD_DISABLE): S.DISABLED,
    (S.HOLD, E.REQ_DISABLE): S.DISABLED,
    (S.HOLD, E.ESTOP): S.FAULT,
    (S.HOLD, E.WATCHDOG): S.TIMEOUT,
    (S.HOLD, E.SENSOR_FAULT): S.FAULT,
    (S.FAULT, E.CMD_ENABLE): REFUSED,
    (S.FAULT, E.CMD_DISABLE): REFUSED,
    (S.FAULT, E.CMD_RESET): S.DISABLED,
    (S.TIMEOUT, E.CMD_ENABLE): REFUSED,
    (S.TIMEOUT, E.CMD_DISABLE): REFUSED,
    (S.TIMEOUT, E.CMD_RESET): S.DISABLED,
    (S.TIMEOUT, E.ESTOP): S.FAULT,
    (S.TIMEOUT, E.SENSOR_FAULT): S.FAULT,
}
del S, E


@dataclass(frozen=True)
class Transition:
    time: float
    source: DriveState
    target: DriveState
    event: Event


@dataclass(frozen=True)
class Outcome:
    """What one event did: state before/after, whether it was refused."""

    source: DriveState
    target: DriveState
    refused: bool

    @property
    def changed(self) -> bool:
        return self.source is not self.target


class DriveStateMachine:
    """Holds the state and the latched fault reasons; no timing, no I/O."""

    def __init__(self):
        self.state = DriveState.DISABLED
        self.estop_latched = False  # FaultEStop: set by ESTOP, cleared by RESET
        self.watchdog_latched = False  # FaultWatchdog
        self.sensor_latched = False  # FaultSensor
        self.estop_active = False  # the ESTOP message currently says ACTIVE

    def handle(self, event: Event) -> Outcome:
        source = self.state
        if event is Event.ESTOP:
            self.estop_latched = True
        target = TRANSITIONS.get((source, event), source)
        refused = target == REFUSED
        if event is Event.CMD_RESET and target is DriveState.DISABLED and self.estop_active:
            refused, target = True, source
        if refused:
            return Outcome(source, source, True)
        if event is Event.WATCHDOG and target is DriveState.TIMEOUT:
            self.watchdog_latched = True
        if event is Event.SENSOR_FAULT and target is DriveState.FAULT:
            self.sensor_latched = True
        if event is Event.CMD_RESET and target is DriveState.DISABLED:
            self.estop_latched = self.watchdog_latched = self.sensor_latched = False
        self.state = target
        return Outcome(source, target, False)

    @property
    def latched(self) -> bool:
        return self.state in (DriveState.FAULT, DriveState.TIMEOUT)

    @property
    def follows_setpoint(self) -> bool:
        """Only an ENABLED drive applies setpoints; every other state takes the safe action."""
        return self.state is DriveState.ENABLED

    @property
    def supervised(self) -> bool:
        """The setpoint watchdog is armed while the controller owns the drive."""
        return self.state in (DriveState.ENABLED, DriveState.HOLD)
