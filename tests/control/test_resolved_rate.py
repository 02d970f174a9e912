import numpy as np
import pytest

from heavylift.control.resolved_rate import ResolvedRate, ResolvedRateParams, damped_pseudo_inverse_solve


@pytest.fixture(scope="module")
def model(rigid_model):
    return rigid_model


def make_rr(model, qd_max=1.0, clik=5.0):
    p = ResolvedRateParams(model.q_lower, model.q_upper, np.full(6, qd_max), clik_gain=clik)
    return ResolvedRate(p, model.kinematics)


def test_straight_line_cartesian_motion(model):
    rr = make_rr(model)
    q0 = model.nominal_q + np.array([0.1, 0.2, 0.0, -0.2, 0.3, 0.1])
    rr.seed(q0)
    p0, r0, _ = model.kinematics(q0)
    v = np.array([0.05, -0.03, 0.02, 0.0, 0.0, 0.0])
    dt = 1e-3
    worst = 0.0
    for k in range(1, 2001):
        q = rr.step_twist(dt, v)
        p, r, _ = model.kinematics(q)
        worst = max(worst, np.linalg.norm(p - (p0 + v[:3] * k * dt)))
    assert worst < 1e-4  # 0.1 mm off a 12 cm straight line
    assert np.allclose(r, r0, atol=1e-4)  # orientation held


def test_singular_pose_gives_bounded_rates():
    # planar 2-link arm fully stretched: rank-1 Jacobian in (x, y)
    def kin(q):
        l1, l2 = 1.0, 1.0
        jac = np.zeros((6, 2))
        jac[0] = [-l1 * np.sin(q[0]) - l2 * np.sin(q[0] + q[1]), -l2 * np.sin(q[0] + q[1])]
        jac[1] = [l1 * np.cos(q[0]) + l2 * np.cos(q[0] + q[1]), l2 * np.cos(q[0] + q[1])]
        return np.zeros(3), np.eye(3), jac

    p = ResolvedRateParams(np.full(2, -3.0), np.full(2, 3.0), np.full(2, 100.0), damping_max=0.05, clik_gain=0.0)
    rr = ResolvedRate(p, kin)
    rr.seed([0.0, 0.0])
    v = np.array([0.1, 0.0, 0, 0, 0, 0.0])  # along the stretched arm: unreachable
    rr.step_twist(1e-3, v)
    assert np.all(np.abs(rr.qd_des) <= np.linalg.norm(v) / (2 * 0.05) + 1e-9)
    assert rr.status.damping == pytest.approx(0.05)
    # away from the singularity no damping: exact inverse
    _, _, jac = kin(np.array([0.3, 1.0]))
    qd, s_min, lam = damped_pseudo_inverse_solve(jac, jac @ [0.2, -0.1], 0.05, 0.05)
    assert lam == 0.0 and np.allclose(qd, [0.2, -0.1])


def test_joint_position_and_velocity_limits(model):
    rr = make_rr(model, qd_max=0.2)
    q0 = model.nominal_q.copy()
    q0[2] = 0.99  # 1 cm from the j3 extension limit
    rr.seed(q0)
    p0 = model.kinematics(q0)[0]
    for _ in range(3000):
        q = rr.step_twist(1e-3, [0.1, 0.0, 0.0, 0, 0, 0])  # extend along the boom
        assert np.all(q <= model.q_upper + 1e-12) and np.all(q >= model.q_lower - 1e-12)
        assert np.all(np.abs(rr.qd_des) <= 0.2 + 1e-12)
    assert q[2] == pytest.approx(model.q_upper[2])
    assert rr.status.at_limit[2]
    # the stretched arm cannot extend further without j3: it stops there, bounded
    assert model.kinematics(q)[0][0] - p0[0] == pytest.approx(0.01, abs=2e-3)


def test_direct_joint_mode_clamps(model):
    rr = make_rr(model, qd_max=0.1)
    rr.seed(model.nominal_q)
    for _ in range(12000):
        q = rr.step_joint(1e-3, [0.5, 0, 0, 0, 0, -0.05])
    assert q[0] == pytest.approx(model.q_upper[0])
    assert q[5] == pytest.approx(-0.05 * 12.0 * 0.2)  # scaled by the common factor 0.1/0.5


def test_the_cartesian_speed_and_turn_rate_are_bounded_keeping_the_direction(model):
    params = ResolvedRateParams(model.q_lower, model.q_upper, np.full(6, 10.0), clik_gain=0.0,
                                speed_max=0.1, rate_max=0.05)
    rr = ResolvedRate(params, model.payload_kinematics)
    rr.seed(model.nominal_q)
    q0 = model.nominal_q.copy()
    twist = np.array([0.3, -0.4, 0.0, 0.0, 0.0, 0.2])  # 0.5 m/s, 0.2 rad/s
    rr.step_twist(0.001, twist)
    achieved = model.frame_jacobian(q0) @ rr.qd_des
    assert achieved[:3] == pytest.approx([0.06, -0.08, 0.0], abs=1e-9)  # 0.1 m/s along the same line
    assert achieved[3:] == pytest.approx([0.0, 0.0, 0.05], abs=1e-9)
    within = ResolvedRate(params, model.payload_kinematics)
    within.seed(q0)
    slow = np.array([0.05, 0.0, 0.02, 0.0, 0.01, 0.0])
    within.step_twist(0.001, slow)
    assert model.frame_jacobian(q0) @ within.qd_des == pytest.approx(slow, abs=1e-9)
