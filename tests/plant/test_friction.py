"""Friction: the equations at sample points, and what the simulation realises."""
import math

import numpy as np
import pytest

from heavylift.virtual_bus.plant.friction import (TABLE_I_J6, Eq1Params, FrictionConfig, default_eq1,
                                        default_eq2, eq1_friction, eq2_friction,
                                        stribeck_friction)
from heavylift.virtual_bus.plant.friction_drift import DriftConfig, FrictionDrift
from heavylift.virtual_bus.plant.physics import Plant


def test_eq2_table_i_sample_points():
    p = TABLE_I_J6
    for qd, tau in [(0.05, 1000.0), (-0.2, 3000.0), (0.5, -2500.0), (1.0, 0.0)]:
        hand = -(1 + 10 * abs(qd)) * (350 + 0.187 * abs(tau) - 1e-6 * tau * tau) * math.copysign(1, qd)
        assert eq2_friction(qd, tau, p) == pytest.approx(hand, rel=1e-9)


def test_eq1_sample_points_and_static_above_sliding():
    p = Eq1Params(a1=0.02, a2=1500.0, a3=2e4, b1=1.0, b2=-0.3, b3=200.0)
    for v, F in [(0.01, 5e4), (-0.1, 8e4), (0.2, -3e4)]:
        s = 1.0 - 0.3 * (1 - math.exp(-200 * abs(v)))
        hand = -((1500 + 0.02 * abs(F)) * s + 2e4 * abs(v)) * math.copysign(1, v)
        assert eq1_friction(v, F, p) == pytest.approx(hand, rel=1e-9)
    # Stribeck drop: just above zero speed more than at sliding speed (viscous removed)
    low = -eq1_friction(1e-3, 0.0, Eq1Params(a1=0, a2=1000, a3=0))
    high = -eq1_friction(0.1, 0.0, Eq1Params(a1=0, a2=1000, a3=0))
    assert low > 1.2 * high
    # smooth sign goes through zero
    assert eq1_friction(0.0, 1e4, p) == 0.0


def test_stribeck_variant_reduces_to_eq2_when_fast():
    p = TABLE_I_J6
    cfg = FrictionConfig(form="stribeck")
    assert stribeck_friction(0.5, 1000.0, p, cfg.stribeck) == pytest.approx(
        eq2_friction(0.5, 1000.0, p), rel=1e-9)
    assert abs(stribeck_friction(1e-3, 1000.0, p, cfg.stribeck)) > abs(eq2_friction(1e-3, 1000.0, p)) * 1.3


def _drive_j6(friction, tau_extra, seconds=1.0, payload="light"):
    p = Plant(payload, friction=friction, noise=False)
    tau = p.hold_torques()
    tau[5] += tau_extra
    log = []
    t = 0.0
    for _ in range(int(seconds / p.timestep)):
        p.step(t, tau)
        t += p.timestep
        tr = p.truth()
        log.append((tr.drive_velocity[5], tr.motor_force[5], tr.friction[5]))
    return p, np.array(log)


def test_simulated_j6_friction_follows_eq2_when_sliding():
    _, log = _drive_j6("paper", tau_extra=900.0)
    v, tau, fr = log.T
    moving = np.abs(v) > 0.02
    assert moving.sum() > 100
    expected = eq2_friction(v[moving], tau[moving], default_eq2()["DD_J6"])
    np.testing.assert_allclose(fr[moving], expected, rtol=1e-3)


def test_j6_sticks_below_breakaway_and_frictionless_does_not():
    p, log = _drive_j6("paper", tau_extra=300.0)  # below a2 = 350 N m
    assert np.abs(log[-100:, 0]).max() < 1e-4
    assert abs(p.truth().q[5]) < 1e-4
    assert log[-1, 2] == pytest.approx(-300.0, rel=0.01)  # stiction balances the torque
    p, log = _drive_j6("none", tau_extra=300.0, seconds=0.2)
    assert p.truth().q[5] > 0.05


def test_stick_slip_on_j3():
    """A spring-like P controller dragging j3 at 1 mm/s: with eq. (1) the joint
    alternates between stuck and slipping (static level above sliding); without
    friction it just follows."""
    def run(friction):
        p = Plant("light", friction=friction, noise=False)
        tau0 = p.hold_torques()
        fpt = p.force_per_torque[2]
        x0 = p.truth().q[2]
        vs = []
        t = 0.0
        for i in range(4000):
            ref = x0 + 1e-3 * t
            tau = tau0.copy()
            tau[2] = tau0[2] + 1e6 * (ref - p.data.qpos[p.active_qpos[2]]) / fpt
            p.step(t, tau)
            t += p.timestep
            vs.append(p.data.qvel[p.active_dof[2]])
        return np.array(vs[500:])

    def count_slips(v):
        """Stuck spells of >= 50 ms (stiction, not a zero crossing) each followed by
        a slip faster than twice the dragging speed."""
        stuck = np.abs(v) < 2e-5
        fast = np.abs(v) > 2e-3
        run_len, armed, slips = 0, False, 0
        for s, f in zip(stuck, fast):
            run_len = run_len + 1 if s else 0
            if run_len >= 50:
                armed = True
            elif f and armed:
                slips += 1
                armed = False
        return slips

    assert count_slips(run("paper")) >= 3
    assert count_slips(run("none")) == 0


