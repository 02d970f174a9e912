"""The actuator drives' learned screw friction feed-forward (drives/screw_friction.py)."""
import dataclasses
import math

import numpy as np
import pytest

from heavylift.drives.screw_friction import ScrewFriction, ScrewFrictionConfig
from tests.drives.drive_test_bus import LA_SENSORS, SYNC_PERIOD, Sender, enabled_drive, feed, la_config

DT = 1e-3


def stored(**changes) -> ScrewFrictionConfig:
    return dataclasses.replace(ScrewFrictionConfig(coulomb_n=1000.0, load_slope=0.01, viscous_ns_per_m=2e4,
                                                   breakaway_ratio=1.4), **changes)


def test_at_rest_it_breaks_away_toward_the_reference_with_the_breakaway_level():
    f = ScrewFriction(stored())
    level = 1000.0 + 0.01 * 50_000.0
    assert f.step(DT, 0.0, 0.01, 50_000.0, 0.0, learning=False) == pytest.approx(1.4 * level)
    assert f.step(DT, 0.0, -0.01, -50_000.0, 0.0, learning=False) == pytest.approx(-1.4 * level)
    # no reference, no direction: nothing to break away toward
    assert f.step(DT, 0.0, 0.0, 50_000.0, 0.0, learning=False) == 0.0
    # inside the reference's linear zone the push is proportional (no relay at a hold)
    assert f.step(DT, 0.0, 0.25 * f.config.reference_speed, 50_000.0, 0.0, learning=False) == pytest.approx(
        0.25 * 1.4 * level)


def test_sliding_it_cancels_the_friction_of_the_actual_motion_not_the_reference():
    f = ScrewFriction(stored())
    level = 1000.0 + 0.01 * 30_000.0
    # sliding back against a reference that already points forward (an overshoot): the
    # friction brakes the actual motion, so that is what is cancelled
    v = -0.05
    expected = level * -1.0 + 2e4 * v
    got = f.step(DT, v, +0.02, 30_000.0, 0.0, learning=False)
    assert got == pytest.approx(expected, rel=1e-3)  # exp(-25) of the breakaway blend is left


def test_it_learns_the_friction_the_integrator_keeps_finding():
    # steady sliding: the force loop's integrator settles on the friction the feed-forward
    # misses, so feed it that residual and let the parameters follow
    true_c0, true_c1, true_cv = 1050.0, 0.014, 2.0e4
    f = ScrewFriction(ScrewFrictionConfig(adaptation_time_s=1.0))
    t = np.arange(0.0, 400.0, DT)
    v = 0.03 * np.sin(2 * np.pi * t / 7.0)
    load = 50_000.0 + 30_000.0 * np.sin(2 * np.pi * t / 23.0)
    for vi, fi in zip(v.tolist(), load.tolist()):
        s = (vi > 0) - (vi < 0)
        truth = (true_c0 + true_c1 * abs(fi)) * s + true_cv * vi
        ff_now = f.level(fi) * s + f.cv * vi
        f.step(DT, vi, vi, fi, truth - ff_now)
    assert f.c0 == pytest.approx(true_c0, rel=0.02)
    assert f.c1 == pytest.approx(true_c1, rel=0.02)
    assert f.cv == pytest.approx(true_cv, rel=0.02)


def test_it_learns_only_while_sliding_and_when_allowed():
    f = ScrewFriction(stored())
    before = (f.c0, f.c1, f.cv)
    f.step(DT, 0.5 * f.config.learn_speed, 0.01, 50_000.0, 500.0)  # creeping: the integrator holds stiction
    f.step(DT, 0.02, 0.02, 50_000.0, 500.0, learning=False)  # e.g. the loop's output limited
    assert (f.c0, f.c1, f.cv) == before
    f.step(DT, 0.02, 0.02, 50_000.0, 500.0)
    assert f.level(50_000.0) + 0.02 * f.cv > before[0] + 0.01 * 50_000.0 + 0.02 * before[2]


