"""Joint PID with derivative on measurement and conditional-integration anti-windup.

One instance drives a vector of joints (element-wise gains). Why these choices:

* Derivative on measurement (D acts on -qd, optionally plus a weighted desired
  velocity): a step in the desired position does not kick the drive, and the
  reference-to-position transfer function stays the plain second-order
  ``wn^2 / (s^2 + 2 zeta wn s + wn^2)`` that ``tuning`` designs for.
* The velocity used by D is low-pass filtered (first order, exact discretisation
  for any dt) because encoder-differentiated velocity is noisy and the structure
  resonates at 5-9 Hz, a decade above the loop bandwidth.
* Anti-windup: the integrator freezes whenever the (externally) saturated output
  would be pushed further into saturation, and its contribution is clamped to
  ``i_limit``. The caller reports saturation through ``saturated`` because the
  final torque limit applies to PID + gravity + friction, not to the PID alone.
"""
from __future__ import annotations

from dataclasses import dataclass

import math

import numpy as np


@dataclass(frozen=True)
class PidGains:
    """Per-joint gains (arrays of length n_joints).

    kp [N*m/rad or N/m], ki [N*m/(rad*s)], kd [N*m*s/rad], i_limit: bound on the
    integral torque |ki * integral| in output units, d_cutoff_hz: cutoff of the
    low-pass on the velocity used by the D term (inf = unfiltered),
    velocity_weight: weight c of the desired velocity in the D term
    ``kd * (c * qd_des - qd)``; c = 0 is pure derivative-on-measurement.
    """

    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    i_limit: np.ndarray
    d_cutoff_hz: float = np.inf
    velocity_weight: float = 0.0

    def __post_init__(self):
        n = np.size(self.kp)
        for name in ("kp", "ki", "kd", "i_limit"):
            value = np.asarray(getattr(self, name), dtype=float)
            if value.shape != (n,):
                raise ValueError(f"PidGains.{name} has shape {value.shape}, expected ({n},) like kp")
            if np.any(np.isnan(value)) or np.any(value < 0) or (name != "i_limit" and not np.all(np.isfinite(value))):
                raise ValueError(f"PidGains.{name} must be >= 0 (finite, except i_limit may be inf), got {value}")
            object.__setattr__(self, name, value)
        if not self.d_cutoff_hz > 0:
            raise ValueError(f"PidGains.d_cutoff_hz must be > 0 (inf for no filter), got {self.d_cutoff_hz}")

    @property
    def n(self) -> int:
        return self.kp.size


