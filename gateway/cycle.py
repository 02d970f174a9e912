"""One gateway cycle: received frames in, frames to send out. No I/O.

`on_frame` files every received frame, given as its raw fields (flags:
heavylift.dbc.frame_flags), in the input store (`on_message` takes a Message). A SYNC
with a new cycle number (from whichever bus carries it first) runs the cycle: the
latest valid feedback becomes the controller's measurements, the supervisor decides
what the drives may do, and the result is a list of (bus, can.Message) to send within
the cycle. The gateway's clock is the SYNC cycle count, so simulated and real runs
compute identically and tests need no sleeps.

The signals a cycle reads are read in place from each stream's latest bytes
(`Field`s, looked up once by the names the machine description gives), into the
measurement vector and the supervisor's inputs, both kept from cycle to cycle.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import can
import numpy as np

from heavylift.control.controller import Commands, Controller, JoystickMode, Measurements, Mode
from heavylift.dbc import Protocol
from heavylift.dbc.frame_flags import message_flags
from heavylift.dbc.enums import FrictionMode, ModeRequest, NodeState
from heavylift.dbc.enums import Mode as StatusMode
from heavylift.dbc.machine import Machine
from heavylift.gateway.config import GatewayConfig
from heavylift.gateway.frames import FrameBuilder
from heavylift.gateway.inputs import InputStore
from heavylift.gateway.joystick_interlock import ZeroPositionInterlock
from heavylift.gateway.supervision import ControlMode, Phase, Supervisor, SupervisorInputs, SupervisorOutputs

log = logging.getLogger("heavylift.gateway")

STATUS_EVERY = 10  # cycles: CTRL_STATUS at 100 Hz with a 1 kHz cycle
HEARTBEAT_EVERY = 100  # cycles: 10 Hz heartbeats
STATUS_MODE = {ControlMode.POSITION: StatusMode.POSITION, ControlMode.INSERTION: StatusMode.INSERTION,
               ControlMode.HOLD: StatusMode.HOLD}
FRICTION_MODE = {"none": FrictionMode.NONE, "observer": FrictionMode.OBSERVER, "feedforward": FrictionMode.FEEDFORWARD}
_CONTROL_MODE = {ControlMode.HOLD: Mode.HOLD, ControlMode.POSITION: Mode.POSITION, ControlMode.INSERTION: Mode.INSERTION}


@dataclass
class CycleStats:
    cycles: int = 0
    missed_cycles: int = 0  # SYNC numbers skipped
    not_computed: int = 0  # cycles without a full set of valid measurements
    events: list[tuple[float, str]] = field(default_factory=list)


class CycleResult:
    """What one cycle decided: the frames to send, the supervisor's outputs, the controller's in and out."""

    def __init__(self, frames: list[tuple[str, can.Message]], supervisor: SupervisorOutputs, commands: Commands | None,
                 measurements: Measurements | None):
        self.frames = frames
        self.supervisor = supervisor
        self.commands = commands
        self.measurements = measurements

    def __repr__(self) -> str:
        return (f"CycleResult(frames={len(self.frames)}, phase={self.supervisor.phase.value}, "
                f"commands={self.commands is not None})")


class GatewayCycle:
    def __init__(self, protocol: Protocol, machine: Machine, config: GatewayConfig, controller: Controller):
        machine.check_protocol(protocol)
        self.protocol = protocol
        self.machine = machine
        self.config = config
        self.controller = controller
        self.rate_hz = config.controller.rate_hz
        sup = config.supervision
        self.store = InputStore(protocol)
        self.supervisor = Supervisor({d.name: d.bus for d in machine.drives},
                                     hold_before_disable_s=sup.hold_before_disable_s,
                                     startup_timeout_s=sup.startup_timeout_s)
        self.frames = FrameBuilder(protocol, machine, force_limit_n=config.limits.force_setpoint_n,
                                   torque_limit_nm=config.limits.torque_setpoint_nm)
        self.stats = CycleStats()
        self.cycle: int | None = None
        self.stop_requested = False
        self._heartbeat_cycles = max(1, round(sup.heartbeat_timeout_s * self.rate_hz))
        self._stale_cycles = sup.feedback_stale_cycles
        self._gateway_node_id = protocol.nodes["GATEWAY"]
        self._nodes = tuple(n for n in protocol.nodes if n != "GATEWAY")
        self._estop_frame = False
        self._estop_relayed = False
        self._estop_sent_at = 0
        self._collisions_seen = 0
        self._collision_cycle: int | None = None
        self.interlock = ZeroPositionInterlock()
        store = self.store
        # the streams a cycle reads and their signals, looked up once: nodes' heartbeats, each
        # drive's feedback, and the joints' encoders J1..J6 in the order the controller takes them
        self._node_names = list(self._nodes)
        self._heartbeats = [store.stream(f"HB_{n}") for n in self._nodes]
        self._drive_names = [d.name for d in machine.drives]
        self._feedback = [store.stream(d.feedback) for d in machine.drives]
        self._drive_state = [s.field("DriveState") for s in self._feedback]
        self._zero_setpoints = (0.0,) * len(machine.drives)
        if len(machine.encoder_feedback) != 6:
            raise ValueError(f"the controller takes six joints; {machine.source.name} has {machine.joint_names}")
        imu, joystick, handle, ft = (store.stream(machine.sensor(n).message) for n in ("IMU", "JOYSTICK", "HANDLE", "FTS"))
        self._imu, self._joystick, self._handle, self._ft = imu, joystick, handle, ft
        self._joystick_max_age = max(self._stale_cycles, round(0.05 * self.rate_hz))
        self._sync, self._estop = store.stream("SYNC"), store.stream("ESTOP")
        self._sync_cycle, self._estop_active = self._sync.field("SyncCycle"), self._estop.field("EStopActive")
        self._joystick_buttons = [joystick.field(n) for n in ("EStopButton", "ModeRequest", "ControlSpace", "DeadMan")]
        # the measurement vector, in its order (see _build_measurements): one field per element
        encoders = [store.stream(k) for k in machine.encoder_feedback]
        self._measured = ([s.field("Position") for s in encoders] + [s.field("Velocity") for s in encoders]
                          + [store.stream(d.feedback).field(d.effort_signal) for d in machine.drives]
                          + [imu.field(n) for n in ("AccelX", "AccelY", "AccelZ")])
        self._ft_fields, self._handle_fields = (
            [s.field(n) for n in ("ForceX", "ForceY", "ForceZ", "TorqueX", "TorqueY", "TorqueZ")] for s in (ft, handle))
        self._axes = [joystick.field(n) for n in ("LinVelX", "LinVelY", "LinVelZ", "AngVelX", "AngVelY", "AngVelZ")]
        # the supervisor's inputs, updated in place every cycle
        self._inputs = SupervisorInputs(now=0.0, nodes_alive=dict.fromkeys(self._nodes, False),
                                        drive_states=dict.fromkeys(self._drive_names), feedback_fresh=dict.fromkeys(
                                            self._drive_names, False), estop=False,
                                        sensors_fresh={imu.name: False})

    # -- input -----------------------------------------------------------------
    def on_message(self, bus: str, msg: can.Message) -> CycleResult | None:
        """`on_frame` for a python-can Message."""
        return self.on_frame(bus, msg.timestamp, msg.arbitration_id, msg.data, message_flags(msg))

    def on_frame(self, bus: str, timestamp: float, frame_id: int, data, flags: int) -> CycleResult | None:
        """File one received frame (flags: heavylift.dbc.frame_flags); a new SYNC runs the cycle
        and returns its result."""
        cycle = self.cycle if self.cycle is not None else -1
        latest = self.store.receive(bus, timestamp, frame_id, data, flags, cycle)
        if latest is None:
            return None
        if latest is self._estop:
            self._estop_frame = self._estop_active.integer_value() != 0
        elif latest is self._sync:
            number = self._sync_cycle.integer_value()
            if self.cycle is None or number > self.cycle:
                if self.cycle is not None and number > self.cycle + 1:
                    self.stats.missed_cycles += number - self.cycle - 1
                self.cycle = number
                return self.run_cycle(number)
        return None

    # -- the cycle ---------------------------------------------------------------
    def run_cycle(self, number: int) -> CycleResult:
        now = number / self.rate_hz
        self.stats.cycles += 1
        stale = self._stale_cycles
        joystick = self._joystick.fresh(number, self._joystick_max_age)
        estop_button, mode_request, _, _ = self._joystick_buttons
        pressed = joystick and estop_button.integer_value() != 0
        inputs = self._inputs
        alive = inputs.nodes_alive
        for name, heartbeat in zip(self._node_names, self._heartbeats):
            alive[name] = heartbeat.fresh(number, self._heartbeat_cycles)
        states, fresh = inputs.drive_states, inputs.feedback_fresh
        complete = True  # every drive's feedback heard
        for name, feedback, state in zip(self._drive_names, self._feedback, self._drive_state):
            if feedback.received == 0:
                states[name], fresh[name] = None, False
                complete = False
            else:
                states[name], fresh[name] = state.integer_value(), number - feedback.cycle <= stale
        imu = self._imu
        inputs.sensors_fresh[imu.name] = imu.fresh(number, stale)
        inputs.now = now
        inputs.estop = self._estop_frame or pressed
        inputs.mode_request = mode_request.integer_value() if joystick else ModeRequest.NONE
        inputs.id_collision = self._collision_recent(number)
        if self.stop_requested:
            self.supervisor.force_safe_hold(now)
        sup = self.supervisor.step(inputs)
        for event in sup.events:
            self.stats.events.append((now, event))
            log.info("cycle %d: %s", number, event)
        for warning in sup.warnings:
            self.stats.events.append((now, warning))
            log.warning("cycle %d: %s", number, warning)

        meas = self._build_measurements(number, sup, joystick) if imu.received > 0 and complete else None
        commands = None
        state_request = int(sup.state_request)
        if meas is not None:
            if sup.phase is not Phase.RUNNING:
                self.controller.restart(meas.q)  # braked or re-enabling: bumpless when it runs again
            commands = self.controller.step(now, meas)
            frames = self.frames.setpoint_frames(
                commands.actuator_forces.tolist() + commands.motor_torques.tolist(), state_request,
                commands.actuator_velocity_refs.tolist())
        else:
            self.stats.not_computed += 1
            frames = self.frames.setpoint_frames(self._zero_setpoints, state_request)

        if pressed or self._estop_relayed:
            frames += self._relay_estop(number, pressed)
        for drive, command in sup.drive_commands:
            frames.append(self.frames.drive_command(drive, command))
        if number % STATUS_EVERY == 0:
            frames += self.frames.status(self._status_values(number, sup, commands))
        if number % HEARTBEAT_EVERY == 0:
            frames += self.frames.heartbeats(NodeState.OPERATIONAL)
        return CycleResult(frames, sup, commands, meas)

    def _relay_estop(self, number: int, pressed: bool) -> list:
        """The joystick's e-stop button reaches the drives on every bus as ESTOP frames.

        Sent at once on the press, repeated every 100 ms while held (a drive that
        reboots meanwhile still hears it), and one release frame afterwards.
        """
        if pressed:
            due = not self._estop_relayed or number - self._estop_sent_at >= HEARTBEAT_EVERY
            if not due:
                return []
            self._estop_relayed, self._estop_sent_at = True, number
            return self.frames.estop(True, self._gateway_node_id)
        if self._estop_relayed:
            self._estop_relayed = False
            return self.frames.estop(False, self._gateway_node_id)
        return []

    # -- helpers -------------------------------------------------------------------
    def _collision_recent(self, number: int) -> bool:
        """An ID collision heard within the last second (the intruder may still be there)."""
        total = self.store.collision_count
        if total != self._collisions_seen:
            self._collisions_seen, self._collision_cycle = total, number
        return self._collision_cycle is not None and number - self._collision_cycle < self.rate_hz

    def drive_states(self) -> dict[str, int | None]:
        """Each drive's last reported DriveState (None: no feedback yet)."""
        return {name: (state.integer_value() if feedback.received else None)
                for name, feedback, state in zip(self._drive_names, self._feedback, self._drive_state)}

    def _build_measurements(self, number: int, sup: SupervisorOutputs, joystick: bool) -> Measurements:
        """From the latest feedback of every drive (all heard) and IMU_ACCEL, the wrenches and the joystick."""
        stale = self._stale_cycles
        ft_fresh = self._ft.fresh(number, stale)
        handle_fresh = self._handle.fresh(number, stale)
        # every vector in one array, the fields are views of it: positions and velocities J1..J6,
        # each drive's effort (load cells J1-J3, motor torques J4-J6), the IMU's specific force,
        # then the F/T sensor's and the handle's wrenches and the joystick's axes (zero when stale)
        x = np.empty(_MEASURED)
        out = x  # written element by element (in the compiled module: through a typed view)
        k = 0
        for signal in self._measured:
            out[k] = signal.value()
            k += 1
        for signal in self._ft_fields:
            out[k] = signal.value() if ft_fresh else 0.0
            k += 1
        for signal in self._handle_fields:
            out[k] = signal.value() if handle_fresh else 0.0
            k += 1
        space = JoystickMode.CARTESIAN
        deadman = False
        mode = _CONTROL_MODE[sup.mode]
        if mode is Mode.INSERTION and not (ft_fresh and handle_fresh):
            mode = Mode.HOLD  # no insertion on stale contact or operator forces
        if joystick:
            for signal in self._axes:
                out[k] = signal.value()
                k += 1
            axes = tuple(x[33:39].tolist())
            _, _, control_space, deadman_button = self._joystick_buttons
            space = JoystickMode.JOINT if control_space.integer_value() else JoystickMode.CARTESIAN
            deadman = self._lever_released(number, sup.phase is Phase.RUNNING and mode is Mode.POSITION
                                           and deadman_button.integer_value() != 0, axes)
        else:
            while k < _MEASURED:
                out[k] = 0.0
                k += 1
            self._lever_released(number, False, None)
        return Measurements(
            q=x[0:6],
            qd=x[6:12],
            load_cells=x[12:15],
            motor_torques=x[15:18],
            ft_wrench=x[21:27],
            handle_wrench=x[27:33],
            accel=x[18:21],
            joystick=x[33:39],
            joystick_mode=space,
            deadman=deadman,
            mode=mode,
        )

    def _lever_released(self, number: int, permitted: bool, axes) -> bool:
        """The zero-position interlock's verdict; its transitions go to the event log."""
        interlock = self.interlock
        was_waiting = interlock.waiting
        released = interlock.step(permitted, axes)
        if interlock.waiting != was_waiting:
            now = number / self.rate_hz
            event = ("joystick interlock: lever off neutral, holding" if interlock.waiting
                     else "joystick interlock: lever at neutral, released" if released
                     else "joystick interlock: motion no longer permitted")
            self.stats.events.append((now, event))
            log.info("cycle %d: %s", number, event)
        return released

    def _status_values(self, number: int, sup: SupervisorOutputs, commands: Commands | None) -> dict:
        if sup.phase is Phase.WAIT_NODES or sup.phase is Phase.ENABLING:
            mode = StatusMode.STARTUP
        elif sup.phase is Phase.DISABLED:
            mode = StatusMode.DISABLED
        elif sup.phase is Phase.SAFE_HOLD:
            mode = StatusMode.FAULT
        else:
            mode = STATUS_MODE[sup.mode]
        f = sup.faults
        # the last joint's source (no negative index: the compiled module does not wrap indices around)
        sources = commands.friction_source if commands is not None else ()
        source = sources[len(sources) - 1] if sources else "none"
        tracking = min(commands.tracking_error, 6.5535) if commands is not None else 0.0
        return {
            "Mode": mode, "Cycle": number & 0xFFFFFFFF,
            "FaultStaleFeedback": int("stale_feedback" in f), "FaultHeartbeat": int("heartbeat" in f),
            "FaultEStop": int("estop" in f), "FaultE2E": int(any(self.store.dropped.values())),
            "FaultDrive": int("drive" in f), "FaultOverrun": 0,
            "FaultLimit": int(commands is not None and any(commands.saturated.tolist())),
            "FaultContact": int(commands is not None and commands.in_contact),
            "FrictionMode": FRICTION_MODE.get(str(source), FrictionMode.NONE),
            "TrackingError": tracking,
        }


_MEASURED = 39  # the measurement vector: q, qd (6 each), efforts (6), accel (3), two wrenches, the joystick (6 each)
