"""Model-based friction feed-forward for insertion mode (joints 4-6).

tau_ff = +(1 + a1|qd|)(a2 + a3|tau_m| + a4 tau_m^2) * s(qd), the negative of eq. (2).

s(qd) is sgn(qd) smoothed linearly inside |qd| < smoothing_speed: at rest the
exact sign would flip the full Coulomb level every cycle on encoder noise
(chattering against the structure). tau_m is the *measured* motor torque of the
previous cycle (using this cycle's command would be an algebraic loop through
the feed-forward itself). The load-dependent magnitude is clipped at >= 0
because a4 < 0 makes the quadratic turn negative at very large torques outside
the fitted range.
"""
from __future__ import annotations

import numpy as np

from .models import DirectDriveFrictionParams, direct_drive_friction_magnitude


def smooth_sign(qd, smoothing_speed: float):
    qd = np.asarray(qd, dtype=float)
    if smoothing_speed <= 0:
        return np.sign(qd)
    return np.minimum(np.maximum(qd / smoothing_speed, -1.0), 1.0)  # = np.clip, minus its dispatch cost


class FrictionFeedforward:
    def __init__(self, params: DirectDriveFrictionParams, smoothing_speed: float = 0.005):
        if smoothing_speed < 0:
            raise ValueError(f"smoothing_speed must be >= 0 rad/s, got {smoothing_speed}")
        self.params = params
        self.smoothing_speed = smoothing_speed

    def magnitude(self, qd, tau_motor):
        return np.maximum(direct_drive_friction_magnitude(self.params, qd, tau_motor), 0.0)

    def torque(self, qd, tau_motor):
        return self.magnitude(qd, tau_motor) * smooth_sign(qd, self.smoothing_speed)
