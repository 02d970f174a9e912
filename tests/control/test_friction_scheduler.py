"""The scheduler's breakaway adaptation on one stick-slip joint.

The joint: J qdd = u + tau_fc - friction, with true stiction (held while the
net torque is within the level, sliding friction at the level otherwise), a PD
loop with velocity feed-forward at a 0.5 Hz design (the heavy payload's), a
slow reference ramp below the observer's cut-off (so the Friedland-Park
observer has nothing to learn from), and a prior 3 % below the true level,
the Table I identified-vs-actual gap on a loaded joint.
"""
import math

import numpy as np
import pytest

from heavylift.control.friction.models import DirectDriveFrictionParams
from heavylift.control.friction.observer import ObserverGains
from heavylift.control.friction.scheduler import FrictionScheduler, SchedulerConfig

DT = 1e-3
J = 100.0  # kg m^2
LEVEL = 350.0  # true Coulomb level, N m
WN = 2 * math.pi * 0.5 / 1.01
KP, KD = J * WN ** 2, 2 * 0.7 * WN * J
GAINS = ObserverGains(k=50.0, mu=1.0, v_cutoff=0.02, max_rate=500.0, sign_smoothing=0.002)


def run(breakaway_gain, prior_level=0.97 * LEVEL, speed=0.005, insertion=False, profile=None, offset=0.0,
        unknown_level_scale=None, scheduler_out=None):
    """Returns (times, tracking errors, largest breakaway correction b, observer correction).
    prior_level None: no model (a machine not commissioned)."""
    prior = None if prior_level is None else DirectDriveFrictionParams(a1=0.0, a2=prior_level, a3=0.0, a4=0.0)
    sched = FrictionScheduler(SchedulerConfig((GAINS,), prior=(prior,), breakaway_gain=breakaway_gain,
                                              unknown_level_scale=unknown_level_scale))
    if scheduler_out is not None:
        scheduler_out.append(sched)
    profile = profile or (lambda t: speed if 0.5 <= t < 2.5 else (-speed if 2.5 <= t < 4.5 else 0.0))
    q = qd = 0.0
    q_des = offset
    comp = 0.0
    ts, errs, b_max = [], [], 0.0
    for k in range(int(5.0 / DT)):
        t = k * DT
        qd_des = profile(t)
        q_des += qd_des * DT
        e = q_des - q
        u = KP * e + KD * (qd_des - qd)
        v_ref = qd_des + KP / KD * e
        applied = u + comp  # what last cycle's command applied (the drive's measured torque)
        comp = float(sched.step(t, insertion, 0.0, [qd], [applied], [J], [applied], [v_ref], [u], [qd_des])[0])
        b_max = max(b_max, sched.static[0])
        net = u + comp
        if qd == 0.0 and abs(net) <= LEVEL:
            pass  # stiction holds the whole applied torque
        else:
            direction = math.copysign(1.0, qd if qd != 0.0 else net)
            new = qd + DT / J * (net - LEVEL * direction)
            qd = 0.0 if new * direction < 0.0 else new  # friction stops the joint, it cannot reverse it
        q += qd * DT
        ts.append(t)
        errs.append(q_des - q)
    return np.array(ts), np.array(errs), b_max, sched.observers[0].level


def test_breakaway_adaptation_removes_the_stick_error_at_starts_and_reversals():
    _, err_off, b_off, observed_off = run(0.0)
    ts, err_on, b_on, observed_on = run(1000.0)
    assert observed_off == observed_on == 0.0  # below its cut-off the observer learns nothing
    moving = ts >= 0.5
    worst_off = np.max(np.abs(err_off[moving]))
    # without it the joint sticks until the PD makes up the 3 % deficit (10.5 N m / Kp ~ 11 mrad)
    assert worst_off > 0.8 * 0.03 * LEVEL / KP
    assert b_off == 0.0
    # with it: a small stick-slip around the reference instead (measured 0.52 vs 9.9 mrad)
    assert np.max(np.abs(err_on[moving])) < 0.1 * worst_off
    rms = lambda x: float(np.sqrt(np.mean(x ** 2)))  # noqa: E731
    assert rms(err_on[moving]) < 0.1 * rms(err_off[moving])
    after_reversal = (ts >= 2.5) & (ts < 4.5)
    assert np.max(np.abs(err_on[after_reversal])) < 0.1 * np.max(np.abs(err_off[after_reversal]))
    # the correction it learns is the deficit's order, not the bound (0.6 x the level)
    assert 0.03 * LEVEL < b_on < 0.2 * LEVEL


def test_holds_and_insertion_leave_it_at_zero():
    # a hold with a standing error (the reference does not move, the PD is below the
    # level): adapting there would hunt around q_des
    _, err, b, _ = run(1000.0, profile=lambda t: 0.0, offset=0.005)
    assert b == 0.0 and np.all(err == 0.005)
    # insertion mode: contact forces hold joints too, so nothing adapts there
    assert run(1000.0, insertion=True)[2] == 0.0


