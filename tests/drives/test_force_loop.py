"""PI force loop against an actuator-load model with friction before the load cell."""
import math

import numpy as np
import pytest

from la_test_plant import ActuatorLoadModel
from heavylift.drives.force_loop import ForceLoop, ForceLoopConfig

DT = 1e-3  # the plant's physics step
ACT_MASS, LOAD_MASS = 10_857.0, 40_000.0
PLANT_GAIN = LOAD_MASS / (LOAD_MASS + ACT_MASS)
# a soft load spring (0.3 Hz with the load mass): the load is mass-like in the loop's band
LOAD = dict(actuator_mass=ACT_MASS, load_mass=LOAD_MASS, load_stiffness=LOAD_MASS * (2 * math.pi * 0.3) ** 2)


def config(**kw):
    base = dict(lead_m=0.02, gear_ratio=5.0, max_force=150_000.0, plant_gain=PLANT_GAIN, max_torque_rate=1e5)
    return ForceLoopConfig(**{**base, **kw})


def sine_gain(cfg, f, amp=30_000.0, **plant):
    m, loop = ActuatorLoadModel(**{**LOAD, **plant}), ForceLoop(cfg)
    duration = max(2.0, 8.0 / f)
    n = int(duration / DT)
    t = np.arange(1, n + 1) * DT
    y = np.empty(n)
    for k in range(n):
        out = loop.step(DT, amp * math.sin(2 * math.pi * f * k * DT), m.load_cell_force, m.v_a)
        m.advance(DT, out.torque)
        y[k] = m.load_cell_force
    keep = t > duration / 2
    w = 2 * math.pi * f * t[keep]
    basis = np.c_[np.sin(w), np.cos(w), np.ones_like(w)]
    c = np.linalg.lstsq(basis, y[keep], rcond=None)[0]
    # a stable loop answers a sine with that sine: an unstable drivetrain mode
    # would hide from the fundamental's fit, so bound what the fit leaves over
    residual = y[keep] - basis @ c
    assert np.sqrt(np.mean(residual ** 2)) < 0.1 * amp, f"{f} Hz: response is not a clean sine"
    return math.hypot(c[0], c[1]) / amp


def bandwidth(cfg, **plant):
    """-3 dB frequency by bisection on log f (the response is monotonic past 2 Hz here)."""
    lo, hi = 1.5, 20.0
    assert sine_gain(cfg, lo, **plant) > 2 ** -0.5 > sine_gain(cfg, hi, **plant)
    for _ in range(9):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if sine_gain(cfg, mid, **plant) > 2 ** -0.5 else (lo, mid)
    return math.sqrt(lo * hi)


@pytest.mark.parametrize("design_hz", [5.0, 9.0])
def test_closed_loop_bandwidth_with_feedforward(design_hz):
    cfg = config(bandwidth_hz=design_hz)
    measured = bandwidth(cfg)
    print(f"design {design_hz} Hz, measured {measured:.2f} Hz")
    assert measured == pytest.approx(design_hz, rel=0.15)


def test_feedback_path_bandwidth():
    # the PI alone (no feed-forward, no reference model) meets its own design too
    cfg = config(bandwidth_hz=5.0, feedforward=False, reference_filter=False)
    assert bandwidth(cfg) == pytest.approx(5.0, rel=0.15)


def test_design_model_is_exactly_minus_3db_at_bandwidth():
    for kw in (dict(), dict(kp=0.0), dict(plant_gain=1.0), dict(feedforward=False, reference_filter=False)):
        assert abs(config(**kw).design_response(5.0)) == pytest.approx(2 ** -0.5, rel=1e-9)


def run_step(cfg, setpoint, seconds, **plant):
    m, loop = ActuatorLoadModel(**{**LOAD, **plant}), ForceLoop(cfg)
    forces = []
    for _ in range(int(seconds / DT)):
        out = loop.step(DT, setpoint, m.load_cell_force, m.v_a)
        m.advance(DT, out.torque)
        forces.append(m.load_cell_force)
    return np.array(forces), loop


