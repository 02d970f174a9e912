"""Direct-drive motor node (DD_J4, DD_J5, DD_J6).

Consumes SP_x (TorqueSetpoint, N m), produces FB_x with the joint encoder and the
motor torque from the drive's current measurement, and each physics step passes
the applied setpoint (or the safe action's torque) through the motor model
(`direct_drive`: current-loop lag, torque limit, optional ripple). The returned
ActuatorCommand.motor_torque is the torque the plant applies to the joint.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from heavylift.dbc import Protocol
from heavylift.dbc.machine import Drive
from heavylift.drives.direct_drive import MotorModel, MotorModelConfig
from heavylift.drives.encoder_check import EncoderCheck, EncoderCheckConfig
from heavylift.drives.io import ActuatorCommand, DirectDriveSensors
from heavylift.drives.model_numbers import numbers_from_model
from heavylift.drives.node import DriveNode, NodeConfig
from heavylift.drives.safe_action import PositionHoldConfig
from heavylift.drives.state_machine import Event


@dataclass(frozen=True)
class DirectDriveConfig:
    """motor: limits and current-loop lag; rotor_inertia [kg m^2] (for the default
    hold gains: the hold only has to move the rotor plus what it carries, so it is
    scaled by load_inertia when given); node: bus-side settings."""

    motor: MotorModelConfig
    rotor_inertia: float = 1.0
    load_inertia: float | None = None
    node: NodeConfig = field(default_factory=NodeConfig)
    encoder_check: EncoderCheckConfig = field(default_factory=EncoderCheckConfig)

    @classmethod
    def from_numbers(cls, max_torque: float, *, rotor_inertia: float = 1.0, load_inertia: float | None = None,
                     node: NodeConfig | None = None, **motor) -> "DirectDriveConfig":
        return cls(MotorModelConfig(max_torque=max_torque, **motor), rotor_inertia, load_inertia, node or NodeConfig())

    @classmethod
    def from_mujoco(cls, model, prefix: str, **overrides) -> "DirectDriveConfig":
        """Read `<prefix>_max_torque`, `_rotor_inertia` from a mujoco.MjModel's custom numerics
        (prefix: the drive's model actuator, e.g. dd_j4)."""
        keys = {"max_torque": "max_torque", "rotor_inertia": "rotor_inertia"}
        return cls.from_numbers(**numbers_from_model(model, prefix, keys, overrides))


class DirectDriveDrive(DriveNode):
    KIND = "direct_drive"

    def __init__(self, drive: Drive, protocol: Protocol, config: DirectDriveConfig):
        inertia = config.rotor_inertia + (config.load_inertia or 0.0)
        hold = config.node.hold or PositionHoldConfig.for_inertia(inertia, frequency_hz=5.0)
        super().__init__(drive, protocol, config.node, hold)
        self.config = config
        self.motor = MotorModel(config.motor)
        self.encoder_check = EncoderCheck(config.encoder_check)
        self._command = ActuatorCommand(0.0, True)

    def measured_effort(self) -> float:
        return self.motor.measured_torque

    def control_step(self, now: float, sensors: DirectDriveSensors) -> ActuatorCommand:
        s = sensors  # the record, with its fields typed when compiled
        dt = self._begin_step(now, s)
        self._check_encoder(now, dt, s)
        if self.machine.follows_setpoint and self.setpoint is not None:
            self._start_following()
            wanted, brake = self.setpoint, False
        else:
            wanted, brake = self._safe_effort(s.position, s.velocity, self.motor.measured_torque)
        out = self.motor.step(dt, wanted, s.position if s.finite else 0.0)
        self._flag_overload |= out.limited
        self._command = ActuatorCommand(out.torque, brake)
        return self._command

    def _check_encoder(self, now: float, dt: float, sensors: DirectDriveSensors) -> None:
        """A frozen or implausible encoder is a sensor fault (FAULT, safe action), checked
        while the drive follows setpoints; otherwise the check starts afresh."""
        if sensors.motor_velocity is None or not self.machine.follows_setpoint:
            self.encoder_check.reset()
            return
        if self.encoder_check.step(dt, sensors.position, sensors.motor_velocity):
            self.diagnostics.encoder_faults += 1
            self._event(now, Event.SENSOR_FAULT)
            self.encoder_check.reset()

    @property
    def command(self) -> ActuatorCommand:
        return self._command