def _one_step(insertion, qd, v_ref, a1=10.0, contact_force=0.0, static=0.0):
    prior = DirectDriveFrictionParams(a1=a1, a2=LEVEL, a3=0.0, a4=0.0)
    sched = FrictionScheduler(SchedulerConfig((GAINS,), prior=(prior,)))
    sched.static[0] = static
    return float(sched.step(0.0, insertion, contact_force, [qd], [0.0], [J], [0.0], [v_ref], [0.0], [v_ref])[0])


def test_coulomb_part_breaks_away_toward_the_reference_viscous_part_follows_the_motion():
    # at rest: the full level toward where the joint should go
    assert _one_step(False, 0.0, 0.01) == LEVEL
    assert _one_step(True, 0.0, -0.01) == -LEVEL
    # moving with its reference: eq. (2) exactly, (1 + a1 |qd|) L sgn(qd)
    assert math.isclose(_one_step(False, 0.05, 0.04), LEVEL * 1.5)
    # sliding against its reference in position mode: Coulomb toward the reference,
    # viscous against the actual motion's friction (not 1.5 L of extra braking)
    assert math.isclose(_one_step(False, -0.05, 0.01), LEVEL * (1.0 - 0.5))
    # ... and in insertion (contact reverses the reference at every wall): cancel the
    # friction of the actual motion, -1.5 L, so the joint has the PID's dynamics
    assert math.isclose(_one_step(True, -0.05, 0.01), -LEVEL * 1.5)


def _creep(qd, qd_des, lag, steps=200, b0=0.0):
    """b after `steps` cycles of a joint sliding at qd below the cut-off, its reference at
    qd_des, v_ref = qd_des + lag."""
    prior = DirectDriveFrictionParams(a1=0.0, a2=LEVEL, a3=0.0, a4=0.0)
    sched = FrictionScheduler(SchedulerConfig((GAINS,), prior=(prior,)))
    sched.static[0] = b0
    for k in range(steps):
        sched.step(k * DT, False, 0.0, [qd], [0.0], [J], [0.0], [qd_des + lag], [0.0], [qd_des])
    return sched.static[0]


def test_a_joint_creeping_behind_its_reference_raises_the_breakaway_correction():
    # dynamic (LuGre) friction has no true stiction: below its Stribeck level the joint
    # creeps at a few mrad/s (above stuck_speed) while the reference runs away
    b = _creep(qd=0.005, qd_des=0.05, lag=0.02)
    assert 0.0 < b <= SchedulerConfig((GAINS,)).breakaway_limit * LEVEL
    assert _creep(qd=-0.005, qd_des=-0.05, lag=-0.02) == b  # symmetric
    # faster than its reference (catching up a lag): nothing to learn
    assert _creep(qd=0.01, qd_des=0.004, lag=0.02) == 0.0
    # creeping ahead of its reference still lowers it
    assert _creep(qd=0.005, qd_des=0.05, lag=-0.02, b0=100.0) < 100.0


def test_the_breakaway_correction_relaxes_once_the_joint_slides_where_the_observer_learns():
    """b is the level at rest's excess over the model. Kept while sliding above the observer's
    cut-off, a b learned from a momentary slowdown (the light J4 at 11 mrad/s in a 20 mrad/s
    move) pushed it on at 12 % of its 124 N m for 0.8 s: 2.4 mrad, 2.2 mm at the payload."""
    config = SchedulerConfig((GAINS,))
    sliding = 2 * GAINS.v_cutoff
    steps = int(config.breakaway_decay_s / DT)
    # one decay time: b / e (the observer's cut-off is where it starts)
    assert _creep(qd=sliding, qd_des=sliding, lag=0.0, steps=steps + 1, b0=100.0) == \
        __import__("pytest").approx(100.0 / math.e, rel=0.02)
    # below the cut-off (creeping, or stuck) it is kept for the breakaway it is there for
    assert _creep(qd=0.0, qd_des=0.0, lag=0.0, steps=steps, b0=100.0) == 100.0


