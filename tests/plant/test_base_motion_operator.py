import numpy as np
import pytest

from heavylift.virtual_bus.commands import SEA_STATES as SEA_STATE_NAMES
from heavylift.virtual_bus.plant.base_motion import SEA_STATES, BaseMotion, ship_motion
from heavylift.virtual_bus.plant.operator import HumanOperator, PiecewiseLinear
from heavylift.virtual_bus.plant.physics import Plant


def test_default_is_level_and_still():
    bm = BaseMotion()
    for t in (0.0, 3.7, 100.0):
        np.testing.assert_array_equal(bm.gravity(t), [0.0, 0.0, -9.81])


def test_ship_motion_seeded_and_heave_changes_apparent_gravity():
    a = [BaseMotion(sea_state="rough", seed=4).gravity(t).copy() for t in np.arange(0, 20, 0.5)]
    b = [BaseMotion(sea_state="rough", seed=4).gravity(t).copy() for t in np.arange(0, 20, 0.5)]
    c = [BaseMotion(sea_state="rough", seed=5).gravity(t).copy() for t in np.arange(0, 20, 0.5)]
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    bm = BaseMotion(sea_state="rough", seed=4)
    _, _, xdd = bm.motion(3.0)
    g = bm.gravity(3.0)
    # heave acceleration (lever arm 0) adds to |g| to first order; small angles
    assert abs(np.linalg.norm(g) - abs(-9.81 - xdd[0])) < 0.05
    assert np.ptp([np.linalg.norm(x) for x in a]) > 0.1


def test_plant_accelerometer_follows_ship_heave():
    bm = BaseMotion(sea_state="moderate", seed=1)
    p = Plant("none", base_motion=bm, noise=False)
    tau = p.hold_torques()
    t = 0.0
    for _ in range(500):
        p.step(t, tau)
        t += p.timestep
    acc = p.read_sensors(t).accel
    np.testing.assert_allclose(acc, -bm.gravity(t - p.timestep), atol=2e-3)


def test_the_commands_offer_every_sea_state():
    assert SEA_STATE_NAMES == tuple(SEA_STATES)


def test_a_sea_state_is_the_ships_motion_of_the_seed():
    assert ship_motion("calm", 3) is None
    rough, again, other = ship_motion("rough", 3), ship_motion("rough", 3), ship_motion("rough", 4)
    assert rough.moving
    times = np.linspace(0.0, 30.0, 61)
    heave = np.array([rough.motion(t)[0] for t in times])
    assert np.array_equal(heave, np.array([again.motion(t)[0] for t in times]))
    assert not np.array_equal(heave, np.array([other.motion(t)[0] for t in times]))
    # the sum of n sinusoids of amplitude A / sqrt(n) each: RMS A / sqrt(2) over many periods
    long = np.linspace(0.0, 3000.0, 30001)
    rms = np.sqrt(np.mean([rough.motion(t)[0] ** 2 for t in long], axis=0))
    state = SEA_STATES["rough"]
    amplitudes = np.array([state.heave_amplitude, state.roll_amplitude, state.pitch_amplitude])
    assert rms == pytest.approx(amplitudes / np.sqrt(2), rel=0.1)
    with pytest.raises(ValueError, match="expected one of calm, moderate, rough"):
        ship_motion("stormy", 0)


def test_piecewise_linear_profile():
    f = PiecewiseLinear([0.0, 1.0, 1.0, 3.0], [[0.0], [10.0], [0.0], [4.0]])
    assert f(-1.0)[0] == 0.0
    assert f(0.5)[0] == pytest.approx(5.0)
    assert f(2.0)[0] == pytest.approx(2.0)
    assert f(5.0)[0] == 4.0


def test_human_operator_drives_a_mass_to_target_with_limited_force():
    dt = 1e-3
    op = HumanOperator(target=[1.0, 0.0, 0.0], dt=dt)
    x = np.zeros(3)
    v = np.zeros(3)
    fmax = 0.0
    for _ in range(20000):
        f = op.handle_force(0.0, x, v)[:3]
        fmax = max(fmax, np.abs(f).max())
        v += dt * (f - 500.0 * v) / 300.0   # 300 kg admittance-like load
        x += dt * v
    assert x[0] == pytest.approx(1.0, abs=0.01)
    assert fmax <= op.p.max_force + 1e-9
