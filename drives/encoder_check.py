"""Encoder plausibility: the joint encoder against the motor's own speed estimate.

A direct drive commutates and measures its phase voltages and currents, so it
knows the rotor speed from the back-EMF (u = R i + L di/dt + k_e w) without the
encoder. An encoder that freezes (a decoupled shaft, a hung interface that keeps
returning its last position with a valid protocol) is invisible to every frame
check: the drive keeps sending fresh, well-formed feedback. The danger is in the
loop: the controller sees the joint stand still, its error grows, its integrator
winds up and the real joint runs away (found by the fault campaign: a J5 encoder
frozen for 3 s let the payload drift 53 mm off, nobody noticed).

The check integrates the difference between the back-EMF speed and the encoder's
motion, i.e. compares the rotor position the motor says it travelled with the one
the encoder says, and trips when they disagree by more than `tolerance_rad`. The
integral leaks with `leak_s`, so a bias in the speed estimate (it is poor at low
speed: resistance drift, dead time) settles at bias * leak_s instead of growing:
with the defaults, estimates within 8 mrad/s never trip it. Cost of the leak:
motion slower than tolerance / leak_s (8 mrad/s) is not detectable; a frozen
encoder is caught once the joint has really moved about 2 mrad (3 mm at the
payload through J5's lever), which the controller's wind-up brings quickly.

It runs only while the drive follows setpoints (the case where a frozen encoder
drives the loop away); on entering any other state it forgets, so a drive that
was reset after the fault starts with a clean slate.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

NO_READING = float("nan")  # the last encoder reading before there was one


@dataclass(frozen=True)
class EncoderCheckConfig:
    tolerance_rad: float = 0.002
    leak_s: float = 0.25

    def __post_init__(self):
        if not (self.tolerance_rad > 0 and self.leak_s > 0):
            raise ValueError(f"EncoderCheckConfig needs tolerance_rad > 0 and leak_s > 0, got {self}")


class EncoderCheck:
    def __init__(self, config: EncoderCheckConfig | None = None):
        self.config = config or EncoderCheckConfig()
        self._tolerance = self.config.tolerance_rad
        self._leak_s = self.config.leak_s
        self.gap = 0.0  # rad: motor travel minus encoder travel, leaky
        self._last_position = NO_READING  # a reading kept here is always finite

    def reset(self) -> None:
        self.gap = 0.0
        self._last_position = NO_READING

    def step(self, dt: float, encoder_position: float, motor_velocity: float) -> bool:
        """One control step; True when encoder and motor disagree beyond the tolerance."""
        if not (math.isfinite(encoder_position) and math.isfinite(motor_velocity)):
            return False  # a non-finite reading is the sensor check's business
        last, self._last_position = self._last_position, encoder_position
        if math.isnan(last) or dt <= 0:
            return False
        self.gap += motor_velocity * dt - (encoder_position - last)
        self.gap -= self.gap * min(1.0, dt / self._leak_s)
        return abs(self.gap) > self._tolerance
