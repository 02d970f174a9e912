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
from .vecmath import matvec3, read_matrix, read_vector, to_numpy, zeros

DEFAULT_ACCEL_CUTOFF_HZ = 2.0

NAN = float("nan")


class LowPass:
    """First-order low-pass, y += (1 - exp(-2 pi fc dt)) (x - y), of a vector; the first
    sample (or reset(value)) sets its length and seeds it."""

    def __init__(self, cutoff_hz: float):
        if not cutoff_hz > 0:
            raise ValueError(f"low-pass cutoff must be > 0 Hz, got {cutoff_hz}")
        self.cutoff_hz = cutoff_hz
        self.n = 0
        self.y = zeros(0)
        self.primed = False  # y holds a value
        self._gain = 0.0  # for the period _gain_dt and the cutoff _gain_fc
        self._gain_dt = NAN
        self._gain_fc = NAN

    @property
    def value(self):
        return to_numpy(self.y, 0, self.n) if self.primed else None

    def reset(self, value=None) -> None:
        self.primed = False
        if value is not None:
            self._seed(np.asarray(value, dtype=float).ravel())

    def step(self, dt: float, x) -> np.ndarray:
        self.update(dt, np.asarray(x, dtype=float).ravel())
        return self.value

    def update(self, dt: float, x) -> None:
        """step() on a buffer: the filtered value into self.y."""
        if not self.primed:
            self._seed(x)
            return
        if len(x) != self.n:
            raise ValueError(f"low-pass input has {len(x)} values, the filter {self.n}")
        if not dt > 0:
            raise ValueError(f"low-pass dt must be > 0 s, got {dt}")
        if dt != self._gain_dt or self.cutoff_hz != self._gain_fc:  # constant period in practice
            self._gain_dt, self._gain_fc = dt, self.cutoff_hz
            self._gain = 1.0 - math.exp(-2.0 * math.pi * self.cutoff_hz * dt)
        gain = self._gain
        for i in range(self.n):
            self.y[i] += gain * (x[i] - self.y[i])

    def _seed(self, x) -> None:
        if len(x) != self.n:
            self.n = len(x)
            self.y = zeros(self.n)
        for i in range(self.n):
            self.y[i] = x[i]
        self.primed = True


class AccelGravity:
    """Filtered effective gravity in the base frame from the IMU specific force."""

    def __init__(self, cutoff_hz: float = DEFAULT_ACCEL_CUTOFF_HZ, imu_rotation=None):
        self.filter = LowPass(cutoff_hz)
        self.imu_rotation = np.eye(3) if imu_rotation is None else np.asarray(imu_rotation, dtype=float)
        self._rotation = zeros(9)  # imu_rotation, row-major
        read_matrix(self.imu_rotation, self._rotation, 3, 3)
        self._f = zeros(3)  # the last specific force
        self.g = zeros(3)  # the last effective gravity, base frame

    def step(self, dt: float, specific_force) -> np.ndarray:
        self.update(dt, specific_force)
        return to_numpy(self.g, 0, 3)

    def update(self, dt: float, specific_force) -> None:
        """step() into self.g."""
        f = self._f
        if not (read_vector(specific_force, f, 3) and math.isfinite(f[0]) and math.isfinite(f[1])
                and math.isfinite(f[2])):
            raise ValueError(f"accelerometer specific force must be 3 finite values, got {np.asarray(specific_force)}")
        self.filter.update(dt, f)
        matvec3(self._rotation, 0, self.filter.y, 0, self.g, 0)
        for i in range(3):
            self.g[i] = -self.g[i]


class GravityCompensation:
    """tau_g(q, f): torques that hold the rigid model against the effective gravity.
    The control cycle takes tau_g from its one pass of the rigid model (rigid_model.ModelPass)
    at the gravity update() leaves in g_base."""

    def __init__(self, model: RigidModel, cutoff_hz: float = DEFAULT_ACCEL_CUTOFF_HZ, imu_rotation=None):
        self.model = model
        self.gravity = AccelGravity(cutoff_hz, imu_rotation)
        self.gravity.g[2] = -9.81  # before the first sample

    @property
    def g_base(self) -> np.ndarray:
        return to_numpy(self.gravity.g, 0, 3)

    def update(self, dt: float, specific_force) -> None:
        self.gravity.update(dt, specific_force)

    def step(self, dt: float, q, specific_force) -> np.ndarray:
        self.update(dt, specific_force)
        return self.model.gravity_torque(q, self.g_base)
