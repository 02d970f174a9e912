"""Setpoint watchdog, counted in SYNC cycles, with a wall-time backstop.

The controller sends one setpoint per SYNC cycle, after the cycle's SYNC. On each
SYNC the drive asks: did a *valid* setpoint (CRC right, counter advanced, values in
range) arrive since the previous SYNC? `cycles` SYNCs in a row without one trip
the watchdog; the state machine latches TIMEOUT. Counting SYNCs rather than time
makes the trip point exact and independent of where in the cycle frames land.

If SYNC itself stops, no cycle is ever counted, so a backstop on the time since the
last valid setpoint (checked every control step) trips too: default two watchdog
windows, so it never pre-empts the cycle count while SYNC runs.

The watchdog only runs while armed (the drive is ENABLED or HOLD); arming starts a
fresh window, because a drive that was just enabled has not missed anything yet.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class WatchdogConfig:
    cycles: int = 5  # missed SYNC cycles that trip (5 x 1 ms)
    sync_period_s: float = 0.001
    backstop_s: float | None = None  # default 2 * cycles * sync_period_s

    def __post_init__(self):
        if self.cycles < 1:
            raise ValueError(f"WatchdogConfig.cycles must be >= 1, got {self.cycles}")
        if not self.sync_period_s > 0:
            raise ValueError(f"WatchdogConfig.sync_period_s must be > 0, got {self.sync_period_s}")
        if self.backstop_s is None:
            object.__setattr__(self, "backstop_s", 2.0 * self.cycles * self.sync_period_s)
        if not self.backstop_s > 0:
            raise ValueError(f"WatchdogConfig.backstop_s must be > 0, got {self.backstop_s}")


class SetpointWatchdog:
    def __init__(self, config: WatchdogConfig):
        self.config = config
        self._cycles = config.cycles
        self._backstop_s = config.backstop_s
        self.armed = False
        self.missed = 0  # consecutive SYNC cycles without a valid setpoint
        self._fresh = False  # a valid setpoint arrived since the last SYNC
        self._last_valid = -math.inf

    def arm(self, now: float) -> None:
        self.armed = True
        self.missed = 0
        self._fresh = False
        self._last_valid = now

    def disarm(self) -> None:
        self.armed = False
        self.missed = 0

    @property
    def last_valid(self) -> float:
        """When the last valid setpoint arrived (or the watchdog was armed): an outage's start."""
        return self._last_valid

    def setpoint_valid(self, now: float) -> None:
        self._fresh = True
        self._last_valid = now

    def on_sync(self) -> bool:
        """Count one cycle; True when this SYNC trips the watchdog."""
        fresh, self._fresh = self._fresh, False
        if not self.armed:
            return False
        self.missed = 0 if fresh else self.missed + 1
        return self.missed >= self._cycles

    def check_time(self, now: float) -> bool:
        """Backstop for a lost SYNC: True when no valid setpoint for backstop_s."""
        return self.armed and now - self._last_valid > self._backstop_s
