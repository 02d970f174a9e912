"""Resolved-rate motion: payload twist (or joint rates) -> desired joint positions.

Twist convention: [v (3), w (3)] of payload_site in the base frame, matching the
LOCAL_WORLD_ALIGNED Jacobian of the rigid model.

* Damped least squares, qd = V diag(s/(s^2 + lam^2)) U^T v, with the damping
  switched on only near a singularity: lam^2 = lam_max^2 (1 - (s_min/eps)^2) when
  the smallest singular value s_min < eps (Maciejewski-Klein). Away from
  singularities the solution is the exact inverse; at one the joint rates are
  bounded by |v| / (2 lam_max).
* The Jacobian is evaluated at the *desired* joints being integrated, so the
  desired trajectory is a consistent kinematic path independent of tracking error.
* Optional closed-loop correction (CLIK): a reference pose is integrated from
  the commanded twist and the pose error of q_des is fed back with clik_gain, so
  the O(dt) drift of pure integration does not accumulate (straight lines stay
  straight). The stored error is capped at max_drift so an unreachable
  reference (singularity, limit) cannot cause a lurch later.
* Cartesian limits: a commanded payload speed above speed_max, or a turn rate
  above rate_max, is scaled down to it, keeping its direction.
* Limits: a joint whose next step would cross its position limit is driven
  exactly onto the limit and removed from the solve (the other joints take over
  the task as well as they can); then all rates are scaled by one common factor
  so each |qd_i| <= qd_max_i, which keeps the Cartesian direction.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .vecmath import (clip, copy, dot, invert, limit_norm3, matmul3, matmul3_transposed, matrix_to_numpy, matvec,
                      read_matrix, read_vector, to_numpy, zeros)

# kinematics(q) -> (position (3,), rotation (3,3), jacobian (6,n)) of the tracked point
Kinematics = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]

NAN = float("nan")
INF = float("inf")


@dataclass(frozen=True)
class ResolvedRateParams:
    q_lower: np.ndarray
    q_upper: np.ndarray
    qd_max: np.ndarray
    damping_max: float = 0.05  # lam_max, in twist units
    singular_threshold: float = 0.05  # eps on the smallest singular value
    clik_gain: float = 5.0  # 1/s, 0 disables the pose feedback
    max_drift: float = 0.02  # m (and rad) cap on stored reference error
    speed_max: float | None = None  # m/s of the commanded twist's linear part; None: unbounded
    rate_max: float | None = None  # rad/s of its angular part; None: unbounded

    def __post_init__(self):
        lo, hi, vm = (np.asarray(getattr(self, k), dtype=float) for k in ("q_lower", "q_upper", "qd_max"))
        if not (lo.shape == hi.shape == vm.shape and lo.ndim == 1):
            raise ValueError(f"q_lower, q_upper, qd_max must be 1-D and equal length, got {lo.shape}, {hi.shape}, {vm.shape}")
        if np.any(lo > hi):
            raise ValueError(f"q_lower must be <= q_upper, got {lo} > {hi}")
        if np.any(vm <= 0):
            raise ValueError(f"qd_max must be > 0, got {vm}")
        if self.damping_max <= 0 or self.singular_threshold <= 0:
            raise ValueError("damping_max and singular_threshold must be > 0")
        for name in ("speed_max", "rate_max"):
            value = getattr(self, name)
            if value is not None and not value > 0:
                raise ValueError(f"{name} must be > 0 or None, got {value}")
        object.__setattr__(self, "q_lower", lo)
        object.__setattr__(self, "q_upper", hi)
        object.__setattr__(self, "qd_max", vm)


def damped_pseudo_inverse_solve(jacobian: np.ndarray, twist: np.ndarray, damping_max: float, threshold: float):
    """qd minimising |J qd - v|^2 + lam^2 |qd|^2, lam from the smallest singular value."""
    u, s, vt = np.linalg.svd(jacobian, full_matrices=False)
    s_min = s[s.size - 1] if s.size else 0.0  # the smallest (SVD sorts them descending)
    lam2 = damping_max**2 * (1.0 - (s_min / threshold) ** 2) if s_min < threshold else 0.0
    gain = s / (s * s + lam2) if lam2 > 0 else np.where(s > 0, 1.0 / np.where(s > 0, s, 1.0), 0.0)
    return vt.T @ (gain * (u.T @ twist)), float(s_min), float(np.sqrt(lam2))


def well_conditioned_solve(jacobian, twist, threshold: float):
    """J^-1 v when J is square and provably far from singular, else None.

    Every cycle away from a singularity pays only an inverse instead of an SVD:
    s_min = 1 / |J^-1|_2 >= 1 / |J^-1|_F, so a Frobenius bound >= threshold proves
    lam = 0, where damped_pseudo_inverse_solve is the exact inverse too (equal up
    to rounding). Anything else (tall J at a joint limit, near-singular, singular)
    is left to the SVD."""
    jac = np.asarray(jacobian, dtype=float)
    rows, cols = jac.shape
    if rows != cols:
        return None
    a, v, out = zeros(rows * rows), zeros(rows), zeros(rows)
    read_matrix(jac, a, rows, rows)
    if not read_vector(twist, v, rows):
        raise ValueError(f"twist has shape {np.shape(twist)}, expected ({rows},)")
    if not inverse_solve(a, v, threshold, zeros(rows * rows), zeros(rows * rows), out, rows):
        return None
    return to_numpy(out, 0, rows)


def inverse_solve(jac, twist, threshold: float, inv, work, out, n: int) -> bool:
    """well_conditioned_solve on buffers (jac n x n row-major, inv and work n * n scratch), the
    solution into out; False where it returns None."""
    if not invert(jac, inv, work, n):
        return False
    fro = math.sqrt(dot(inv, 0, inv, 0, n * n))
    if not fro * threshold <= 1.0:  # also refuses NaN / inf
        return False
    matvec(inv, twist, out, n, n)
    return True


def _rotation_log(r: np.ndarray) -> np.ndarray:
    """so(3) log as a rotation vector (robust near 0 and pi)."""
    buf, out = zeros(9), zeros(3)
    read_matrix(r, buf, 3, 3)
    rotation_log_into(buf, out, 0)
    return to_numpy(out, 0, 3)


def rotation_log_into(r, out, at: int) -> None:
    """_rotation_log of the row-major 3x3 r into out[at:at + 3]."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]
    cos = clip((r00 + r11 + r22 - 1.0) * 0.5, -1.0, 1.0)
    angle = math.acos(cos)
    wx, wy, wz = r21 - r12, r02 - r20, r10 - r01
    if angle < 1e-6:
        out[at], out[at + 1], out[at + 2] = 0.5 * wx, 0.5 * wy, 0.5 * wz
    elif math.pi - angle < 1e-4:
        # axis from the diagonal of R = I + 2 sin^2(angle/2) K^2 ... use eigenvector
        m = matrix_to_numpy(r, 3, 3)
        vals, vecs = np.linalg.eigh(0.5 * (m + m.T))
        axis = vecs[:, np.argmax(vals)]
        if axis @ np.array([wx, wy, wz]) < 0:
            axis = -axis
        out[at], out[at + 1], out[at + 2] = angle * axis[0], angle * axis[1], angle * axis[2]
    else:
        f = angle / (2.0 * math.sin(angle))
        out[at], out[at + 1], out[at + 2] = f * wx, f * wy, f * wz


