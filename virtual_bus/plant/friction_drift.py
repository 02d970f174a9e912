"""Friction parameter drift during a run (temperature, wear, lubrication).

Multiplicative scales on the Coulomb and viscous parts of each channel:
scale(t) = 1 + ramp * t + random walk, clipped to [min_scale, max_scale]. The
random walk advances in fixed increments of `update_period` of *simulated* time,
so a run is bit-reproducible from the seed regardless of how often it is queried.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DriftConfig:
    coulomb_ramp: float = 0.0     # fractional change per second (e.g. -1e-3: warming up)
    viscous_ramp: float = 0.0
    coulomb_walk: float = 0.0     # random-walk std per sqrt(second), fractional
    viscous_walk: float = 0.0
    update_period: float = 0.1    # s of simulated time between random-walk steps
    min_scale: float = 0.3
    max_scale: float = 3.0


class FrictionDrift:
    """Drift scales for n channels. `advance(now)` returns (coulomb, viscous) arrays
    (views, updated in place; copy them to keep a history)."""

    def __init__(self, config: DriftConfig, n: int, rng: np.random.Generator):
        self.config = config
        self._rng = rng
        self._walk_c = np.zeros(n)
        self._walk_v = np.zeros(n)
        self.coulomb = np.ones(n)
        self.viscous = np.ones(n)
        self._next = config.update_period
        self._sd = np.sqrt(config.update_period)

    def advance(self, now: float):
        cfg = self.config
        while now >= self._next:  # fixed simulated-time grid: reproducible
            if cfg.coulomb_walk:
                self._walk_c += cfg.coulomb_walk * self._sd * self._rng.standard_normal(self._walk_c.size)
            if cfg.viscous_walk:
                self._walk_v += cfg.viscous_walk * self._sd * self._rng.standard_normal(self._walk_v.size)
            self._next += cfg.update_period
        np.add(self._walk_c, 1.0 + cfg.coulomb_ramp * now, out=self.coulomb)
        np.clip(self.coulomb, cfg.min_scale, cfg.max_scale, out=self.coulomb)
        np.add(self._walk_v, 1.0 + cfg.viscous_ramp * now, out=self.viscous)
        np.clip(self.viscous, cfg.min_scale, cfg.max_scale, out=self.viscous)
        return self.coulomb, self.viscous
