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

from dataclasses import dataclass

import numpy as np

from .vecmath import cross, limit_norm3, matvec3, norm3, read_matrix, read_vector, to_numpy, zeros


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


def _deadband(v, at: int, width: float) -> None:
    """Norm deadband of v[at:at + 3], in place, continuous: shrinks the vector by `width`."""
    norm = norm3(v, at)
    if norm <= width:
        for i in range(at, at + 3):
            v[i] = 0.0
    else:
        k = 1.0 - width / norm
        for i in range(at, at + 3):
            v[i] = v[i] * k


class Admittance:
    def __init__(self, params: AdmittanceParams):
        self.twist_buffer = zeros(6)
        self._mass, self._damping = zeros(6), zeros(6)
        self._wrench, self._contact = zeros(6), zeros(6)  # scratch
        self.params = params

    @property
    def params(self) -> AdmittanceParams:
        return self._params

    @params.setter
    def params(self, params: AdmittanceParams) -> None:
        self._params = params
        for i in range(6):
            self._mass[i], self._damping[i] = params.mass[i], params.damping[i]
        self._force_deadband, self._torque_deadband = params.force_deadband, params.torque_deadband
        self._contact_force_deadband = params.contact_force_deadband
        self._contact_torque_deadband = params.contact_torque_deadband
        self._max_linear_speed, self._max_angular_speed = params.max_linear_speed, params.max_angular_speed

    @property
    def twist(self) -> np.ndarray:
        return to_numpy(self.twist_buffer, 0, 6)

    def reset(self, twist=None) -> None:
        """Bumpless entry: start from the payload's current commanded twist (or rest)."""
        if twist is None:
            for i in range(6):
                self.twist_buffer[i] = 0.0
        elif not read_vector(twist, self.twist_buffer, 6):
            raise ValueError(f"admittance twist must have shape (6,), got {np.shape(twist)}")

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
        w = zeros(6)
        if not read_vector(wrench, w, 6):
            raise ValueError(f"wrench must have shape (6,) [force, torque], got {np.shape(wrench)}")
        c = None
        if contact is not None:
            c = zeros(6)
            if not read_vector(contact, c, 6):
                raise ValueError(f"contact wrench must have shape (6,) [force, torque], got {np.shape(contact)}")
        self.update(dt, w, c)
        return self.twist

    def update(self, dt: float, wrench, contact) -> None:
        """step() on buffers of 6 (contact: None if not given), the twist into self.twist_buffer."""
        if not dt > 0:
            raise ValueError(f"admittance dt must be > 0 s, got {dt}")
        w = self._wrench
        for i in range(6):
            w[i] = wrench[i]
        if contact is not None:
            c = self._contact
            for i in range(6):
                c[i] = contact[i]
            _deadband(c, 0, self._contact_force_deadband)
            _deadband(c, 3, self._contact_torque_deadband)
            for i in range(6):
                w[i] = w[i] + c[i]
        _deadband(w, 0, self._force_deadband)
        _deadband(w, 3, self._torque_deadband)
        v = self.twist_buffer
        for i in range(6):  # implicit Euler of M v' + D v = w
            v[i] = (self._mass[i] * v[i] + dt * w[i]) / (self._mass[i] + dt * self._damping[i])
        limit_norm3(v, 0, self._max_linear_speed)
        limit_norm3(v, 3, self._max_angular_speed)


def shift_wrench(wrench, from_point, to_point) -> np.ndarray:
    """Same wrench (world-aligned), moment taken about to_point instead of from_point."""
    w, p, q = _vectors((wrench, 6), (from_point, 3), (to_point, 3))
    shift_wrench_into(w, p, 0, q, 0, w)
    return to_numpy(w, 0, 6)


def shift_wrench_into(wrench, p, at_p: int, q, at_q: int, out) -> None:
    """shift_wrench from the point p[at_p:at_p + 3] to q[at_q:at_q + 3] into out (out may be wrench)."""
    f0, f1, f2 = wrench[0], wrench[1], wrench[2]
    c0, c1, c2 = cross(p[at_p] - q[at_q], p[at_p + 1] - q[at_q + 1], p[at_p + 2] - q[at_q + 2], f0, f1, f2)
    out[3], out[4], out[5] = wrench[3] + c0, wrench[4] + c1, wrench[5] + c2
    out[0], out[1], out[2] = f0, f1, f2


def rotate_wrench(rotation, wrench) -> np.ndarray:
    """Express a wrench given in a sensor frame in the world frame (R = world_R_sensor)."""
    (w,) = _vectors((wrench, 6))
    r = zeros(9)
    read_matrix(rotation, r, 3, 3)
    out = zeros(6)
    rotate_wrench_into(r, 0, w, out)
    return to_numpy(out, 0, 6)


def rotate_wrench_into(r, at_r: int, wrench, out) -> None:
    """rotate_wrench with R the row-major 3x3 at r[at_r:at_r + 9], into out (out may be wrench)."""
    matvec3(r, at_r, wrench, 0, out, 0)
    matvec3(r, at_r, wrench, 3, out, 3)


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
    s, c, p, g = _vectors((ft_wrench_world, 6), (payload_com_world, 3), (ft_point_world, 3), (gravity_world, 3))
    contact_wrench_into(s, float(payload_mass), c, 0, p, 0, g, s)
    return to_numpy(s, 0, 6)


def contact_wrench_into(ft_wrench_world, payload_mass: float, com, at_com: int, ft_point, at_ft: int, gravity,
                        out) -> None:
    """contact_wrench with the points at com[at_com:at_com + 3] and ft_point[at_ft:at_ft + 3], into out
    (out may be ft_wrench_world)."""
    m = payload_mass
    w0, w1, w2 = m * gravity[0], m * gravity[1], m * gravity[2]
    t0, t1, t2 = cross(com[at_com] - ft_point[at_ft], com[at_com + 1] - ft_point[at_ft + 1],
                       com[at_com + 2] - ft_point[at_ft + 2], w0, w1, w2)
    s = ft_wrench_world
    out[0], out[1], out[2] = -s[0] - w0, -s[1] - w1, -s[2] - w2
    out[3], out[4], out[5] = -s[3] - t0, -s[4] - t1, -s[5] - t2


def _vectors(*specs) -> list:
    """Each (vector, n) as a buffer of n floats (ValueError naming its shape otherwise)."""
    out = []
    for v, n in specs:
        buf = zeros(n)
        if not read_vector(v, buf, n):
            raise ValueError(f"expected a vector of {n} values, got shape {np.shape(v)}")
        out.append(buf)
    return out
