"""Sensor models: quantisation and seeded Gaussian noise on true signals.

Layout of one raw measurement vector (27 values), in order:
  q (6, j1..j6: rad, rad, m, rad, rad, rad)          encoders
  load cell (3, la_a, la_b, la_j3: N)                after the transmission
  motor torque (3, j4..j6: N m)                      as the drive reports it
  ft wrench (6: N, N m in the ft_site frame)         payload F/T sensor
  handle wrench (6: N, N m, world/base frame)        force the operator applies
  accel (3: m/s^2 in the imu_site frame)             specific force, +9.81 z at rest
Velocities come from the quantised encoder positions (backward difference), as a
drive would compute them, so they carry the encoder's quantisation.

Sign conventions: load cell force > 0 when the rod pushes (tension < 0), i.e. the
same sign as the actuator's positive (extending) force. F/T: force and torque the
payload exerts on the fork (MuJoCo force/torque sensor at ft_site): at rest with
the heavy payload it reads about +m*g along the site's -gravity direction
(MuJoCo's convention: the force from the child subtree's side, in the site frame).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

N_RAW = 27
SAMPLE_SIZE = N_RAW + 6  # the raw layout above, then qd (6)
# where each reading sits in SensorSample.values
Q, LOAD_CELL, MOTOR_TORQUE, FT_WRENCH, HANDLE_WRENCH, ACCEL, QD = 0, 6, 9, 12, 18, 24, 27
NOISE_BLOCK = 64  # samples of noise drawn at once (14 KB: stays in cache)
_SL_Q = slice(0, 6)
_SL_LC = slice(6, 9)
_SL_TAU = slice(9, 12)
_SL_FT = slice(12, 18)
_SL_H = slice(18, 24)
_SL_ACC = slice(24, 27)


@dataclass(frozen=True)
class SensorConfig:
    """Resolution (quantum) and noise std of each sensor; noise=False disables all
    Gaussian noise (quantisation stays unless quantise=False)."""

    noise: bool = True
    quantise: bool = True
    encoder_rad: float = 1e-6       # 1 urad
    encoder_m: float = 1e-6         # 1 um (j3)
    encoder_noise_counts: float = 0.0  # encoders: quantisation only by default
    load_cell_res: float = 1.0      # N (~18 bit on +-150 kN)
    load_cell_noise: float = 20.0   # N
    torque_res: float = 0.5         # N m
    torque_noise: float = 2.0       # N m
    ft_force_res: float = 0.5       # N
    ft_force_noise: float = 5.0
    ft_torque_res: float = 0.1      # N m
    ft_torque_noise: float = 2.0
    handle_force_res: float = 0.05  # N
    handle_force_noise: float = 0.3
    handle_torque_res: float = 0.01
    handle_torque_noise: float = 0.05
    accel_res: float = 1e-3         # m/s^2
    accel_noise: float = 5e-3       # m/s^2 (~0.5 mg)

    def vectors(self):
        res = np.empty(N_RAW)
        sd = np.empty(N_RAW)
        res[_SL_Q] = self.encoder_rad
        res[2] = self.encoder_m
        sd[_SL_Q] = self.encoder_noise_counts * res[_SL_Q]
        res[_SL_LC], sd[_SL_LC] = self.load_cell_res, self.load_cell_noise
        res[_SL_TAU], sd[_SL_TAU] = self.torque_res, self.torque_noise
        res[12:15], sd[12:15] = self.ft_force_res, self.ft_force_noise
        res[15:18], sd[15:18] = self.ft_torque_res, self.ft_torque_noise
        res[18:21], sd[18:21] = self.handle_force_res, self.handle_force_noise
        res[21:24], sd[21:24] = self.handle_torque_res, self.handle_torque_noise
        res[_SL_ACC], sd[_SL_ACC] = self.accel_res, self.accel_noise
        if not self.noise:
            sd[:] = 0.0
        return res, sd


class SensorSample:
    """What the sensors read at time t, all in one flat `values` array (33 floats),
    so filling or copying a sample is one operation. The named fields are views
    into it (writing one writes the sample), at the offsets below.

    q, qd: j1..j6 (rad, m for j3); load_cell: la_a, la_b, la_j3 (N);
    motor_torque: j4..j6 (N m); ft_wrench: fx fy fz tx ty tz (ft_site frame);
    handle_wrench: (base frame); accel: specific force (imu_site frame)."""

    def __init__(self):
        self.t = 0.0
        self.values = np.zeros(SAMPLE_SIZE)

    @property
    def q(self) -> np.ndarray:
        return self.values[Q:Q + 6]

    @property
    def load_cell(self) -> np.ndarray:
        return self.values[LOAD_CELL:LOAD_CELL + 3]

    @property
    def motor_torque(self) -> np.ndarray:
        return self.values[MOTOR_TORQUE:MOTOR_TORQUE + 3]

    @property
    def ft_wrench(self) -> np.ndarray:
        return self.values[FT_WRENCH:FT_WRENCH + 6]

    @property
    def handle_wrench(self) -> np.ndarray:
        return self.values[HANDLE_WRENCH:HANDLE_WRENCH + 6]

    @property
    def accel(self) -> np.ndarray:
        return self.values[ACCEL:ACCEL + 3]

    @property
    def qd(self) -> np.ndarray:
        return self.values[QD:QD + 6]

    def copy(self) -> "SensorSample":
        s = SensorSample()
        s.t = self.t
        np.copyto(s.values, self.values)
        return s


def _rint(x: float) -> float:
    """x rounded to an integer, halves to even: np.rint's result, bit for bit (sign of zero included).

    Below 2**52 adding 2**52 leaves no fraction bits, so the addition rounds (to even, the
    IEEE default) and the subtraction is exact; at or above it every double is an integer."""
    if not abs(x) < 4503599627370496.0:  # 2**52; also inf and NaN, returned as they are
        return x
    return math.copysign((abs(x) + 4503599627370496.0) - 4503599627370496.0, x)


class SensorModel:
    """Turns a true raw vector into a SensorSample. Deterministic given its rng.

    The noise is drawn from the rng in blocks of NOISE_BLOCK samples: the same draws in
    the same order as one standard_normal(N_RAW) per sample, a fraction of the calls."""

    def __init__(self, config: SensorConfig, rng: np.random.Generator, dt: float):
        self.config = config
        self._rng = rng
        self._res, self._sd = config.vectors()
        self._any_noise = bool(np.any(self._sd))
        self._quantise = config.quantise
        self._noise = np.zeros(N_RAW * NOISE_BLOCK)
        self._next_noise = len(self._noise)  # where the next sample's draws start; at the end: draw a block
        self._q_prev = np.zeros(6)
        self._t_prev = None
        self._dt = dt

    def reset(self, q_true, t: float | None = None):
        """Forget the previous encoder reading (velocity restarts at 0)."""
        first = Q
        for j in range(6):
            q = float(q_true[j])
            self._q_prev[j] = _rint(q / self._res[first + j]) * self._res[first + j] if self._quantise else q
        self._t_prev = t

    def _draws(self) -> int:
        """Where this sample's N_RAW standard normal draws start in the noise block."""
        if self._next_noise == len(self._noise):
            self._rng.standard_normal(out=np.asarray(self._noise))
            self._next_noise = 0
        start = self._next_noise
        self._next_noise = start + N_RAW
        return start

    def measure(self, t: float, raw, out: SensorSample) -> SensorSample:
        m = out.values
        k = self._draws() if self._any_noise else -1
        # per reading, the operations of raw + n * sd, then x / res rounded, times res
        for i in range(N_RAW):
            x = raw[i]
            if k >= 0:
                x = x + self._noise[k + i] * self._sd[i]
            if self._quantise:
                x = _rint(x / self._res[i]) * self._res[i]
            m[i] = x
        out.t = t
        # velocity from successive encoder readings over the elapsed sim time
        dt = self._dt if self._t_prev is None or t <= self._t_prev else t - self._t_prev
        q_at, qd_at = Q, QD
        for j in range(6):
            q = m[q_at + j]
            m[qd_at + j] = (q - self._q_prev[j]) / dt
            self._q_prev[j] = q
        self._t_prev = t
        return out