class JointPid:
    """Vector PID; ``step(dt, q_des, q, qd, ...) -> torque``."""

    def __init__(self, gains: PidGains):
        self._integral = np.zeros(gains.n)  # integral of position error [rad*s]
        self._qd_filtered: np.ndarray | None = None
        self._use_gains(gains)

    def _use_gains(self, gains: PidGains) -> None:
        # the integral's bound and the filter constant only change with the gains
        # (and dt): computing them once keeps the per-cycle step to a few ufuncs
        self._gains = gains
        with np.errstate(divide="ignore", invalid="ignore"):
            self._bound = np.where(gains.ki > 0, gains.i_limit / gains.ki, 0.0)
        self._neg_bound = -self._bound
        # the same numbers as float lists, for _step_floats
        self._gain_lists = tuple(zip(gains.kp.tolist(), gains.ki.tolist(), gains.kd.tolist(),
                                     self._neg_bound.tolist(), self._bound.tolist()))
        self._alpha_dt = None
        self._alpha = 0.0

    @property
    def gains(self) -> PidGains:
        return self._gains

    def set_gains(self, gains: PidGains) -> None:
        """Swap gains (payload change) keeping the integral *torque* continuous."""
        if gains.n != self._gains.n:
            raise ValueError(f"new gains are for {gains.n} joints, this PID has {self._gains.n}")
        old_torque = self._gains.ki * self._integral
        with np.errstate(divide="ignore", invalid="ignore"):
            self._integral = np.where(gains.ki > 0, old_torque / gains.ki, 0.0)
        self._use_gains(gains)

    @property
    def integral_torque(self) -> np.ndarray:
        return self._gains.ki * self._integral

    def reset(self) -> None:
        self._integral[:] = 0.0
        self._qd_filtered = None

    def step(self, dt: float, q_des, q, qd, qd_des=None, saturated=None) -> np.ndarray:
        """One control period.

        saturated: optional array of -1/0/+1 per joint, the sign in which the final
        command was clipped during the *previous* period; integration that would
        deepen that saturation is skipped.
        """
        if not dt > 0:
            raise ValueError(f"PID dt must be > 0 s, got {dt}")
        g = self._gains
        q_des = np.asarray(q_des, dtype=float)
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        shape = g.kp.shape
        if (self._qd_filtered is not None and math.isfinite(g.d_cutoff_hz) and q_des.shape == shape
                and q.shape == shape and qd.shape == shape and (qd_des is None or np.shape(qd_des) == shape)
                and (saturated is None or np.shape(saturated) == shape)):
            return self._step_floats(dt, g, q_des, q, qd, qd_des, saturated)
        error = q_des - q

        if self._qd_filtered is None or not math.isfinite(g.d_cutoff_hz):
            self._qd_filtered = qd.copy()
        else:
            if dt != self._alpha_dt:  # constant period in practice: exp() once
                self._alpha_dt = dt
                self._alpha = 1.0 - np.exp(-2.0 * np.pi * g.d_cutoff_hz * dt)
            self._qd_filtered += self._alpha * (qd - self._qd_filtered)
        velocity_term = -self._qd_filtered
        if qd_des is not None and g.velocity_weight != 0.0:
            velocity_term = velocity_term + g.velocity_weight * np.asarray(qd_des, dtype=float)

        # Conditional integration: do not integrate in the direction of a saturation.
        increment = error * dt
        if saturated is not None:
            sat = np.sign(np.asarray(saturated, dtype=float))
            increment = np.where(sat * increment > 0, 0.0, increment)
        self._integral += increment
        # = np.clip(integral, -bound, bound) in place, without clip's Python wrapper
        np.maximum(self._integral, self._neg_bound, out=self._integral)
        np.minimum(self._integral, self._bound, out=self._integral)

        return g.kp * error + g.ki * self._integral + g.kd * velocity_term

    def _step_floats(self, dt, g, q_des, q, qd, qd_des, saturated) -> np.ndarray:
        """step() of the steady state on Python floats: the same IEEE operations per
        joint in the same order as the array code above (so the same numbers),
        without a dozen ufunc calls on 6-vectors."""
        if dt != self._alpha_dt:  # constant period in practice: exp() once
            self._alpha_dt = dt
            self._alpha = 1.0 - np.exp(-2.0 * np.pi * g.d_cutoff_hz * dt)
        alpha = float(self._alpha)
        weight = g.velocity_weight if qd_des is not None else 0.0
        qdd = np.asarray(qd_des, dtype=float).tolist() if weight != 0.0 else None
        sat = np.asarray(saturated, dtype=float).tolist() if saturated is not None else None
        filtered, integral, out = [], [], []
        for i, (qdes_i, q_i, qd_i, f, s_i, (kp, ki, kd, lo, hi)) in enumerate(zip(
                q_des.tolist(), q.tolist(), qd.tolist(), self._qd_filtered.tolist(), self._integral.tolist(),
                self._gain_lists)):
            error = qdes_i - q_i
            f += alpha * (qd_i - f)
            filtered.append(f)
            velocity = -f if qdd is None else -f + weight * qdd[i]
            increment = error * dt
            if sat is not None:  # np.where(sign(sat) * increment > 0, 0.0, increment)
                c = sat[i]
                if (c > 0.0 and increment > 0.0) or (c < 0.0 and increment < 0.0):
                    increment = 0.0
            s_i += increment
            s_i = lo if s_i < lo else s_i  # np.maximum / np.minimum (NaN stays NaN)
            s_i = hi if s_i > hi else s_i
            integral.append(s_i)
            out.append(kp * error + ki * s_i + kd * velocity)
        self._qd_filtered = np.array(filtered)
        self._integral = np.array(integral)
        return np.array(out)
