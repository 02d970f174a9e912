import numpy as np
import pytest

from control.admittance import Admittance, AdmittanceParams, contact_wrench, shift_wrench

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
