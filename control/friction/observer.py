"""Friedland-Park friction observer for one joint (paper eqs 4-8).

Continuous form:

    J qdd = tau_app + tau_fric,    tau_app = tau_PID + tau_fc,   tau_fc = a_hat sgn(qd)
    a_hat = z - J k |qd|^mu
    z_dot = k mu |qd|^(mu-1) (tau_app - tau_fc) sgn(qd)      (tau_app - tau_fc = tau_PID)

which gives, for Coulomb friction tau_fric = -a sgn(qd),
d(a_hat)/dt = gamma(|qd|) (a - a_hat) with gamma(v) = k mu v^(mu-1).

Discrete form used here (why it is safe at 1 ms and near rest):

* gamma is replaced by a bounded gain: 0 below the low-velocity cut-off
  ``v_cutoff`` (adaptation freezes: at rest there is no information, and
  v^(mu-1) blows up for mu < 1), and clipped at ``max_rate`` so that
  gamma*dt stays well below 1 (the error update e <- (1 - gamma dt) e is then a
  contraction). The term ``J k |qd|^mu`` is replaced by ``J Phi(|qd|)`` with
  Phi' = the same clipped gamma, so the cancellation that makes the error
  dynamics independent of the applied torque is exact.
* The state kept is a_hat itself (z = a_hat + J Phi is implicit). One step is
      a_hat += dt gamma(|qd_prev|) tau_PID_prev sgn(qd_prev) - J (Phi(|qd|) - Phi(|qd_prev|))
  with the *current* J in both Phi terms: when J changes (configuration), z is
  effectively re-based so a_hat stays continuous instead of jumping by dJ*Phi.
* Frozen (adapt=False, e.g. in contact, where contact forces would be mistaken
  for friction): a_hat is held; on resume it continues from the held value.
* A period so long that gamma*dt > 1 (late cycle) skips the adaptation for that
  period rather than taking an overshooting step; ``skipped_updates`` counts them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class ObserverGains:
    """k [1/s for mu=1], mu [-], v_cutoff [rad/s]: adaptation frozen below,
    max_rate [1/s]: bound on the adaptation rate gamma (keep max_rate*dt <= 0.5),
    sign_smoothing [rad/s]: below this speed the applied compensation uses
    qd/sign_smoothing instead of sgn(qd) to avoid chattering at rest (must be
    <= v_cutoff so the observer never adapts while its assumption is violated),
    a_max [N*m]: a_hat is projected onto [0, a_max],
    settle_time [s] (LevelObserver): adapt only once the joint has slid above
    v_cutoff in one direction for this long (0: at once). Dynamic (bristle)
    friction does not reverse with sgn(qd): after a start or a reversal it passes
    through its pre-sliding range first, and an observer that adapts there reads
    the bristle transient as a level change."""

    k: float
    mu: float = 1.0
    v_cutoff: float = 0.005
    max_rate: float = 500.0
    sign_smoothing: float = 0.0
    a_max: float = math.inf
    settle_time: float = 0.0

    def __post_init__(self):
        if not (self.k > 0 and math.isfinite(self.k)):
            raise ValueError(f"observer gain k must be finite and > 0, got {self.k}")
        if not self.mu > 0:
            raise ValueError(f"observer exponent mu must be > 0, got {self.mu}")
        if not self.v_cutoff > 0:
            raise ValueError(f"v_cutoff must be > 0 rad/s (mu-1 power is singular at 0), got {self.v_cutoff}")
        if not self.max_rate > 0:
            raise ValueError(f"max_rate must be > 0 1/s, got {self.max_rate}")
        if not 0 <= self.sign_smoothing <= self.v_cutoff:
            raise ValueError(
                f"sign_smoothing must be in [0, v_cutoff={self.v_cutoff}], got {self.sign_smoothing}"
            )
        if not self.a_max > 0:
            raise ValueError(f"a_max must be > 0, got {self.a_max}")
        if not self.settle_time >= 0:
            raise ValueError(f"settle_time must be >= 0 s, got {self.settle_time}")

    def rate(self, speed: float) -> float:
        """Bounded adaptation rate gamma(|qd|) [1/s]."""
        if speed < self.v_cutoff:
            return 0.0
        return min(self.k * self.mu * speed ** (self.mu - 1.0), self.max_rate)

    def _crossover(self) -> float:
        """Speed at which k mu v^(mu-1) equals max_rate (inf/0 if never)."""
        if self.mu == 1.0:
            return math.inf if self.k <= self.max_rate else 0.0
        return (self.max_rate / (self.k * self.mu)) ** (1.0 / (self.mu - 1.0))

    def phi(self, speed: float) -> float:
        """Integral of rate() from 0 to speed; replaces k |qd|^mu."""
        vc = self.v_cutoff
        if speed <= vc:
            return 0.0
        if self.mu == 1.0:
            return min(self.k, self.max_rate) * (speed - vc)
        vs = self._crossover()
        if self.mu > 1.0:  # unclipped below vs, clipped above
            lo = min(speed, max(vs, vc))
            unclipped = self.k * (lo**self.mu - vc**self.mu)
            return unclipped + self.max_rate * max(0.0, speed - max(vs, vc))
        # mu < 1: clipped below vs, unclipped above
        hi = max(vc, min(speed, vs))
        clipped = self.max_rate * (hi - vc)
        start = max(vc, vs)
        return clipped + (self.k * (speed**self.mu - start**self.mu) if speed > start else 0.0)



def _elapsed(now: float, last_time: float | None, inertia: float) -> float | None:
    """The step's dt (None on the first call), after the checks both observers need."""
    if not inertia > 0:
        raise ValueError(f"effective inertia must be > 0, got {inertia}")
    if last_time is None:
        return None
    dt = now - last_time
    if not dt > 0:
        raise ValueError(f"observer time must increase: now={now}, previous={last_time}")
    return dt


