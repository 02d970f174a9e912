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

try:  # the gufunc behind np.linalg.inv, without its per-call checks and error-state setup
    from numpy.linalg._umath_linalg import inv as _inv_gufunc
except ImportError:  # pragma: no cover - other numpy layouts
    _inv_gufunc = None

# kinematics(q) -> (position (3,), rotation (3,3), jacobian (6,n)) of the tracked point
Kinematics = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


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
    s_min = s[-1] if s.size else 0.0
    lam2 = damping_max**2 * (1.0 - (s_min / threshold) ** 2) if s_min < threshold else 0.0
    gain = s / (s * s + lam2) if lam2 > 0 else np.where(s > 0, 1.0 / np.where(s > 0, s, 1.0), 0.0)
    return vt.T @ (gain * (u.T @ twist)), float(s_min), float(np.sqrt(lam2))


def well_conditioned_solve(jacobian: np.ndarray, twist: np.ndarray, threshold: float):
    """J^-1 v when J is square and provably far from singular, else None.

    Every cycle away from a singularity pays only an inverse instead of an SVD:
    s_min = 1 / |J^-1|_2 >= 1 / |J^-1|_F, so a Frobenius bound >= threshold proves
    lam = 0, where damped_pseudo_inverse_solve is the exact inverse too (equal up
    to rounding). Anything else (tall J at a joint limit, near-singular, singular)
    is left to the SVD."""
    rows, cols = jacobian.shape
    if rows != cols:
        return None
    if _inv_gufunc is not None and jacobian.dtype == np.float64:
        # same LAPACK call and bits as np.linalg.inv; a singular J gives NaN (refused below)
        # where np.linalg.inv raises
        with np.errstate(all="ignore"):
            inv = _inv_gufunc(jacobian, signature="d->d")
    else:
        try:
            inv = np.linalg.inv(jacobian)
        except np.linalg.LinAlgError:
            return None
    flat = inv.ravel()
    fro = math.sqrt(flat.dot(flat))
    if not fro * threshold <= 1.0:  # also refuses NaN / inf
        return None
    return inv @ twist


