"""The plant host: the machine, its drives' firmware and its sensor nodes, as bus nodes.

It is the SYNC master. Each control cycle it emits SYNC on every bus, every
drive answers with its feedback frame and every sensor node with its sample, all
taken at the SYNC instant; frames it receives go to the drive firmware they are
addressed to; between SYNCs the physics runs in timesteps, each drive closing its
own inner loop on every step. Everything is a pure function of `now` and the
frames given to it: `heavylift sim` runs it in lockstep with the simulated bus,
`heavylift plant` runs it against any python-can bus.

Seams (seams.py): sensor readings pass `sensor_filters`, and each drive's bus
connection its `drive_taps[name]`. A drive's bus side takes its turn at SYNC: it
answers and polls its heartbeat only when it hears the SYNC, so a drive whose tap
drops everything is off the bus (its control loop runs on).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from heavylift.dbc import Protocol
from heavylift.drives.direct_drive_drive import DirectDriveConfig, DirectDriveDrive
from heavylift.drives.io import DirectDriveSensors, Frame, LinearActuatorSensors
from heavylift.drives.linear_actuator import LinearActuatorConfig, LinearActuatorDrive
from heavylift.virtual_bus.plant import seams
from heavylift.virtual_bus.plant.physics import Plant
from heavylift.virtual_bus.plant.sensor_nodes import AccelerometerNode, JoystickNode, SyncMaster, WrenchNode, rotate_into
from heavylift.virtual_bus.plant.sensors import ACCEL, FT_WRENCH, HANDLE_WRENCH, LOAD_CELL, Q, QD, SensorSample

JOYSTICK_PERIOD_S = 0.01
STUCK_LOAD_CELL_SAMPLES = 10  # 10 ms of bit-identical readings: about 1e-17 likely with 20 N of noise on 1 N counts


@dataclass(frozen=True)
class OperatorInput:
    """What the operator does at one instant: joystick axes and buttons, handle wrench (base frame)."""

    axes: np.ndarray
    mode_request: int = 0
    joint_space: bool = False
    deadman: bool = False
    estop: bool = False
    handle_wrench: np.ndarray | None = None


class IdleOperator:
    """Nobody at the controls: no motion command, no handle force."""

    def __call__(self, now: float, plant: Plant) -> OperatorInput:
        return OperatorInput(axes=np.zeros(6))


class PlantHost:
    def __init__(self, protocol: Protocol, plant: Plant, operator=None, *, rate_hz: float = 1000.0,
                 screw_friction: bool = False):
        """screw_friction: the actuator drives feed their screws' friction forward
        (drives/screw_friction.py), from the values the model stores for them."""
        self.protocol = protocol
        self.plant = plant
        self.operator = operator if operator is not None else IdleOperator()
        self.period = 1.0 / rate_hz
        m, d = plant.model, plant.data
        machine = plant.machine
        machine.check_protocol(protocol)
        # the simulated load cells carry noise of many counts, so a stuck one is recognisable
        # (drives/stuck_signal.py); a noise-free plant's would look stuck whenever the load is steady
        sensing = plant.sensors.config
        stuck = STUCK_LOAD_CELL_SAMPLES if sensing.noise and sensing.load_cell_noise > 0 else None

        def drive_node(drive):
            if drive.kind == "linear_actuator":
                config = LinearActuatorConfig.from_mujoco(m, drive.model_actuator, screw_friction=screw_friction)
                return LinearActuatorDrive(drive, protocol, dataclasses.replace(config, stuck_load_cell_samples=stuck))
            return DirectDriveDrive(drive, protocol, DirectDriveConfig.from_mujoco(m, drive.model_actuator))

        self.drive_names = machine.drive_names
        self.drives = {d.name: drive_node(d) for d in machine.drives}
        self._drive_list = tuple(self.drives[name] for name in self.drive_names)  # the plant's channel order
        self._drive_bus = {d.name: d.bus for d in machine.drives}
        # route received frames by ID to the drives that consume them
        self._routes: dict[int, list] = {}
        for drive in self.drives.values():
            for fid in drive.frame_ids:
                self._routes.setdefault(fid, []).append(drive)
        self.sync = SyncMaster(protocol)

        def sensor_node(cls, name):
            sensor = machine.sensor(name)
            return cls(protocol, sensor.message, f"HB_{sensor.name}")

        self.imu = sensor_node(AccelerometerNode, "IMU")
        self.ft = sensor_node(WrenchNode, "FTS")
        self.handle = sensor_node(WrenchNode, "HANDLE")
        self.joystick = sensor_node(JoystickNode, "JOYSTICK")
        self._sensor_nodes = (self.imu, self.ft, self.handle, self.joystick)
        self._sync_id = self.sync.codec.frame_id
        self._handle_site = m.site(machine.sensor("HANDLE").model_site).id
        # per drive, in channel order, what its sensor record is read from: where in the sample its
        # encoder's position and velocity and its load cell sit, the tendon it acts through (-1: none),
        # the dof of its rotor
        joint_index = {j.name: k for k, j in enumerate(machine.joints)}
        encoder_joint = {j.encoder: joint_index[j.name] for j in machine.joints}
        linear = plant.names.linear
        self._position_at = np.array([Q + encoder_joint[n] for n in self.drive_names], dtype=np.intp)
        self._velocity_at = np.array([QD + encoder_joint[n] for n in self.drive_names], dtype=np.intp)
        self._load_cell_at = np.array([LOAD_CELL + linear.index(n) if n in linear else -1 for n in self.drive_names],
                                      dtype=np.intp)
        self._tendon_of = np.array([m.tendon(machine.drive(n).model_tendon).id if machine.drive(n).model_tendon else -1
                                    for n in self.drive_names], dtype=np.intp)
        dofs = [int(i) for i in plant.active_dof]
        self._rotor_dof_of = np.array([dofs[joint_index[machine.drive(n).moves[0]]] for n in self.drive_names],
                                      dtype=np.intp)
        # the MuJoCo state the records read beside the sample (views, stable for the life of the data)
        self._ten_length, self._ten_velocity, self._qvel = d.ten_length, d.ten_velocity, d.qvel
        self._site_xmat = d.site_xmat
        self.sensor_filters: list[seams.SensorFilter] = []
        self.drive_taps: dict[str, list[seams.DriveTap]] = {name: [] for name in self.drives}
        self._next_joystick = 0.0
        self._operator_input = OperatorInput(axes=np.zeros(6))
        self._torques = np.zeros(6)  # the drives' commands, channel order (brakes: 1.0 engaged)
        self._brakes = np.zeros(6)
        self._handle_local = np.zeros(6)  # the handle wrench in the handle site's frame
        self.sample = self.read_sensors(plant.time)
        self.cycle = 0
        self.unrouted = 0
        # the drives' sensor records of one (sample, its time, physics time): SYNC and the control step share them
        self._records_of = None
        self._records_t = self._records_time = 0.0
        self._records = ()

    def read_sensors(self, now: float) -> SensorSample:
        """The plant's sensors at `now`, through the sensor filters."""
        sample = self.plant.read_sensors(now)
        for sensor_filter in self.sensor_filters:
            sample = sensor_filter(now, sample)
        return sample

    # -- bus side ---------------------------------------------------------------
    def start(self, now: float) -> list[tuple[str, Frame]]:
        frames = []
        for name, drive in self.drives.items():
            booted = drive.start(now)
            taps = self.drive_taps[name]
            if taps:
                booted = seams.sends(taps, now, booted)
            frames += [(self._drive_bus[name], f) for f in booted]
        for node in self._sensor_nodes:
            frames += node.heartbeats(now)
        frames += self.sync.heartbeats(now)
        return frames

    def begin_cycle(self, now: float) -> list[tuple[str, Frame]]:
        """SYNC on every bus, then every node's answer sampled at this instant."""
        self.cycle += 1
        frames = self.sync.frames(self.cycle)
        sync_data = frames[0][1].data
        self.sample = self.read_sensors(now)
        records = self._drive_records()
        for k in range(len(self._drive_list)):
            drive = self._drive_list[k]
            taps = self.drive_taps[drive.name]
            if taps and not seams.hears(taps, now, self._sync_id, sync_data):
                continue  # no SYNC heard: no answer, no heartbeat this cycle
            replies = drive.on_frame(now, self._sync_id, sync_data, records[k]) + drive.poll(now)
            if taps:
                replies = seams.sends(taps, now, replies)
            bus = self._drive_bus[drive.name]
            for reply in replies:
                frames.append((bus, reply))
        values = self.sample.values
        frames.append(self.imu.frame(_floats(values, ACCEL, 3)))
        frames.append(self.ft.frame(_floats(values, FT_WRENCH, 6)))
        rotate_into(self._site_xmat[self._handle_site], values[HANDLE_WRENCH:HANDLE_WRENCH + 6], self._handle_local)
        frames.append(self.handle.frame(_floats(self._handle_local, 0, 6)))
        op = self._operator_input = self.operator(now, self.plant)
        if now + 1e-9 >= self._next_joystick:
            self._next_joystick += JOYSTICK_PERIOD_S
            frames.append(self.joystick.frame(op.axes, mode_request=op.mode_request, joint_space=op.joint_space,
                                              deadman=op.deadman, estop=op.estop))
        for node in self._sensor_nodes:
            frames += node.heartbeats(now)
        frames += self.sync.heartbeats(now)
        return frames

    def on_frame(self, now: float, bus: str, frame_id: int, data: bytes, is_fd: bool | None = None) -> list[tuple[str, Frame]]:
        drives = self._routes.get(frame_id)
        if drives is None:
            self.unrouted += 1
            return []
        out = []
        for drive in drives:
            if self._drive_bus[drive.name] != bus:
                continue  # same ID on another bus is another drive's business
            taps = self.drive_taps[drive.name]
            if taps and not seams.hears(taps, now, frame_id, data):
                continue
            replies = drive.on_frame(now, frame_id, data, None, is_fd)
            if taps:
                replies = seams.sends(taps, now, replies)
            out += [(bus, f) for f in replies]
        return out

    # -- physics side --------------------------------------------------------------
    def physics_step(self, now: float) -> None:
        """One plant timestep from `now`: every drive's inner loop, then the physics."""
        sample = self.read_sensors(now) if now != self.sample.t else self.sample
        self.sample = sample
        records = self._drive_records()
        for k in range(len(self._drive_list)):
            drive = self._drive_list[k]
            command = drive.control_step(now, records[k])
            self._torques[k] = command.motor_torque
            self._brakes[k] = 1.0 if command.brake_engaged else 0.0
        self.plant.step_commands(now, self._torques, self._brakes, self._operator_input.handle_wrench)

    def _drive_records(self) -> tuple:
        """The drives' sensor records (channel order) of the current sample, made once per sample
        and physics time."""
        s = self.sample
        if s is not self._records_of or s.t != self._records_t or self.plant.time != self._records_time:
            self._records_of, self._records_t, self._records_time = s, s.t, self.plant.time
            self._records = tuple([self._read_drive_sensors(k, s.values) for k in range(len(self._drive_list))])
        return self._records

    def _read_drive_sensors(self, k: int, values):
        position, velocity = values[self._position_at[k]], values[self._velocity_at[k]]
        load_cell = self._load_cell_at[k]
        if load_cell >= 0:
            t = self._tendon_of[k]
            if t >= 0:  # the base pair: a joint encoder (J1/J2), its own stroke from the motor encoder
                return LinearActuatorSensors(position, velocity, values[load_cell], self._ten_length[t],
                                             self._ten_velocity[t])
            return LinearActuatorSensors(position, velocity, values[load_cell])
        # the drive's back-EMF speed estimate sees the rotor itself, not the encoder
        return DirectDriveSensors(position, velocity, self._qvel[self._rotor_dof_of[k]])


def _floats(values, start: int, n: int) -> list:
    """values[start:start + n] as a list of floats."""
    return [values[start + i] for i in range(n)]
