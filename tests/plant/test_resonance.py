"""Lowest structural resonance, measured from the model (not from constants)."""
import mujoco
import numpy as np
import pytest
import scipy.linalg

from heavylift.virtual_bus.plant.physics import Plant

TARGET = {"heavy": 5.0, "light": 9.0}


def linearised_flex_frequencies(plant):
    """Eigen-frequencies of the flex DOFs with the active joints clamped: the flex
    sub-block of the mass matrix and of the stiffness (spring + gravity, by finite
    differences of the generalised forces)."""
    m, d = plant.model, plant.data
    f = plant.flex_dof
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_forward(m, d)
    mujoco.mj_fullM(m, d, M)
    Mff = M[np.ix_(f, f)]
    K = np.zeros((f.size, f.size))
    h = 1e-6
    for j, (qa, dof) in enumerate(zip(plant.flex_qpos, f)):
        forces = []
        for s in (+h, -h):
            d.qpos[qa] += s
            mujoco.mj_forward(m, d)
            forces.append((d.qfrc_passive - d.qfrc_bias)[f].copy())
            d.qpos[qa] -= s
        K[:, j] = -(forces[0] - forces[1]) / (2 * h)
    mujoco.mj_forward(m, d)
    w2 = scipy.linalg.eigh(K, Mff, eigvals_only=True)
    return np.sqrt(w2) / (2 * np.pi)


@pytest.mark.parametrize("payload", ["heavy", "light"])
def test_eigen_frequency(payload):
    p = Plant(payload, friction="none", noise=False)
    fz = linearised_flex_frequencies(p)
    assert fz.min() == pytest.approx(TARGET[payload], rel=0.10)


@pytest.mark.parametrize("payload", ["heavy", "light"])
def test_ring_down_fft(payload):
    """Kick the boom with all drives braked (clamped) and read the peak of the
    flex angle's spectrum."""
    p = Plant(payload, friction="paper", noise=False)
    tau = p.hold_torques()
    brake = np.ones(6, dtype=bool)
    p.data.qpos[p.flex_qpos[0]] += 2e-3
    n = 4096
    x = np.empty(n)
    t = 0.0
    for i in range(n):
        p.step(t, tau, brake=brake)
        t += p.timestep
        x[i] = p.data.qpos[p.flex_qpos[0]]
    x -= x.mean()
    spec = np.abs(np.fft.rfft(x * np.hanning(n), 8 * n))
    freqs = np.fft.rfftfreq(8 * n, p.timestep)
    f_peak = freqs[np.argmax(spec[1:]) + 1]
    assert f_peak == pytest.approx(TARGET[payload], rel=0.10)
    # and it decays (structural damping present)
    assert np.abs(x[-500:]).max() < 0.2 * np.abs(x[:500]).max()
