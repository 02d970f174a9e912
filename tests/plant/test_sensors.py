"""Sensor readings against the physics they measure."""
import mujoco
import numpy as np
import pytest

from heavylift.virtual_bus.plant.base_motion import BaseMotion
from heavylift.virtual_bus.plant.physics import Plant


def test_load_cell_reads_rod_force_after_friction_and_inertia():
    """la_j3 sliding under friction: the load cell equals the force the structure
    receives, M_struct[j3,:] qacc + bias[j3] (armature = motor/screw side excluded),
    and differs from the motor force by friction and reflected inertia."""
    p = Plant("light", friction="paper", noise=False)
    tau = p.hold_torques()
    tau[2] += 3000.0 / p.force_per_torque[2]  # 3 kN above hold: slides
    m, d = p.model, p.data
    M = np.zeros((m.nv, m.nv))
    j3 = m.joint("j3_extend").dofadr[0]
    t = 0.0
    checked = 0
    for i in range(400):
        p.step(t, tau)
        t += p.timestep
        tr = p.truth()
        if tr.drive_velocity[2] > 0.01:
            mujoco.mj_fullM(m, d, M)  # M and qacc of the step just taken
            M[j3, j3] -= m.dof_armature[j3]
            structure_side = M[j3] @ d.qacc + d.qfrc_bias[j3]
            assert tr.load_cell[2] == pytest.approx(structure_side, rel=2e-3, abs=5.0)
            assert tr.friction[2] < -400.0
            assert tr.load_cell[2] < tr.motor_force[2] + tr.friction[2] + 1.0
            checked += 1
    assert checked > 100


def test_load_cell_equals_hold_force_at_rest():
    p = Plant("heavy", friction="paper", noise=False)
    tau = p.hold_torques()
    for i in range(100):
        p.step(i * p.timestep, tau)
    np.testing.assert_allclose(p.truth().load_cell, p.hold_forces()[:3], rtol=1e-4, atol=1.0)


def test_accelerometer_reads_plus_g_at_rest_and_tilt_rotates_it():
    p = Plant("none", friction="paper", noise=False)
    p.step(0.0, p.hold_torques())
    np.testing.assert_allclose(p.read_sensors(p.timestep).accel, [0, 0, 9.81], atol=1e-3)
    roll, pitch = 0.1, -0.05
    p = Plant("none", friction="paper", noise=False, base_motion=BaseMotion(roll, pitch))
    p.step(0.0, p.hold_torques())
    cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
    R = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]]) @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    expected = R.T @ np.array([0, 0, 9.81])   # specific force rotated into the base
    np.testing.assert_allclose(p.read_sensors(p.timestep).accel, expected, atol=1e-3)
    assert np.linalg.norm(expected) == pytest.approx(9.81)


def _samples(seed, noise=True, n=30):
    p = Plant("light", seed=seed, noise=noise)
    tau = p.hold_torques()
    out = []
    t = 0.0
    for _ in range(n):
        p.step(t, tau)
        t += p.timestep
        out.append(p.read_sensors(t).values.copy())
    return np.array(out)


def test_same_seed_bit_identical_different_seed_differs():
    a, b, c = _samples(7), _samples(7), _samples(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    # noise free: two seeds agree exactly
    assert np.array_equal(_samples(1, noise=False), _samples(2, noise=False))


def test_noise_free_sample_is_quantised_truth():
    p = Plant("heavy", noise=False)
    tau = p.hold_torques()
    p.step(0.0, tau)
    s = p.read_sensors(p.timestep)
    tr = p.truth()
    np.testing.assert_allclose(s.q, tr.q, atol=0.5e-6 + 1e-12)
    np.testing.assert_allclose(s.load_cell, tr.load_cell, atol=0.5 + 1e-9)
    # heavy payload weight appears in the F/T sensor
    assert np.linalg.norm(s.ft_wrench[:3]) == pytest.approx(1350 * 9.81, rel=1e-3)


def test_handle_reads_applied_wrench_and_moves_machine():
    p = Plant("light", friction="none", noise=False)
    tau = p.hold_torques()
    w = np.array([0.0, 0.0, 500.0, 0, 0, 0])
    z0 = p.truth().payload_pos[2]
    t = 0.0
    for _ in range(200):
        p.step(t, tau, handle_wrench=w)
        t += p.timestep
    s = p.read_sensors(t)
    np.testing.assert_allclose(s.handle_wrench, w, atol=0.05)
    assert p.truth().payload_pos[2] > z0 + 1e-4
