"""Feed-forward gravity compensation from the base accelerometer.

The accelerometer measures specific force f = a - g (sensor frame). The arm,
riding on the base, feels the effective gravity g_eff = g - a = -f, so
``g_base = -R_base_imu f`` compensates deck tilt *and* heave/surge/sway
accelerations (it does not model the base's rotational rates; those effects are
second order at ship roll rates).

The signal is low-passed (first order, exact discretisation for any dt) with a
default cutoff of 2 Hz: ship motion lives below ~0.3 Hz (wave periods of 3-20 s),
where the filter's phase lag is < 9 deg; structural vibration at 5-9 Hz, which
the accelerometer picks up through the base, is attenuated by 8-13 dB and must
not be fed back as torque at the resonance. The filter is seeded with the first
sample so the arm does not start with zero gravity compensation.
"""
from __future__ import annotations

import math

import numpy as np

from .rigid_model import RigidModel

DEFAULT_ACCEL_CUTOFF_HZ = 2.0


class LowPass:
    """First-order low-pass, y += (1 - exp(-2 pi fc dt)) (x - y)."""

    def __init__(self, cutoff_hz: float):
        if not cutoff_hz > 0:
            raise ValueError(f"low-pass cutoff must be > 0 Hz, got {cutoff_hz}")
        self.cutoff_hz = cutoff_hz
        self._y: np.ndarray | None = None
        self._gains: dict[float, float] = {}  # gain per dt, for cutoff _fc
        self._fc = cutoff_hz

    @property
    def value(self):
        return None if self._y is None else self._y.copy()

    def reset(self, value=None) -> None:
        self._y = None if value is None else np.array(value, dtype=float)

    def step(self, dt: float, x) -> np.ndarray:
        return self._update(dt, x).copy()

    def _update(self, dt: float, x) -> np.ndarray:
        """step() without the copy: the filter's own state, for callers that only read it."""
        x = np.asarray(x, dtype=float)
        if self._y is None:
            self._y = x.copy()
        else:
            if not dt > 0:
                raise ValueError(f"low-pass dt must be > 0 s, got {dt}")
            if self.cutoff_hz != self._fc:
                self._fc, self._gains = self.cutoff_hz, {}
            gain = self._gains.get(dt)
            if gain is None:  # a handful of dt values in practice (the period, rounded): exp() once each
                gain = 1.0 - np.exp(-2.0 * np.pi * self.cutoff_hz * dt)
                if len(self._gains) < 64:
                    self._gains[dt] = gain
            self._y += gain * (x - self._y)
        return self._y


class AccelGravity:
    """Filtered effective gravity in the base frame from the IMU specific force."""

    def __init__(self, cutoff_hz: float = DEFAULT_ACCEL_CUTOFF_HZ, imu_rotation=None):
        self.filter = LowPass(cutoff_hz)
        self.imu_rotation = np.eye(3) if imu_rotation is None else np.asarray(imu_rotation, dtype=float)

    def step(self, dt: float, specific_force) -> np.ndarray:
        f = np.asarray(specific_force, dtype=float)
        if f.shape != (3,) or not all(map(math.isfinite, f.tolist())):  # = np.isfinite(f).all(), cheaper
            raise ValueError(f"accelerometer specific force must be 3 finite values, got {f}")
        return -(self.imu_rotation @ self.filter._update(dt, f))  # a new array: the state is only read


class GravityCompensation:
    """tau_g(q, f): torques that hold the rigid model against the effective gravity."""

    def __init__(self, model: RigidModel, cutoff_hz: float = DEFAULT_ACCEL_CUTOFF_HZ, imu_rotation=None):
        self.model = model
        self.gravity = AccelGravity(cutoff_hz, imu_rotation)
        self.g_base = np.array([0.0, 0.0, -9.81])

    def step(self, dt: float, q, specific_force) -> np.ndarray:
        self.g_base = self.gravity.step(dt, specific_force)
        return self.model.gravity_torque(q, self.g_base)
