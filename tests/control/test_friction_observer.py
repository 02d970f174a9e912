"""Friedland-Park observer against the analytic error dynamics."""
import math

import numpy as np
import pytest

from heavylift.control.friction.models import TABLE_I_ACTUAL, direct_drive_friction, direct_drive_friction_magnitude
from heavylift.control.friction.observer import FrictionObserver, ObserverGains

DT = 1e-3


def simulate(gains, a_true, v_ref, t_end, inertia=500.0, adapt=True, a0=0.0):
    """1-DOF joint J qdd = tau_pid + tau_fc - a sgn(qd), velocity held by a stiff P loop."""
    obs = FrictionObserver(gains, a0)
    qd = v_ref
    kv = 500.0 * inertia  # stiff 500 1/s velocity loop: |qd| stays ~constant
    ts, errs = [], []
    tau_fc = obs.step(0.0, qd, 0.0, inertia, adapt)
    for k in range(1, int(t_end / DT) + 1):
        tau_pid = kv * (v_ref - qd)
        qd += DT / inertia * (tau_pid + tau_fc - a_true * math.copysign(1.0, qd))
        tau_fc = obs.step(k * DT, qd, kv * (v_ref - qd), inertia, adapt)
        ts.append(k * DT)
        errs.append(a_true - obs.a_hat)
    return np.array(ts), np.array(errs), obs


@pytest.mark.parametrize("mu,k,speed", [(1.0, 20.0, 0.1), (2.0, 100.0, 0.2), (1.5, 60.0, 0.3)])
def test_error_decays_as_analytic_exponential(mu, k, speed):
    gains = ObserverGains(k=k, mu=mu, v_cutoff=0.005, max_rate=500.0)
    a = 300.0
    ts, err, _ = simulate(gains, a, speed, 0.5)
    rate = k * mu * speed ** (mu - 1)
    expected = a * np.exp(-rate * ts)
    assert np.max(np.abs(err - expected)) < 0.02 * a
    assert abs(err[-1]) < 0.01 * a or rate * 0.5 < 5


def test_no_convergence_at_rest_and_frozen_when_not_adapting():
    gains = ObserverGains(k=20.0, mu=1.0)
    _, err, obs = simulate(gains, 300.0, 0.0, 0.3)  # qd = 0: stuck
    obs2 = FrictionObserver(gains, 120.0)
    for k in range(300):
        obs2.step(k * DT, 0.0, 50.0, 10.0)
    assert obs2.a_hat == 120.0  # below cut-off: no information, no adaptation
    _, err, obs = simulate(gains, 300.0, 0.1, 0.5, adapt=False, a0=100.0)
    assert obs.a_hat == 100.0
    assert np.allclose(err, 200.0)


def test_a_hat_continuous_when_inertia_changes():
    gains = ObserverGains(k=20.0)
    obs = FrictionObserver(gains, 50.0)
    obs.step(0.0, 0.2, 0.0, 10.0)
    obs.step(DT, 0.2, 0.0, 10.0)
    before = obs.a_hat
    obs.step(2 * DT, 0.2, 0.0, 30.0)  # J triples at constant speed, no torque
    assert obs.a_hat == pytest.approx(before)  # a naive z-form would jump by dJ*k*|qd|


def test_gain_bound_keeps_update_contracting_for_mu_below_one():
    # mu < 1: k mu |qd|^(mu-1) explodes near rest; the bound keeps gamma*dt <= 0.5
    gains = ObserverGains(k=20.0, mu=0.5, v_cutoff=1e-4, max_rate=500.0)
    assert gains.rate(1e-4) == 500.0
    # phi is the integral of rate: check numerically
    v = np.linspace(0, 1, 200001)
    rate = np.array([gains.rate(x) for x in v])
    integral = np.concatenate([[0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(v))])
    assert gains.phi(1.0) == pytest.approx(integral[-1], rel=1e-3)
    ts, err, _ = simulate(gains, 300.0, 0.002, 0.3)
    assert np.all(np.abs(err) <= 300.0 + 1e-9)  # never overshoots / diverges
    assert abs(err[-1]) < 1.0


