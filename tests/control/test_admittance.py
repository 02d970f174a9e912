import numpy as np
import pytest

from heavylift.control.admittance import Admittance, AdmittanceParams, contact_wrench, shift_wrench

PARAMS = AdmittanceParams(mass=[100.0] * 6, damping=[2000.0] * 6, force_deadband=0.0, torque_deadband=0.0,
                          max_linear_speed=1.0, max_angular_speed=1.0)


def test_constant_force_gives_steady_velocity_w_over_d():
    adm = Admittance(PARAMS)
    w = np.array([40.0, -20.0, 0.0, 0.0, 0.0, 10.0])
    for _ in range(2000):
        v = adm.step(1e-3, w)
    assert np.allclose(v, w / PARAMS.damping, rtol=1e-6)
    # first-order response with time constant M/D = 50 ms
    adm.reset()
    for _ in range(50):
        v = adm.step(1e-3, w)
    assert v[0] / (w[0] / 2000.0) == pytest.approx(1 - np.exp(-1), abs=0.01)


def test_contact_force_cancels_operator_and_payload_stops():
    adm = Admittance(PARAMS)
    x, wall, k_env = 0.0, 0.01, 2e5  # stiff wall 1 cm ahead
    f_op = 100.0
    for _ in range(5000):
        f_contact = -k_env * max(0.0, x - wall)
        v = adm.step(1e-3, [f_op + f_contact, 0, 0, 0, 0, 0])
        x += v[0] * 1e-3
    assert abs(v[0]) < 1e-6
    assert x - wall == pytest.approx(f_op / k_env, rel=1e-3)  # penetration only as deep as the force balance


def test_speed_limit_and_deadband():
    adm = Admittance(AdmittanceParams(mass=[10.0] * 6, damping=[100.0] * 6, force_deadband=5.0, max_linear_speed=0.05))
    assert np.all(adm.step(1e-3, [4.0, 0, 0, 0, 0, 0]) == 0.0)
    for _ in range(1000):
        v = adm.step(1e-3, [1000.0, 1000.0, 0, 0, 0, 0])
    assert np.linalg.norm(v[:3]) == pytest.approx(0.05)


def test_the_contact_estimate_has_its_own_deadband_so_its_bias_does_not_steer_the_push():
    """An operator pushes along the slot (60 N, x); the contact estimate carries a free-space
    bias sideways (4 N, y) and a small moment. Summed before one norm deadband, 92 % of
    the bias passes and drifts the payload sideways at F / D; deadbanded on its own it does
    not. A wall's reaction, far above that floor, still acts less only the deadband."""
    params = AdmittanceParams(mass=[100.0] * 6, damping=[1500.0] * 6, contact_force_deadband=10.0,
                              contact_torque_deadband=1.0, max_linear_speed=1.0, max_angular_speed=1.0)
    push, bias = np.array([60.0, 0, 0, 0, 0, 0]), np.array([0.0, 4.0, 0, 0, 0, 0.5])
    shared, separate = Admittance(params), Admittance(params)
    for _ in range(3000):
        v_shared = shared.step(1e-3, push + bias)
        v_separate = separate.step(1e-3, push, bias)
    kept = 1.0 - 5.0 / np.hypot(60.0, 4.0)  # the shared norm deadband shrinks the sum by 5 N
    assert v_shared[1] == pytest.approx(kept * 4.0 / 1500.0, rel=1e-3)  # 2.4 mm/s sideways
    assert v_separate[1] == 0.0 and v_separate[5] == 0.0
    assert v_separate[0] == pytest.approx((60.0 - params.force_deadband) / 1500.0, rel=1e-3)
    wall = Admittance(params)
    for _ in range(3000):
        v_wall = wall.step(1e-3, push, [-500.0, 0, 0, 0, 0, 0])
    assert v_wall[0] == pytest.approx((60.0 - (500.0 - 10.0) + 5.0) / 1500.0, rel=1e-3)
    with pytest.raises(ValueError, match=r"contact wrench must have shape \(6,\)"):
        wall.step(1e-3, push, [1.0, 2.0, 3.0])


def test_contact_wrench_removes_payload_weight():
    m, g = 135.0, np.array([0.0, 0.3, -9.8])  # tilted deck
    com, ft = np.array([1.0, 0.0, 1.5]), np.array([0.8, 0.0, 1.5])
    weight = m * g
    support = np.concatenate([-weight, -np.cross(com - ft, weight)])  # sensor holds the payload
    assert np.allclose(contact_wrench(support, m, com, ft, g), 0.0, atol=1e-9)
    push = np.array([-50.0, 0, 0, 0, 0, 0])  # environment pushes on the payload at com
    env_about_ft = shift_wrench(push, com, ft)
    reading = support - env_about_ft  # sensor now also balances the contact
    assert np.allclose(contact_wrench(reading, m, com, ft, g), env_about_ft)
