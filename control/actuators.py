"""Joint torques <-> actuator forces for J1-J3.

J1 (yaw) and J2 (pitch) are driven together by the two base linear actuators
la_a, la_b. Actuator length L_i = |p_boom_i(q) - p_base_i| (base sites fixed),
so dL_i/dq = u_i^T J_p,i(q) with u_i the unit vector base -> boom site and J_p,i
the linear part of the boom site's (world-aligned) Jacobian. With the 2x2
moment-arm matrix A = dL/d(q1, q2), virtual work F^T dL = tau^T dq gives

    tau_12 = A^T F_ab      and      F_ab = A^-T tau_12

F positive = pushing (lengthening), the MJCF tendon actuator convention. A is
checked for conditioning every call: a near-singular A means the actuators
cannot produce an arbitrary (yaw, pitch) torque and the geometry (or model) is
wrong, so that is an error, not something to clip silently.

J3 is prismatic with its actuator along the joint axis: F_j3 = tau_3.
Screw transmission (paper): F_loadcell = tau_motor * 2 pi R_g / L.
"""
from __future__ import annotations

from dataclasses import dataclass

import math

import numpy as np

from .rigid_model import RigidModel, read_fixed_site_pose


class ActuatorGeometryError(ValueError):
    """The base actuator moment-arm matrix is (near) singular."""


@dataclass(frozen=True)
class ScrewTransmission:
    lead: float  # m per screw revolution
    gear_ratio: float  # motor revolutions per screw revolution

    def force_from_motor_torque(self, tau_motor):
        return np.asarray(tau_motor) * 2.0 * np.pi * self.gear_ratio / self.lead

    def motor_torque_from_force(self, force):
        return np.asarray(force) * self.lead / (2.0 * np.pi * self.gear_ratio)

    @classmethod
    def from_custom(cls, custom: dict, actuator: str) -> "ScrewTransmission":
        try:
            return cls(float(custom[f"{actuator}_lead"][0]), float(custom[f"{actuator}_gear_ratio"][0]))
        except KeyError as exc:
            raise ValueError(f"MJCF <custom> lacks {exc.args[0]!r} needed for actuator {actuator}") from None


class BaseActuators:
    """Geometry of the base pair (J1, J2) and the j3 actuator.

    attachments: each base actuator's (base site, boom site), the pair's order;
    joints: the two model joints the pair moves (yaw, pitch)."""

    def __init__(self, model: RigidModel, attachments, joints, max_condition: float = 1e3):
        if len(attachments) != 2 or len(joints) != 2:
            raise ValueError(f"the base pair is two actuators on two joints, got {attachments} on {joints}")
        self.model = model
        self.max_condition = max_condition
        q0 = model.nominal_q
        # base sites are on the base body (fixed); pinocchio drops them, read the file
        self._base_points = [read_fixed_site_pose(model.path, b)[0] for b, _ in attachments]
        self._boom_names = [m for _, m in attachments]
        self._boom_ids = [model.frame_id(m) for m in self._boom_names]
        self._cols = [model.joint_names.index(j) for j in joints]

    def lengths(self, q) -> np.ndarray:
        booms = self.model.frame_points(q, self._boom_names)
        return np.array([np.linalg.norm(b - a) for a, b in zip(self._base_points, booms)])

    def moment_arms(self, q, *, kinematics_done: bool = False) -> np.ndarray:
        """A[i, j] = dL_i / dq_j, i in (la_a, la_b), j in (j1, j2); metres per radian.
        kinematics_done: the model's data already holds the joint Jacobians at q
        (RigidModel.joint_jacobians(q) this cycle): no second kinematics pass."""
        m = self.model
        if not kinematics_done:
            m.joint_jacobians(q)
        a = np.empty((2, 2))
        c1, c2 = self._cols
        for i, (base, fid) in enumerate(zip(self._base_points, self._boom_ids)):
            boom = m.frame_placement(fid).translation
            jac = m.frame_jacobian_computed(fid)
            d = boom - base
            # = d / np.sqrt(d @ d) and u @ jac[:3, c]: the same sqrt and the same dot routine
            # (matmul of two 1-D arrays is np.dot's), without the ufunc dispatch
            u = d / math.sqrt(d.dot(d))
            a[i, 0] = u.dot(jac[:3, c1])
            a[i, 1] = u.dot(jac[:3, c2])
        return a

    def _checked(self, a: np.ndarray) -> np.ndarray:
        # 2x2 condition number in closed form (np.linalg.cond costs ~10 us):
        # smax^2 + smin^2 = |A|_F^2, smax * smin = |det A|
        # Python floats: element access on a 2x2 ndarray costs more than the maths
        (a00, a01), (a10, a11) = a.tolist()
        det = abs(a00 * a11 - a01 * a10)
        fro2 = a00 * a00 + a01 * a01 + a10 * a10 + a11 * a11
        smax2 = 0.5 * (fro2 + math.sqrt(max(fro2 * fro2 - 4.0 * det * det, 0.0)))
        cond = smax2 / det if det > 0 else np.inf
        if not cond < self.max_condition:
            raise ActuatorGeometryError(
                f"base actuator moment-arm matrix A = {a.tolist()} has condition {cond:.3g} "
                f"(> {self.max_condition:.3g}); cannot map (j1, j2) torques onto la_a, la_b"
            )
        return a

    def forces_from_torques(self, q, tau_12, arms=None) -> np.ndarray:
        """[F_la_a, F_la_b] (N, push > 0) producing joint torques (tau_j1, tau_j2).
        ``arms``: A already computed at q this cycle (saves the kinematics)."""
        a = self._checked(self.moment_arms(q) if arms is None else arms)
        t1, t2 = np.asarray(tau_12, dtype=float).tolist()
        # solve A^T F = tau explicitly (2x2), in floats (same operations as the ndarray form)
        (a00, a01), (a10, a11) = a.tolist()
        det = a00 * a11 - a01 * a10
        return np.array([(a11 * t1 - a10 * t2) / det, (-a01 * t1 + a00 * t2) / det])

    def torques_from_forces(self, q, forces_ab, arms=None) -> np.ndarray:
        """(tau_j1, tau_j2) from load-cell forces [F_la_a, F_la_b]."""
        a = self.moment_arms(q) if arms is None else arms
        return a.T @ np.asarray(forces_ab, dtype=float)

    def setpoints(self, q, joint_torque, arms=None) -> np.ndarray:
        """[F_la_a, F_la_b, F_la_j3] for the first three joint torques/forces."""
        tau = np.asarray(joint_torque, dtype=float)
        f = np.empty(3)
        f[:2] = self.forces_from_torques(q, tau[self._cols], arms)
        f[2] = tau[2]
        return f

    def stroke_rates(self, q, qd, arms=None) -> np.ndarray:
        """[dL_la_a, dL_la_b, dL_la_j3]/dt (m/s, extending > 0) for joint rates qd (j1..j3 used)."""
        a = self.moment_arms(q) if arms is None else arms
        v = np.asarray(qd, dtype=float)
        out = np.empty(3)
        out[:2] = a @ v[self._cols]
        out[2] = v[2]
        return out

    def joint_torques(self, q, forces, arms=None) -> np.ndarray:
        """(tau_j1, tau_j2, F_j3) from [F_la_a, F_la_b, F_la_j3] load cells."""
        f = np.asarray(forces, dtype=float)
        out = np.empty(3)
        out[:2] = self.torques_from_forces(q, f[:2], arms)
        out[2] = f[2]
        return out
