"""Per-joint friction compensation selector for the direct-drive joints (J4-J6).

| situation                                    | observer | compensation magnitude            |
|----------------------------------------------|----------|-----------------------------------|
| position mode, no contact                    | adapting | L_hat (1 + a1|qd|)  (observer)    |
| insertion mode OR contact detected           | frozen   | eq. (2) feed-forward with the     |
|                                              |          | latest accepted fit (else frozen  |
|                                              |          | observer)                         |

Contact forces look like friction to the observer (it would try to cancel them),
hence the freeze. Contact is |F_contact| above ``contact_on`` and ends below
``contact_off`` (hysteresis). In position mode a contact freezes the learning and
nothing else: the direction rules stay position mode's.

Prior model: ``prior`` holds a nominal eq. (2) model per joint; the compensation
magnitude is (1 + a1|qd|)(a2 + a3|tau_m| + a4 tau_m^2 + delta_hat), where the observer
estimates the correction delta_hat online (it sees the applied torque minus the
prior's friction) and tau_m is the motor torque this very command will ask for,
compensation included (a fixed point, solved by a few substitutions; it converges while
a3 (1 + a1|qd|) < 1). Without a prior (None: a machine not commissioned) the observer
starts at 0 with a1 = 0: the paper's observer.

Sign: the Coulomb part is applied in the direction the joint is *meant* to move,
s(v_ref) with v_ref = qd_des + lambda (q_des - q), linear inside a zone
(``_reference_zones``); at rest sgn(qd) = 0 would give no breakaway torque at all. The
viscous part follows the actual motion, and the observer itself uses sgn(qd) (friction
opposes actual motion). In insertion a joint sliding faster than ``stuck_speed`` gets
sgn(qd), as the paper's feed-forward: contact reverses the reference at every wall.

Breakaway adaptation (``_breakaway``): below the observer's cut-off it learns nothing,
so a correction b >= 0, applied near rest only, climbs with the lag of a joint stuck
while its reference moves, until the joint breaks away.

Position-mode data are recorded for each joint; every ``refit_period`` seconds a new
fit is attempted from the recent data and replaces the feed-forward only if usable.
``step`` itself never fits (the caller decides where: ``refit_due`` / ``refit``).
Why each rule is there, with the runs that showed it: docs/friction.md.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .feedforward import FrictionFeedforward
from .fit import FitOptions, FitRecorder, FitResult, fit_from_recorder
from .models import DirectDriveFrictionParams
from .observer import LevelObserver, ObserverGains

SOURCE_OBSERVER = "observer"
SOURCE_FEEDFORWARD = "feedforward"
SOURCE_FROZEN = "frozen_observer"


@dataclass(frozen=True)
class SchedulerConfig:
    observer_gains: tuple[ObserverGains, ...]
    prior: tuple[DirectDriveFrictionParams | None, ...] | None = None
    contact_on: float = 200.0  # N
    contact_off: float = 100.0  # N
    refit_period: float = 10.0  # s
    recorder_capacity: int = 6000
    recorder_decimation: int = 10
    fit_options: FitOptions = field(default_factory=FitOptions)
    feedforward_smoothing: float = 0.005  # rad/s
    # rad/s, the linear zone of s(v_ref): reference_smoothing at holds and in insertion;
    # per joint, moving_reference_smoothing where the push makes up a lag along a moving
    # reference (|qd_des| > ref_moving_speed), widening back over hold_widening_s once it
    # stops (see FrictionScheduler._reference_zones). None: reference_smoothing everywhere.
    reference_smoothing: float = 0.002
    moving_reference_smoothing: tuple[float, ...] | None = None
    hold_widening_s: float = 0.5  # s
    # Breakaway adaptation (see FrictionScheduler._breakaway): a low-speed correction
    # b >= 0 per joint, learned from a joint that sticks while its reference moves and
    # applied with the weight exp(-(qd/static_speed)^2), i.e. where the observer (cut-off
    # 0.02 rad/s) cannot learn. breakaway_gain [1/rad] sets how fast b follows the lag;
    # b <= breakaway_limit x the prior level. 0 disables it. static_speed lies inside the
    # band where a dynamic (LuGre) joint creeps, 0.01-0.02 rad/s, so b still acts there.
    breakaway_gain: float = 1000.0
    stuck_speed: float = 0.003  # rad/s
    static_speed: float = 0.015  # rad/s
    ref_moving_speed: float = 0.001  # rad/s
    breakaway_limit: float = 1.2
    # b is the excess of the level at rest over the model; once the joint slides above the
    # observer's cut-off the observer has the friction and b relaxes with this time constant
    # (kept, a b learned from a momentary slowdown would push the sliding joint on).
    breakaway_decay_s: float = 0.05
    # one observer level per direction of sliding (observer.LevelObserver, directional)
    directional_levels: bool = True
    # N m per joint: with no model (a machine not commissioned), the least level the breakaway
    # correction's rate and bound take: the observer knows only a sliding level, if any, and
    # that does not bound the level at rest. None: the observer's level alone.
    unknown_level_scale: tuple[float, ...] | None = None
    # A joint with no commissioned model takes each usable refit as its model in position mode:
    # learning as it goes. The observer alone (a1 = 0) learns the whole magnitude at the speed it
    # slid at, viscous part included, and applies it at rest, too high by a1|qd|.
    adopt_fits: bool = True

    def __post_init__(self):
        if not 0 <= self.contact_off <= self.contact_on:
            raise ValueError(f"need 0 <= contact_off ({self.contact_off}) <= contact_on ({self.contact_on})")
        for name in ("reference_smoothing", "hold_widening_s"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"SchedulerConfig.{name} must be >= 0, got {getattr(self, name)}")
        zones = self.moving_reference_smoothing
        if zones is not None:
            if len(zones) != len(self.observer_gains):
                raise ValueError(f"SchedulerConfig.moving_reference_smoothing has {len(zones)} entries, "
                                 f"one per joint expected ({len(self.observer_gains)})")
            if not all(0.0 <= w <= self.reference_smoothing for w in zones):
                raise ValueError(f"SchedulerConfig.moving_reference_smoothing must be in [0, reference_smoothing="
                                 f"{self.reference_smoothing}] rad/s per joint, got {zones}")
        if self.prior is not None and len(self.prior) != len(self.observer_gains):
            raise ValueError(f"prior has {len(self.prior)} entries, observer_gains {len(self.observer_gains)}")


def _saturated_sign(v: float, zone: float) -> float:
    """v / zone clipped to [-1, 1]; sgn(v) for a zero zone."""
    if zone <= 0.0:
        return float((v > 0.0) - (v < 0.0))
    return min(max(v / zone, -1.0), 1.0)


class ContactDetector:
    def __init__(self, on: float, off: float):
        self.on, self.off = on, off
        self.in_contact = False

    def step(self, force_magnitude: float) -> bool:
        if self.in_contact:
            self.in_contact = force_magnitude > self.off
        else:
            self.in_contact = force_magnitude > self.on
        return self.in_contact


class FrictionScheduler:
    def __init__(self, config: SchedulerConfig):
        self.config = config
        n = len(config.observer_gains)
        prior = config.prior or (None,) * n
        self.prior = list(prior)  # a joint's model: commissioned, or (adopt_fits) its latest usable refit
        self._commissioned = [p is not None for p in prior]
        self.observers = [LevelObserver(g, p.a1 if p is not None else 0.0, 0.0, -np.inf if p is not None else 0.0,
                                        directional=config.directional_levels)
                          for g, p in zip(config.observer_gains, prior)]
        self.recorders = [
            FitRecorder(config.recorder_capacity, config.recorder_decimation, config.fit_options.transient_speed)
            for _ in range(n)
        ]
        self.feedforward: list[FrictionFeedforward | None] = [None] * n
        self.last_fits: list[FitResult | None] = [None] * n
        self.contact = ContactDetector(config.contact_on, config.contact_off)
        self.sources = [SOURCE_OBSERVER] * n
        self._last_refit: float | None = None
        self._last_step: float | None = None
        self.static = [0.0] * n  # breakaway corrections b, N m
        self._a_hat = np.zeros(n)
        self._since_moving = [math.inf] * n  # s since each joint's reference last moved
        self._moving_direction = [0.0] * n  # and the direction it moved in
        self.n = n

    @property
    def a_hat(self) -> np.ndarray:
        """Observer estimates of the friction magnitude (N*m), j4..j6, at the last step."""
        return self._a_hat.copy()

    @staticmethod
    def _prior_level(p: DirectDriveFrictionParams | None, tau_m: float) -> float:
        if p is None:
            return 0.0
        return p.a2 + p.a3 * abs(tau_m) + p.a4 * tau_m * tau_m

    def _compensation(self, i: int, qd: float, tau_other: float | None, tau_motor: float, sign: float,
                      fitted: FrictionFeedforward | None, insertion_mode: bool) -> float:
        """Signed compensation torque of joint i at the motor torque it implies.

        Eq. (2) is (1 + a1|qd|) L(tau_m) sgn(qd) = L sgn(qd) + a1 L qd: a Coulomb part and
        a viscous part. Only the Coulomb part takes the reference's direction s(v_ref)
        (breakaway from rest); the viscous part cancels the viscous friction of the
        *actual* motion, a1 L qd: with both in s(v_ref), a joint running against its
        reference would be braked twice, by its friction and by the compensation."""
        obs = self.observers[i]
        if fitted is not None:
            fp = fitted.params
            a1, a2, a3, a4, delta = fp.a1, fp.a2, fp.a3, fp.a4, 0.0
        else:
            p, a1, delta = self.prior[i], obs.a1, obs.level_toward(sign)
            a2, a3, a4 = (0.0, 0.0, 0.0) if p is None else (p.a2, p.a3, p.a4)
        # b only in position mode (frozen there in contact, like the observer): learned from
        # free-space stiction, it is stale in insertion, where contact holds the joints
        static = self.static[i] if fitted is None and not insertion_mode else 0.0
        if static > 0.0:
            x = qd / self.config.static_speed
            static *= math.exp(-x * x)
        factor = sign + a1 * qd  # per unit of the level L(tau_m)
        # L at the motor torque this very command implies (fixed point; see the module docstring)
        t = tau_motor
        for _ in range(4 if tau_other is not None else 1):
            level = max(a2 + a3 * abs(t) + a4 * t * t + delta, 0.0)
            torque = level * factor + static * sign
            if tau_other is None:
                break
            t = tau_other + torque
        return torque

    def step(self, now, insertion_mode: bool, contact_force: float, qd, tau_applied, inertia, tau_motor,
             v_ref=None, tau_other=None, qd_des=None, learning: bool = True) -> np.ndarray:
        """Compensation torques for the n joints this cycle.

        qd: measured velocities; tau_applied: torque actually applied to each joint
        apart from friction (measured motor torque minus gravity and inertial
        coupling); inertia: M_ii; tau_motor: measured motor torque; v_ref: the
        velocity the joint should have (its sign gives the compensation's
        direction; default qd); qd_des: the reference velocity (enables the
        breakaway adaptation, with v_ref); learning: False freezes the observer, the
        breakaway correction and the recording whatever the rest says (the controller
        learns in position mode only: in a hold the drives may be braking, and a braked
        joint's deceleration is not friction)."""
        if self._last_refit is None:
            self._last_refit = now
        dt = 0.0 if self._last_step is None else now - self._last_step
        self._last_step = now
        contact = self.contact.step(float(contact_force))
        adapt = learning and not (insertion_mode or contact)
        toward = np.asarray(qd if v_ref is None else v_ref, dtype=float).tolist()
        qdes_l = None if qd_des is None else np.asarray(qd_des, dtype=float).tolist()
        zones = self._reference_zones(dt, insertion_mode, qdes_l, toward)
        sign = [_saturated_sign(v, w) for v, w in zip(toward, zones)]
        if v_ref is not None and insertion_mode:
            # Insertion (the paper's feed-forward follows sgn(qd) there): sliding, the
            # friction is exactly L sgn(qd), so cancel that; only stuck is it anywhere in
            # [-L, L] and the reference's direction the one to break away in. Not in
            # position mode, where a creeping joint's sgn(qd) is velocity noise.
            moving = self.config.stuck_speed
            sign = [(1.0 if q > 0.0 else -1.0) if abs(q) >= moving else sg
                    for q, sg in zip(np.asarray(qd, dtype=float).tolist(), sign)]
        # plain floats for the per-joint scalar maths (numpy scalars cost ~10x per operation)
        qd_l, tm_l = np.asarray(qd, dtype=float).tolist(), np.asarray(tau_motor, dtype=float).tolist()
        ta_l, in_l = np.asarray(tau_applied, dtype=float).tolist(), np.asarray(inertia, dtype=float).tolist()
        other_l = None if tau_other is None else np.asarray(tau_other, dtype=float).tolist()
        breakaway = (adapt and dt > 0.0 and qd_des is not None and v_ref is not None
                     and self.config.breakaway_gain > 0.0)
        if breakaway:
            vr_l = np.asarray(v_ref, dtype=float).tolist()
        out = [0.0] * self.n
        for i, obs in enumerate(self.observers):
            q_i, tm = qd_l[i], tm_l[i]
            # the observer sees the applied torque minus the prior's friction: it estimates the correction
            known = obs.factor(q_i) * self._prior_level(self.prior[i], tm) * ((q_i > 0.0) - (q_i < 0.0))
            # not while sliding against a moving reference (see _reference_zones), and the fit
            # records only what the observer learns from
            learns = adapt and not (qdes_l is not None and q_i * qdes_l[i] < 0.0)
            obs.step(now, q_i, ta_l[i] - known, in_l[i], learns)
            if breakaway:
                self._breakaway(i, dt, q_i, qdes_l[i], vr_l[i], tm, sign[i], ta_l[i])
            other = None if other_l is None else other_l[i]
            if adapt:
                if learns:
                    self.recorders[i].record(now, self.estimate(i, q_i, tm), tm, q_i)
                fitted, self.sources[i] = None, SOURCE_OBSERVER
            elif self.feedforward[i] is not None:
                fitted, self.sources[i] = self.feedforward[i], SOURCE_FEEDFORWARD
            else:
                fitted, self.sources[i] = None, SOURCE_FROZEN
            out[i] = self._compensation(i, q_i, other, tm, sign[i], fitted, insertion_mode)
        self._a_hat = np.array([self.estimate(i, qd_l[i], tm_l[i]) for i in range(self.n)])
        return np.array(out)

    def _reference_zones(self, dt: float, insertion_mode: bool, qd_des: list[float] | None,
                         toward: list[float]) -> list[float]:
        """The linear zone of s(v_ref) per joint: narrow behind a moving reference.

        At rest the zone w is a dead band: a stuck joint gets only |v_ref|/w of its level
        and waits for the PID to make up the rest, so with v_ref ~ lambda e (lambda =
        Kp/Kd) it lags by up to w/lambda. Narrow, the push is a relay on the position
        error. So only the push that makes up a lag along the reference's last motion gets
        the narrow zone; a joint ahead of its reference, or a push back against the
        reference's motion, keeps the wide one, and a relay needs both. It widens again
        over hold_widening_s of a hold. Insertion keeps the wide zone: the admittance's
        reference is contact noise around zero there. The narrow zone is per joint
        (control.controller.MOVING_REFERENCE_SMOOTHING). A joint that slides against its
        moving reference is rebounding (stick-slip), not sliding its own way: ``step``
        does not let the observer learn from it.
        """
        c = self.config
        if qd_des is None or insertion_mode or c.moving_reference_smoothing is None:
            self._since_moving = [math.inf] * self.n
            return [c.reference_smoothing] * self.n
        zones = []
        for i, v in enumerate(qd_des):
            if abs(v) > c.ref_moving_speed:
                since, self._moving_direction[i] = 0.0, (1.0 if v > 0.0 else -1.0)
            else:
                since = self._since_moving[i] + dt
            self._since_moving[i] = since
            direction = self._moving_direction[i]
            if toward[i] * direction <= 0.0 or (toward[i] - v) * direction <= 0.0:
                widened = 1.0  # not a push that makes up a lag along the reference's motion: see above
            elif since == 0.0:
                widened = 0.0
            else:
                widened = min(since / c.hold_widening_s, 1.0) if c.hold_widening_s > 0.0 else 1.0
            narrow, wide = c.moving_reference_smoothing[i], c.reference_smoothing
            zones.append(narrow + (wide - narrow) * widened)
        return zones

    def _breakaway(self, i: int, dt: float, qd: float, qd_des: float, v_ref: float, tau_motor: float,
                   sign: float, applied: float) -> None:
        """Learn the low-speed level from a stuck joint that should move; the observer
        cannot (no information below its cut-off). Stuck, the friction holds the whole
        applied torque, so a joint that stays stuck while its reference runs away shows
        that the friction at rest is above the compensation: raise b at a rate
        proportional to the lag along the motion, v_ref - qd_des = (Kp/Kd)(q_des - q).
        Stuck ramps the lag at |qd_des|, so a deficit of a fraction r of the level is
        made up after sqrt(2 r / (gain (Kp/Kd) |qd_des|)) s, and b stops growing at
        breakaway: it is the static level's excess over the model (a Stribeck breakaway
        as well as a prior that is too low). It acts with the weight
        exp(-(qd/static_speed)^2): full at rest, gone where the observer takes over.

        Rules: a joint sliding slowly *ahead* of its reference lowers b; a joint stuck
        ahead does not (it waits for its reference after an overshoot). A joint that
        *creeps* behind a reference running away raises b like a stuck one (dynamic
        friction has no true stiction: its bristles let a joint slide at a few mrad/s).
        The lag is the reference's, not the sliding error v_ref - qd, which would raise b
        for a joint waiting ahead. Holds (qd_des ~ 0) are left alone (adapting there
        hunts around q_des). A stuck joint shows a deficit only once the compensation
        pushes the whole modelled level its way (|s(v_ref)| = 1).
        """
        c = self.config
        speed = abs(qd)
        obs = self.observers[i]
        if speed >= c.stuck_speed and self.prior[i] is None and self.static[i] > 0.0 and not obs.learned(qd):
            # With no model, the torque a joint breaks away at is the one measurement of this
            # direction's level (the friction held all of it) until the observer learns it: the
            # level starts there. Else b, fading with speed, holds the joint creeping just below
            # the observer's cut-off, where nothing learns.
            obs.seed_level(qd, abs(applied))
            self.static[i] = 0.0
        if speed >= obs.gains.v_cutoff:
            if c.breakaway_decay_s > 0.0:
                self.static[i] *= math.exp(-dt / c.breakaway_decay_s)
            return
        if abs(qd_des) <= c.ref_moving_speed:
            return
        direction = 1.0 if qd_des > 0.0 else -1.0
        lag = (v_ref - qd_des) * direction
        stuck = speed < c.stuck_speed
        if stuck:
            if lag <= 0.0 or abs(sign) < 1.0:
                return
        elif lag < 0.0:
            pass  # sliding slowly ahead of its reference: over-estimate, lower b
        elif lag > 0.0 and qd * direction < abs(qd_des) and abs(sign) >= 1.0:
            pass  # creeping behind a reference that runs away (see below): raise b
        else:
            return
        prior = self._prior_level(self.prior[i], tau_motor)
        level = max(prior + obs.level_toward(qd_des), 0.0)
        if prior <= 0.0 and c.unknown_level_scale is not None:
            level = max(level, c.unknown_level_scale[i])
        bound = c.breakaway_limit * prior if prior > 0.0 else c.breakaway_limit * level
        b = self.static[i] + dt * c.breakaway_gain * level * lag
        self.static[i] = min(max(b, 0.0), bound)

    def estimate(self, i: int, qd: float, tau_motor: float) -> float:
        """Observer estimate of joint i's friction magnitude (prior + correction)."""
        obs = self.observers[i]
        return max(obs.factor(qd) * (self._prior_level(self.prior[i], tau_motor) + obs.level_toward(qd)), 0.0)

    def refit_due(self, now) -> bool:
        return self._last_refit is not None and now - self._last_refit >= self.config.refit_period

    def refit(self, now) -> list[FitResult]:
        """Fit every joint from its recent data; adopt usable fits."""
        self._last_refit = now
        results = []
        for i, rec in enumerate(self.recorders):
            res = fit_from_recorder(rec, self.config.fit_options)
            self.last_fits[i] = res
            if res.usable:
                self.feedforward[i] = FrictionFeedforward(res.params, self.config.feedforward_smoothing)
                if self.config.adopt_fits and not self._commissioned[i] and res.params.is_friction:
                    # the fit is of these very estimates: the observer goes on as a correction over it
                    self.prior[i] = res.params
                    self.observers[i].rebase(res.params.a1)
            results.append(res)
        return results
