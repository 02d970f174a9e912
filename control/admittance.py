"""Insertion-mode admittance: wrench -> payload twist, M_a v_dot + D_a v = W.

W = operator wrench at the handle + contact wrench on the payload, both moved to
the payload site and expressed in the base (world-aligned) frame. Because the
environment's reaction enters W with its own sign, pushing into a surface makes
the contact force grow until it cancels the operator's force and the payload
stops: the operator cannot drive the payload into the environment.

Discretised with implicit Euler, v+ = (M v + dt W) / (M + dt D), stable for any
dt, and exact in steady state (v = W / D). Twist and wrench ordering is
[linear (3), angular (3)] as in pinocchio.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class AdmittanceParams:
    """mass [kg, kg*m^2] and damping [N*s/m, N*m*s/rad] per twist axis (6),
    force/torque deadband [N, N*m] on the input wrench (sensor offset, hand tremor),
    contact_force/torque_deadband [N, N*m] on the contact estimate alone, before it
    joins the handle's wrench (its error floor, see Admittance.step),
    max_linear_speed [m/s], max_angular_speed [rad/s] (norm limits on the output)."""

    mass: np.ndarray
    damping: np.ndarray
    force_deadband: float = 5.0
    torque_deadband: float = 1.0
    contact_force_deadband: float = 0.0
    contact_torque_deadband: float = 0.0
    max_linear_speed: float = 0.05
    max_angular_speed: float = 0.1

    def __post_init__(self):
        for name in ("mass", "damping"):
            value = np.broadcast_to(np.asarray(getattr(self, name), dtype=float), (6,)).copy()
            if np.any(value <= 0) or not np.all(np.isfinite(value)):
                raise ValueError(f"admittance {name} must be 6 finite values > 0, got {value}")
            object.__setattr__(self, name, value)
        for name in ("force_deadband", "torque_deadband", "contact_force_deadband", "contact_torque_deadband",
                     "max_linear_speed", "max_angular_speed"):
            if getattr(self, name) < 0:
                raise ValueError(f"admittance {name} must be >= 0, got {getattr(self, name)}")


def _cross(a, b) -> np.ndarray:
    """3-vector cross product (np.cross costs ~15 us on 3-vectors); the products on Python floats
    (numpy scalars do the same IEEE operations, at ten times the cost per element)."""
    a0, a1, a2 = a.tolist() if isinstance(a, np.ndarray) else a
    b0, b1, b2 = b.tolist() if isinstance(b, np.ndarray) else b
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _cross_floats(a0, a1, a2, b0, b1, b2) -> tuple[float, float, float]:
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


def _deadband(vec: np.ndarray, width: float) -> np.ndarray:
    """Norm deadband that is continuous: shrinks the vector by `width`."""
    norm = math.sqrt(vec.dot(vec))  # = float(np.linalg.norm(vec)) on a 1-D float vector, without its dispatch
    if norm <= width:
        return np.zeros(3)
    return vec * (1.0 - width / norm)


def _limit_norm(vec: np.ndarray, limit: float) -> np.ndarray:
    norm = math.sqrt(vec.dot(vec))  # = float(np.linalg.norm(vec))
    return vec * (limit / norm) if norm > limit else vec


class Admittance:
    def __init__(self, params: AdmittanceParams):
        self.params = params
        self._twist = np.zeros(6)

    @property
    def twist(self) -> np.ndarray:
        return self._twist.copy()

    def reset(self, twist=None) -> None:
        """Bumpless entry: start from the payload's current commanded twist (or rest)."""
        self._twist = np.zeros(6) if twist is None else np.asarray(twist, dtype=float).copy()

    def step(self, dt: float, wrench, contact=None) -> np.ndarray:
        """Twist for the operator's wrench plus the estimated contact wrench.

        The contact estimate (F/T minus the payload's modelled weight and inertia) has an
        error floor the handle's own sensor does not: the deck's motion and the model's
        orientation error at the F/T sensor. On the light payload in free space it reads
        a few N of lateral bias and 6-17 N of scatter; with the operator pushing along the
        slot, the shared norm deadband passes nearly all of that bias, and 3.8 N against the
        operator's 2 N/mm correction drifted the payload 1.3 mm sideways, into the mouth's
        face of the 2 mm slot. Hence its own deadband, above that bias and below the
        contacts that guide the payload into the mouth (control.controller.CONTACT_DEADBAND)."""
        if not dt > 0:
            raise ValueError(f"admittance dt must be > 0 s, got {dt}")
        w = np.asarray(wrench, dtype=float)
        if w.shape != (6,):
            raise ValueError(f"wrench must have shape (6,) [force, torque], got {w.shape}")
        p = self.params
        if contact is not None:
            c = np.asarray(contact, dtype=float)
            if c.shape != (6,):
                raise ValueError(f"contact wrench must have shape (6,) [force, torque], got {c.shape}")
            w = w + np.concatenate([_deadband(c[:3], p.contact_force_deadband),
                                    _deadband(c[3:], p.contact_torque_deadband)])
        w = np.concatenate([_deadband(w[:3], p.force_deadband), _deadband(w[3:], p.torque_deadband)])
        v = (p.mass * self._twist + dt * w) / (p.mass + dt * p.damping)
        v[:3] = _limit_norm(v[:3], p.max_linear_speed)
        v[3:] = _limit_norm(v[3:], p.max_angular_speed)
        self._twist = v
        return v.copy()