def test_brake_holds_against_torque():
    p = Plant("light", friction="none", noise=False)
    tau = p.hold_torques()
    tau[5] += 2000.0
    t = 0.0
    brake = np.array([0, 0, 0, 0, 0, 1], dtype=bool)
    q0 = p.truth().q[5]
    for _ in range(500):
        p.step(t, tau, brake=brake)
        t += p.timestep
    assert abs(p.truth().q[5] - q0) < 1e-4


def test_drift_is_seeded_and_ramps():
    cfg = DriftConfig(coulomb_ramp=0.01, coulomb_walk=0.05)
    a = FrictionDrift(cfg, 6, np.random.default_rng(1))
    b = FrictionDrift(cfg, 6, np.random.default_rng(1))
    c = FrictionDrift(cfg, 6, np.random.default_rng(2))
    for t in np.arange(0, 10, 0.01):
        ka, _ = a.advance(t)
        kb, _ = b.advance(t)
        kc, _ = c.advance(t)
    np.testing.assert_array_equal(ka, kb)
    assert not np.array_equal(ka, kc)
    ramp_only = FrictionDrift(DriftConfig(coulomb_ramp=0.01), 6, np.random.default_rng(0))
    np.testing.assert_allclose(ramp_only.advance(10.0)[0], 1.1)


def test_drift_changes_realised_level():
    cfg = FrictionConfig(form="paper", drift=DriftConfig(coulomb_ramp=0.5))
    p = Plant("light", friction=cfg, noise=False)
    tau = p.hold_torques()
    p.step(0.0, tau)
    c0 = p.truth().friction_coulomb[5]
    p.step(1.0, tau)
    assert p.truth().friction_coulomb[5] == pytest.approx(1.5 * c0, rel=1e-6)


def test_lugre_variant_sticks_and_slides():
    _, log = _drive_j6("lugre", tau_extra=200.0)
    assert np.abs(log[-100:, 0]).max() < 5e-3  # pre-sliding only
    _, log = _drive_j6("lugre", tau_extra=1500.0)
    v, tau, fr = log.T
    moving = np.abs(v) > 0.05
    assert moving.sum() > 50
    # steady sliding: LuGre -> Coulomb level + viscous of eq. (2)
    np.testing.assert_allclose(fr[moving][-20:], eq2_friction(v[moving][-20:], tau[moving][-20:],
                                                               default_eq2()["DD_J6"]), rtol=0.05)


def test_lugre_bristles_are_damped_and_explicitly_stable():
    """The LuGre force is explicit in the 1 ms step: sigma1 dt / J well below 2 on the
    lightest direct drive, and the pre-sliding mode sqrt(sigma0 / J) of J4 damped by
    sigma1 alone (the controller cancels the viscous part) far from the 0.03-0.08 of
    sigma1 = 2e3, which rang at every hold."""
    import mujoco

    p = Plant("light", friction="lugre", noise=False)
    lug = p.friction.config.lugre
    mujoco.mj_forward(p.model, p.data)
    full = np.zeros((p.model.nv, p.model.nv))
    mujoco.mj_fullM(p.model, p.data, full)
    inertia = full[p._dd_dofs, p._dd_dofs]
    assert lug.sigma1 * p.timestep / inertia.min() < 1.0
    assert lug.sigma1 / (2.0 * np.sqrt(lug.sigma0 * inertia[0])) > 0.3


def _j3_force_to(p, direction, tau0, fpt, rate=500.0, limit=3.0):
    """Ramp J3's motor force from the hold at `rate` N/s in `direction` until the joint moves:
    the extra force at breakaway (N). A drive's commissioning breakaway test, on the plant."""
    dof = p.active_dof[2]
    t = p.time
    start = t
    while t - start < limit:
        tau = tau0.copy()
        tau[2] = tau0[2] + direction * rate * (t - start) / fpt
        p.step(t, tau)
        t += p.timestep
        if abs(p.data.qvel[dof]) > 1e-6:  # slow ramp, fine threshold: 0.5 % over the true level
            return rate * (t - start)
    raise AssertionError("J3 never broke away")


def test_the_j3_actuators_breakaway_test_gives_the_ratio_its_drive_stores():
    """The screw friction feed-forward breaks a stuck actuator away with its sliding level
    times a stored breakaway ratio (drives/screw_friction.py). That ratio is what a
    commissioning breakaway test measures: ramp the force from a hold until the stroke moves
    (both ways, so gravity cancels), against the level the drive slides at (20 mm/s, where
    eq. (1)'s shaping has settled)."""
    from heavylift.drives.linear_actuator import LinearActuatorConfig
    from heavylift.virtual_bus.plant.friction import default_eq1
    p = Plant("light", friction="paper", noise=False)
    tau0, fpt = p.hold_torques(), p.force_per_torque[2]
    for _ in range(200):  # settle onto the hold
        p.step(p.time, tau0)
    up = _j3_force_to(p, +1.0, tau0, fpt)
    p2 = Plant("light", friction="paper", noise=False)
    for _ in range(200):
        p2.step(p2.time, tau0)
    down = _j3_force_to(p2, -1.0, tau0, fpt)
    rest_level = 0.5 * (up + down)  # the hold's own error cancels between the two directions
    eq1 = default_eq1()["LA_J3"]
    load = abs(p.hold_forces()[2])
    sliding_level = eq1.coulomb(0.02, load)
    stored = LinearActuatorConfig.from_mujoco(p.model, p.names.actuator("LA_J3"), screw_friction=True).screw_friction
    assert rest_level / sliding_level == pytest.approx(stored.breakaway_ratio, rel=0.03)
