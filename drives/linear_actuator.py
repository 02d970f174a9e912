"""Linear-actuator drive node (LA_A, LA_B, LA_J3): gear-motor + roller screw + load cell.

Consumes SP_x (ForceSetpoint, N at the load cell), produces FB_x with the joint
encoder and the load-cell force, and each physics step turns the applied setpoint
into a motor torque through the PI force loop (`force_loop`). In every state but
ENABLED it takes the safe action (default: brake on, zero torque).

Transmission numbers come from the robot model's custom numerics (`la_a_lead`,
`la_a_gear_ratio`, `la_a_max_force`, `la_a_reflected_mass`, ...) through
`LinearActuatorConfig.from_mujoco`, or are passed directly to `from_numbers`.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from heavylift.dbc import Protocol
from heavylift.dbc.machine import Drive
from heavylift.drives.force_loop import ForceLoop, ForceLoopConfig
from heavylift.drives.io import ActuatorCommand, LinearActuatorSensors
from heavylift.drives.model_numbers import numbers_from_model
from heavylift.drives.node import DriveNode, NodeConfig
from heavylift.drives.safe_action import PositionHoldConfig
from heavylift.drives.screw_friction import ScrewFriction, ScrewFrictionConfig
from heavylift.drives.state_machine import Event
from heavylift.drives.stuck_signal import StuckSignal


@dataclass(frozen=True)
class LinearActuatorConfig:
    """reflected_mass [kg]: motor + screw inertia seen at the nut (for the hold
    gains); force_loop: transmission, limits and gains; node: bus-side settings."""

    force_loop: ForceLoopConfig
    reflected_mass: float = 10_000.0
    node: NodeConfig = field(default_factory=NodeConfig)
    # identical load-cell readings in a row that mean a stuck amplifier/ADC (drives/stuck_signal.py);
    # None: no check. Off by default: only a host whose load cell really carries noise may enable it
    stuck_load_cell_samples: int | None = None
    # learned friction feed-forward of the screw (drives/screw_friction.py); None: the force
    # loop alone rejects the friction, as in the paper
    screw_friction: ScrewFrictionConfig | None = None

    @classmethod
    def from_numbers(cls, lead_m: float, gear_ratio: float, max_force: float, *, reflected_mass: float = 10_000.0,
                     load_mass: float | None = None, node: NodeConfig | None = None, **force_loop) -> "LinearActuatorConfig":
        """load_mass [kg]: the arm's inertia reflected to this actuator, if known; it
        sets the force loop's design plant gain m_load / (m_load + m_reflected),
        the share of the nut force that reaches the load cell while accelerating."""
        if load_mass is not None and "plant_gain" not in force_loop:
            force_loop["plant_gain"] = load_mass / (load_mass + reflected_mass)
        loop = ForceLoopConfig(lead_m=lead_m, gear_ratio=gear_ratio, max_force=max_force, **force_loop)
        return cls(force_loop=loop, reflected_mass=reflected_mass, node=node or NodeConfig())

    @classmethod
    def from_mujoco(cls, model, prefix: str, *, screw_friction: bool = False, **overrides) -> "LinearActuatorConfig":
        """Read `<prefix>_lead`, `_gear_ratio`, `_max_force`, `_reflected_mass` from
        a mujoco.MjModel's custom numerics (prefix: the drive's model actuator, e.g. la_a).
        screw_friction: also enable the screw's friction feed-forward, starting from the
        drive's stored `_screw_coulomb`, `_screw_load_slope`, `_screw_viscous` and
        `_screw_breakaway_ratio`. Missing numerics raise KeyError naming them; keyword
        overrides win."""
        keys = {"lead": "lead_m", "gear_ratio": "gear_ratio", "max_force": "max_force",
                "reflected_mass": "reflected_mass"}
        config = cls.from_numbers(**numbers_from_model(model, prefix, keys, overrides))
        if not screw_friction:
            return config
        stored = numbers_from_model(model, prefix, {
            "screw_coulomb": "coulomb_n", "screw_load_slope": "load_slope", "screw_viscous": "viscous_ns_per_m",
            "screw_breakaway_ratio": "breakaway_ratio"}, {})
        return dataclasses.replace(config, screw_friction=ScrewFrictionConfig(**stored))


class LinearActuatorDrive(DriveNode):
    KIND = "linear_actuator"

    def __init__(self, drive: Drive, protocol: Protocol, config: LinearActuatorConfig):
        hold = config.node.hold or PositionHoldConfig.for_inertia(config.reflected_mass, frequency_hz=5.0)
        super().__init__(drive, protocol, config.node, hold)
        self.config = config
        self.loop = ForceLoop(config.force_loop)
        self._torque_per_newton = config.force_loop.torque_per_newton
        self._max_torque = config.force_loop.max_torque
        n = config.stuck_load_cell_samples
        self.load_cell_check = StuckSignal(n) if n else None
        self.friction = ScrewFriction(config.screw_friction) if config.screw_friction is not None else None
        self._loop_limited = False
        self._command = ActuatorCommand(0.0, True)

    def measured_effort(self) -> float:
        return self._sensors.load_cell_force if self._sensors is not None else 0.0

    def control_step(self, now: float, sensors: LinearActuatorSensors) -> ActuatorCommand:
        s = sensors  # the record, with its fields typed when compiled
        dt = self._begin_step(now, s)
        self._check_load_cell(now, s)
        if self.machine.follows_setpoint and self.setpoint is not None:
            if self._start_following():
                self.loop.reset(s.load_cell_force)
            if dt > 0:
                friction = 0.0
                if self.friction is not None:
                    # a limited output leaves the integrator short of the friction: nothing to learn
                    friction = self.friction.step(dt, s.stroke_velocity, self.reference, s.load_cell_force,
                                                  self.loop.integral_force, learning=not self._loop_limited)
                out = self.loop.step(dt, self.setpoint, s.load_cell_force, s.stroke_velocity, friction)
                self._loop_limited = out.torque_limited or out.rate_limited
                self._flag_overload |= out.force_limited or out.torque_limited
                self._flag_rate |= out.rate_limited
            self._command = ActuatorCommand(self.loop.torque, False)
            return self._command
        force, brake = self._safe_effort(s.stroke, s.stroke_velocity, s.load_cell_force)
        torque = force * self._torque_per_newton
        self._flag_overload |= abs(torque) > self._max_torque
        torque = max(-self._max_torque, min(self._max_torque, torque))
        self._command = ActuatorCommand(torque, brake)
        return self._command

    def _check_load_cell(self, now: float, sensors: LinearActuatorSensors) -> None:
        """A stuck load cell is a sensor fault (FAULT, brake). Checked while the drive follows
        setpoints: that is when the force loop acts on it."""
        check = self.load_cell_check
        if check is None:
            return
        if not self.machine.follows_setpoint:
            check.reset()
            return
        if check.step(sensors.load_cell_force):
            self.diagnostics.stuck_load_cell += 1
            self._event(now, Event.SENSOR_FAULT)
            check.reset()

    @property
    def command(self) -> ActuatorCommand:
        return self._command


def replace_node(config: LinearActuatorConfig, **node_changes) -> LinearActuatorConfig:
    """A copy of config with some NodeConfig fields changed (e.g. safe_action)."""
    return dataclasses.replace(config, node=dataclasses.replace(config.node, **node_changes))