def _rotation_exp(w: np.ndarray) -> np.ndarray:
    """Rodrigues, I + sin K + (1 - cos) K^2 with K the unit skew matrix."""
    x, y, z = np.asarray(w, dtype=float).tolist()
    out = zeros(9)
    rotation_exp_into(x, y, z, out)
    return matrix_to_numpy(out, 3, 3)


def rotation_exp_into(x: float, y: float, z: float, out) -> None:
    """_rotation_exp of the rotation vector (x, y, z) into out (row-major 3x3)."""
    angle = math.sqrt(x * x + y * y + z * z)
    if angle < 1e-9:
        out[0], out[1], out[2] = 1.0, -z, y
        out[3], out[4], out[5] = z, 1.0, -x
        out[6], out[7], out[8] = -y, x, 1.0
        return
    x, y, z = x / angle, y / angle, z / angle
    s, c = math.sin(angle), 1.0 - math.cos(angle)
    out[0], out[1], out[2] = 1.0 - c * (y * y + z * z), c * x * y - s * z, c * x * z + s * y
    out[3], out[4], out[5] = c * x * y + s * z, 1.0 - c * (x * x + z * z), c * y * z - s * x
    out[6], out[7], out[8] = c * x * z - s * y, c * y * z + s * x, 1.0 - c * (x * x + y * y)


