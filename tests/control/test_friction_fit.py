"""Fit pipeline recovers Table I; refuses data that do not excite the model."""
import numpy as np
import pytest

from heavylift.control.friction.feedforward import FrictionFeedforward
from heavylift.control.friction.fit import FitOptions, FitRecorder, fit_direct_drive_friction, fit_from_recorder
from heavylift.control.friction.models import TABLE_I_ACTUAL, direct_drive_friction, direct_drive_friction_magnitude


def synthetic(noise=0.002, seed=3, duration=50.0):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration, 1e-3)
    qd = 0.13 * np.sin(2 * np.pi * t / 7.0) + 0.1 * np.sin(2 * np.pi * t / 2.3)  # 0 .. 0.23 rad/s, reversals
    tau = 1500.0 + 1300.0 * np.sin(2 * np.pi * t / 11.0 + 0.3)
    est = direct_drive_friction_magnitude(TABLE_I_ACTUAL, qd, tau) * (1 + noise * rng.standard_normal(t.size))
    # learning transient: the observer starts at 0 and learns while the joint
    # first speeds up; these points must be dropped by the pipeline
    first = np.flatnonzero(np.abs(qd) >= 0.02)[0]
    est[:first] *= np.linspace(0.0, 0.5, first)
    return t, est, tau, qd


def test_recovers_table_i_with_noise():
    t, est, tau, qd = synthetic()
    res = fit_direct_drive_friction(t, est, tau, qd, FitOptions(downsample=10))
    assert res.usable, res.reason
    p = res.params
    assert p.a1 == pytest.approx(10.0, rel=0.02)
    assert p.a2 == pytest.approx(350.0, rel=0.02)
    assert p.a3 == pytest.approx(0.187, rel=0.02)
    assert p.a4 == pytest.approx(-1e-6, abs=0.5e-6)
    assert res.max_percent_error <= 1.99
    assert res.mean_percent_error <= 0.40
    assert np.all(res.std_errors > 0) and res.condition_number < 1e3
    # transient and slow points dropped
    assert res.n_points < t.size / 10


def test_recorder_is_bounded_and_feeds_the_fit():
    t, est, tau, qd = synthetic(duration=60.0)
    rec = FitRecorder(capacity=3000, decimation=10)
    for row in zip(t, est, tau, qd):
        rec.record(*row)
    assert len(rec) == 3000  # last 30 s only
    tt, *_ = rec.arrays()
    assert np.all(np.diff(tt) > 0) and tt[-1] == pytest.approx(t[-10], abs=0.01)
    res = fit_from_recorder(rec)
    assert res.usable, res.reason
    assert res.params.a3 == pytest.approx(0.187, rel=0.02)


def test_refuses_constant_velocity_and_torque():
    t = np.arange(0, 20, 1e-3)
    res = fit_direct_drive_friction(t, np.full(t.size, 700.0), np.full(t.size, 1000.0), np.full(t.size, 0.1))
    assert not res.usable and "velocity span" in res.reason


def test_refuses_ill_conditioned_without_span_checks():
    t, est, tau, qd = synthetic()
    tau = np.full_like(tau, 1000.0)  # torque never varies: a2, a3, a4 indistinguishable
    opts = FitOptions(downsample=10, min_torque_span=0.0)
    res = fit_direct_drive_friction(t, est, tau, qd, opts)
    assert not res.usable
    assert "ill-conditioned" in res.reason or "uncertain" in res.reason


def test_refuses_too_few_points():
    t, est, tau, qd = synthetic(duration=0.6)
    res = fit_direct_drive_friction(t, est, tau, qd, FitOptions(downsample=100))
    assert not res.usable and "too few" in res.reason


def test_feedforward_cancels_friction_and_is_smooth_at_rest():
    ff = FrictionFeedforward(TABLE_I_ACTUAL, smoothing_speed=0.005)
    qd = np.array([-0.2, -0.01, 0.01, 0.2])
    tau = np.array([500.0, -800.0, 1200.0, 3000.0])
    assert np.allclose(ff.torque(qd, tau), -direct_drive_friction(TABLE_I_ACTUAL, qd, tau))
    assert ff.torque(0.0, 1000.0) == 0.0
    assert ff.torque(0.0025, 0.0) == pytest.approx(0.5 * 350.0 * (1 + 10 * 0.0025))