def test_rejects_coulomb_friction_in_steady_state():
    # a well-damped load that comes to rest: steady state exists, and the actuator
    # ends up stuck in static friction, which the integrator has to push through
    coulomb = 6_000.0
    rest = dict(load_stiffness=2e7, load_damping=1.4 * math.sqrt(2e7 * LOAD_MASS), coulomb=coulomb)
    forces, _ = run_step(config(), 60_000.0, 4.0, **rest)
    error = np.abs(60_000.0 - forces[-500:]).max()
    assert error < 0.01 * coulomb
    # the same plant on feed-forward alone is off by about the friction level
    m = ActuatorLoadModel(**{**LOAD, **rest})
    for _ in range(4000):
        m.advance(DT, 60_000.0 * config().torque_per_newton)
    assert abs(60_000.0 - m.load_cell_force) > 0.2 * coulomb


def test_limits_and_anti_windup():
    cfg = config(max_torque=30.0, max_torque_rate=500.0)  # 30 N m ~ 47 kN at the nut
    loop = ForceLoop(cfg)
    out = None
    for _ in range(2000):  # ask for 140 kN against a load cell stuck at 0
        out = loop.step(DT, 140_000.0, 0.0)
    assert out.torque == pytest.approx(30.0) and out.torque_limited
    assert loop.integral_force < 0.05 * cfg.integral_limit  # did not wind up while saturated
    # rate limit: the first steps slew at 500 N m/s
    fresh = ForceLoop(cfg)
    first = fresh.step(DT, 140_000.0, 0.0)
    assert first.torque == pytest.approx(0.5) and first.rate_limited
    over = ForceLoop(config()).step(DT, 400_000.0, 0.0)
    assert over.force_limited and over.reference <= 150_000.0


def test_recovers_from_saturation_without_overshoot_from_windup():
    cfg = config(max_torque=60.0)
    m, loop = ActuatorLoadModel(**LOAD), ForceLoop(cfg)
    peak = 0.0
    for k in range(3000):
        sp = 140_000.0 if k < 1000 else 40_000.0  # saturating, then reachable
        out = loop.step(DT, sp, m.load_cell_force, m.v_a)
        m.advance(DT, out.torque)
        if k > 1500:
            peak = max(peak, m.load_cell_force)
    assert peak < 40_000.0 * 1.1


def test_viscous_compensation_uses_velocity():
    a, b = ForceLoop(config(viscous_compensation=2e4)), ForceLoop(config())
    ta = a.step(DT, 0.0, 0.0, velocity=0.1).torque
    tb = b.step(DT, 0.0, 0.0, velocity=0.1).torque
    assert ta - tb == pytest.approx(2e4 * 0.1 * config().torque_per_newton)


def test_rejects_bad_config():
    with pytest.raises(ValueError, match="lead_m"):
        config(lead_m=0.0)
    with pytest.raises(ValueError, match="cannot reach"):
        config(plant_gain=0.2, kp=0.0, feedback_bandwidth_hz=1.0)


def test_a_restart_holds_the_braked_load_and_starts_the_reference_at_the_setpoint():
    """reset(load cell force): the motor torque starts at what holds the load the brake
    carried (no drop while it slews), and the reference at the first setpoint, not at the
    load cell's reading, which holds the boom's flex transient at the brakes (starting
    there rang the heavy payload's 5 Hz mode and J2 sagged 5 mm)."""
    cfg = config()
    loop = ForceLoop(cfg)
    loop.reset(98_000.0)  # braked: the load cell carries 98 kN
    assert loop.torque == pytest.approx(98_000.0 * cfg.torque_per_newton)
    out = loop.step(DT, 91_000.0, 98_000.0)
    assert out.reference == 91_000.0  # the setpoint, unfiltered on the first step
    # the command moves from the holding torque by at most the rate limit
    assert abs(out.torque - 98_000.0 * cfg.torque_per_newton) <= cfg.max_torque_rate * DT + 1e-9
    out = loop.step(DT, 92_000.0, 97_000.0)
    assert 91_000.0 < out.reference < 92_000.0  # then through the reference model again
