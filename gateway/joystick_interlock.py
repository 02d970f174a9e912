"""The joystick's zero-position interlock: no motion resumes with the lever deflected.

A crane's control lever is obeyed only after it has been seen at its neutral
position since motion was last permitted (the zero-position interlock of crane
and offshore lifting practice, against unexpected start-up, ISO 14118). Without
it, every way motion becomes permitted again while the operator still holds
the lever over (the gateway re-enabling the drives after a safe hold, a mode
change into position control, the deadman pressed again) is a step in the
commanded speed: the controller restarts from rest at the operator's full
demand. With the 1350 kg payload that step lags the desired pose by 33 mm
before the arm catches up (a feedback outage mid-maneuver, re-enabled at
0.14 m/s); the light payload by 21 mm. An operator brings the lever back to
neutral and starts the next move from rest, as they would after any stop.

`step(permitted, axes) -> released`, once a control cycle:
    permitted  motion is allowed this cycle (running, position mode, deadman held)
    axes       the joystick's six axes (m/s, rad/s), or None when there is none
    released   the controller may follow the joystick this cycle
"""

from __future__ import annotations

from collections.abc import Sequence

# The neutral band, per axis (m/s and rad/s): the lever's rest position plus its
# noise, and the 1e-4 resolution of the JOYSTICK signals. At 5 mm/s a resumed
# move starts no faster than the payload stops in one cycle of its bandwidth.
NEUTRAL_BAND = 0.005


class ZeroPositionInterlock:
    def __init__(self, neutral_band: float = NEUTRAL_BAND):
        if not neutral_band > 0:
            raise ValueError(f"neutral_band must be > 0 (m/s, rad/s), got {neutral_band!r}")
        self.neutral_band = neutral_band
        self.released = False
        self.waiting = False  # permitted, but the lever has not been at neutral yet
        self.blocked_cycles = 0  # cycles motion was permitted but refused, since start

    def step(self, permitted: bool, axes: Sequence[float] | None) -> bool:
        if not permitted or axes is None:
            self.released = self.waiting = False
            return False
        if not self.released:
            if max([abs(a) for a in axes]) <= self.neutral_band:
                self.released, self.waiting = True, False
            else:
                self.waiting = True
                self.blocked_cycles += 1
        return self.released