class RateStatus:
    """Diagnostics of the last step. sigma_min (smallest singular value of the
    free Jacobian) is computed on first read when the step skipped the SVD."""

    __slots__ = ("_sigma_min", "_jacobian", "damping", "scale", "at_limit")

    def __init__(self, sigma_min: float = float("nan"), damping: float = 0.0, scale: float = 1.0,
                 at_limit: np.ndarray | None = None, jacobian: np.ndarray | None = None):
        self._sigma_min, self._jacobian = sigma_min, jacobian
        self.damping, self.scale, self.at_limit = damping, scale, at_limit

    @property
    def sigma_min(self) -> float:
        if self._jacobian is not None:
            s = np.linalg.svd(self._jacobian, compute_uv=False)
            self._sigma_min, self._jacobian = float(s[s.size - 1]) if s.size else 0.0, None
        return self._sigma_min

    def __repr__(self):
        return (f"RateStatus(sigma_min={self.sigma_min}, damping={self.damping}, scale={self.scale}, "
                f"at_limit={self.at_limit})")


class ResolvedRate:
    """The integrator of the desired joints. step_* take and return arrays (and step_twist
    asks `kinematics` for the tracked point at the desired joints); update_* are the same
    steps on buffers, the kinematics given, for the control cycle: their result is in
    q_des_buffer / qd_des_buffer."""

    def __init__(self, params: ResolvedRateParams, kinematics: Kinematics):
        n = params.q_lower.size
        self.n = n
        self._kinematics = kinematics
        self.q_des_buffer, self.qd_des_buffer = zeros(n), zeros(n)
        self._lower, self._upper, self._qd_max = zeros(n), zeros(n), zeros(n)
        self.params = params
        # the pose reference of the closed-loop correction (valid from the first twist step on)
        self._ref_valid = False
        self._ref_pos, self._ref_rot = zeros(3), zeros(9)
        # the last step's diagnostics (see status): sigma_min, or the Jacobian to take it from
        self._sigma, self._damping, self._scale = NAN, 0.0, 1.0
        self._at_limit = zeros(n)  # 1.0 for each joint driven onto a position limit
        self._status_jacobian = None  # a Jacobian of the last step's inverse solve (array)...
        self._status_jacobian_is_full = False  # ... or the whole one, then in _full_jacobian
        self._full_jacobian = zeros(6 * n)
        # scratch
        self._twist, self._command, self._error = zeros(6), zeros(6), zeros(6)
        self._qd = zeros(n)
        self._r1, self._r2 = zeros(9), zeros(9)
        self._inv, self._work = zeros(n * n), zeros(n * n)
        self._pos, self._rot, self._jac = zeros(3), zeros(9), zeros(6 * n)

    @property
    def params(self) -> ResolvedRateParams:
        return self._params

    @params.setter
    def params(self, params: ResolvedRateParams) -> None:
        if params.q_lower.size != self.n:
            raise ValueError(f"params are for {params.q_lower.size} joints, this integrator has {self.n}")
        self._params = params
        for i in range(self.n):
            self._lower[i], self._upper[i], self._qd_max[i] = params.q_lower[i], params.q_upper[i], params.qd_max[i]
        self._speed_max = INF if params.speed_max is None else params.speed_max
        self._rate_max = INF if params.rate_max is None else params.rate_max
        self._clik_gain, self._max_drift = params.clik_gain, params.max_drift
        self._damping_max, self._singular_threshold = params.damping_max, params.singular_threshold

    @property
    def q_des(self) -> np.ndarray:
        return to_numpy(self.q_des_buffer, 0, self.n)

    @property
    def qd_des(self) -> np.ndarray:
        return to_numpy(self.qd_des_buffer, 0, self.n)

    @property
    def status(self) -> RateStatus:
        """Diagnostics of the last step."""
        jacobian = self._status_jacobian
        if self._status_jacobian_is_full:
            jacobian = matrix_to_numpy(self._full_jacobian, 6, self.n)
        return RateStatus(sigma_min=self._sigma, damping=self._damping, scale=self._scale,
                          at_limit=to_numpy(self._at_limit, 0, self.n) > 0.0, jacobian=jacobian)

    def seed(self, q_des) -> None:
        """Bumpless (re)start from the current desired joints; clears the pose reference."""
        q = zeros(self.n)
        if not read_vector(q_des, q, self.n):
            raise ValueError(f"seed q_des has shape {np.shape(q_des)}, expected ({self.n},)")
        self.update_seed(q)

    def update_seed(self, q_des) -> None:
        for i in range(self.n):
            self.q_des_buffer[i] = clip(q_des[i], self._lower[i], self._upper[i])
            self.qd_des_buffer[i] = 0.0
        self._ref_valid = False

    def hold(self) -> np.ndarray:
        """No motion this cycle (deadman released): keep q_des, zero rate."""
        self.update_hold()
        return self.q_des

    def update_hold(self) -> None:
        for i in range(self.n):
            self.qd_des_buffer[i] = 0.0
        self._ref_valid = False

    def step_joint(self, dt: float, qd_cmd) -> np.ndarray:
        """Direct joint-rate mode."""
        _check_dt(dt)
        qd = zeros(self.n)
        if not read_vector(qd_cmd, qd, self.n):
            raise ValueError(f"joint rate command has shape {np.shape(qd_cmd)}, expected ({self.n},)")
        self.update_joint(dt, qd)
        return self.q_des

    def update_joint(self, dt: float, qd_cmd) -> None:
        _check_dt(dt)
        self._ref_valid = False
        qd = self._qd
        copy(qd_cmd, 0, qd, 0, self.n)
        scale = _common_scale(qd, self._qd_max, self.n)
        for i in range(self.n):  # each joint stops on its position limit
            qd[i] *= scale
            free = self.q_des_buffer[i] + qd[i] * dt
            nxt = clip(free, self._lower[i], self._upper[i])
            self._at_limit[i] = 1.0 if nxt != free else 0.0
            qd[i] = (nxt - self.q_des_buffer[i]) / dt
        self._set_status(NAN, 0.0, scale, None, False)
        self._integrate(dt, qd)

    def step_twist(self, dt: float, twist) -> np.ndarray:
        """Cartesian mode: payload twist [v, w] in the base frame."""
        _check_dt(dt)
        v = zeros(6)
        if not read_vector(twist, v, 6):
            raise ValueError(f"twist must have shape (6,) [v, w], got {np.shape(twist)}")
        pos, rot, jac = self._kinematics(self.q_des)
        if not read_vector(pos, self._pos, 3):
            raise ValueError(f"kinematics gave a position of shape {np.shape(pos)}, expected (3,)")
        read_matrix(rot, self._rot, 3, 3)
        read_matrix(jac, self._jac, 6, self.n)
        self.update_twist(dt, v, self._pos, self._rot, self._jac)
        return self.q_des

    def update_twist(self, dt: float, twist, pos, rot, jac) -> None:
        """step_twist with the tracked point at q_des given: position (3), rotation (3x3) and
        Jacobian (6 x n), row-major buffers."""
        _check_dt(dt)
        v = self._twist
        copy(twist, 0, v, 0, 6)
        limit_norm3(v, 0, self._speed_max)
        limit_norm3(v, 3, self._rate_max)
        ref_pos, ref_rot, e, cmd = self._ref_pos, self._ref_rot, self._error, self._command
        if not self._ref_valid:
            copy(pos, 0, ref_pos, 0, 3)
            copy(rot, 0, ref_rot, 0, 9)
            self._ref_valid = True
        copy(v, 0, cmd, 0, 6)
        if self._clik_gain > 0:
            # the pose error of q_des against the reference, each part capped at max_drift
            # (the reference moves to the cap), fed back with clik_gain
            for i in range(3):
                e[i] = ref_pos[i] - pos[i]
            matmul3_transposed(ref_rot, rot, self._r1)
            rotation_log_into(self._r1, e, 3)
            limit_norm3(e, 0, self._max_drift)
            limit_norm3(e, 3, self._max_drift)
            for i in range(3):
                ref_pos[i] = pos[i] + e[i]
            rotation_exp_into(e[3], e[4], e[5], self._r1)
            matmul3(self._r1, rot, ref_rot)
            g = self._clik_gain
            for i in range(6):
                cmd[i] = v[i] + g * e[i]
        self._solve_with_limits(dt, jac, cmd)
        # the reference moves with the twist actually achievable this cycle
        scale = self._scale
        for i in range(3):
            ref_pos[i] = ref_pos[i] + scale * v[i] * dt
        rotation_exp_into(scale * v[3] * dt, scale * v[4] * dt, scale * v[5] * dt, self._r1)
        matmul3(self._r1, ref_rot, self._r2)
        copy(self._r2, 0, ref_rot, 0, 9)
        self._integrate(dt, self._qd)

    def _solve_with_limits(self, dt: float, jac, twist) -> None:
        """Joint rates for the twist into self._qd: the whole Jacobian's solve, and where that
        drives a joint past a position limit, the solve of the joints left free
        (_solve_around_limits); then scaled by the common factor (status.scale)."""
        n, qd = self.n, self._qd
        if n == 6 and inverse_solve(jac, twist, self._singular_threshold, self._inv, self._work, qd, n):
            copy(jac, 0, self._full_jacobian, 0, 6 * n)
            self._set_status(NAN, 0.0, 1.0, None, True)
        else:
            sol, sigma, lam = damped_pseudo_inverse_solve(matrix_to_numpy(jac, 6, n), to_numpy(twist, 0, 6),
                                                          self._damping_max, self._singular_threshold)
            read_vector(sol, qd, n)
            self._set_status(sigma, lam, 1.0, None, False)
        crossing = False
        for i in range(n):
            nxt = self.q_des_buffer[i] + qd[i] * dt
            self._at_limit[i] = 0.0
            if nxt > self._upper[i] or nxt < self._lower[i]:
                crossing = True
        if crossing:
            self._solve_around_limits(dt, matrix_to_numpy(jac, 6, n), to_numpy(twist, 0, 6))
        scale = _common_scale(qd, self._qd_max, n)
        self._scale = scale
        for i in range(n):
            qd[i] = qd[i] * scale

    def _solve_around_limits(self, dt: float, jac: np.ndarray, twist: np.ndarray) -> None:
        """From the whole solve in self._qd: each joint it drives past a position limit is driven
        exactly onto the limit and removed from the solve, the others take over the rest of
        the twist, until no free joint crosses a limit (rare: arrays, not buffers)."""
        p = self.params
        n = self.n
        q_des = self.q_des
        qd = to_numpy(self._qd, 0, n)
        free = np.ones(n, dtype=bool)
        residual = twist
        sigma, lam, sigma_jac = self._sigma, self._damping, None
        if self._status_jacobian_is_full:
            sigma_jac = jac
        for k in range(n):
            nxt = q_des + qd * dt
            over = free & ((nxt > p.q_upper) | (nxt < p.q_lower))
            if not over.any():
                break
            target = np.minimum(np.maximum(nxt, p.q_lower), p.q_upper)
            qd[over] = (target[over] - q_des[over]) / dt
            residual = residual - jac[:, over] @ qd[over]
            free &= ~over
            if k == n - 1 or not free.any():
                break
            sub = jac if free.all() else jac[:, free]
            sol = well_conditioned_solve(sub, residual, p.singular_threshold)
            if sol is None:
                sol, sigma, lam = damped_pseudo_inverse_solve(sub, residual, p.damping_max, p.singular_threshold)
                sigma_jac = None
            else:
                lam, sigma_jac = 0.0, sub
            qd[free] = sol
        read_vector(qd, self._qd, n)
        for i in range(n):
            self._at_limit[i] = 0.0 if free[i] else 1.0
        self._set_status(NAN if sigma_jac is not None else sigma, lam, 1.0, sigma_jac, False)

    def _set_status(self, sigma: float, damping: float, scale: float, jacobian, full_jacobian: bool) -> None:
        self._sigma, self._damping, self._scale = sigma, damping, scale
        self._status_jacobian, self._status_jacobian_is_full = jacobian, full_jacobian

    def _integrate(self, dt: float, qd) -> None:
        for i in range(self.n):
            self.qd_des_buffer[i] = qd[i]
            self.q_des_buffer[i] = clip(self.q_des_buffer[i] + qd[i] * dt, self._lower[i], self._upper[i])


def _common_scale(qd, qd_max, n: int) -> float:
    """The one factor that brings every |qd_i| within qd_max_i (1 if they are; 1 if any is NaN)."""
    ratio = 0.0
    for i in range(n):
        r = abs(qd[i]) / qd_max[i]
        if r != r:
            return 1.0
        if r > ratio:
            ratio = r
    return 1.0 / ratio if ratio > 1.0 else 1.0


def _check_dt(dt):
    if not dt > 0:
        raise ValueError(f"resolved-rate dt must be > 0 s, got {dt}")
