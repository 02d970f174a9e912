"""Per-joint friction compensation selector for the direct-drive joints (J4-J6).

| situation                                    | observer | compensation               |
|----------------------------------------------|----------|----------------------------|
| position mode, no contact                    | adapting | a_hat * sgn(qd)            |
| insertion mode OR contact detected           | frozen   | eq. (2) feed-forward with  |
|                                              |          | the latest accepted fit    |

Contact forces look like friction to the observer (it would try to cancel
them), hence the freeze. Contact is |F_contact| above ``contact_on`` and ends
below ``contact_off`` (hysteresis so a force near the threshold does not toggle
the observer each cycle). Until a fit has been accepted, the frozen observer
estimate is used as the feed-forward magnitude (better than nothing, and it
stays continuous).

Position-mode data are recorded for each joint; every ``refit_period`` seconds a
new fit is attempted from the recent data and replaces the feed-forward only if
usable, so slow drift of the friction is tracked and a poor data window never
degrades a good model. A fit costs milliseconds: the caller decides where to
run it (``refit_due`` / ``refit``); ``step`` itself never fits.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .feedforward import FrictionFeedforward
from .fit import FitOptions, FitRecorder, FitResult, fit_from_recorder
from .observer import FrictionObserver, ObserverGains

SOURCE_OBSERVER = "observer"
SOURCE_FEEDFORWARD = "feedforward"
SOURCE_FROZEN = "frozen_observer"


@dataclass(frozen=True)
class SchedulerConfig:
    observer_gains: tuple[ObserverGains, ...]
    contact_on: float = 200.0  # N
    contact_off: float = 100.0  # N
    refit_period: float = 10.0  # s
    recorder_capacity: int = 6000
    recorder_decimation: int = 10
    fit_options: FitOptions = field(default_factory=FitOptions)
    feedforward_smoothing: float = 0.005  # rad/s

    def __post_init__(self):
        if not 0 <= self.contact_off <= self.contact_on:
            raise ValueError(f"need 0 <= contact_off ({self.contact_off}) <= contact_on ({self.contact_on})")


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
        self.observers = [FrictionObserver(g) for g in config.observer_gains]
        self.recorders = [
            FitRecorder(config.recorder_capacity, config.recorder_decimation, config.fit_options.transient_speed)
            for _ in range(n)
        ]
        self.feedforward: list[FrictionFeedforward | None] = [None] * n
        self.last_fits: list[FitResult | None] = [None] * n
        self.contact = ContactDetector(config.contact_on, config.contact_off)
        self.sources = [SOURCE_OBSERVER] * n
        self._last_refit: float | None = None
        self.n = n

    @property
    def a_hat(self) -> np.ndarray:
        return np.array([o.a_hat for o in self.observers])

    def step(self, now, insertion_mode: bool, contact_force: float, qd, tau_pid, inertia, tau_motor) -> np.ndarray:
        """Compensation torques for the n joints this cycle.

        qd, tau_pid (PID torque = applied minus compensation), inertia (M_ii) and
        tau_motor (measured, previous cycle) are arrays over the n joints."""
        if self._last_refit is None:
            self._last_refit = now
        contact = self.contact.step(float(contact_force))
        adapt = not (insertion_mode or contact)
        out = np.zeros(self.n)
        for i, obs in enumerate(self.observers):
            tau_fc = obs.step(now, float(qd[i]), float(tau_pid[i]), float(inertia[i]), adapt)
            if adapt:
                self.recorders[i].record(now, obs.a_hat, float(tau_motor[i]), float(qd[i]))
                out[i], self.sources[i] = tau_fc, SOURCE_OBSERVER
            elif self.feedforward[i] is not None:
                out[i] = float(self.feedforward[i].torque(qd[i], tau_motor[i]))
                self.sources[i] = SOURCE_FEEDFORWARD
            else:
                out[i], self.sources[i] = tau_fc, SOURCE_FROZEN
        return out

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
