"""Per-joint friction compensation selector for the direct-drive joints (J4-J6).

| situation                                    | observer | compensation magnitude            |
|----------------------------------------------|----------|-----------------------------------|
| position mode, no contact                    | adapting | L_hat (1 + a1|qd|)  (observer)    |
| insertion mode OR contact detected           | frozen   | eq. (2) feed-forward with the     |
|                                              |          | latest accepted fit (else frozen  |
|                                              |          | observer)                         |

Contact forces look like friction to the observer (it would try to cancel
them), hence the freeze. Contact is |F_contact| above ``contact_on`` and ends
below ``contact_off`` (hysteresis).

Prior model (the paper's architecture has a model-based term): ``prior`` holds a
nominal eq. (2) model per joint (for J5/J6 the paper's *identified* Table I row,
i.e. the last fit; J4 the same motor family scaled to its torque rating). The
compensation magnitude is then

    (1 + a1|qd|) (a2 + a3|tau_m| + a4 tau_m^2 + delta_hat)

where the observer estimates the correction delta_hat online (it sees the
applied torque minus the prior's friction) and tau_m is the motor torque this
very command will ask for, including the compensation itself (a fixed point,
solved by a few substitutions; it converges while a3 (1 + a1|qd|) < 1, i.e.
below ~0.4 rad/s). Using the previous measured torque instead leaves the
compensation short by a3 times itself (~20 %), and a joint whose Kp is of the
order of its Coulomb level per radian (light J6: 380 N m/rad vs 350 N m) then
sticks for ~0.1 rad; learning the level from 0 is worse still, because the
observer cannot learn at rest. Without a prior (None) the observer starts at 0
with a1 = 0: the paper's observer.

Sign: the friction torque to cancel is applied in the direction the joint is
*meant* to move, s(v_ref) with v_ref = qd_des + lambda (q_des - q) (smoothed
linearly inside ``reference_smoothing``), not sgn(qd): at rest sgn(qd) = 0 gives
no breakaway torque at all, so a joint sticks until the PID alone overcomes
stiction. The observer itself uses sgn(qd) (friction opposes actual motion).

Position-mode data are recorded for each joint; every ``refit_period`` seconds a
new fit is attempted from the recent data and replaces the feed-forward only if
usable. ``step`` itself never fits (the caller decides where: ``refit_due`` /
``refit``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .feedforward import FrictionFeedforward, smooth_sign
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
    reference_smoothing: float = 0.002  # rad/s, linear zone of s(v_ref)

    def __post_init__(self):
        if not 0 <= self.contact_off <= self.contact_on:
            raise ValueError(f"need 0 <= contact_off ({self.contact_off}) <= contact_on ({self.contact_on})")
        if self.prior is not None and len(self.prior) != len(self.observer_gains):
            raise ValueError(f"prior has {len(self.prior)} entries, observer_gains {len(self.observer_gains)}")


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
        self.prior = prior
        self.observers = [LevelObserver(g, p.a1 if p is not None else 0.0, 0.0, -np.inf if p is not None else 0.0)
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
        self._a_hat = np.zeros(n)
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

    def _magnitude(self, i: int, qd: float, tau_other: float | None, tau_motor: float, sign: float,
                   fitted: FrictionFeedforward | None) -> float:
        """Compensation magnitude of joint i at the motor torque it implies."""
        obs = self.observers[i]
        if fitted is not None:
            level_of = lambda t: float(fitted.magnitude(qd, t))  # noqa: E731 (eq. 2 with the fit, incl. velocity)
        else:
            # w (prior(t) + delta), written out: the fixed point below calls it 4x per joint
            # per cycle; same operations in the same order as factor() and _prior_level()
            w = 1.0 + obs.a1 * abs(qd)
            p, delta = self.prior[i], obs.level
            if p is None:
                level_of = lambda t: w * (0.0 + delta)  # noqa: E731
            else:
                a2, a3, a4 = p.a2, p.a3, p.a4
                level_of = lambda t: w * (a2 + a3 * abs(t) + a4 * t * t + delta)  # noqa: E731
        if tau_other is None:
            return max(level_of(tau_motor), 0.0)
        c = max(level_of(tau_motor), 0.0)
        for _ in range(3):
            c = max(level_of(tau_other + sign * c), 0.0)
        return c

    def step(self, now, insertion_mode: bool, contact_force: float, qd, tau_applied, inertia, tau_motor,
             v_ref=None, tau_other=None) -> np.ndarray:
        """Compensation torques for the n joints this cycle.

        qd: measured velocities; tau_applied: torque actually applied to each joint
        apart from friction (measured motor torque minus gravity and inertial
        coupling); inertia: M_ii; tau_motor: measured motor torque; v_ref: the
        velocity the joint should have (its sign gives the compensation's
        direction; default qd)."""
        if self._last_refit is None:
            self._last_refit = now
        contact = self.contact.step(float(contact_force))
        adapt = not (insertion_mode or contact)
        sign = smooth_sign(qd if v_ref is None else v_ref, self.config.reference_smoothing).tolist()
        # plain floats for the per-joint scalar maths (numpy scalars cost ~10x per operation)
        qd_l, tm_l = np.asarray(qd, dtype=float).tolist(), np.asarray(tau_motor, dtype=float).tolist()
        ta_l, in_l = np.asarray(tau_applied, dtype=float).tolist(), np.asarray(inertia, dtype=float).tolist()
        other_l = None if tau_other is None else np.asarray(tau_other, dtype=float).tolist()
        out = [0.0] * self.n
        for i, obs in enumerate(self.observers):
            q_i, tm = qd_l[i], tm_l[i]
            # the observer sees the applied torque minus the prior's friction: it estimates the correction
            known = obs.factor(q_i) * self._prior_level(self.prior[i], tm) * ((q_i > 0.0) - (q_i < 0.0))
            obs.step(now, q_i, ta_l[i] - known, in_l[i], adapt)
            other = None if other_l is None else other_l[i]
            if adapt:
                self.recorders[i].record(now, self.estimate(i, q_i, tm), tm, q_i)
                fitted, self.sources[i] = None, SOURCE_OBSERVER
            elif self.feedforward[i] is not None:
                fitted, self.sources[i] = self.feedforward[i], SOURCE_FEEDFORWARD
            else:
                fitted, self.sources[i] = None, SOURCE_FROZEN
            out[i] = self._magnitude(i, q_i, other, tm, sign[i], fitted) * sign[i]
        self._a_hat = np.array([self.estimate(i, qd_l[i], tm_l[i]) for i in range(self.n)])
        return np.array(out)

    def estimate(self, i: int, qd: float, tau_motor: float) -> float:
        """Observer estimate of joint i's friction magnitude (prior + correction)."""
        obs = self.observers[i]
        return max(obs.factor(qd) * (self._prior_level(self.prior[i], tau_motor) + obs.level), 0.0)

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
            results.append(res)
        return results
