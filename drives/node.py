"""The part of a drive node common to both kinds: bus side, state, watchdog, feedback.

Host contract (the plant or real I/O calls these; nothing here reads a clock or
touches a bus):

    frames = drive.start(now)                 # BOOTUP heartbeat
    frames = drive.on_frame(now, frame_id, data)   # every received frame; on SYNC
                                                   # the answer is this drive's FB_x
    cmd    = drive.control_step(now, sensors) # every physics step (0.5-1 ms)
    frames = drive.poll(now)                  # periodic frames (heartbeat) when due

Setpoints are latched when accepted and *applied* at the next SYNC (the DBC: "drives
apply their latest valid setpoint" on SYNC), so every drive changes its command
in the same cycle, wherever in the cycle its frame landed. A StateRequest that
lowers the state acts as soon as it is accepted: lowering is always safe and
sooner is better. On SYNC the drive first runs the watchdog, then applies the
pending setpoint, then samples the latest sensors (from the last control_step, or
the `sensors` argument) into FB_x.

A drive needs a valid setpoint received after it was enabled before it leaves its
safe action: ENABLED with nothing to follow keeps the brake on rather than
commanding zero force under a load.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from heavylift.dbc import Protocol
from heavylift.dbc.enums import Command, DriveState, StateRequest
from heavylift.dbc.machine import Drive
from heavylift.drives.diagnostics import DriveDiagnostics
from heavylift.drives.heartbeat import Heartbeat
from heavylift.drives.io import ActuatorCommand, DriveSensors, Frame
from heavylift.drives.reception import FrameGate, Received
from heavylift.drives.safe_action import PositionHold, PositionHoldConfig, SafeAction
from heavylift.drives.state_machine import COMMAND_EVENTS, REQUEST_EVENTS, DriveStateMachine, Event, Transition
from heavylift.drives.watchdog import SetpointWatchdog, WatchdogConfig

_FAULT_BITS = ("FaultWatchdog", "FaultE2E", "FaultOverload", "FaultRateLimit", "FaultSensor", "FaultEStop",
               "FaultOverTemp", "FaultInternal")


@dataclass(frozen=True)
class NodeConfig:
    """Settings every drive node has. hold: gains of the HOLD_POSITION safe action
    (None: the kind's default from its inertia)."""

    watchdog: WatchdogConfig = field(default_factory=WatchdogConfig)
    heartbeat_period_s: float = 0.1
    e2e_max_delta: int = 3
    safe_action: SafeAction = SafeAction.BRAKE
    hold: PositionHoldConfig | None = None
    event_log_size: int = 256


class DriveNode:
    """Base of LinearActuatorDrive and DirectDriveDrive; subclasses supply the control law.

    `drive` is the machine description's entry: the node's name, its frames and the
    signals it takes (setpoint, and a motion reference applied with it where its kind
    has one) and reports (its measured effort)."""

    # KIND, set by each subclass: the machine description's drive kind it implements

    def __init__(self, drive: Drive, protocol: Protocol, node: NodeConfig, hold: PositionHoldConfig):
        if drive.kind != self.KIND:
            raise ValueError(f"{drive.name} is a {drive.kind} drive, not a {self.KIND}")
        name = self.name = drive.name
        self.setpoint_signal = drive.setpoint_signal
        self.reference_signal = drive.reference_signal
        self.effort_signal = drive.effort_signal
        self.node_config = node
        self._brakes = node.safe_action is SafeAction.BRAKE
        self.diagnostics = DriveDiagnostics()
        self.diagnostics.transitions = type(self.diagnostics.transitions)(maxlen=node.event_log_size)
        self.machine = DriveStateMachine()
        self.watchdog = SetpointWatchdog(node.watchdog)
        self._gate = FrameGate(protocol, drive, self.diagnostics, node.e2e_max_delta)
        fb = protocol.by_name(drive.feedback)
        # FB_x's signals in the order _feedback_signals gives them (Counter and CRC excluded)
        self._fb_names = ("Position", "Velocity", self.effort_signal, "DriveState") + _FAULT_BITS
        self._fb_id = fb.frame_id
        self._fb_encode = fb.encoder(self._fb_names)
        ranges = {x.name: (x.minimum, x.maximum) for x in fb.signals}  # for _clamped, per SYNC
        self._position_min, self._position_max = ranges["Position"]
        self._velocity_min, self._velocity_max = ranges["Velocity"]
        self._effort_min, self._effort_max = ranges[self.effort_signal]
        self._fb_counter = 0
        self._heartbeat = Heartbeat(protocol.by_name(f"HB_{name}"), node.heartbeat_period_s)
        self._hold = PositionHold(hold)
        self.pending_setpoint: float | None = None  # accepted, applied at next SYNC
        self.setpoint: float | None = None  # applied; None = nothing to follow yet
        self.pending_reference = 0.0  # reference_signal of the pending setpoint's frame
        self.reference = 0.0  # ... of the applied one
        self.sync_cycle: int | None = None
        self._sensors = None  # latest sample from control_step
        self._last_step: float | None = None
        self._following = False
        # per-cycle flags for the FB frame, cleared when it is sent
        self._flag_e2e = self._flag_overload = self._flag_rate = self._flag_range = False
        self._rejected_seen = 0

    # ---- state ---------------------------------------------------------------
    @property
    def state(self) -> DriveState:
        return self.machine.state

    @property
    def frame_ids(self) -> frozenset[int]:
        """IDs this drive consumes (for a host's or controller's acceptance filter)."""
        return self._gate.frame_ids

    def _event(self, now: float, event: Event) -> None:
        outcome = self.machine.handle(event)
        if outcome.refused:
            self.diagnostics.refused[event] += 1
            return
        if event is Event.ESTOP:
            self.diagnostics.estops += 1
        if not outcome.changed:
            return
        self.diagnostics.log(Transition(now, outcome.source, outcome.target, event))
        if event is Event.WATCHDOG:
            self.diagnostics.watchdog_trips += 1
        if event is Event.SENSOR_FAULT:
            self.diagnostics.sensor_faults += 1
        if self.machine.supervised and outcome.source not in (DriveState.ENABLED, DriveState.HOLD):
            self.watchdog.arm(now)  # a freshly enabled drive has missed nothing yet
            self.pending_setpoint = self.setpoint = None  # only setpoints sent after the enable count
        if not self.machine.supervised:
            self.watchdog.disarm()
            self.pending_setpoint = self.setpoint = None  # must get a fresh one after enable
        if outcome.target is DriveState.DISABLED and event is Event.CMD_RESET:
            self._gate.reset_counters()

    # ---- bus side ------------------------------------------------------------
    def start(self, now: float) -> list[Frame]:
        return self._heartbeat.boot(now)

    def poll(self, now: float) -> list[Frame]:
        return self._heartbeat.poll(now, self.machine.state)

    def on_frame(self, now: float, frame_id: int, data: bytes, sensors=None, is_fd: bool | None = None) -> list[Frame]:
        received = self._gate.receive(frame_id, data, is_fd)
        if self._gate.rejections != self._rejected_seen:
            self._rejected_seen = self._gate.rejections
            self._flag_e2e = True
        if received is None:
            return []
        return self._dispatch(now, received, sensors)

    def _dispatch(self, now: float, rx: Received, sensors) -> list[Frame]:
        v = rx.values
        kind = rx.kind
        if kind == "SYNC":
            return self._on_sync(now, int(v["SyncCycle"]), sensors)
        if kind == "SP":
            self.watchdog.setpoint_valid(now)
            self.pending_setpoint = float(v[self.setpoint_signal])
            if self.reference_signal is not None:
                self.pending_reference = float(v[self.reference_signal])
            request = v["StateRequest"]  # one of StateRequest's values (the gate checked)
            if request != StateRequest.OPERATE or self.machine.state is DriveState.HOLD:
                self._event(now, REQUEST_EVENTS[StateRequest(request)])
        elif kind == "ESTOP":
            active = v["EStopActive"] == 1
            self.machine.estop_active = active
            if active:
                self._event(now, Event.ESTOP)
        elif kind == "CMD":
            self._event(now, COMMAND_EVENTS[Command(v["Command"])])
        return []

    def _on_sync(self, now: float, cycle: int, sensors) -> list[Frame]:
        self.sync_cycle = cycle
        if self.watchdog.on_sync():
            self._event(now, Event.WATCHDOG)
        if self.machine.supervised and self.pending_setpoint is not None:
            self.setpoint, self.pending_setpoint = self.pending_setpoint, None
            self.reference = self.pending_reference
        if sensors is not None:
            self._sensors = sensors
        return [self.feedback_frame()]

    # ---- feedback ------------------------------------------------------------
    def _clamped(self, value: float, minimum: float, maximum: float) -> float:
        """A reading as FB_x can carry it: within the signal's range (flagged), 0 if not a number."""
        if not math.isfinite(value):
            self._flag_range = True
            return 0.0
        if not minimum <= value <= maximum:
            self._flag_range = True
            return min(maximum, max(minimum, value))
        return value

    def measured_effort(self) -> float:
        raise NotImplementedError

    def _feedback_signals(self) -> tuple:
        """The FB_x frame's signals now, in the order of _fb_names."""
        s = self._sensors
        position = self._clamped(s.position if s is not None else 0.0, self._position_min, self._position_max)
        velocity = self._clamped(s.velocity if s is not None else 0.0, self._velocity_min, self._velocity_max)
        effort = self._clamped(self.measured_effort(), self._effort_min, self._effort_max)
        m = self.machine
        # the _FAULT_BITS, in that order
        return (position, velocity, effort, int(m.state), int(m.watchdog_latched), int(self._flag_e2e),
                int(self._flag_overload), int(self._flag_rate), int(m.sensor_latched or self._flag_range or s is None),
                int(m.estop_latched), 0, 0)

    def feedback_values(self) -> dict:
        """Signal values of the FB_x frame now (Counter and CRC excluded)."""
        return dict(zip(self._fb_names, self._feedback_signals()))

    def feedback_frame(self) -> Frame:
        data = bytes(self._fb_encode(self._fb_counter, *self._feedback_signals()))
        self._fb_counter = (self._fb_counter + 1) & 0xFF
        self._flag_e2e = self._flag_overload = self._flag_rate = self._flag_range = False
        return Frame(self._fb_id, data)

    # ---- control side --------------------------------------------------------
    def control_step(self, now: float, sensors) -> ActuatorCommand:
        """One physics step of the drive's inner loop on `sensors`: the command to the actuator."""
        raise NotImplementedError

    def _begin_step(self, now: float, sensors: DriveSensors) -> float:
        """Common start of control_step: dt, sensor plausibility, watchdog backstop."""
        dt = 0.0 if self._last_step is None else now - self._last_step
        self._last_step = now
        self._sensors = sensors
        if not sensors.finite:
            self._event(now, Event.SENSOR_FAULT)
        if self.watchdog.check_time(now):
            self._event(now, Event.WATCHDOG)
        return max(dt, 0.0)

    def _safe_effort(self, position: float, velocity: float, bias: float) -> tuple[float, bool]:
        """(effort, brake) of the safe action; captures the hold anchor on entry."""
        self._following = False
        if self._brakes:
            self._hold.release()
            return 0.0, True
        if self._hold.anchor is None:
            self._hold.capture(position, bias)
        if not (math.isfinite(position) and math.isfinite(velocity)):
            return self._hold.bias, False  # no trustworthy feedback: keep the last effort
        return self._hold.effort(position, velocity), False

    def _start_following(self) -> bool:
        """True on the first step of following (the loop must start bumplessly)."""
        first = not self._following
        self._following = True
        self._hold.release()
        return first
