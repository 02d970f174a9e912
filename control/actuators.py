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

import math
from array import array
from dataclasses import dataclass

import numpy as np

from .rigid_model import RigidModel, read_fixed_site_pose
from .vecmath import matrix_to_numpy, read_matrix, read_vector, to_numpy, zeros

INF = float("inf")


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
    joints: the two model joints the pair moves (yaw, pitch), the first two of the model's.

    The moment-arm matrix A (2x2) is a row-major buffer of 4 in the *_into methods, which
    the control cycle calls on its buffers; the others take and return arrays."""

    def __init__(self, model: RigidModel, attachments, joints, max_condition: float = 1e3):
        if len(attachments) != 2 or len(joints) != 2:
            raise ValueError(f"the base pair is two actuators on two joints, got {attachments} on {joints}")
        self.model = model
        self.max_condition = max_condition
        # base sites are on the base body (fixed); pinocchio drops them, read the file
        self._base_points = [read_fixed_site_pose(model.path, b)[0] for b, _ in attachments]
        self._base = zeros(6)
        for i in range(2):
            for k in range(3):
                self._base[3 * i + k] = self._base_points[i][k]
        self.boom_frames = tuple(m for _, m in attachments)
        self._boom_ids = [model.frame_id(m) for m in self.boom_frames]
        self._c1, self._c2 = (model.joint_names.index(j) for j in joints)

    def lengths(self, q) -> np.ndarray:
        booms = self.model.frame_points(q, self.boom_frames)
        return np.array([np.linalg.norm(b - a) for a, b in zip(self._base_points, booms)])

    def moment_arms(self, q, *, kinematics_done: bool = False) -> np.ndarray:
        """A[i, j] = dL_i / dq_j, i in (la_a, la_b), j in (j1, j2); metres per radian.
        kinematics_done: the model's data already holds the joint Jacobians at q
        (RigidModel.joint_jacobians(q)): no second kinematics pass."""
        m = self.model
        if not kinematics_done:
            m.joint_jacobians(q)
        n = m.n
        boom, jac, arms = zeros(3), zeros(6 * n), zeros(4)
        for i in range(2):
            read_vector(m.frame_placement(self._boom_ids[i]).translation, boom, 3)
            read_matrix(m.frame_jacobian_computed(self._boom_ids[i]), jac, 6, n)
            self._arm_row(i, boom, 0, jac, 0, n, arms)
        return matrix_to_numpy(arms, 2, 2)

    def moment_arms_into(self, positions, at_a: int, at_b: int, jacobians, jac_a: int, jac_b: int, n: int,
                         arms) -> None:
        """A into arms from the boom sites' positions (3 at at_a, at_b) and LOCAL_WORLD_ALIGNED
        Jacobians (6 x n row-major at jac_a, jac_b), as a rigid_model.ModelPass holds them."""
        self._arm_row(0, positions, at_a, jacobians, jac_a, n, arms)
        self._arm_row(1, positions, at_b, jacobians, jac_b, n, arms)

    def _arm_row(self, i: int, boom, at_p: int, jac, at_j: int, n: int, arms) -> None:
        """Row i of A: u^T J_p[:, (j1, j2)], u the unit vector from the base site to the boom site."""
        d0, d1, d2 = boom[at_p] - self._base[3 * i], boom[at_p + 1] - self._base[3 * i + 1], \
            boom[at_p + 2] - self._base[3 * i + 2]
        length = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        u0, u1, u2 = d0 / length, d1 / length, d2 / length
        c1, c2 = self._c1, self._c2
        arms[2 * i] = u0 * jac[at_j + c1] + u1 * jac[at_j + n + c1] + u2 * jac[at_j + 2 * n + c1]
        arms[2 * i + 1] = u0 * jac[at_j + c2] + u1 * jac[at_j + n + c2] + u2 * jac[at_j + 2 * n + c2]

    def _check(self, arms) -> None:
        # 2x2 condition number in closed form (np.linalg.cond costs ~10 us):
        # smax^2 + smin^2 = |A|_F^2, smax * smin = |det A|
        a00, a01, a10, a11 = arms[0], arms[1], arms[2], arms[3]
        det = abs(a00 * a11 - a01 * a10)
        fro2 = a00 * a00 + a01 * a01 + a10 * a10 + a11 * a11
        disc = fro2 * fro2 - 4.0 * det * det
        smax2 = 0.5 * (fro2 + math.sqrt(disc if disc > 0.0 else 0.0))
        cond = smax2 / det if det > 0 else INF
        if not cond < self.max_condition:
            raise ActuatorGeometryError(
                f"base actuator moment-arm matrix A = {[[a00, a01], [a10, a11]]} has condition {cond:.3g} "
                f"(> {self.max_condition:.3g}); cannot map (j1, j2) torques onto la_a, la_b"
            )

    def _arms(self, q, arms) -> array:
        """A at q (numpy 2x2, or None: computed) as a buffer."""
        buf = zeros(4)
        read_matrix(self.moment_arms(q) if arms is None else arms, buf, 2, 2)
        return buf

    def forces_from_torques(self, q, tau_12, arms=None) -> np.ndarray:
        """[F_la_a, F_la_b] (N, push > 0) producing joint torques (tau_j1, tau_j2).
        ``arms``: A already computed at q this cycle (saves the kinematics)."""
        a = self._arms(q, arms)
        tau = zeros(6)
        t1, t2 = np.asarray(tau_12, dtype=float).tolist()
        tau[self._c1], tau[self._c2] = t1, t2
        out = zeros(3)
        self.setpoints_into(tau, a, out)
        return to_numpy(out, 0, 2)

    def torques_from_forces(self, q, forces_ab, arms=None) -> np.ndarray:
        """(tau_j1, tau_j2) from load-cell forces [F_la_a, F_la_b]."""
        f1, f2 = np.asarray(forces_ab, dtype=float).tolist()
        return self.joint_torques(q, [f1, f2, 0.0], arms)[:2]

    def setpoints(self, q, joint_torque, arms=None) -> np.ndarray:
        """[F_la_a, F_la_b, F_la_j3] for the first three joint torques/forces."""
        a = self._arms(q, arms)
        tau = np.asarray(joint_torque, dtype=float)
        out = zeros(3)
        self.setpoints_into(tau, a, out)
        return to_numpy(out, 0, 3)

    def setpoints_into(self, joint_torque, arms, out) -> None:
        """setpoints() on buffers: solves A^T F = tau explicitly (2x2); ActuatorGeometryError if A is
        ill-conditioned."""
        self._check(arms)
        a00, a01, a10, a11 = arms[0], arms[1], arms[2], arms[3]
        t1, t2 = joint_torque[self._c1], joint_torque[self._c2]
        det = a00 * a11 - a01 * a10
        out[0], out[1] = (a11 * t1 - a10 * t2) / det, (-a01 * t1 + a00 * t2) / det
        out[2] = joint_torque[2]

    def stroke_rates(self, q, qd, arms=None) -> np.ndarray:
        """[dL_la_a, dL_la_b, dL_la_j3]/dt (m/s, extending > 0) for joint rates qd (j1..j3 used)."""
        a = self._arms(q, arms)
        out = zeros(3)
        self.stroke_rates_into(np.asarray(qd, dtype=float), a, out)
        return to_numpy(out, 0, 3)

    def stroke_rates_into(self, qd, arms, out) -> None:
        v1, v2 = qd[self._c1], qd[self._c2]
        out[0], out[1] = arms[0] * v1 + arms[1] * v2, arms[2] * v1 + arms[3] * v2
        out[2] = qd[2]

    def joint_torques(self, q, forces, arms=None) -> np.ndarray:
        """(tau_j1, tau_j2, F_j3) from [F_la_a, F_la_b, F_la_j3] load cells."""
        a = self._arms(q, arms)
        f = zeros(3)
        if not read_vector(forces, f, 3):
            raise ValueError(f"actuator forces must be 3 values [la_a, la_b, la_j3], got shape {np.shape(forces)}")
        out = zeros(3)
        self.joint_torques_into(f, a, out)
        return to_numpy(out, 0, 3)

    def joint_torques_into(self, forces, arms, out) -> None:
        """joint_torques() on buffers: A^T F_ab, F_j3 (out may be forces)."""
        f1, f2 = forces[0], forces[1]
        out[0], out[1] = arms[0] * f1 + arms[2] * f2, arms[1] * f1 + arms[3] * f2
        out[2] = forces[2]
