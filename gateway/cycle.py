"""One gateway cycle: received frames in, frames to send out. No I/O.

`on_frame` files every received frame, given as its raw fields (flags:
heavylift.dbc.frame_flags), in the input store (`on_message` takes a Message). A SYNC with a new cycle
number (from whichever bus carries it first) runs the cycle: the latest valid
feedback becomes the controller's measurements, the supervisor decides what the
drives may do, and the result is a list of (bus, can.Message) to send within the
cycle. The gateway's clock is the SYNC cycle count, so simulated and real runs
compute identically and tests need no sleeps.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import can
import numpy as np

from heavylift.control.controller import Commands, Controller, JoystickMode, Measurements, Mode
from heavylift.dbc import Protocol
from heavylift.dbc.frame_flags import FLAG_ERROR, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE, message_flags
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


@dataclass(frozen=True)
class CycleResult:
    frames: list[tuple[str, can.Message]]
    supervisor: SupervisorOutputs
    commands: Commands | None
    measurements: Measurements | None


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
        # stream names per cycle input, spelled once (no f-strings in the 1 kHz path)
        self._heartbeat_streams = tuple((n, f"HB_{n}") for n in self._nodes)
        # each drive's state, and the joints' encoders: J1..J6 in the order the controller takes them
        self._drive_streams = tuple((d.name, d.feedback) for d in machine.drives)
        self._encoder_streams = machine.encoder_feedback
        self._effort_streams = tuple((d.feedback, d.effort_signal) for d in machine.drives)
        self._zero_setpoints = (0.0,) * len(machine.drives)
        if len(self._encoder_streams) != 6:
            raise ValueError(f"the controller takes six joints; {machine.source.name} has {machine.joint_names}")
        self._imu_stream, self._joystick_stream, self._handle_stream, self._ft_stream = (
            machine.sensor(n).message for n in ("IMU", "JOYSTICK", "HANDLE", "FTS"))
        self._joystick_max_age = max(self._stale_cycles, round(0.05 * self.rate_hz))

    # -- input -----------------------------------------------------------------
    def on_message(self, bus: str, msg: can.Message) -> CycleResult | None:
        """`on_frame` for a python-can Message."""
        return self.on_frame(bus, msg.timestamp, msg.arbitration_id, bytes(msg.data), message_flags(msg))

    def on_frame(self, bus: str, timestamp: float, frame_id: int, data: bytes, flags: int) -> CycleResult | None:
        """File one received frame; a new SYNC runs the cycle and returns its result."""
        cycle = self.cycle if self.cycle is not None else -1
        name = self.store.accept(bus, frame_id, data, cycle=cycle, timestamp=timestamp,
                                 extended=bool(flags & FLAG_EXTENDED), is_fd=bool(flags & FLAG_FD),
                                 error_frame=bool(flags & FLAG_ERROR), remote=bool(flags & FLAG_REMOTE))
        if name == "ESTOP":
            self._estop_frame = bool(self.store.latest["ESTOP"].values["EStopActive"])
        elif name == "SYNC":
            number = self.store.latest["SYNC"].values["SyncCycle"]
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
        latest = self.store.latest
        get = latest.get
        stale = self._stale_cycles
        joy = get(self._joystick_stream)
        joystick = joy.values if joy is not None and number - joy.cycle <= self._joystick_max_age else None
        pressed = bool(joystick and joystick["EStopButton"])
        hb = self._heartbeat_cycles
        nodes_alive = {n: (x := get(k)) is not None and number - x.cycle <= hb for n, k in self._heartbeat_streams}
        feedback = [get(k) for _, k in self._drive_streams]
        drive_states, feedback_fresh = {}, {}
        for (d, _), x in zip(self._drive_streams, feedback):
            if x is None:
                drive_states[d], feedback_fresh[d] = None, False
            else:
                drive_states[d], feedback_fresh[d] = x.values["DriveState"], number - x.cycle <= stale
        imu = get(self._imu_stream)
        inputs = SupervisorInputs(
            now=now,
            nodes_alive=nodes_alive,
            drive_states=drive_states,
            feedback_fresh=feedback_fresh,
            estop=self._estop_frame or pressed,
            mode_request=joystick["ModeRequest"] if joystick else ModeRequest.NONE,
            sensors_fresh={self._imu_stream: imu is not None and number - imu.cycle <= stale},
            id_collision=self._collision_recent(number),
        )
        if self.stop_requested:
            self.supervisor.force_safe_hold(now)
        sup = self.supervisor.step(inputs)
        for event in sup.events:
            self.stats.events.append((now, event))
            log.info("cycle %d: %s", number, event)
        for warning in sup.warnings:
            self.stats.events.append((now, warning))
            log.warning("cycle %d: %s", number, warning)

        meas = None if imu is None or None in feedback else self._build_measurements(number, sup, joystick, imu)
        commands = None
        if meas is not None:
            if sup.phase is not Phase.RUNNING:
                self.controller.restart(meas.q)  # braked or re-enabling: bumpless when it runs again
            commands = self.controller.step(now, meas)
            frames = self.frames.setpoint_frames(
                commands.actuator_forces.tolist() + commands.motor_torques.tolist(), sup.state_request,
                commands.actuator_velocity_refs.tolist())
        else:
            self.stats.not_computed += 1
            frames = self.frames.setpoint_frames(self._zero_setpoints, sup.state_request)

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
        total = self.store.collisions.total()
        if total != self._collisions_seen:
            self._collisions_seen, self._collision_cycle = total, number
        return self._collision_cycle is not None and number - self._collision_cycle < self.rate_hz

    def drive_states(self) -> dict[str, int | None]:
        """Each drive's last reported DriveState (None: no feedback yet)."""
        get = self.store.get
        return {d: (None if (x := get(k)) is None else x.values["DriveState"]) for d, k in self._drive_streams}

    def _build_measurements(self, number: int, sup: SupervisorOutputs, joystick: dict | None, imu) -> Measurements:
        """From the latest feedback of every drive (all present) and imu, the latest IMU_ACCEL."""
        get = self.store.latest.get
        stale = self._stale_cycles
        ft = get(self._ft_stream)
        ft = ft.values if ft is not None and number - ft.cycle <= stale else None
        handle = get(self._handle_stream)
        handle = handle.values if handle is not None and number - handle.cycle <= stale else None
        encoders = [get(k).values for k in self._encoder_streams]
        a = imu.values
        # every vector in one array (one conversion), the fields are views of it: positions and
        # velocities J1..J6, then each drive's effort (load cells J1-J3, motor torques J4-J6)
        flat = [v["Position"] for v in encoders]
        flat += [v["Velocity"] for v in encoders]
        flat += [get(k).values[signal] for k, signal in self._effort_streams]
        flat += [a["AccelX"], a["AccelY"], a["AccelZ"]]
        flat += _ZERO6 if ft is None else _wrench_list(ft)
        flat += _ZERO6 if handle is None else _wrench_list(handle)
        space = JoystickMode.CARTESIAN
        deadman = False
        mode = _CONTROL_MODE[sup.mode]
        if mode is Mode.INSERTION and (ft is None or handle is None):
            mode = Mode.HOLD  # no insertion on stale contact or operator forces
        if joystick is not None:
            axes = (joystick["LinVelX"], joystick["LinVelY"], joystick["LinVelZ"],
                    joystick["AngVelX"], joystick["AngVelY"], joystick["AngVelZ"])
            flat += axes
            space = JoystickMode.JOINT if joystick["ControlSpace"] else JoystickMode.CARTESIAN
            deadman = self._lever_released(number, sup.phase is Phase.RUNNING and mode is Mode.POSITION
                                           and bool(joystick["DeadMan"]), axes)
        else:
            flat += _ZERO6
            self._lever_released(number, False, None)
        x = np.array(flat, dtype=float)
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
        source = commands.friction_source[-1] if commands is not None and commands.friction_source else "none"
        tracking = min(commands.tracking_error, 6.5535) if commands is not None else 0.0
        return {
            "Mode": mode, "Cycle": number & 0xFFFFFFFF,
            "FaultStaleFeedback": int("stale_feedback" in f), "FaultHeartbeat": int("heartbeat" in f),
            "FaultEStop": int("estop" in f), "FaultE2E": int(self.store.dropped.total() > 0),
            "FaultDrive": int("drive" in f), "FaultOverrun": 0,
            "FaultLimit": int(commands is not None and bool(np.any(commands.saturated))),
            "FaultContact": int(commands is not None and commands.in_contact),
            "FrictionMode": FRICTION_MODE.get(str(source), FrictionMode.NONE),
            "TrackingError": tracking,
        }


_ZERO6 = (0.0,) * 6


def _wrench_list(values: dict) -> tuple:
    return (values["ForceX"], values["ForceY"], values["ForceZ"],
            values["TorqueX"], values["TorqueY"], values["TorqueZ"])
