"""The gateway's supervisor: start-up, mode changes and the safe reaction to bad data.

A pure state machine, stepped once per control cycle with what the input store
and heartbeat monitor know. It decides the drives' requested state, the
management commands to send, and the control mode; it never touches a bus.

    WAIT_NODES --every heartbeat and feedback stream present--> ENABLING
    ENABLING  --every drive ENABLED--> RUNNING (mode HOLD: hold position)
    RUNNING   --stale feedback, lost heartbeat, drive fault, e-stop--> SAFE_HOLD
    SAFE_HOLD --hold_before_disable_s--> DISABLED (drives disabled)
    SAFE_HOLD/DISABLED --held and faults cleared for recovery_s--> ENABLING
      (recovery_s doubles, up to 16x, for a fault that returns within stable_s)
      (after an emergency stop only once it is released AND the operator asks
       for a mode again: a ship's crane never restarts by itself after an e-stop)

A start-up (WAIT_NODES, ENABLING) that has not finished after startup_timeout_s
says what it still waits for, and again every startup_timeout_s: the nodes not
heard, the drives without fresh feedback or not enabled. It keeps waiting.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from heavylift.dbc.enums import Command, DriveState, ModeRequest, StateRequest


class Phase(enum.Enum):
    WAIT_NODES = "wait_nodes"
    ENABLING = "enabling"
    RUNNING = "running"
    SAFE_HOLD = "safe_hold"
    DISABLED = "disabled"


class ControlMode(enum.Enum):
    HOLD = "hold"
    POSITION = "position"
    INSERTION = "insertion"


@dataclass
class SupervisorInputs:
    """What the supervisor is told each cycle (the gateway cycle keeps one and updates it in place)."""

    now: float
    nodes_alive: dict[str, bool]
    drive_states: dict[str, int | None]
    feedback_fresh: dict[str, bool]
    estop: bool
    mode_request: int = ModeRequest.NONE
    sensors_fresh: dict[str, bool] = field(default_factory=dict)  # streams the control law needs (IMU)
    id_collision: bool = False  # another node sends with the gateway's IDs: drives may obey it


class SupervisorOutputs:
    """What the supervisor decided this cycle (read-only)."""

    def __init__(self, phase: Phase, mode: ControlMode, state_request: int, drive_commands: tuple[tuple[str, int], ...],
                 faults: frozenset[str], events: tuple[str, ...] = (), warnings: tuple[str, ...] = ()):
        self.phase = phase
        self.mode = mode
        self.state_request = state_request
        self.drive_commands = drive_commands
        self.faults = faults
        self.events = events
        self.warnings = warnings  # what an operator must see (a start-up that does not finish)

    def _fields(self) -> tuple:
        return (self.phase, self.mode, self.state_request, self.drive_commands, self.faults, self.events, self.warnings)

    def __eq__(self, other) -> bool:
        return isinstance(other, SupervisorOutputs) and self._fields() == other._fields()

    def __hash__(self) -> int:
        return hash(self._fields())

    def __repr__(self) -> str:
        return (f"SupervisorOutputs(phase={self.phase}, mode={self.mode}, state_request={self.state_request!r}, "
                f"drive_commands={self.drive_commands!r}, faults={self.faults!r}, events={self.events!r}, "
                f"warnings={self.warnings!r})")


# what the drives are asked to be in each phase, and the control mode each operator request selects
_STATE_REQUEST = {
    Phase.WAIT_NODES: StateRequest.DISABLE,
    Phase.ENABLING: StateRequest.OPERATE,
    Phase.RUNNING: StateRequest.OPERATE,
    Phase.SAFE_HOLD: StateRequest.HOLD,
    Phase.DISABLED: StateRequest.DISABLE,
}
_OPERATOR_MODE = {ModeRequest.POSITION: ControlMode.POSITION, ModeRequest.INSERTION: ControlMode.INSERTION,
                  ModeRequest.HOLD: ControlMode.HOLD}
_NO_FAULTS = frozenset()


class Supervisor:
    """drive_buses: every drive the gateway enables, and the bus it is on."""

    def __init__(self, drive_buses: dict[str, str], hold_before_disable_s: float = 0.5, startup_timeout_s: float = 10.0,
                 recovery_s: float = 0.5, command_retry_s: float = 0.05, phase: Phase = Phase.WAIT_NODES,
                 mode: ControlMode = ControlMode.HOLD, estop_latched: bool = False, stable_s: float = 10.0,
                 shutting_down: bool = False):
        self.drive_buses = drive_buses
        self.hold_before_disable_s = hold_before_disable_s
        self.startup_timeout_s = startup_timeout_s
        self.recovery_s = recovery_s
        self.command_retry_s = command_retry_s
        self.phase = phase
        self.mode = mode
        self.estop_latched = estop_latched
        self.stable_s = stable_s  # running this long without a fault resets the recovery back-off
        self.shutting_down = shutting_down
        self._since = 0.0
        self._comms_ok_since = None
        self._held_since = 0.0
        self._running_since = None
        self._backoff = 1.0
        self._recoveries = 0  # recoveries since the machine last ran stable_s without a fault
        self._last_command = {}
        self._operator_asked = False
        self._pending_events = []  # from force_safe_hold, for the next step's outputs
        self._startup_reported = 0  # start-up timeouts reported since entering the phase

    def __repr__(self) -> str:
        return f"Supervisor(phase={self.phase}, mode={self.mode}, estop_latched={self.estop_latched})"

    def force_safe_hold(self, now: float) -> None:
        """Shutdown: hold, then disable, and never recover. Its transition is reported by the next `step`."""
        if not self.shutting_down:
            self.shutting_down = True
            if self.phase in (Phase.ENABLING, Phase.RUNNING, Phase.WAIT_NODES):
                self._enter(Phase.SAFE_HOLD, now, self._pending_events, {"shutdown"})

    def step(self, inp: SupervisorInputs) -> SupervisorOutputs:
        events, self._pending_events = self._pending_events, []
        faults = self._faults(inp)
        if inp.estop and not self.estop_latched:
            self.estop_latched = True
            self._operator_asked = False
            events.append("emergency stop")
        if self.estop_latched and not inp.estop and inp.mode_request != ModeRequest.NONE:
            self._operator_asked = True
        if self.estop_latched:
            faults = faults | {"estop"}
        comms_ok = (all(inp.nodes_alive.values()) and all(inp.feedback_fresh.values()) and not inp.estop
                    and all(inp.sensors_fresh.values()) and not inp.id_collision)
        if not comms_ok:
            self._comms_ok_since = None
        elif self._comms_ok_since is None:
            self._comms_ok_since = inp.now

        commands: list[tuple[str, int]] = []
        if self.phase is Phase.WAIT_NODES:
            if comms_ok:
                self._enter(Phase.ENABLING, inp.now, events)
        elif self.phase is Phase.ENABLING:
            if faults - {"drive"}:
                self._enter(Phase.SAFE_HOLD, inp.now, events, faults)
            elif self._all_enabled(inp):
                self._enter(Phase.RUNNING, inp.now, events)
                self.mode = ControlMode.HOLD
            else:
                commands = self._enable_commands(inp)
        elif self.phase is Phase.RUNNING:
            if faults:
                self._enter(Phase.SAFE_HOLD, inp.now, events, faults)
            else:
                self._follow_operator(inp.mode_request, events)
        elif self.phase is Phase.SAFE_HOLD:
            if inp.now - self._since >= self.hold_before_disable_s:
                self._enter(Phase.DISABLED, inp.now, events)
            elif self._may_recover(inp):
                self._enter(Phase.ENABLING, inp.now, events)
        elif self.phase is Phase.DISABLED:
            commands = self._disable_commands(inp)
            if self._may_recover(inp):
                self._enter(Phase.ENABLING, inp.now, events)

        warnings = self._startup_warning(inp)
        mode = self.mode if self.phase is Phase.RUNNING else ControlMode.HOLD
        return SupervisorOutputs(self.phase, mode, _STATE_REQUEST[self.phase], tuple(commands),
                                 frozenset(faults) if faults else _NO_FAULTS, tuple(events), warnings)

    def _startup_warning(self, inp: SupervisorInputs) -> tuple[str, ...]:
        if self.phase not in (Phase.WAIT_NODES, Phase.ENABLING):
            return ()
        waited = inp.now - self._since
        if waited < (self._startup_reported + 1) * self.startup_timeout_s:
            return ()
        self._startup_reported += 1
        missing = [n for n, alive in inp.nodes_alive.items() if not alive]
        missing += [f"{d} feedback" for d, fresh in inp.feedback_fresh.items() if not fresh]
        missing += [s for s, fresh in inp.sensors_fresh.items() if not fresh]
        if self.phase is Phase.ENABLING:
            missing += [f"{d} enabled" for d in self.drive_buses if inp.drive_states.get(d) != DriveState.ENABLED]
        return (f"start-up ({self.phase.value}) not finished after {waited:.1f} s, waiting for "
                f"{', '.join(missing) or 'nothing it can name'}",)

    # -------------------------------------------------------------------------
    def _faults(self, inp: SupervisorInputs) -> set[str]:
        faults = set()
        if self.phase is Phase.WAIT_NODES:
            return {"estop"} if inp.estop else faults
        if not all(inp.feedback_fresh.values()):
            faults.add("stale_feedback")
        if not all(inp.nodes_alive.values()):
            faults.add("heartbeat")
        if self._any_drive_faulted(inp):
            faults.add("drive")
        if inp.estop:
            faults.add("estop")
        if not all(inp.sensors_fresh.values()):
            faults.add("stale_sensor")
        if inp.id_collision:
            faults.add("id_collision")
        return faults

    def _all_enabled(self, inp: SupervisorInputs) -> bool:
        for d in self.drive_buses:
            if inp.drive_states.get(d) != DriveState.ENABLED:
                return False
        return True

    def _any_drive_faulted(self, inp: SupervisorInputs) -> bool:
        for d in self.drive_buses:
            if inp.drive_states.get(d) in (DriveState.FAULT, DriveState.TIMEOUT):
                return True
        return False

    def _enter(self, phase: Phase, now: float, events: list[str], faults=None) -> None:
        why = f" ({', '.join(sorted(faults))})" if faults else ""
        events.append(f"{self.phase.value} -> {phase.value}{why}")
        if phase is Phase.SAFE_HOLD:
            self._held_since = now
            # a fault that keeps coming back waits longer each time before the next recovery
            returned = self._recoveries > 0 and self._running_since is not None and now - self._running_since < self.stable_s
            self._backoff = min(self._backoff * 2, 16.0) if returned else 1.0
            if not returned:
                self._recoveries = 0
        if phase is Phase.ENABLING and self.phase in (Phase.SAFE_HOLD, Phase.DISABLED):
            self._recoveries += 1
        if phase is Phase.RUNNING:
            self._running_since = now
        self.phase = phase
        self._since = now
        self._startup_reported = 0
        self._last_command.clear()
        if phase is Phase.ENABLING:
            self.estop_latched = False
            self._operator_asked = False

    def _may_recover(self, inp: SupervisorInputs) -> bool:
        if self.shutting_down:
            return False
        if self.estop_latched and not self._operator_asked:
            return False
        wait = self.recovery_s * self._backoff
        if inp.now - self._held_since < wait:
            return False
        # drive faults do not block recovery: the enabling sequence resets them
        return self._comms_ok_since is not None and inp.now - self._comms_ok_since >= wait

    def _follow_operator(self, request: int, events: list[str]) -> None:
        wanted = _OPERATOR_MODE.get(request)
        if wanted is not None and wanted is not self.mode:
            events.append(f"mode {self.mode.value} -> {wanted.value}")
            self.mode = wanted

    def _send_once_per_bus(self, now: float, wanted: dict[str, int]) -> list[tuple[str, int]]:
        # one management frame per bus per cycle: the bus budget reserves exactly one
        commands, used = [], set()
        for drive, command in wanted.items():
            bus = self.drive_buses[drive]
            if bus in used or now - self._last_command.get(drive, -1e9) < self.command_retry_s:
                continue
            used.add(bus)
            self._last_command[drive] = now
            commands.append((drive, command))
        return commands

    def _enable_commands(self, inp: SupervisorInputs) -> list[tuple[str, int]]:
        wanted = {}
        for d in self.drive_buses:
            state = inp.drive_states.get(d)
            if state in (DriveState.FAULT, DriveState.TIMEOUT):
                wanted[d] = Command.RESET_FAULT
            elif state in (DriveState.DISABLED, DriveState.HOLD):
                wanted[d] = Command.ENABLE
        return self._send_once_per_bus(inp.now, wanted)

    def _disable_commands(self, inp: SupervisorInputs) -> list[tuple[str, int]]:
        wanted = {d: Command.DISABLE for d in self.drive_buses if inp.drive_states.get(d) in (DriveState.ENABLED, DriveState.HOLD)}
        return self._send_once_per_bus(inp.now, wanted)
