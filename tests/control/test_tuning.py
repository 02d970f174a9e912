"""The tuned PID on a rigid J s^2 joint has the paper's bandwidth and damping."""
import numpy as np
import pytest

from heavylift.control.pid import JointPid
from heavylift.control.tuning import closed_loop_bandwidth, design_pid, second_order_bandwidth_ratio
from heavylift.dbc.machine import load_machine

INERTIAS = np.array([48942.0, 2150.0, 161.9])  # j2, j3, j6 of the heavy model at nominal


def test_second_order_bandwidth_ratio_at_0_7():
    zeta = 0.7
    wn = 1.0
    w = second_order_bandwidth_ratio(zeta)
    mag = abs(wn**2 / ((1j * w) ** 2 + 2 * zeta * wn * 1j * w + wn**2))
    assert mag == pytest.approx(1 / np.sqrt(2), rel=1e-9)
    assert w == pytest.approx(1.0100, abs=1e-4)


def _amplitude_ratio(gains, inertia, freq, dt=1e-3, periods=14):
    """Drive the discrete PID + J s^2 (semi-implicit Euler) with a sine reference;
    fit the steady-state output amplitude over the last periods."""
    n = freq.size
    pid = JointPid(gains)
    q = np.zeros(n)
    qd = np.zeros(n)
    t_end = periods / freq.min()
    steps = int(t_end / dt)
    keep = int(4 / freq.min() / dt)
    ts, ys = [], []
    for k in range(steps):
        t = k * dt
        ref = np.sin(2 * np.pi * freq * t)
        u = pid.step(dt, ref, q, qd)
        qd = qd + dt * u / inertia
        q = q + dt * qd
        if k >= steps - keep:
            ts.append(t + dt)
            ys.append(q.copy())
    ts, ys = np.array(ts), np.array(ys)
    amp = []
    for i in range(n):
        basis = np.column_stack([np.sin(2 * np.pi * freq[i] * ts), np.cos(2 * np.pi * freq[i] * ts), np.ones_like(ts)])
        c, *_ = np.linalg.lstsq(basis, ys[:, i], rcond=None)
        amp.append(np.hypot(c[0], c[1]))
    return np.array(amp)


@pytest.mark.parametrize("payload,bandwidth", [("heavy", 0.5), ("light", 0.9)])
def test_bandwidth_and_damping(payload, bandwidth):
    """The machine's schedule: a decade below the payload's structural mode, damping 0.7."""
    schedule = load_machine().payload(payload)
    assert (schedule.bandwidth_hz, schedule.damping_ratio) == (bandwidth, 0.7)
    gains, design = design_pid(INERTIAS, schedule.bandwidth_hz, schedule.damping_ratio)
    # frequency domain on the continuous design model
    for j, kp, ki, kd in zip(INERTIAS, gains.kp, gains.ki, gains.kd):
        assert closed_loop_bandwidth(j, kp, ki, kd) / (2 * np.pi) == pytest.approx(bandwidth, rel=0.01)
        # dominant pole pair, including the D-term filter pole
        tau = 1 / (2 * np.pi * gains.d_cutoff_hz)
        # J s^2 (tau s + 1) s + Kd s^2 + (Kp s + Ki)(tau s + 1) = 0
        den = np.polyadd(np.polymul([j, 0, 0, 0], [tau, 1]), np.polyadd([kd, 0, 0], np.polymul([kp, ki], [tau, 1])))
        roots = np.roots(den)
        pair = roots[np.abs(roots.imag) > 1e-9]
        zeta = -pair.real[0] / np.abs(pair[0])
        assert zeta == pytest.approx(0.7, abs=0.05)
        assert np.all(roots.real < 0)
    # time domain: the implemented discrete PID at 1 ms, one joint per test frequency
    for j, index in zip(INERTIAS[[0, 2]], (0, 2)):
        freq = bandwidth * np.array([0.9, 1.0, 1.1])
        from heavylift.control.pid import PidGains

        g = PidGains(
            kp=np.full(3, gains.kp[index]), ki=np.full(3, gains.ki[index]), kd=np.full(3, gains.kd[index]),
            i_limit=np.full(3, np.inf), d_cutoff_hz=gains.d_cutoff_hz,
        )
        amp = _amplitude_ratio(g, j, freq)
        # -3 dB crossing lies within +-10 % of the target bandwidth
        assert amp[0] > 1 / np.sqrt(2) > amp[2], amp
        assert amp[1] == pytest.approx(1 / np.sqrt(2), abs=0.03)


def test_gains_formula_and_errors():
    gains, design = design_pid([1.0], 0.5, 0.7, integral_ratio=0.0)
    wn = 2 * np.pi * 0.5 / second_order_bandwidth_ratio(0.7)
    assert gains.kp[0] == pytest.approx(wn**2)
    assert gains.kd[0] == pytest.approx(2 * 0.7 * wn)
    assert gains.ki[0] == 0.0
    with pytest.raises(ValueError, match="bandwidth_hz"):
        design_pid([1.0], 0.0, 0.7)
    with pytest.raises(ValueError, match="inertias"):
        design_pid([0.0], 0.5, 0.7)


def test_anti_windup_stops_integrating_into_saturation():
    gains, _ = design_pid([10.0], 0.9, 0.7, i_limit=5.0)
    pid = JointPid(gains)
    for _ in range(1000):
        pid.step(1e-3, [1.0], [0.0], [0.0], saturated=[1.0])
    assert pid.integral_torque[0] == 0.0
    for _ in range(100000):
        pid.step(1e-3, [1.0], [0.0], [0.0])
    assert pid.integral_torque[0] == pytest.approx(5.0)