def test_contact_in_position_mode_freezes_adaptation_and_nothing_else():
    """A contact read in position mode stops the learning; the compensation keeps the
    position-mode rules. Switching to insertion's sgn(qd) there fed a joint's own
    velocity back as +-L: the heavy payload's J4 (L ~ 3 kN m), barely moving, chattered
    at 12 Hz, the F/T sensor read the vibration as contact, and the contact kept it
    going (a patrol 16 % of the time in contact, 39 mm)."""
    contact = 500.0  # N, above contact_on
    # sliding against its reference: Coulomb toward the reference, as without contact
    assert math.isclose(_one_step(False, -0.05, 0.01, contact_force=contact), LEVEL * (1.0 - 0.5))
    # at rest, the breakaway correction learned in free space still applies
    assert _one_step(False, 0.0, 0.01, contact_force=contact, static=40.0) == LEVEL + 40.0
    # insertion: sgn(qd) while sliding, and no breakaway correction
    assert math.isclose(_one_step(True, -0.05, 0.01, contact_force=contact), -LEVEL * 1.5)
    assert _one_step(True, 0.0, 0.01, static=40.0) == LEVEL
    # the observer does not adapt in contact
    prior = DirectDriveFrictionParams(a1=0.0, a2=LEVEL, a3=0.0, a4=0.0)
    sched = FrictionScheduler(SchedulerConfig((GAINS,), prior=(prior,)))
    for k in range(100):
        sched.step(k * DT, False, contact, [0.05], [LEVEL + 200.0], [J], [LEVEL + 200.0], [0.05], [0.0], [0.05])
    assert sched.observers[0].level == 0.0 and sched.sources == ["frozen_observer"]


def test_the_push_at_rest_is_full_only_where_it_makes_up_a_lag_along_a_moving_reference():
    """A stuck joint behind a moving reference: the zone is 0.5 mrad/s and 1.5 mrad/s of v_ref
    gets its whole level (the heavy J4 stuck 0.62 mrad behind a reference slowing to a stop
    with the 2 mrad/s zone everywhere). Anything else keeps the 2 mrad/s zone: a joint ahead
    of its reference, a push back against the reference's motion (with both, the push is a
    relay on the position error, and the light J4 on a LuGre plant chattered through a
    reversal), insertion; and at a hold the zone widens back over hold_widening_s. Without a
    narrow zone (None, a joint of its own) the 2 mrad/s zone holds everywhere."""
    prior = DirectDriveFrictionParams(a1=0.0, a2=LEVEL, a3=0.0, a4=0.0)
    config = SchedulerConfig((GAINS,), prior=(prior,), breakaway_gain=0.0, moving_reference_smoothing=(0.0005,))
    assert (config.reference_smoothing, config.hold_widening_s) == (0.002, 0.5)
    sched = FrictionScheduler(config)
    wide = FrictionScheduler(SchedulerConfig((GAINS,), prior=(prior,), breakaway_gain=0.0))
    clock = iter(range(10_000))

    def push(qd_des, v_ref, insertion=False):
        t = next(clock) * DT
        out = float(sched.step(t, insertion, 0.0, [0.0], [0.0], [J], [0.0], [v_ref], [0.0], [qd_des])[0])
        assert wide.step(t, insertion, 0.0, [0.0], [0.0], [J], [0.0], [v_ref], [0.0], [qd_des])[0] == \
            LEVEL * min(max(v_ref / 0.002, -1.0), 1.0)
        return out

    assert push(0.0012, 0.0015) == LEVEL  # behind a moving reference: 1.5 over the 0.5 mrad/s zone
    assert push(0.0012, 0.0010) == LEVEL * 0.0010 / 0.002  # ahead of it: the wide zone
    assert push(0.0012, -0.0010) == -LEVEL * 0.0010 / 0.002  # back against its motion: wide
    assert push(0.0012, 0.0015, insertion=True) == LEVEL * 0.0015 / 0.002  # insertion: wide
    assert push(0.0012, 0.0015) == LEVEL
    # the reference stops with the joint 1 mrad/s of v_ref behind: the zone widens linearly,
    # 0.5 + 1.5 x 0.25 / 0.5 = 1.25 mrad/s after 0.25 s, 2 mrad/s after 0.5 s
    pushes = [push(0.0, 0.001) for _ in range(1000)]
    assert math.isclose(pushes[249], LEVEL * 0.001 / 0.00125, rel_tol=1e-9)
    assert all(a >= b for a, b in zip(pushes, pushes[1:]))  # it only widens during the hold
    assert pushes[-1] == LEVEL * 0.001 / 0.002
    assert push(0.0012, 0.0015) == LEVEL  # moving again: narrow at once


def test_a_zone_config_error_names_the_field():
    with pytest.raises(ValueError, match=r"moving_reference_smoothing must be in \[0, reference_smoothing"):
        SchedulerConfig((GAINS,), moving_reference_smoothing=(-1e-3,))
    with pytest.raises(ValueError, match=r"moving_reference_smoothing must be in \[0, reference_smoothing"):
        SchedulerConfig((GAINS,), moving_reference_smoothing=(0.003,))  # wider than the zone it narrows
    with pytest.raises(ValueError, match="moving_reference_smoothing has 2 entries, one per joint expected"):
        SchedulerConfig((GAINS,), moving_reference_smoothing=(0.0005, 0.0005))
    with pytest.raises(ValueError, match="hold_widening_s"):
        SchedulerConfig((GAINS,), hold_widening_s=float("nan"))


