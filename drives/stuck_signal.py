"""A live analog sensor never repeats itself exactly: a reading that stays bit-identical is stuck.

A load cell's bridge amplifier and ADC carry noise of many counts (20 N against a
1 N count here), so two equal consecutive readings are rare (about 1 in 70) and
ten in a row do not happen (about 1e-17). An amplifier that fails to a constant
output, or an ADC that stops converting and keeps its last register, reads a
plausible, finite value: nothing else in the drive notices it, and the force loop
winds up against a force it can no longer see (found by the fault campaign: LA_A's
load cell stuck at 0 N let the payload run 96 mm off, undetected).

`samples` identical readings in a row trip it. Only for sensors that do carry
noise: a noise-free simulated sensor would look stuck whenever the load is steady
(the host disables the check for such a plant).
"""
from __future__ import annotations

import math

NO_READING = float("nan")  # the last reading before there was one: equal to no reading


class StuckSignal:
    def __init__(self, samples: int = 10):
        if samples < 2:
            raise ValueError(f"StuckSignal needs samples >= 2, got {samples}")
        self.samples = samples
        self.repeats = 0
        self._last = NO_READING

    def reset(self) -> None:
        self.repeats = 0
        self._last = NO_READING

    def step(self, value: float) -> bool:
        """One reading; True once the last `samples` readings were all the same."""
        if not math.isfinite(value):
            self.reset()  # a non-finite reading is the sensor check's business
            return False
        self.repeats = self.repeats + 1 if value == self._last else 1
        self._last = value
        return self.repeats >= self.samples
