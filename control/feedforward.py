"""Inertial feed-forward from the desired motion (beyond the paper).

The paper sums only gravity and friction compensation with the PID. At a 0.5 Hz
loop bandwidth that leaves an acceleration error of about qdd_des / wn^2 per
joint (~1 cm at the payload for the heavy maneuvers) plus the inertial coupling
of the other joints' accelerations, which the low-bandwidth end joints feel as
a disturbance (J6 whipping while J4/J5 accelerate). Feeding M(q) qdd_des from
the rigid model removes both to first order, without raising the bandwidth (the
structural modes still see the same feedback gains).

qdd_des comes from differentiating the resolved-rate output. That is a staircase
(the joystick frame arrives every 10 ms) so the derivative is low-passed
(first order, exact discretisation) at ``cutoff_hz``: a few Hz passes the
minimum-jerk profiles of a maneuver (seconds) with ~40 ms of lag and keeps
impulses away from the 5-9 Hz structure. Coriolis/centrifugal terms are left
out: at <= 0.3 rad/s they are below 1 % of the gravity torques.
"""
from __future__ import annotations

import math

import numpy as np

from .vecmath import to_numpy, zeros

NAN = float("nan")


class AccelerationEstimate:
    """Filtered d/dt of the desired joint velocity."""

    def __init__(self, n: int, cutoff_hz: float):
        if not cutoff_hz > 0:
            raise ValueError(f"feed-forward acceleration cutoff must be > 0 Hz, got {cutoff_hz}")
        self.n = n
        self.cutoff_hz = cutoff_hz
        self.qdd_buffer = zeros(n)
        self._qd_prev = zeros(n)
        self._primed = False  # _qd_prev holds the previous sample
        self._dt = NAN
        self._alpha = 0.0

    @property
    def qdd(self) -> np.ndarray:
        return to_numpy(self.qdd_buffer, 0, self.n)

    def reset(self) -> None:
        for i in range(self.n):
            self.qdd_buffer[i] = 0.0
        self._primed = False

    def step(self, dt: float, qd_des) -> np.ndarray:
        qd = np.asarray(qd_des, dtype=float)
        if qd.shape != (self.n,):
            raise ValueError(f"desired joint velocity has shape {qd.shape}, expected ({self.n},)")
        self.update(dt, qd)
        return self.qdd

    def update(self, dt: float, qd_des) -> None:
        """step() on a buffer of n velocities: the estimate into self.qdd_buffer."""
        if not self._primed:
            self._primed = True
            for i in range(self.n):
                self._qd_prev[i] = qd_des[i]
            return
        if dt != self._dt:  # constant period in practice: exp() once
            self._dt = dt
            self._alpha = 1.0 - math.exp(-2.0 * math.pi * self.cutoff_hz * dt)
        alpha = self._alpha
        for i in range(self.n):
            raw = (qd_des[i] - self._qd_prev[i]) / dt
            self.qdd_buffer[i] += alpha * (raw - self.qdd_buffer[i])
            self._qd_prev[i] = qd_des[i]
