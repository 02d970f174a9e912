"""Rigid model against MuJoCo on the same MJCF; actuator moment arms against geometry."""
import time

import mujoco
import numpy as np
import pytest

from heavylift.control.actuators import ActuatorGeometryError, BaseActuators, ScrewTransmission
from heavylift.dbc.machine import load_machine

ACTIVE_JOINTS = load_machine().model_joints
PAIR = (("la_a_base", "la_a_boom"), ("la_b_base", "la_b_boom")), ("j1_yaw", "j2_pitch")


@pytest.fixture(scope="module")
def setup(rigid_model, heavy_path):
    rm = rigid_model
    mm = mujoco.MjModel.from_xml_path(heavy_path)
    return rm, mm, mujoco.MjData(mm)


def _mj_state(mm, d, q):
    d.qpos[:] = 0.0
    d.qvel[:] = 0.0
    for name, value in zip(ACTIVE_JOINTS, q):
        d.qpos[mm.joint(name).qposadr[0]] = value
    mujoco.mj_forward(mm, d)
    return [mm.joint(n).dofadr[0] for n in ACTIVE_JOINTS]


def random_q(rm, rng):
    return rm.q_lower + (rm.q_upper - rm.q_lower) * rng.uniform(0.1, 0.9, rm.n)


def test_gravity_kinematics_jacobian_match_mujoco(setup):
    rm, mm, d = setup
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = random_q(rm, rng)
        g = np.array([0.5, -0.8, -9.7])  # tilted deck
        mm.opt.gravity[:] = g
        dofs = _mj_state(mm, d, q)
        tendon_free = d.qfrc_bias[dofs]  # qvel = 0: gravity only
        assert np.allclose(rm.gravity_torque(q, g), tendon_free, rtol=1e-9, atol=1e-6)
        pos, rot, jac = rm.kinematics(q)
        sid = mm.site("payload_site").id
        assert np.allclose(pos, d.site_xpos[sid], atol=1e-12)
        assert np.allclose(rot, d.site_xmat[sid].reshape(3, 3), atol=1e-12)
        jp, jr = np.zeros((3, mm.nv)), np.zeros((3, mm.nv))
        mujoco.mj_jacSite(mm, d, jp, jr, sid)
        assert np.allclose(jac, np.vstack([jp, jr])[:, dofs], atol=1e-12)
    mm.opt.gravity[:] = [0, 0, -9.81]


def test_effective_inertia_is_mass_matrix_diagonal(setup):
    rm, mm, d = setup
    q = rm.nominal_q
    m = rm.mass_matrix(q)
    assert np.allclose(m, m.T) and np.all(np.linalg.eigvalsh(m) > 0)
    assert np.allclose(rm.effective_inertia(q), np.diag(m))
    # j3 (slide): everything beyond it translates along the axis: total mass beyond
    dofs = _mj_state(mm, d, q)
    beyond = sum(mm.body_mass[mm.body(b).id] for b in ("inner_boom", "wrist_pitch", "wrist_yaw", "tool", "payload"))
    assert rm.effective_inertia(q)[2] == pytest.approx(beyond)  # j3 armature behind the force loop: removed
    # j6 inertia: MuJoCo's M_66 (armature is real rotor inertia and kept)
    full = np.zeros((mm.nv, mm.nv))
    mujoco.mj_fullM(mm, d, full)
    assert rm.effective_inertia(q)[5] == pytest.approx(full[dofs[5], dofs[5]], rel=1e-9)


def test_per_call_cost(setup):
    rm, *_ = setup
    q, g = rm.nominal_q, np.array([0, 0, -9.81])
    costs = {}
    for name, fn in [("gravity", lambda: rm.gravity_torque(q, g)), ("inertia", lambda: rm.effective_inertia(q)),
                     ("kinematics", lambda: rm.kinematics(q))]:
        n = 2000
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        costs[name] = (time.perf_counter() - t0) / n * 1e6
    print("rigid model per-call cost [us]:", costs)
    assert max(costs.values()) < 50.0  # a few us each; generous bound for loaded CI machines


def test_moment_arms_hand_computation_and_finite_differences(setup):
    rm, *_ = setup
    act = BaseActuators(rm, *PAIR)
    q = np.zeros(6)
    # hand computation at q = 0: pivot (0,0,1.5), boom site a at pivot + (0.9, 0.35, -0.4), base site (0.9, 0.85, 0.3)
    boom, base = np.array([0.9, 0.35, 1.1]), np.array([0.9, 0.85, 0.3])
    u = (boom - base) / np.linalg.norm(boom - base)
    v_yaw = np.cross([0, 0, 1], boom)  # j1 about +z through the origin
    v_pitch = np.cross([0, -1, 0], boom - [0, 0, 1.5])  # j2 about -y through the pivot
    a = act.moment_arms(q)
    assert a[0] == pytest.approx([u @ v_yaw, u @ v_pitch], abs=1e-12)
    assert act.lengths(q)[0] == pytest.approx(np.linalg.norm(boom - base))
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = random_q(rm, rng)
        fd = np.zeros((2, 2))
        h = 1e-6
        for j in range(2):
            dq = np.zeros(6)
            dq[j] = h
            fd[:, j] = (act.lengths(q + dq) - act.lengths(q - dq)) / (2 * h)
        assert np.allclose(act.moment_arms(q), fd, atol=1e-8)
        tau = rng.normal(size=6) * 1e4
        f = act.setpoints(q, tau)
        assert np.allclose(act.joint_torques(q, f), tau[:3])
        # virtual work: F . dL = tau . dq
        assert f[:2] @ act.moment_arms(q) @ [0.3, -0.2] == pytest.approx(tau[:2] @ [0.3, -0.2])


def test_singular_actuator_geometry_is_an_error(setup):
    rm, *_ = setup
    act = BaseActuators(rm, *PAIR, max_condition=1.0 + 1e-9)  # only a perfectly isotropic A would pass
    with pytest.raises(ActuatorGeometryError, match="condition"):
        act.forces_from_torques(rm.nominal_q, [1.0, 1.0])


def test_screw_transmission_from_custom(setup):
    rm, *_ = setup
    tr = ScrewTransmission.from_custom(rm.custom, "la_a")
    assert tr.force_from_motor_torque(95.0) == pytest.approx(95.0 * 2 * np.pi * 5 / 0.02)
    assert tr.motor_torque_from_force(tr.force_from_motor_torque(12.0)) == pytest.approx(12.0)
