"""The per-cycle fast paths against the straightforward implementations they replace."""
import numpy as np
import pytest

from heavylift.control.actuators import BaseActuators
from heavylift.control.friction.feedforward import smooth_sign
from heavylift.control.resolved_rate import _rotation_exp, _rotation_log, damped_pseudo_inverse_solve, well_conditioned_solve


def _reference_exp(w):
    angle = float(np.linalg.norm(w))
    k = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    if angle < 1e-9:
        return np.eye(3) + k
    k /= angle
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def _reference_log(r):
    angle = np.arccos(np.clip((np.trace(r) - 1.0) * 0.5, -1.0, 1.0))
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    return 0.5 * w if angle < 1e-6 else angle / (2.0 * np.sin(angle)) * w


def test_rotation_exp_and_log_match_the_matrix_forms():
    rng = np.random.default_rng(0)
    for scale in (1e-12, 1e-7, 1e-3, 0.3, 2.5):
        for _ in range(200):
            w = rng.normal(size=3) * scale
            assert np.allclose(_rotation_exp(w), _reference_exp(w), rtol=0, atol=1e-14)
            r = _reference_exp(w)
            assert np.allclose(_rotation_log(r), _reference_log(r), rtol=1e-12, atol=1e-15)


def test_inverse_fast_path_matches_the_svd_solve_and_refuses_near_singular():
    rng = np.random.default_rng(1)
    taken = 0
    for _ in range(2000):
        jac = rng.normal(size=(6, 6)) * rng.uniform(0.05, 3.0)
        jac[:, rng.integers(6)] *= rng.choice([1.0, 1e-3, 0.0])  # some near-singular / singular ones
        v = rng.normal(size=6)
        ref, s_min, lam = damped_pseudo_inverse_solve(jac, v, 0.05, 0.05)
        fast = well_conditioned_solve(jac, v, 0.05)
        if fast is None:
            continue
        taken += 1
        assert s_min >= 0.05 and lam == 0.0  # only taken where the SVD path does not damp
        assert np.allclose(fast, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
    assert taken > 500
    assert well_conditioned_solve(rng.normal(size=(6, 5)), rng.normal(size=6), 0.05) is None  # tall: SVD


def test_smooth_sign_is_the_clipped_ratio():
    qd = np.array([-1.0, -0.002, -1e-4, 0.0, 1e-4, 0.002, 1.0, np.inf, -np.inf])
    assert np.array_equal(smooth_sign(qd, 0.002), np.clip(qd / 0.002, -1.0, 1.0))


@pytest.fixture(scope="module")
def model(rigid_model):
    return rigid_model


def test_mass_matrix_and_actuator_solve_are_bit_identical_to_the_array_forms(model):
    import pinocchio as pin
    act = BaseActuators(model, (("la_a_base", "la_a_boom"), ("la_b_base", "la_b_boom")), ("j1_yaw", "j2_pitch"))
    rng = np.random.default_rng(2)
    for _ in range(50):
        q = np.clip(model.nominal_q + rng.normal(size=6) * 0.2, model.q_lower, model.q_upper)
        pin.crba(model.model, model.data, q)
        m = model.data.M
        assert np.array_equal(model.mass_matrix(q), np.triu(m) + np.triu(m, 1).T)
        a = act.moment_arms(q)
        t1, t2 = rng.normal(size=2) * 1e4
        det = a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]
        ref = np.array([a[1, 1] * t1 - a[1, 0] * t2, -a[0, 1] * t1 + a[0, 0] * t2]) / det
        assert np.array_equal(act.forces_from_torques(q, [t1, t2], a), ref)