def test_an_impact_moves_the_learned_friction_only_at_the_bounded_rate():
    """A slot-wall impact on the light insertion's J3: the stroke rebounds at 0.1-0.3 m/s
    and the force loop's integrator holds -3.4 kN of the reflected mass's deceleration for
    tens of ms. That is not friction. Each learning step believes at most residual_limit_n
    of it, with the centred regressors bounded to regressor_limit of their scales, so 50 ms
    of it moves cv by at most that rate (4.3e3 -> 3.2e3); unbounded it took cv to 0."""
    def impact(config):
        f = ScrewFriction(config)
        for _ in range(20_000):  # steady sliding at 30 mm/s, no residual: the centres settle there
            f.step(DT, 0.03, 0.03, 60.0, 0.0)
        before = (f.c0, f.cv)
        for _ in range(50):
            f.step(DT, -0.25, 0.03, 60.0, 3400.0)
        return before, (f.c0, f.cv)

    c = stored(coulomb_n=550.0, load_slope=1e-4, viscous_ns_per_m=4300.0)
    (c0, cv), (c0_after, cv_after) = impact(c)
    rate = c.residual_limit_n / c.adaptation_time_s * c.regressor_limit / c.speed_scale  # N s/m per s
    assert 0.0 < abs(cv_after - cv) <= 1.0001 * 50 * DT * rate  # 1.1e3 on 4.3e3
    assert abs(c0_after - c0) < 0.1 * c0
    (_, cv), (_, cv_unbounded) = impact(dataclasses.replace(c, residual_limit_n=1e12, regressor_limit=1e12))
    assert abs(cv_unbounded - cv) > 3 * abs(cv_after - cv)


def test_bad_settings_name_the_field():
    with pytest.raises(ValueError, match="breakaway_ratio must be >= 1, got 0.9"):
        ScrewFrictionConfig(breakaway_ratio=0.9)
    with pytest.raises(ValueError, match="adaptation_time_s must be finite and > 0, got 0"):
        ScrewFrictionConfig(adaptation_time_s=0.0)
    with pytest.raises(ValueError, match="coulomb_n must be finite and >= 0, got -1"):
        ScrewFrictionConfig(coulomb_n=-1.0)
    with pytest.raises(ValueError, match="residual_limit_n must be finite and > 0, got inf"):
        ScrewFrictionConfig(residual_limit_n=math.inf)


def test_the_drive_adds_the_feed_forward_to_its_force_loop_at_the_nut():
    config = stored(adaptation_time_s=1e9)
    plain, tx, now = enabled_drive(setpoint=50_000.0)
    with_ff, tx2, _ = enabled_drive(setpoint=50_000.0)
    with_ff.friction = ScrewFriction(config)
    for drive, sender in ((plain, tx), (with_ff, tx2)):
        feed(drive, now + 0.0002, sender.sp(50_000.0, reference=0.01))
        feed(drive, now + SYNC_PERIOD, sender.sync())
    a = plain.control_step(now + SYNC_PERIOD + DT, LA_SENSORS).motor_torque
    b = with_ff.control_step(now + SYNC_PERIOD + DT, LA_SENSORS).motor_torque
    level = 1000.0 + 0.01 * LA_SENSORS.load_cell_force
    per_newton = la_config().force_loop.torque_per_newton
    assert b - a == pytest.approx(1.4 * level * per_newton, rel=1e-6)  # at rest: the breakaway push


def test_the_model_stores_what_the_drives_start_from():
    import mujoco

    from heavylift.dbc.machine import load_machine
    from heavylift.drives.linear_actuator import LinearActuatorConfig

    machine = load_machine()
    for payload in machine.payloads.values():
        model = mujoco.MjModel.from_xml_path(str(payload.model))
        for drive in machine.drives_of_kind("linear_actuator"):
            name = drive.model_actuator
            assert LinearActuatorConfig.from_mujoco(model, name).screw_friction is None
            sf = LinearActuatorConfig.from_mujoco(model, name, screw_friction=True).screw_friction
            assert sf.coulomb_n > 0 and sf.breakaway_ratio > 1 and math.isfinite(sf.viscous_ns_per_m)