def shift_wrench(wrench, from_point, to_point) -> np.ndarray:
    """Same wrench (world-aligned), moment taken about to_point instead of from_point."""
    # elementwise on Python floats: the same IEEE operations as the 3-vector numpy form
    f0, f1, f2, t0, t1, t2 = _floats(wrench)
    p0, p1, p2 = _floats(from_point)
    q0, q1, q2 = _floats(to_point)
    c0, c1, c2 = _cross_floats(p0 - q0, p1 - q1, p2 - q2, f0, f1, f2)
    return np.array([f0, f1, f2, t0 + c0, t1 + c1, t2 + c2])


def rotate_wrench(rotation, wrench) -> np.ndarray:
    """Express a wrench given in a sensor frame in the world frame (R = world_R_sensor)."""
    w = np.asarray(wrench, dtype=float)
    out = np.empty(6)
    np.matmul(rotation, w[:3], out=out[:3])  # = np.concatenate([R @ w[:3], R @ w[3:]])
    np.matmul(rotation, w[3:], out=out[3:])
    return out


def contact_wrench(ft_wrench_world, payload_mass: float, payload_com_world, ft_point_world, gravity_world):
    """Wrench the environment exerts on the payload, about the F/T sensor point.

    ft_wrench_world: what the sensor reports, rotated into the world frame, with
    the convention *wrench exerted by the sensor on the payload side* (about the
    sensor point). Quasi-static balance of the payload,
    W_sensor + W_gravity + W_contact = 0, gives W_contact = -W_sensor - W_gravity
    where W_gravity = (m g, (c - p_ft) x m g). Dynamic (inertial) forces of the
    payload are neglected: at insertion speeds (cm/s) they are far below the
    contact forces of interest.
    """
    # elementwise on Python floats: the same IEEE operations as the 3-vector numpy form
    m = float(payload_mass)
    g0, g1, g2 = _floats(gravity_world)
    w0, w1, w2 = m * g0, m * g1, m * g2
    c0, c1, c2 = _floats(payload_com_world)
    p0, p1, p2 = _floats(ft_point_world)
    t0, t1, t2 = _cross_floats(c0 - p0, c1 - p1, c2 - p2, w0, w1, w2)
    s0, s1, s2, s3, s4, s5 = _floats(ft_wrench_world)
    return np.array([-s0 - w0, -s1 - w1, -s2 - w2, -s3 - t0, -s4 - t1, -s5 - t2])


def _floats(v) -> list:
    """The elements of a vector as Python floats (what np.asarray(v, dtype=float) would hold)."""
    return v.tolist() if isinstance(v, np.ndarray) and v.dtype == np.float64 else np.asarray(v, dtype=float).tolist()
