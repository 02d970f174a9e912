"""Scriptable operator: time profiles of handle wrench / joystick command, and a
simple human-like controller that pushes the handle toward a target.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


class PiecewiseLinear:
    """Vector signal through (time, value) knots; holds the end values outside.

    times: increasing (n,); values: (n, k). A step is two knots at equal time."""

    def __init__(self, times, values):
        self.times = np.asarray(times, dtype=float)
        self.values = np.atleast_2d(np.asarray(values, dtype=float))
        if self.values.shape[0] != self.times.size:
            raise ValueError("one value row per knot")
        if np.any(np.diff(self.times) < 0):
            raise ValueError("times must be non-decreasing")
        self._out = np.zeros(self.values.shape[1])

    def __call__(self, t: float) -> np.ndarray:
        """Value at t (view into a buffer; copy it to keep it)."""
        ts, vs, out = self.times, self.values, self._out
        if t <= ts[0]:
            np.copyto(out, vs[0])
        elif t >= ts[-1]:
            np.copyto(out, vs[-1])
        else:
            i = int(np.searchsorted(ts, t, side="right")) - 1
            w = (t - ts[i]) / (ts[i + 1] - ts[i])
            np.multiply(vs[i], 1.0 - w, out=out)
            out += w * vs[i + 1]
        return out

    @classmethod
    def constant(cls, value):
        v = np.asarray(value, dtype=float)
        return cls([0.0], [v])


@dataclass
class OperatorScript:
    """Open-loop operator: handle wrench (6, N and N m, base frame, applied at
    handle_site) and joystick payload-velocity command (6, m/s and rad/s) as
    functions of time. Either may be None (= zero)."""

    handle: PiecewiseLinear | None = None
    joystick: PiecewiseLinear | None = None

    def handle_wrench(self, t: float) -> np.ndarray:
        return self.handle(t) if self.handle is not None else np.zeros(6)

    def joystick_velocity(self, t: float) -> np.ndarray:
        return self.joystick(t) if self.joystick is not None else np.zeros(6)


@dataclass(frozen=True)
class HumanParams:
    stiffness: float = 2000.0   # N/m, how hard the operator pulls per metre of error
    damping: float = 1500.0     # N s/m
    bandwidth_hz: float = 1.5   # human force bandwidth (second-order, critically damped)
    reaction_delay: float = 0.15  # s
    max_force: float = 200.0    # N, per axis
    tremor_std: float = 0.0     # N, seeded Gaussian force tremor


class HumanOperator:
    """PD toward a target position, low-passed at human bandwidth, delayed, limited.

    Call `handle_force(t, pos, vel)` once per control step with the payload (or
    handle) position and velocity in the base frame; returns the 6-vector wrench
    (torque 0). Time is passed in; dt is the call period."""

    def __init__(self, target, dt: float, params: HumanParams | None = None,
                 rng: np.random.Generator | None = None):
        self.p = params if params is not None else HumanParams()
        self.target = np.asarray(target, dtype=float).copy()
        self.dt = dt
        self._rng = rng
        if self.p.tremor_std and rng is None:
            raise ValueError("tremor needs an rng")
        n_delay = max(1, int(round(self.p.reaction_delay / dt)))
        self._buf = np.zeros((n_delay, 3))
        self._k = 0
        self._y = np.zeros(3)   # filter state: output
        self._yd = np.zeros(3)  # and its rate
        self._out = np.zeros(6)

    def handle_force(self, t: float, pos, vel) -> np.ndarray:
        p = self.p
        cmd = p.stiffness * (self.target - np.asarray(pos)) - p.damping * np.asarray(vel)
        # reaction delay: ring buffer
        delayed = self._buf[self._k].copy()
        self._buf[self._k] = cmd
        self._k = (self._k + 1) % self._buf.shape[0]
        # critically damped 2nd-order low-pass at the human bandwidth (semi-implicit Euler)
        w = 2 * math.pi * p.bandwidth_hz
        ydd = w * w * (delayed - self._y) - 2 * w * self._yd
        self._yd += self.dt * ydd
        self._y += self.dt * self._yd
        f = np.clip(self._y, -p.max_force, p.max_force)
        if p.tremor_std:
            f = f + p.tremor_std * self._rng.standard_normal(3)
        self._out[:3] = f
        self._out[3:] = 0.0
        return self._out