class FrictionObserver:
    """``step(now, qd, tau_pid, inertia, adapt) -> tau_fc`` for one joint."""

    def __init__(self, gains: ObserverGains, a_hat0: float = 0.0):
        self.gains = gains
        self._a_hat = float(a_hat0)
        self._last_time: float | None = None
        self._last_qd = 0.0
        self._last_tau_pid = 0.0
        self.skipped_updates = 0

    @property
    def a_hat(self) -> float:
        """Estimated friction magnitude [N*m]."""
        return self._a_hat

    def z(self, qd: float, inertia: float) -> float:
        """The paper's intermediate variable z = a_hat + J k|qd|^mu (bounded form)."""
        return self._a_hat + inertia * self.gains.phi(abs(qd))

    def reset(self, a_hat0: float = 0.0) -> None:
        self._a_hat = float(a_hat0)
        self._last_time = None

    def compensation(self, qd: float) -> float:
        """tau_fc = a_hat * sgn(qd) (smoothed below gains.sign_smoothing)."""
        return self._a_hat * self._sign(float(qd))

    def _sign(self, qd: float) -> float:
        s = self.gains.sign_smoothing
        if s > 0.0 and abs(qd) < s:
            return qd / s
        return (qd > 0.0) - (qd < 0.0)

    def step(self, now: float, qd: float, tau_pid: float, inertia: float, adapt: bool = True) -> float:
        """Advance to ``now`` given this cycle's velocity, the PID torque of this
        cycle (applied torque minus friction compensation, i.e. tau_app - tau_fc)
        and the current effective inertia J. Returns this cycle's tau_fc."""
        qd, tau_pid, inertia = float(qd), float(tau_pid), float(inertia)
        dt = _elapsed(now, self._last_time, inertia)
        if dt is not None:
            if adapt:
                g = self.gains
                prev_speed = abs(self._last_qd)
                rate = g.rate(prev_speed)
                if rate * dt > 1.0:
                    self.skipped_updates += 1
                else:
                    prev_sign = (self._last_qd > 0.0) - (self._last_qd < 0.0)
                    a = (
                        self._a_hat
                        + dt * rate * self._last_tau_pid * prev_sign
                        - inertia * (g.phi(abs(qd)) - g.phi(prev_speed))
                    )
                    self._a_hat = min(max(a, 0.0), g.a_max)
        self._last_time = now
        self._last_qd = qd
        self._last_tau_pid = tau_pid
        return self.compensation(qd)