def test_the_observer_does_not_learn_from_sliding_against_a_moving_reference():
    """A LuGre joint's stick-slip rebounds run backwards at 20-30 mrad/s while its reference
    moves on; read as sliding, they took the other direction's level 830 N m below the prior.
    The same torque while sliding along the reference, or at a hold, is learned."""
    prior = DirectDriveFrictionParams(a1=0.0, a2=LEVEL, a3=0.0, a4=0.0)

    def learned(qd, qd_des):
        sched = FrictionScheduler(SchedulerConfig((GAINS,), prior=(prior,), breakaway_gain=0.0))
        for k in range(200):  # 0.2 s with 200 N m more applied than the prior's friction explains
            applied = -(LEVEL + 200.0)
            sched.step(k * DT, False, 0.0, [qd], [applied], [J], [applied], [qd_des], [0.0], [qd_des])
        return sched.observers[0].level_toward(-1.0)

    assert learned(-0.03, 0.01) == 0.0  # sliding backwards against a forward reference
    assert learned(-0.03, -0.01) > 190.0  # along it: the 200 N m the prior misses is learned (20 ms)
    assert learned(-0.03, 0.0) > 190.0  # at a hold


def test_from_zero_the_breakaway_torque_starts_the_observer_and_the_joint_tracks():
    """No model: b grows to the integrator-sized bound's scale, the joint breaks away, and the torque
    it broke away at starts that direction's observer level (the friction held all of it). Without
    the scale (no level known, so no b) the PD alone must build the whole level from the error."""
    profile = lambda t: 0.05 if 0.5 <= t < 2.5 else (-0.05 if 2.5 <= t < 4.5 else 0.0)  # above the cut-off
    scheds = []
    _, err, _, _ = run(1000.0, prior_level=None, profile=profile, unknown_level_scale=(3.0 * LEVEL,),
                       scheduler_out=scheds)
    _, err_none, _, _ = run(1000.0, prior_level=None, profile=profile)
    obs = scheds[0].observers[0]
    assert obs.learned(1.0) and obs.learned(-1.0)
    assert abs(obs.level_toward(1.0) - LEVEL) < 0.05 * LEVEL and abs(obs.level_toward(-1.0) - LEVEL) < 0.05 * LEVEL
    assert np.abs(err).max() < 0.25 * np.abs(err_none).max()
    assert np.abs(err).max() < 0.01  # rad: the first breakaway of each direction, with nothing known


def test_a_learned_level_is_not_reseeded_by_a_later_breakaway():
    from heavylift.control.friction.observer import LevelObserver

    obs = LevelObserver(GAINS, directional=True)
    obs.seed_level(1.0, 300.0)
    assert obs.level_toward(1.0) == 300.0 and obs.level_toward(-1.0) == 0.0
    for k in range(50):  # sliding forward above the cut-off: it adapts
        obs.step(k * DT, 0.05, 350.0, J)
    learned = obs.level_toward(1.0)
    obs.seed_level(1.0, 10.0)
    assert obs.learned(1.0) and obs.level_toward(1.0) == learned


def test_an_uncommissioned_joint_takes_its_usable_refit_as_its_model_a_commissioned_one_keeps_its_own():
    from heavylift.control.friction.models import TABLE_I_ACTUAL, direct_drive_friction_magnitude

    commissioned = DirectDriveFrictionParams(a1=9.0, a2=300.0, a3=0.2, a4=0.0)
    sched = FrictionScheduler(SchedulerConfig((GAINS, GAINS), prior=(None, commissioned), recorder_decimation=1))
    rng = np.random.default_rng(2)
    for k in range(6000):  # eq. (2) estimates over speeds and loads that excite it
        t = k * 0.01
        qd = 0.13 * math.sin(2 * math.pi * t / 7.0) + 0.1 * math.sin(2 * math.pi * t / 2.3)
        tau = 1500.0 + 1300.0 * math.sin(2 * math.pi * t / 11.0 + 0.3)
        est = float(direct_drive_friction_magnitude(TABLE_I_ACTUAL, qd, tau)) * (1 + 0.002 * rng.standard_normal())
        for rec in sched.recorders:
            rec.record(t, est, tau, qd)
    results = sched.refit(60.0)
    assert all(r.usable for r in results), [r.reason for r in results]
    assert sched.prior[0] == results[0].params and sched.observers[0].a1 == results[0].params.a1
    assert sched.observers[0].learned(1.0) and sched.observers[0].level_toward(-1.0) == 0.0
    assert sched.prior[1] == commissioned  # the commissioned model stays; its fit feeds insertion only
    assert sched.feedforward[1] is not None
