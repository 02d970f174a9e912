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


class AccelerationEstimate:
    """Filtered d/dt of the desired joint velocity."""

    def __init__(self, n: int, cutoff_hz: float):
        if not cutoff_hz > 0:
            raise ValueError(f"feed-forward acceleration cutoff must be > 0 Hz, got {cutoff_hz}")
        self.cutoff_hz = cutoff_hz
        self._qdd = np.zeros(n)
        self._qd_prev: np.ndarray | None = None
        self._dt = math.nan
        self._alpha = 0.0

    @property
    def qdd(self) -> np.ndarray:
        return self._qdd

    def reset(self) -> None:
        self._qdd[:] = 0.0
        self._qd_prev = None

    def step(self, dt: float, qd_des: np.ndarray) -> np.ndarray:
        if self._qd_prev is None:
            self._qd_prev = qd_des.copy()
            return self._qdd
        if dt != self._dt:  # constant period in practice: exp() once
            self._dt = dt
            self._alpha = 1.0 - math.exp(-2.0 * math.pi * self.cutoff_hz * dt)
        raw = (qd_des - self._qd_prev) / dt
        self._qdd += self._alpha * (raw - self._qdd)
        self._qd_prev[:] = qd_des
        return self._qdd