def test_tracks_table_i_friction_while_moving():
    """Observer on a joint whose friction is eq. (2): estimate follows the true magnitude."""
    gains = ObserverGains(k=200.0, mu=1.0, max_rate=500.0)
    obs = FrictionObserver(gains)
    inertia, load = 160.0, 1500.0
    qd, kv = 0.0, 20.0 * 160.0
    tau_fc = 0.0
    errors = []
    for k in range(1, 6001):
        t = k * DT
        v_ref = 0.15 + 0.1 * np.sin(2 * np.pi * t / 3.0)
        tau_pid = kv * (v_ref - qd)
        tau_motor = tau_pid + tau_fc + load  # the motor also holds a static load (cancelled by "gravity")
        fric = direct_drive_friction(TABLE_I_ACTUAL, qd, tau_motor)
        qd += DT / inertia * (tau_pid + tau_fc + fric)
        tau_fc = obs.step(t, qd, kv * (v_ref - qd), inertia)
        if t > 1.0:
            errors.append(obs.a_hat / direct_drive_friction_magnitude(TABLE_I_ACTUAL, qd, tau_motor) - 1)
    assert np.max(np.abs(errors)) < 0.03


def test_bad_inputs_rejected():
    with pytest.raises(ValueError, match="v_cutoff"):
        ObserverGains(k=1.0, v_cutoff=0.0)
    obs = FrictionObserver(ObserverGains(k=1.0))
    obs.step(1.0, 0.1, 0.0, 1.0)
    with pytest.raises(ValueError, match="time must increase"):
        obs.step(1.0, 0.1, 0.0, 1.0)
    with pytest.raises(ValueError, match="inertia"):
        obs.step(2.0, 0.1, 0.0, 0.0)


def test_level_observer_settle_time_waits_out_each_start_and_reversal():
    from heavylift.control.friction.observer import LevelObserver

    def run(settle, speeds, u=100.0):
        obs = LevelObserver(ObserverGains(k=50.0, v_cutoff=0.02, settle_time=settle))
        levels = []
        for k, v in enumerate(speeds):
            obs.step(k * 1e-3, v, u * (1 if v >= 0 else -1), 10.0)
            levels.append(obs.level)
        return np.array(levels)

    speeds = [0.05] * 300 + [-0.05] * 300
    plain, settled = run(0.0, speeds), run(0.1, speeds)
    assert plain[5] > 0.0  # adapts from the second cycle on
    assert np.all(settled[:100] == 0.0) and settled[105] > 0.0  # only after 100 ms of sliding
    after_reversal = settled[300:400]
    assert np.all(after_reversal == after_reversal[0])  # held for 100 ms after the reversal
    assert settled[-1] > after_reversal[0]
    # both converge to the same level (u = L at constant speed)
    assert settled[-1] == pytest.approx(plain[-1], rel=0.05)
    with pytest.raises(ValueError):
        ObserverGains(k=1.0, settle_time=-1.0)


def test_a_directional_level_observer_keeps_each_directions_level_across_reversals():
    """A torque the model does not know (here a constant 20 N m pushing forward) reads as
    friction L - d sliding forward and L + d sliding back. One level carries the last
    direction's value into the next slide; per direction each starts from its own."""
    from heavylift.control.friction.observer import LevelObserver

    level, push, inertia = 300.0, 20.0, 10.0
    forward, back = level - push, level + push  # u needed to slide at constant speed

    def run(directional):
        obs = LevelObserver(ObserverGains(k=50.0, v_cutoff=0.02), directional=directional)
        at_reversal = []
        k = 0
        for lap in range(4):
            for v, u in ((0.05, forward), (-0.05, -back)):
                at_reversal.append(obs.level_toward(v))  # what the new slide is compensated with
                for _ in range(400):
                    obs.step(k * DT, v, u, inertia)
                    k += 1
        return obs, at_reversal

    obs, starts = run(True)
    assert obs.level_toward(1.0) == pytest.approx(forward, rel=1e-3)
    assert obs.level_toward(-1.0) == pytest.approx(back, rel=1e-3)
    assert np.allclose(starts[2::2], forward, rtol=1e-3) and np.allclose(starts[3::2], back, rtol=1e-3)
    single, starts = run(False)
    # the single level starts every slide from the other direction's value: 2 d off
    assert np.allclose(starts[2::2], back, rtol=1e-3) and np.allclose(starts[3::2], forward, rtol=1e-3)
    assert single.level_toward(1.0) == single.level_toward(-1.0) == single.level
