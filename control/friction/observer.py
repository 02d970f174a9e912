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
    a_max [N*m]: a_hat is projected onto [0, a_max]."""

    k: float
    mu: float = 1.0
    v_cutoff: float = 0.005
    max_rate: float = 500.0
    sign_smoothing: float = 0.0
    a_max: float = math.inf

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
        if not inertia > 0:
            raise ValueError(f"effective inertia must be > 0, got {inertia}")
        if self._last_time is not None:
            dt = now - self._last_time
            if not dt > 0:
                raise ValueError(f"observer time must increase: now={now}, previous={self._last_time}")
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
