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

from .vecmath import clip, read_vector, to_numpy, zeros

NAN = float("nan")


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
        n = gains.n
        self.n = n
        self._integral = zeros(n)  # integral of position error [rad*s]
        self._qd_filtered = zeros(n)
        self._filtering = False  # _qd_filtered holds the filter's state (not before the first step)
        self._kp, self._ki, self._kd = zeros(n), zeros(n), zeros(n)
        self._bound = zeros(n)  # |integral| <= i_limit / ki
        self._use_gains(gains)

    def _use_gains(self, gains: PidGains) -> None:
        # the integral's bound and the filter constant only change with the gains (and dt)
        self._gains = gains
        for i in range(self.n):
            self._kp[i], self._ki[i], self._kd[i] = gains.kp[i], gains.ki[i], gains.kd[i]
            self._bound[i] = gains.i_limit[i] / gains.ki[i] if gains.ki[i] > 0 else 0.0
        self._weight = gains.velocity_weight
        self._filtered = math.isfinite(gains.d_cutoff_hz)
        self._alpha_dt = NAN
        self._alpha = 0.0

    @property
    def gains(self) -> PidGains:
        return self._gains

    def set_gains(self, gains: PidGains) -> None:
        """Swap gains (payload change) keeping the integral *torque* continuous."""
        if gains.n != self._gains.n:
            raise ValueError(f"new gains are for {gains.n} joints, this PID has {self._gains.n}")
        for i in range(self.n):
            torque = self._ki[i] * self._integral[i]
            self._integral[i] = torque / gains.ki[i] if gains.ki[i] > 0 else 0.0
        self._use_gains(gains)

    @property
    def integral_torque(self) -> np.ndarray:
        return self._gains.ki * to_numpy(self._integral, 0, self.n)

    def reset(self) -> None:
        for i in range(self.n):
            self._integral[i] = 0.0
        self._filtering = False

    def step(self, dt: float, q_des, q, qd, qd_des=None, saturated=None) -> np.ndarray:
        """One control period.

        saturated: optional array of -1/0/+1 per joint, the sign in which the final
        command was clipped during the *previous* period; integration that would
        deepen that saturation is skipped.
        """
        n = self.n
        buffers = {}
        for name, v in (("q_des", q_des), ("q", q), ("qd", qd), ("qd_des", qd_des), ("saturated", saturated)):
            if v is not None:
                buffers[name] = zeros(n)
                if not read_vector(v, buffers[name], n):
                    raise ValueError(f"PID {name} has shape {np.shape(v)}, expected ({n},)")
        out = zeros(n)
        self.update(dt, buffers["q_des"], buffers["q"], buffers["qd"], buffers.get("qd_des"), buffers.get("saturated"),
                    out)
        return to_numpy(out, 0, n)

    def update(self, dt: float, q_des, q, qd, qd_des, saturated, out) -> None:
        """step() on buffers of n values (qd_des, saturated: None if not given), the torque into out."""
        if not dt > 0:
            raise ValueError(f"PID dt must be > 0 s, got {dt}")
        filtering = self._filtering and self._filtered
        if filtering and dt != self._alpha_dt:  # constant period in practice: exp() once
            self._alpha_dt = dt
            self._alpha = 1.0 - math.exp(-2.0 * math.pi * self._gains.d_cutoff_hz * dt)
        alpha = self._alpha
        weight = self._weight if qd_des is not None else 0.0
        for i in range(self.n):
            error = q_des[i] - q[i]
            # the D term's velocity: low-passed from the second step on
            f = qd[i]
            if filtering:
                f = self._qd_filtered[i]
                f += alpha * (qd[i] - f)
            self._qd_filtered[i] = f
            velocity = -f if weight == 0.0 else -f + weight * qd_des[i]
            # conditional integration: not in the direction of the last saturation
            increment = error * dt
            if saturated is not None:
                c = saturated[i]
                if (c > 0.0 and increment > 0.0) or (c < 0.0 and increment < 0.0):
                    increment = 0.0
            s = clip(self._integral[i] + increment, -self._bound[i], self._bound[i])
            self._integral[i] = s
            out[i] = self._kp[i] * error + self._ki[i] * s + self._kd[i] * velocity
        self._filtering = True