def _rotation_log(r: np.ndarray) -> np.ndarray:
    """so(3) log as a rotation vector (robust near 0 and pi). Scalar maths on
    Python floats: the 3x3 numpy calls cost more than the arithmetic."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = r.tolist()
    cos = min(max((r00 + r11 + r22 - 1.0) * 0.5, -1.0), 1.0)
    angle = math.acos(cos)
    wx, wy, wz = r21 - r12, r02 - r20, r10 - r01
    if angle < 1e-6:
        return np.array([0.5 * wx, 0.5 * wy, 0.5 * wz])
    if math.pi - angle < 1e-4:
        # axis from the diagonal of R = I + 2 sin^2(angle/2) K^2 ... use eigenvector
        vals, vecs = np.linalg.eigh(0.5 * (r + r.T))
        axis = vecs[:, np.argmax(vals)]
        if axis @ np.array([wx, wy, wz]) < 0:
            axis = -axis
        return angle * axis
    f = angle / (2.0 * math.sin(angle))
    return np.array([f * wx, f * wy, f * wz])


def _rotation_exp(w: np.ndarray) -> np.ndarray:
    """Rodrigues, I + sin K + (1 - cos) K^2 with K the unit skew matrix, in scalars."""
    x, y, z = w.tolist()
    return _rotation_exp_floats(x, y, z)


def _rotation_exp_floats(x: float, y: float, z: float) -> np.ndarray:
    """_rotation_exp of the rotation vector (x, y, z) given as floats."""
    angle = math.sqrt(x * x + y * y + z * z)
    if angle < 1e-9:
        return np.array([[1.0, -z, y], [z, 1.0, -x], [-y, x, 1.0]])
    x, y, z = x / angle, y / angle, z / angle
    s, c = math.sin(angle), 1.0 - math.cos(angle)
    return np.array([
        [1.0 - c * (y * y + z * z), c * x * y - s * z, c * x * z + s * y],
        [c * x * y + s * z, 1.0 - c * (x * x + z * z), c * y * z - s * x],
        [c * x * z - s * y, c * y * z + s * x, 1.0 - c * (x * x + y * y)],
    ])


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
            self._sigma_min, self._jacobian = float(s[-1]) if s.size else 0.0, None
        return self._sigma_min

    def __repr__(self):
        return (f"RateStatus(sigma_min={self.sigma_min}, damping={self.damping}, scale={self.scale}, "
                f"at_limit={self.at_limit})")


class ResolvedRate:
    def __init__(self, params: ResolvedRateParams, kinematics: Kinematics):
        self.params = params
        self._kinematics = kinematics
        n = params.q_lower.size
        self._q_des = np.zeros(n)
        self._qd_des = np.zeros(n)
        self._ref_pos: np.ndarray | None = None
        self._ref_rot: np.ndarray | None = None
        self.status = RateStatus()
        self._limits_of: ResolvedRateParams | None = None
        self._limits: tuple = ()

    @property
    def q_des(self) -> np.ndarray:
        return self._q_des.copy()

    @property
    def qd_des(self) -> np.ndarray:
        return self._qd_des.copy()

    def seed(self, q_des) -> None:
        """Bumpless (re)start from the current desired joints; clears the pose reference."""
        q = np.asarray(q_des, dtype=float)
        if q.shape != self._q_des.shape:
            raise ValueError(f"seed q_des has shape {q.shape}, expected {self._q_des.shape}")
        self._q_des = np.clip(q, self.params.q_lower, self.params.q_upper)
        self._qd_des = np.zeros_like(self._q_des)
        self._ref_pos = self._ref_rot = None

    def hold(self) -> np.ndarray:
        """No motion this cycle (deadman released): keep q_des, zero rate."""
        self._qd_des[:] = 0.0
        self._ref_pos = self._ref_rot = None
        return self._q_des.copy()

    def step_joint(self, dt: float, qd_cmd) -> np.ndarray:
        """Direct joint-rate mode."""
        _check_dt(dt)
        qd = np.asarray(qd_cmd, dtype=float)
        if qd.shape != self._q_des.shape:
            raise ValueError(f"joint rate command has shape {qd.shape}, expected {self._q_des.shape}")
        self._ref_pos = self._ref_rot = None
        return self._integrate(dt, self._limit_to_range(dt, qd.copy()))

    def step_twist(self, dt: float, twist) -> np.ndarray:
        """Cartesian mode: payload twist [v, w] in the base frame."""
        _check_dt(dt)
        p = self.params
        v = np.asarray(twist, dtype=float)
        if v.shape != (6,):
            raise ValueError(f"twist must have shape (6,) [v, w], got {v.shape}")
        v = _bounded_twist(v, p.speed_max, p.rate_max)
        pos, rot, jac = self._kinematics(self._q_des)
        if self._ref_pos is None:
            self._ref_pos, self._ref_rot = np.array(pos, dtype=float), np.array(rot, dtype=float)
        v_cmd = v
        # the 3-vector arithmetic on Python floats (the same IEEE operations, element by element,
        # as the numpy form it replaces); the norms stay numpy dot products (the same reduction)
        v0, v1, v2, v3, v4, v5 = v.tolist()
        if p.clik_gain > 0:
            r0, r1, r2 = self._ref_pos.tolist()
            p0, p1, p2 = pos.tolist()
            e0, e1, e2 = r0 - p0, r1 - p1, r2 - p2
            e3, e4, e5 = _rotation_log(self._ref_rot @ rot.T).tolist()
            err = np.array([e0, e1, e2, e3, e4, e5])
            lin, ang = err[:3], err[3:]
            norm = math.sqrt(lin.dot(lin))  # = np.linalg.norm, without its dispatch
            if norm > p.max_drift:  # cap stored error: move the reference
                k = p.max_drift / norm
                e0, e1, e2 = e0 * k, e1 * k, e2 * k
            norm = math.sqrt(ang.dot(ang))
            if norm > p.max_drift:
                k = p.max_drift / norm
                e3, e4, e5 = e3 * k, e4 * k, e5 * k
            ref_p = [p0 + e0, p1 + e1, p2 + e2]
            self._ref_rot = _rotation_exp_floats(e3, e4, e5) @ rot
            g = p.clik_gain
            v_cmd = np.array([v0 + g * e0, v1 + g * e1, v2 + g * e2, v3 + g * e3, v4 + g * e4, v5 + g * e5])
        else:
            ref_p = self._ref_pos.tolist()

        qd = self._solve_with_limits(dt, jac, v_cmd)
        scale = self.status.scale
        # the reference moves with the twist actually achievable this cycle
        self._ref_pos = np.array([ref_p[0] + scale * v0 * dt, ref_p[1] + scale * v1 * dt, ref_p[2] + scale * v2 * dt])
        self._ref_rot = _rotation_exp_floats(scale * v3 * dt, scale * v4 * dt, scale * v5 * dt) @ self._ref_rot
        return self._integrate(dt, qd)

    def _solve_with_limits(self, dt, jac, twist):
        p = self.params
        n = self._q_des.size
        free = None  # None: every joint free, the common case, without the mask arithmetic
        qd = np.zeros(n)
        residual = twist
        sigma, lam, sigma_jac = float("nan"), 0.0, None
        for _ in range(n):
            if free is None:
                sub = jac
            else:
                if not free.any():
                    break
                sub = jac if free.all() else jac[:, free]
            sol = well_conditioned_solve(sub, residual, p.singular_threshold)
            if sol is None:
                sol, sigma, lam = damped_pseudo_inverse_solve(sub, residual, p.damping_max, p.singular_threshold)
                sigma_jac = None
            else:
                lam, sigma_jac = 0.0, sub
            if free is None:
                qd = sol
            else:
                qd[free] = sol
            if free is None:
                # (q_des + qd dt > q_upper) | (... < q_lower), on floats (the same operations)
                lower, upper, _ = self._limit_lists(p)
                if not any(x > hi or x < lo for x, lo, hi in zip(
                        [q0 + v * dt for q0, v in zip(self._q_des.tolist(), qd.tolist())], lower, upper)):
                    break
                free = np.ones(n, dtype=bool)
            nxt = self._q_des + qd * dt
            over = free & ((nxt > p.q_upper) | (nxt < p.q_lower))
            if not over.any():
                break
            target = np.minimum(np.maximum(nxt, p.q_lower), p.q_upper)
            qd[over] = (target[over] - self._q_des[over]) / dt
            residual = residual - jac[:, over] @ qd[over]
            free &= ~over
        at_limit = np.zeros(n, dtype=bool) if free is None else ~free
        scale = _common_scale_floats(qd.tolist(), self._limit_lists(p)[2])
        self.status = RateStatus(sigma_min=sigma, damping=lam, scale=scale, at_limit=at_limit, jacobian=sigma_jac)
        return qd * scale

    def _limit_lists(self, p: ResolvedRateParams) -> tuple[list, list, list]:
        """q_lower, q_upper, qd_max of the params as float lists (per params object)."""
        if self._limits_of is not p:
            self._limits_of = p
            self._limits = (p.q_lower.tolist(), p.q_upper.tolist(), p.qd_max.tolist())
        return self._limits

    def _limit_to_range(self, dt, qd):
        p = self.params
        scale = _common_scale(qd, p.qd_max)
        qd *= scale
        nxt = np.clip(self._q_des + qd * dt, p.q_lower, p.q_upper)
        at_limit = nxt != self._q_des + qd * dt
        qd = (nxt - self._q_des) / dt
        self.status = RateStatus(scale=scale, at_limit=at_limit)
        return qd

    def _integrate(self, dt, qd):
        self._qd_des = qd
        # = np.clip(..., q_lower, q_upper) without clip's Python-level dispatch
        self._q_des = np.minimum(np.maximum(self._q_des + qd * dt, self.params.q_lower), self.params.q_upper)
        return self._q_des.copy()


def _bounded_twist(twist: np.ndarray, speed_max: float | None, rate_max: float | None) -> np.ndarray:
    """The twist with its linear part scaled to at most speed_max and its angular part to rate_max."""
    out = twist
    for part, limit in ((slice(0, 3), speed_max), (slice(3, 6), rate_max)):
        if limit is None:
            continue
        w = twist[part]
        norm = math.sqrt(w.dot(w))
        if norm > limit:
            if out is twist:
                out = twist.copy()
            out[part] = w * (limit / norm)
    return out


def _common_scale(qd, qd_max) -> float:
    ratio = (np.abs(qd) / qd_max).max() if qd.size else 0.0  # the method: no np.max dispatch
    return 1.0 / ratio if ratio > 1.0 else 1.0


def _common_scale_floats(qd: list, qd_max: list) -> float:
    """_common_scale on floats: the same ratios and the same result (NaN included)."""
    if not qd:
        return 1.0
    ratios = [abs(v) / m for v, m in zip(qd, qd_max)]
    ratio = max(ratios)
    if ratio != ratio or any(r != r for r in ratios):  # np.max propagates NaN; max() need not
        return 1.0
    return 1.0 / ratio if ratio > 1.0 else 1.0


def _check_dt(dt):
    if not dt > 0:
        raise ValueError(f"resolved-rate dt must be > 0 s, got {dt}")
