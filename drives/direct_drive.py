"""Motor model of a direct-drive joint motor: torque command -> motor torque.

The drive's current loop is much faster than anything else in the system, so it
is modelled as what it looks like from outside: a first-order lag (time constant
about 1 ms, the closed current-loop bandwidth of ~160 Hz) after a current limit,
which is the torque limit. Discretised exactly (exp(-dt/T)), so any physics step
from 0.1 to 1 ms gives the same response.

Optional torque ripple (commutation/cogging): a multiplicative sin of the rotor
angle, `ripple_fraction * tau * sin(ripple_periods * theta)`. It is applied to the
torque delivered to the joint but not to the *reported* torque, because the
drive reports what its current measurement says (tau = kt * i) and ripple is not
visible in the current.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class MotorModelConfig:
    max_torque: float  # N m, the current limit times kt
    time_constant_s: float = 1e-3
    ripple_fraction: float = 0.0
    ripple_periods: float = 0.0  # ripple periods per revolution (e.g. pole pairs * 6)

    def __post_init__(self):
        if not (math.isfinite(self.max_torque) and self.max_torque > 0):
            raise ValueError(f"MotorModelConfig.max_torque must be finite and > 0, got {self.max_torque}")
        if not self.time_constant_s >= 0:
            raise ValueError(f"MotorModelConfig.time_constant_s must be >= 0, got {self.time_constant_s}")
        if not 0 <= self.ripple_fraction < 1:
            raise ValueError(f"MotorModelConfig.ripple_fraction must be in [0, 1), got {self.ripple_fraction}")


class MotorOutput:
    """torque: delivered to the joint, ripple included [N m]; measured_torque: what the
    current measurement reports [N m]; limited: the command exceeded max_torque."""

    def __init__(self, torque: float, measured_torque: float, limited: bool):
        self.torque = torque
        self.measured_torque = measured_torque
        self.limited = limited


class MotorModel:
    def __init__(self, config: MotorModelConfig):
        self.config = config
        # the configuration's numbers, read once (this runs every physics step)
        self._max_torque = config.max_torque
        self._time_constant_s = config.time_constant_s
        self._ripple_fraction = config.ripple_fraction
        self._ripple_periods = config.ripple_periods
        self._torque = 0.0

    @property
    def measured_torque(self) -> float:
        return self._torque

    def reset(self) -> None:
        self._torque = 0.0

    def step(self, dt: float, torque_command: float, rotor_angle: float = 0.0) -> MotorOutput:
        max_torque = self._max_torque
        limited = abs(torque_command) > max_torque
        target = max(-max_torque, min(max_torque, torque_command))
        if dt > 0:
            alpha = 1.0 if self._time_constant_s == 0 else 1.0 - math.exp(-dt / self._time_constant_s)
            self._torque += alpha * (target - self._torque)
        delivered = self._torque
        if self._ripple_fraction:
            delivered += self._ripple_fraction * self._torque * math.sin(self._ripple_periods * rotor_angle)
        return MotorOutput(delivered, self._torque, limited)
