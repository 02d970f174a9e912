"""The controller's own rigid-body model of the manipulator (pinocchio).

Built from the robot model (MJCF) with every passive flex joint locked at 0 (the
model's flex springref makes 0 the loaded static shape at the nominal pose) and no
friction. The base frame is pinocchio's world frame (the base is fixed to the
vehicle). Joint order is the ``active_joints`` given, whatever the MJCF order.

Frames: every Jacobian here is LOCAL_WORLD_ALIGNED: the linear part is the
velocity of the frame's origin and the angular part the angular velocity, both
in base-frame coordinates, so Cartesian teleoperation twists need no rotation.

Actuator inertia: pinocchio reads joint ``armature`` (j3: reflected screw+motor
mass; j4-j6: rotor inertia) but not tendon armature (la_a, la_b). The load cells
of J1-J3 sit *after* the screws and their drives close a force loop on them, so
the reflected motor mass of J1-J3 is inside that loop and invisible to the
joint PID; by default it is therefore removed (``j1_j3_inertia_behind_force_loop``).
Direct-drive rotor inertia (j4-j6) is real inertia at the joint and is kept.

All pinocchio data are allocated once; each query costs a few microseconds.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from array import array
from pathlib import Path

import numpy as np
import pinocchio as pin

from .vecmath import cross, zeros

LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def read_custom_numerics(mjcf_path) -> dict[str, np.ndarray]:
    """``<custom><numeric name data>`` of an MJCF file (pinocchio ignores them)."""
    root = ET.parse(mjcf_path).getroot()
    out = {}
    for node in root.iter("numeric"):
        name = node.get("name")
        data = node.get("data", "")
        out[name] = np.array([float(x) for x in data.split()])
    return out


def _quat_matrix(wxyz) -> np.ndarray:
    w, x, y, z = np.asarray(wxyz, dtype=float) / np.linalg.norm(wxyz)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def read_fixed_site_pose(mjcf_path, site: str):
    """World pose of a site on a joint-free body chain, read from the MJCF.

    Pinocchio's MJCF parser drops sites of bodies welded to the world (the base
    here: imu_site, la_*_base), so they are read from the file. Supports pos and
    quat (MuJoCo defaults: radian angles irrelevant); other orientation
    attributes are refused rather than misread.
    """
    root = ET.parse(mjcf_path).getroot()
    parents = {child: parent for parent in root.iter() for child in parent}
    node = next((s for s in root.iter("site") if s.get("name") == site), None)
    if node is None:
        raise ValueError(f"site {site!r} not found in {mjcf_path}")
    chain = []
    while node is not None and node.tag in ("site", "body"):
        if node.tag == "body" and node.find("joint") is not None or node.find("freejoint") is not None:
            raise ValueError(f"site {site!r} is not fixed to the base: body {node.get('name')!r} has a joint")
        for attr in ("euler", "axisangle", "xyaxes", "zaxis"):
            if node.get(attr) is not None:
                raise ValueError(f"{node.tag} {node.get('name')!r} uses {attr}=; only pos/quat are supported here")
        chain.append(node)
        node = parents.get(node)
    pos, rot = np.zeros(3), np.eye(3)
    for n in reversed(chain):  # from the world down to the site
        local_p = np.array([float(x) for x in n.get("pos", "0 0 0").split()])
        local_r = _quat_matrix([float(x) for x in n.get("quat", "1 0 0 0").split()])
        pos = pos + rot @ local_p
        rot = rot @ local_r
    return pos, rot


class RigidModel:
    """active_joints: the model joints the controller drives, in its order; payload_frame: the
    site tracked (the default frame of the queries below); flex_prefix: passive joints, locked."""

    def __init__(self, mjcf_path, active_joints, payload_frame: str, flex_prefix: str = "flex_",
                 j1_j3_inertia_behind_force_loop: bool = True):
        path = Path(mjcf_path)
        if not path.is_file():
            raise FileNotFoundError(f"MJCF model not found: {path}")
        self.path = path
        full = pin.buildModelFromMJCF(str(path))
        names = list(full.names)[1:]
        missing = [j for j in active_joints if j not in names]
        if missing:
            raise ValueError(f"MJCF {path.name} lacks active joints {missing}; it has {names}")
        lock_ids = [full.getJointId(n) for n in names if n not in active_joints]
        unexpected = [n for n in names if n not in active_joints and not n.startswith(flex_prefix)]
        if unexpected:
            raise ValueError(f"MJCF {path.name} has joints {unexpected} that are neither active nor {flex_prefix}*")
        q_lock = pin.neutral(full)  # flex joints are hinges: neutral = 0
        self.model = pin.buildReducedModel(full, lock_ids, q_lock) if lock_ids else full
        self.data = self.model.createData()
        self.joint_names = tuple(active_joints)
        # index maps between our (active_joints) order and pinocchio's q/v order
        reduced = list(self.model.names)[1:]
        if any(self.model.joints[self.model.getJointId(n)].nq != 1 for n in reduced):
            raise ValueError("every active joint must be 1-DOF (hinge or slide)")
        self._to_pin = np.array([self.model.joints[self.model.getJointId(n)].idx_q for n in active_joints])
        self._identity_order = bool(np.all(self._to_pin == np.arange(len(active_joints))))
        self.n = len(active_joints)

        self.custom = read_custom_numerics(path)
        if j1_j3_inertia_behind_force_loop:
            for n in active_joints[:3]:
                self.model.armature[self.model.joints[self.model.getJointId(n)].idx_v] = 0.0
        self.q_lower = self._from_pin(self.model.lowerPositionLimit)
        self.q_upper = self._from_pin(self.model.upperPositionLimit)
        self.nominal_q = self.custom.get("nominal_q", np.zeros(self.n)).copy()
        if self.nominal_q.shape != (self.n,):
            raise ValueError(f"custom nominal_q has {self.nominal_q.size} values, expected {self.n}")
        self._frame_ids: dict[str, int] = {}
        self._q = np.zeros(self.model.nq)
        self._jac = np.zeros((6, self.model.nv))
        self.payload_frame = payload_frame
        self._payload_id = self.frame_id(payload_frame)
        # strict lower triangle: mass_matrix mirrors crba's upper triangle into it
        # by index (np.triu(m) + np.triu(m, 1).T gives the same bits at ~5x the cost)
        self._lower = np.tril_indices(self.model.nv, -1)
        self._upper_of_lower = (self._lower[1], self._lower[0])
        # the same two index sets flat (indexing the raveled matrix is the cheaper copy)
        nv2 = (self.model.nv, self.model.nv)
        self._lower_flat = np.ravel_multi_index(self._lower, nv2)
        self._upper_of_lower_flat = np.ravel_multi_index(self._upper_of_lower, nv2)

    # --- ordering helpers -------------------------------------------------
    def _pin_q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.n,):
            raise ValueError(f"joint vector has shape {q.shape}, expected ({self.n},) in order {self.joint_names}")
        if self._identity_order:
            return q
        self._q[self._to_pin] = q
        return self._q

    def _from_pin(self, v) -> np.ndarray:
        return np.array(v)[self._to_pin] if not self._identity_order else np.array(v)

    def frame_id(self, name: str) -> int:
        if name not in self._frame_ids:
            if not self.model.existFrame(name):
                raise ValueError(f"frame/site {name!r} not in model {self.path.name}")
            self._frame_ids[name] = self.model.getFrameId(name)
        return self._frame_ids[name]

    # --- dynamics ----------------------------------------------------------
    def gravity_torque(self, q, gravity_base) -> np.ndarray:
        """Joint torques/forces that hold the arm against ``gravity_base`` (m/s^2,
        base frame; from the accelerometer g = -f so tilt and heave are included)."""
        self.model.gravity.linear = np.asarray(gravity_base, dtype=float)
        return self._from_pin(pin.computeGeneralizedGravity(self.model, self.data, self._pin_q(q)))

    def mass_matrix(self, q) -> np.ndarray:
        pin.crba(self.model, self.data, self._pin_q(q))
        m = self.data.M.copy()
        flat = m.reshape(-1)  # a view: m is a fresh C-ordered copy
        flat[self._lower_flat] = flat[self._upper_of_lower_flat]  # crba fills the upper triangle only
        return m if self._identity_order else m[np.ix_(self._to_pin, self._to_pin)]

    def effective_inertia(self, q) -> np.ndarray:
        """M_ii(q): inertia of everything beyond joint i about (along) its axis,
        the other joints held; the observer's J and the tuning's nominal J."""
        pin.crba(self.model, self.data, self._pin_q(q))
        return self._from_pin(np.diag(self.data.M))

    # --- kinematics --------------------------------------------------------
    def frame_pose(self, q, name: str | None = None):
        """(position (3,), rotation (3,3)) of a frame (default: the payload's) in the base frame."""
        fid = self.frame_id(name or self.payload_frame)
        pin.forwardKinematics(self.model, self.data, self._pin_q(q))
        oMf = pin.updateFramePlacement(self.model, self.data, fid)
        return oMf.translation.copy(), oMf.rotation.copy()

    def frame_position(self, q, name: str | None = None) -> np.ndarray:
        """frame_pose(q, name)[0] without copying the rotation."""
        fid = self.frame_id(name or self.payload_frame)
        pin.forwardKinematics(self.model, self.data, self._pin_q(q))
        return pin.updateFramePlacement(self.model, self.data, fid).translation.copy()

    def forward_kinematics(self, q) -> None:
        """Joint placements at q into self.data (then pin.updateFramePlacement per frame)."""
        pin.forwardKinematics(self.model, self.data, self._pin_q(q))

    def frame_jacobian(self, q, name: str | None = None) -> np.ndarray:
        """6 x n LOCAL_WORLD_ALIGNED Jacobian [v; w] of a frame (columns in our joint order)."""
        jac = pin.computeFrameJacobian(self.model, self.data, self._pin_q(q), self.frame_id(name or self.payload_frame),
                                       LWA)
        return jac.copy() if self._identity_order else jac[:, self._to_pin]

    def kinematics(self, q, name: str | None = None):
        """(position, rotation, 6xn LWA Jacobian) of a frame in one pass."""
        fid = self.frame_id(name or self.payload_frame)
        jac = pin.computeFrameJacobian(self.model, self.data, self._pin_q(q), fid, LWA)
        oMf = pin.updateFramePlacement(self.model, self.data, fid)
        jac = jac.copy() if self._identity_order else jac[:, self._to_pin]
        return oMf.translation.copy(), oMf.rotation.copy(), jac

    def frame_points(self, q, names) -> list[np.ndarray]:
        """Positions of several frames after one forward-kinematics pass."""
        pin.forwardKinematics(self.model, self.data, self._pin_q(q))
        return [pin.updateFramePlacement(self.model, self.data, self.frame_id(n)).translation.copy() for n in names]

    def joint_jacobians(self, q) -> None:
        """Joint placements and joint Jacobians at q into self.data, in one pass (what
        forward_kinematics computes, plus the Jacobians): then frame_placement and
        frame_jacobian_computed read any frame without another pass."""
        pin.computeJointJacobians(self.model, self.data, self._pin_q(q))

    def frame_placement(self, fid: int):
        """The frame's placement (pin.SE3) from the joint placements in self.data."""
        return pin.updateFramePlacement(self.model, self.data, fid)

    def frame_jacobian_computed(self, fid: int) -> np.ndarray:
        """6 x n LWA Jacobian of a frame from the joint Jacobians in self.data (see joint_jacobians)."""
        jac = pin.getFrameJacobian(self.model, self.data, fid, LWA)  # a fresh array
        return jac if self._identity_order else jac[:, self._to_pin]

    def frames_kinematics(self, q, names):
        """[(position, 6xn LWA Jacobian)] of several frames after one pass."""
        pin.computeJointJacobians(self.model, self.data, self._pin_q(q))
        out = []
        for n in names:
            fid = self.frame_id(n)
            pos = pin.updateFramePlacement(self.model, self.data, fid).translation.copy()
            jac = pin.getFrameJacobian(self.model, self.data, fid, LWA)
            out.append((pos, jac.copy() if self._identity_order else jac[:, self._to_pin]))
        return out

    def payload_kinematics(self, q):
        return self.kinematics(q, self.payload_frame)


class _FrameSlot:
    """One frame a ModelPass reads: views of its placement in the pass's data, where its
    results go in the pass's buffers, and the joints that move it."""

    def __init__(self, model: RigidModel, data, name: str, jac_at: int):
        fid = model.frame_id(name)
        placement = data.oMf[fid]  # pinocchio keeps it in place: the views follow every pass
        self.translation, self.rotation = placement.translation, placement.rotation
        self.jac_at = jac_at  # offset of its Jacobian in ModelPass.jacobians, -1: none
        support = set(model.model.supports[model.model.frames[fid].parentJoint])
        self.moved_by = zeros(model.n)  # 1.0 for each joint (our order) that moves the frame
        for i, name_i in enumerate(model.joint_names):
            self.moved_by[i] = 1.0 if model.model.getJointId(name_i) in support else 0.0


class ModelPass:
    """One Pinocchio pass at a configuration, and every quantity the control cycle reads of it.

    update(q, gravity): generalized gravity at that gravity, the mass matrix (crba), the
    joint placements and Jacobians (computeJointJacobians) and every frame's placement
    (updateFramePlacements) into a pin.Data of its own; update_kinematics(q): the last two
    only, and nothing at all when q is the configuration of the last pass. The results are
    read through views of that data taken once, into buffers in our joint order:

    - q (n), gravity_torque (n), mass (n x n, full: crba fills the upper triangle);
    - per frame k of `frames`: positions[3k:3k+3], rotations[9k:9k+9] (base frame);
    - per frame j of `jacobian_frames` (a subset of frames, in that order): its
      LOCAL_WORLD_ALIGNED Jacobian, 6 x n at jacobians[6nj:6n(j+1)], built from the joint
      Jacobians as pinocchio's getFrameJacobian does (linear part v - p x w).
    """

    def __init__(self, model: RigidModel, frames, jacobian_frames=()):
        self.model = model
        self.n = n = model.n
        self._pin_model, self._data = model.model, model.model.createData()
        self.frames = tuple(frames)
        missing = [f for f in jacobian_frames if f not in self.frames]
        if missing:
            raise ValueError(f"jacobian_frames {missing} are not among the pass's frames {self.frames}")
        jac_at = {f: 6 * n * j for j, f in enumerate(jacobian_frames)}
        self._slots = tuple(_FrameSlot(model, self._data, f, jac_at.get(f, -1)) for f in self.frames)
        self._to_pin = array("i", model._to_pin.tolist())  # pinocchio's q and v index of each of our joints
        # the arrays handed to pinocchio, and the same arrays as the buffers the loops fill
        self._q_pin = np.zeros(model.model.nq)
        self._gravity = np.zeros(3)
        self._q_pin_v, self._gravity_v = self._q_pin, self._gravity
        self._model_gravity = model.model.gravity  # a reference: setting its linear part sets the model's
        self._g, self._mass_pin, self._jac_pin = self._data.g, self._data.M, self._data.J  # views
        self.q = zeros(n)
        self.gravity_torque = zeros(n)
        self.mass = zeros(n * n)
        self.positions = zeros(3 * len(self.frames))
        self.rotations = zeros(9 * len(self.frames))
        self.jacobians = zeros(6 * n * len(jacobian_frames))
        self._valid = False  # the buffers hold a pass at self.q

    def slot(self, frame: str) -> int:
        """k of a frame: its position at positions[3k], its rotation at rotations[9k]."""
        return self.frames.index(frame)

    def jacobian_at(self, frame: str) -> int:
        """The offset of a frame's Jacobian in jacobians."""
        return self._slots[self.slot(frame)].jac_at

    def update(self, q, gravity) -> None:
        """The whole pass at q (n) under gravity (3, m/s^2, base frame)."""
        self._set_q(q)
        for i in range(3):
            self._gravity_v[i] = gravity[i]
        self._model_gravity.linear = self._gravity
        pin.computeGeneralizedGravity(self._pin_model, self._data, self._q_pin)
        pin.crba(self._pin_model, self._data, self._q_pin)
        self._kinematics()
        n, to_pin, g, m_pin = self.n, self._to_pin, self._g, self._mass_pin
        for i in range(n):
            self.gravity_torque[i] = g[to_pin[i]]
            for j in range(n):
                a, b = to_pin[i], to_pin[j]
                self.mass[i * n + j] = m_pin[a, b] if a <= b else m_pin[b, a]

    def update_kinematics(self, q) -> None:
        """Frame placements and Jacobians at q (n), unless they are already at q."""
        if self._valid:
            same = True
            for i in range(self.n):
                if q[i] != self.q[i]:
                    same = False
                    break
            if same:
                return
        self._set_q(q)
        self._kinematics()

    def _set_q(self, q) -> None:
        for i in range(self.n):
            self.q[i] = q[i]
            self._q_pin_v[self._to_pin[i]] = q[i]

    def _kinematics(self) -> None:
        pin.computeJointJacobians(self._pin_model, self._data, self._q_pin)
        pin.updateFramePlacements(self._pin_model, self._data)
        n, to_pin, jac_pin = self.n, self._to_pin, self._jac_pin
        for k in range(len(self._slots)):
            slot = self._slots[k]
            t, r = slot.translation, slot.rotation
            for i in range(3):
                self.positions[3 * k + i] = t[i]
                for j in range(3):
                    self.rotations[9 * k + 3 * i + j] = r[i, j]
            if slot.jac_at < 0:
                continue
            p0, p1, p2 = t[0], t[1], t[2]
            out = self.jacobians
            at = slot.jac_at
            for c in range(n):
                if slot.moved_by[c] == 0.0:
                    for i in range(6):
                        out[at + i * n + c] = 0.0
                    continue
                col = to_pin[c]
                v0, v1, v2 = jac_pin[0, col], jac_pin[1, col], jac_pin[2, col]
                w0, w1, w2 = jac_pin[3, col], jac_pin[4, col], jac_pin[5, col]
                x0, x1, x2 = cross(p0, p1, p2, w0, w1, w2)
                out[at + c], out[at + n + c], out[at + 2 * n + c] = v0 - x0, v1 - x1, v2 - x2
                out[at + 3 * n + c], out[at + 4 * n + c], out[at + 5 * n + c] = w0, w1, w2
        self._valid = True