class LevelObserver:
    """Friedland-Park observer (mu = 1) with the known velocity factor of eq. (2).

    The paper's observer estimates one constant magnitude a. The direct drives'
    friction is (1 + a1|qd|) L(tau_m): with a1 = 10 s/rad its magnitude doubles
    between rest and 0.1 rad/s, so a constant-a estimate lags every speed change
    by 1/k and, used as compensation, cancels the (large) viscous part only with
    that lag, which acts like extra inertia (a1 L / k). Here the regressor w(qd) = 1 + a1|qd| is known (prior a1)
    and the observer estimates the slowly varying level L only:

        J qdd = u - L w(qd) sgn(qd)            u: torque actually applied (net of
                                                gravity and inertial coupling)
        L_hat = z - J k |qd|
        z_dot = k (u sgn(qd) - w(qd) L_hat)   =>  dL_hat/dt = k w (L - L_hat)

    With a1 = 0 this is exactly the paper's equations (4)-(8) with mu = 1. The
    update uses the torque *actually applied* (the drive's measured motor torque),
    not the controller's command: the command differs by the current-loop lag
    and, in saturation, by the clipped part, and an observer fed the command
    reads an unapplied torque as friction and runs away. ``a_hat`` reports the
    total magnitude L_hat w(qd), the quantity the paper's observer estimates
    (and the fit pipeline fits eq. (2) to). Adaptation stops below v_cutoff
    and while frozen (contact), like FrictionObserver.

    directional=True keeps one level per direction of sliding, each adapted only
    while the joint slides that way and read through ``level_toward``. Why: u is
    net of the model's gravity and coupling only, so whatever else the joint
    needs (the PID integrator's share of a model error, a cable, an asymmetric
    seal) the observer reads as friction: +d sliding one way, -d the other. One
    level would carry the last direction's offset into the next slide; per
    direction each slide starts from what that direction last needed.
    """

    def __init__(self, gains: ObserverGains, velocity_factor: float = 0.0, level0: float = 0.0,
                 lower: float = 0.0, directional: bool = False):
        if gains.mu != 1.0:
            raise ValueError(f"LevelObserver implements mu = 1 only, got mu={gains.mu}")
        if not velocity_factor >= 0:
            raise ValueError(f"velocity_factor (a1) must be >= 0 s/rad, got {velocity_factor}")
        self.gains = gains
        self.a1 = float(velocity_factor)
        self.lower = float(lower)  # < 0 when the level is a correction to a prior model
        self.directional = bool(directional)
        self._levels = [float(level0), float(level0)]  # sliding negative, positive (one shared if not directional)
        self._learned = [False, False]  # whether each level has adapted yet
        self._last_time: float | None = None
        self._last_qd = 0.0
        self._last_u = 0.0
        self._slide_start: float | None = None  # start of the current one-direction slide
        self._slide_sign = 0
        self.skipped_updates = 0

    def _index(self, direction: float) -> int:
        return 1 if self.directional and direction > 0.0 else 0

    @property
    def level(self) -> float:
        """The level toward the last velocity's direction (the only one if not directional)."""
        return self._levels[self._index(self._last_qd)]

    def level_toward(self, direction: float) -> float:
        """The level of sliding in the direction of ``direction``'s sign."""
        return self._levels[self._index(direction)]

    def learned(self, direction: float) -> bool:
        """Whether the level toward ``direction`` has adapted at least once."""
        return self._learned[self._index(direction)]

    def seed_level(self, direction: float, level: float) -> None:
        """Start a level that has not adapted yet from ``level`` (a measurement from elsewhere:
        the torque a stuck joint broke away at); a learned level is left alone."""
        i = self._index(direction)
        if not self._learned[i]:
            self._levels[i] = min(max(float(level), self.lower), self.gains.a_max)

    def rebase(self, velocity_factor: float) -> None:
        """The level becomes a correction over a new model (its a1 known): both directions start at
        0, may go negative, and count as learned (no breakaway torque seeds them)."""
        if not velocity_factor >= 0:
            raise ValueError(f"velocity_factor (a1) must be >= 0 s/rad, got {velocity_factor}")
        self.a1 = float(velocity_factor)
        self.lower = -math.inf
        self._levels = [0.0, 0.0]
        self._learned = [True, True]

    def factor(self, qd: float) -> float:
        return 1.0 + self.a1 * abs(qd)

    @property
    def a_hat(self) -> float:
        """Estimated total friction magnitude at the last velocity [N*m]."""
        return self.level * self.factor(self._last_qd)

    def set_level(self, level: float) -> None:
        """Set the level (both directions' if directional)."""
        level = min(max(float(level), self.lower), self.gains.a_max)
        self._levels = [level, level]

    def step(self, now: float, qd: float, u: float, inertia: float, adapt: bool = True) -> float:
        """Advance to ``now``; u: torque applied to the joint (excluding friction),
        measured this cycle. Returns the level estimate."""
        qd, u, inertia = float(qd), float(u), float(inertia)
        dt = _elapsed(now, self._last_time, inertia)
        if dt is not None:
            g = self.gains
            prev_speed = abs(self._last_qd)
            settled = True
            if g.settle_time > 0.0:
                sg = (self._last_qd > 0.0) - (self._last_qd < 0.0)
                if prev_speed < g.v_cutoff:
                    self._slide_start = None
                elif self._slide_start is None or sg != self._slide_sign:
                    self._slide_start, self._slide_sign = self._last_time, sg
                settled = self._slide_start is not None and self._last_time - self._slide_start >= g.settle_time
            if adapt and settled and prev_speed >= g.v_cutoff:
                rate = min(g.k, g.max_rate)
                w = self.factor(prev_speed)
                if rate * w * dt > 1.0:
                    self.skipped_updates += 1
                else:
                    sign = (self._last_qd > 0.0) - (self._last_qd < 0.0)
                    i = self._index(sign)
                    old = self._levels[i]
                    level = (old + dt * rate * (self._last_u * sign - w * old)
                             - inertia * (g.phi(abs(qd)) - g.phi(prev_speed)))
                    self._levels[i] = min(max(level, self.lower), g.a_max)
                    self._learned[i] = True
        self._last_time = now
        self._last_qd = qd
        self._last_u = u
        return self.level
