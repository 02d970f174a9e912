"""One gateway cycle: received frames in, frames to send out. No I/O.

`on_frame` files every received frame in the input store. A SYNC with a new cycle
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
from heavylift.gateway.config import GatewayConfig
from heavylift.gateway.frames import FrameBuilder
from heavylift.gateway.inputs import InputStore
from heavylift.gateway.joystick_interlock import ZeroPositionInterlock
from heavylift.gateway.supervision import (DRIVES, MODE_NONE, ControlMode, Phase, Supervisor, SupervisorInputs,
                                 SupervisorOutputs)

log = logging.getLogger("heavylift.gateway")

JOINT_FEEDBACK = ("FB_LA_A", "FB_LA_B", "FB_LA_J3", "FB_DD_J4", "FB_DD_J5", "FB_DD_J6")  # J1..J6 encoders
SENSOR_NODES = ("IMU", "JOYSTICK", "HANDLE", "FTS")
STATUS_EVERY = 10  # cycles: CTRL_STATUS at 100 Hz with a 1 kHz cycle
HEARTBEAT_EVERY = 100  # cycles: 10 Hz heartbeats
NODE_OPERATIONAL = 5
GATEWAY_NODE_ID = 0x01
MODE_CODE = {ControlMode.POSITION: 1, ControlMode.INSERTION: 2, ControlMode.HOLD: 3}
FRICTION_CODE = {"none": 0, "observer": 1, "feedforward": 2}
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
    def __init__(self, protocol: Protocol, config: GatewayConfig, controller: Controller):
        self.protocol = protocol
        self.config = config
        self.controller = controller
        self.rate_hz = config.controller.rate_hz
        sup = config.supervision
        self.store = InputStore(protocol)
        self.supervisor = Supervisor(hold_before_disable_s=sup.hold_before_disable_s)
        self.frames = FrameBuilder(protocol, force_limit_n=config.limits.force_setpoint_n,
                                   torque_limit_nm=config.limits.torque_setpoint_nm)
        self.stats = CycleStats()
        self.cycle: int | None = None
        self.stop_requested = False
        self._heartbeat_cycles = max(1, round(sup.heartbeat_timeout_s * self.rate_hz))
        self._stale_cycles = sup.feedback_stale_cycles
        self._nodes = tuple(n for n in protocol.nodes if n not in ("GATEWAY",))
        self._estop_frame = False
        self._estop_relayed = False
        self._estop_sent_at = 0
        self._collisions_seen = 0
        self._collision_cycle: int | None = None
        self.interlock = ZeroPositionInterlock()
        # stream names per cycle input, spelled once (no f-strings in the 1 kHz path)
        self._heartbeat_streams = tuple((n, f"HB_{n}") for n in self._nodes)
        self._feedback_streams = tuple((d, f"FB_{d}") for d in DRIVES)
        self._joystick_max_age = max(self._stale_cycles, round(0.05 * self.rate_hz))
        assert tuple(f for _, f in self._feedback_streams) == JOINT_FEEDBACK  # J1..J6 = drive order

    # -- input -----------------------------------------------------------------
    def on_frame(self, bus: str, msg: can.Message) -> CycleResult | None:
        """File one received frame; a new SYNC runs the cycle and returns its result."""
        cycle = self.cycle if self.cycle is not None else -1
        name = self.store.accept(bus, msg.arbitration_id, bytes(msg.data), cycle=cycle, timestamp=msg.timestamp,
                                 extended=msg.is_extended_id, is_fd=msg.is_fd, error_frame=msg.is_error_frame,
                                 remote=msg.is_remote_frame)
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
        joy = get("JOYSTICK")
        joystick = joy.values if joy is not None and number - joy.cycle <= self._joystick_max_age else None
        pressed = bool(joystick and joystick["EStopButton"])
        hb = self._heartbeat_cycles
        nodes_alive = {n: (x := get(k)) is not None and number - x.cycle <= hb for n, k in self._heartbeat_streams}
        feedback = [get(k) for _, k in self._feedback_streams]
        drive_states, feedback_fresh = {}, {}
        for (d, _), x in zip(self._feedback_streams, feedback):
            if x is None:
                drive_states[d], feedback_fresh[d] = None, False
            else:
                drive_states[d], feedback_fresh[d] = x.values["DriveState"], number - x.cycle <= stale
        imu = get("IMU_ACCEL")
        inputs = SupervisorInputs(
            now=now,
            nodes_alive=nodes_alive,
            drive_states=drive_states,
            feedback_fresh=feedback_fresh,
            estop=self._estop_frame or pressed,
            mode_request=joystick["ModeRequest"] if joystick else MODE_NONE,
            sensors_fresh={"IMU_ACCEL": imu is not None and number - imu.cycle <= stale},
            id_collision=self._collision_recent(number),
        )
        if self.stop_requested:
            self.supervisor.force_safe_hold(now)
        sup = self.supervisor.step(inputs)
        for event in sup.events:
            self.stats.events.append((now, event))
            log.info("cycle %d: %s", number, event)

        meas = None if imu is None or None in feedback else self._build_measurements(number, sup, joystick, feedback,
                                                                                      imu)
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
            frames = self.frames.setpoint_frames(_ZERO_SETPOINTS, sup.state_request)

        if pressed or self._estop_relayed:
            frames += self._relay_estop(number, pressed)
        for drive, command in sup.drive_commands:
            frames.append(self.frames.drive_command(drive, command))
        if number % STATUS_EVERY == 0:
            frames += self.frames.status(self._status_values(number, sup, commands))
        if number % HEARTBEAT_EVERY == 0:
            frames += self.frames.heartbeats(NODE_OPERATIONAL)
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
            return self.frames.estop(True, GATEWAY_NODE_ID)
        if self._estop_relayed:
            self._estop_relayed = False
            return self.frames.estop(False, GATEWAY_NODE_ID)
        return []

    # -- helpers -------------------------------------------------------------------
    def _fresh(self, name: str, number: int, max_age: int) -> dict | None:
        latest = self.store.get(name)
        if latest is None or number - latest.cycle > max_age:
            return None
        return latest.values

    def _alive(self, node: str, number: int) -> bool:
        return self._fresh(f"HB_{node}", number, self._heartbeat_cycles) is not None

    def _collision_recent(self, number: int) -> bool:
        """An ID collision heard within the last second (the intruder may still be there)."""
        total = self.store.collisions.total()
        if total != self._collisions_seen:
            self._collisions_seen, self._collision_cycle = total, number
        return self._collision_cycle is not None and number - self._collision_cycle < self.rate_hz

    def drive_states(self) -> dict[str, int | None]:
        return {d: self._drive_state(d) for d in DRIVES}

    def _drive_state(self, drive: str) -> int | None:
        latest = self.store.get(f"FB_{drive}")
        return None if latest is None else latest.values["DriveState"]

    def _measurements(self, number: int, sup: SupervisorOutputs, joystick: dict | None) -> Measurements | None:
        fb = [self.store.get(n) for n in JOINT_FEEDBACK]
        imu = self.store.get("IMU_ACCEL")
        if any(f is None for f in fb) or imu is None:
            return None
        return self._build_measurements(number, sup, joystick, fb, imu)

    def _build_measurements(self, number: int, sup: SupervisorOutputs, joystick: dict | None, fb: list,
                            imu) -> Measurements:
        """fb: the latest FB_* of J1..J6 (all present), imu: the latest IMU_ACCEL."""
        get = self.store.latest.get
        stale = self._stale_cycles
        ft = get("FT_WRENCH")
        ft = ft.values if ft is not None and number - ft.cycle <= stale else None
        handle = get("HANDLE_WRENCH")
        handle = handle.values if handle is not None and number - handle.cycle <= stale else None
        v0, v1, v2, v3, v4, v5 = (f.values for f in fb)
        a = imu.values
        # every vector in one array (one conversion), the fields are views of it
        flat = [v0["Position"], v1["Position"], v2["Position"], v3["Position"], v4["Position"], v5["Position"],
                v0["Velocity"], v1["Velocity"], v2["Velocity"], v3["Velocity"], v4["Velocity"], v5["Velocity"],
                v0["LoadCellForce"], v1["LoadCellForce"], v2["LoadCellForce"],
                v3["MotorTorque"], v4["MotorTorque"], v5["MotorTorque"],
                a["AccelX"], a["AccelY"], a["AccelZ"]]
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
            mode = 0
        elif sup.phase is Phase.DISABLED:
            mode = 4
        elif sup.phase is Phase.SAFE_HOLD:
            mode = 5
        else:
            mode = MODE_CODE[sup.mode]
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
            "FrictionMode": FRICTION_CODE.get(str(source), 0),
            "TrackingError": tracking,
        }


_ZERO_SETPOINTS = (0.0,) * len(DRIVES)
_ZERO6 = (0.0,) * 6


def _wrench_list(values: dict) -> tuple:
    return (values["ForceX"], values["ForceY"], values["ForceZ"],
            values["TorqueX"], values["TorqueY"], values["TorqueZ"])


def _wrench(values: dict | None) -> np.ndarray:
    if values is None:
        return np.zeros(6)
    return np.array([values["ForceX"], values["ForceY"], values["ForceZ"],
                     values["TorqueX"], values["TorqueY"], values["TorqueZ"]])
