"""What a drive does when it is not following setpoints (DISABLED, HOLD, FAULT, TIMEOUT).

BRAKE (default): engage the holding brake and command zero motor torque; the
brake carries the load, the motor is idle. The gear-motors of J1-J3 have brakes.
HOLD_POSITION: for drives without a brake, the drive closes a stiff PD on its own
position sensor around where it was when it stopped following, with the effort
it was delivering at that moment as a bias, so the load does not sag or jump
while the PD builds up its error. The PD works in the drive's effort unit (N for
a linear actuator on its stroke, N m for a direct drive on its angle).
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass


class SafeAction(enum.Enum):
    BRAKE = "brake_and_hold"
    HOLD_POSITION = "hold_position"


@dataclass(frozen=True)
class PositionHoldConfig:
    stiffness: float  # effort per unit position error (N/m or N m/rad)
    damping: float  # effort per unit velocity (N s/m or N m s/rad)

    def __post_init__(self):
        for name in ("stiffness", "damping"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"PositionHoldConfig.{name} must be finite and >= 0, got {value}")

    @classmethod
    def for_inertia(cls, inertia: float, frequency_hz: float, damping_ratio: float = 0.7) -> "PositionHoldConfig":
        """PD of a 2nd-order hold at frequency_hz on the given (reflected) inertia."""
        w = 2.0 * math.pi * frequency_hz
        return cls(stiffness=inertia * w * w, damping=2.0 * damping_ratio * w * inertia)


class PositionHold:
    def __init__(self, config: PositionHoldConfig):
        self.config = config
        self._stiffness = config.stiffness
        self._damping = config.damping
        self.anchor: float | None = None
        self.bias = 0.0

    def capture(self, position: float, bias: float) -> None:
        self.anchor = position
        self.bias = bias

    def release(self) -> None:
        self.anchor = None

    def effort(self, position: float, velocity: float) -> float:
        if self.anchor is None:
            raise RuntimeError("PositionHold.effort before capture")
        return self.bias - self._stiffness * (position - self.anchor) - self._damping * velocity
