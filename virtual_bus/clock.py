"""The two time sources a bus can run on.

The medium itself never reads a clock: it is told the time (`run_until(t)`), which
keeps it deterministic. Whoever drives it picks one of these:

- `SimulatedClock`: time moves only when the simulation says so; a run repeats
  exactly for a given seed.
- `RealTimeClock`: wall-clock seconds (time.monotonic, so never jumping with NTP),
  offset so that readings look like epoch timestamps in logs.
"""

from __future__ import annotations

import time


class SimulatedClock:
    """Deterministic time in seconds, advanced explicitly and never backwards."""

    def __init__(self, start: float = 0.0):
        self._now = float(start)

    def now(self) -> float:
        return self._now

    def advance_to(self, t: float) -> None:
        if t < self._now:
            raise ValueError(f"simulated time runs forward only: asked for {t!r} s, it is already {self._now!r} s")
        self._now = t

    def advance(self, dt: float) -> None:
        if dt < 0:
            raise ValueError(f"simulated time runs forward only: dt must be >= 0, got {dt!r}")
        self._now += dt

    def sleep_until(self, t: float) -> None:
        # nobody waits on simulated time: waiting *is* advancing
        if t > self._now:
            self._now = t


class RealTimeClock:
    """Wall-clock seconds from time.monotonic, offset to the epoch at construction."""

    def __init__(self) -> None:
        self._offset = time.time() - time.monotonic()

    def now(self) -> float:
        return time.monotonic() + self._offset

    def sleep_until(self, t: float) -> None:
        remaining = t - self.now()
        if remaining > 0:
            time.sleep(remaining)
