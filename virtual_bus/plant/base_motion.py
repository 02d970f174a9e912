"""Deck inclination and ship motion, as a time-varying effective gravity.

The world frame of the simulation *is* the base (deck) frame. A base that is
tilted by R (base -> inertial) and accelerates with a_base (inertial) is, for
the manipulator, equivalent to gravity g_eff = R^T (g - a_base) in the base frame.
So the plant writes g_eff into model.opt.gravity every step, and MuJoCo's
accelerometer on the base then reads the specific force R^T (a_base - g):
+9.81 m/s^2 up when the deck is level and still.

Neglected: the fictitious forces of the deck's *rotation* on the links (Euler
-alpha x r, centrifugal, Coriolis -2 omega x v), r measured from the base. For a
ship rolling 5 deg at a 10 s period, omega ~ 0.055 rad/s and alpha ~ 0.035 rad/s^2:
centrifugal ~ omega^2 r = 0.015 m/s^2 and Coriolis ~ 2 omega v = 0.02 m/s^2 at 5 m
and 0.2 m/s; the Euler term alpha r ~ 0.17 m/s^2 (~2 % g) at the payload is the
largest and is a known modelling limit (it is a pose-dependent part of the ship
disturbance the base accelerometer cannot observe anyway). The rotational part of
the *base* acceleration (lever arm from the ship's motion centre) is included.

Small-angle rotation: R = Rx(roll) Ry(pitch); omega ~ (roll', pitch', 0).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

G = 9.81


@dataclass(frozen=True)
class SeaState:
    """Ship motion spectrum summary, turned into sums of sinusoids by ShipMotion.

    Amplitudes are of the whole signal (split over n_components), periods are
    drawn uniformly in [period_min, period_max]."""

    heave_amplitude: float = 0.0   # m
    roll_amplitude: float = 0.0    # rad
    pitch_amplitude: float = 0.0   # rad
    period_min: float = 6.0        # s
    period_max: float = 12.0       # s
    n_components: int = 4


# Named profiles for experiments (roughly sea states 0, 3, 5).
SEA_STATES = {
    "calm": SeaState(),
    "moderate": SeaState(heave_amplitude=0.3, roll_amplitude=math.radians(2.0),
                         pitch_amplitude=math.radians(1.0)),
    "rough": SeaState(heave_amplitude=1.0, roll_amplitude=math.radians(5.0),
                      pitch_amplitude=math.radians(2.0)),
}


class BaseMotion:
    """Static tilt plus sinusoidal ship motion. Default: level, still deck.

    Args:
        tilt_roll, tilt_pitch: static deck inclination, rad.
        sea_state: SeaState or a name in SEA_STATES; None = no motion.
        lever_arm: base position relative to the ship's motion centre, m (ship axes).
        rng / seed: randomness for periods and phases (one of them if moving).
    """

    def __init__(self, tilt_roll: float = 0.0, tilt_pitch: float = 0.0,
                 sea_state: SeaState | str | None = None,
                 lever_arm: tuple[float, float, float] = (0.0, 0.0, 0.0),
                 rng: np.random.Generator | None = None, seed: int | None = None):
        if isinstance(sea_state, str):
            sea_state = SEA_STATES[sea_state]
        self.tilt_roll, self.tilt_pitch = float(tilt_roll), float(tilt_pitch)
        self.lever = np.asarray(lever_arm, dtype=float)
        self._moving = bool(sea_state is not None and (
            sea_state.heave_amplitude or sea_state.roll_amplitude or sea_state.pitch_amplitude))
        self._g = np.zeros(3)
        if self._moving:
            if rng is None:
                if seed is None:
                    raise ValueError("ship motion needs rng or seed")
                rng = np.random.default_rng(seed)
            n = sea_state.n_components
            # 3 channels (heave, roll, pitch) x n components
            self._w = 2 * np.pi / rng.uniform(sea_state.period_min, sea_state.period_max, (3, n))
            self._phi = rng.uniform(0, 2 * np.pi, (3, n))
            amp = np.array([sea_state.heave_amplitude, sea_state.roll_amplitude,
                            sea_state.pitch_amplitude])[:, None] / math.sqrt(n)
            self._amp = np.repeat(amp, n, axis=1)
            self._arg = np.zeros((3, n))
            self._s = np.zeros((3, n))

    @property
    def moving(self) -> bool:
        return self._moving

    def motion(self, t: float):
        """(x, xd, xdd) each (heave m, roll rad, pitch rad) of the ship motion part."""
        if not self._moving:
            z = np.zeros(3)
            return z, z.copy(), z.copy()
        arg = self._w * t + self._phi
        x = (self._amp * np.sin(arg)).sum(axis=1)
        xd = (self._amp * self._w * np.cos(arg)).sum(axis=1)
        xdd = -(self._amp * self._w ** 2 * np.sin(arg)).sum(axis=1)
        return x, xd, xdd

    def gravity(self, t: float) -> np.ndarray:
        """Effective gravity in the base frame at time t (view; valid until next call)."""
        self.gravity_into(t, self._g)
        return self._g

    def gravity_into(self, t: float, out) -> None:
        """gravity(t), written into `out` (3 floats: the plant's model.opt.gravity)."""
        roll, pitch = self.tilt_roll, self.tilt_pitch
        ax = ay = 0.0
        az = 0.0
        if self._moving:
            arg, s = self._arg, self._s
            np.multiply(self._w, t, out=arg)
            arg += self._phi
            np.sin(arg, out=s)
            x = (self._amp * s).sum(axis=1)
            xdd = -(self._amp * self._w ** 2 * s).sum(axis=1)
            np.cos(arg, out=s)
            xd = (self._amp * self._w * s).sum(axis=1)
            roll += x[1]
            pitch += x[2]
            # base acceleration in ship axes: heave + alpha x r + omega x (omega x r)
            w = (xd[1], xd[2], 0.0)
            al = (xdd[1], xdd[2], 0.0)
            r = self.lever
            wr = _cross(w, r)
            a_rot = np.add(_cross(al, r), _cross(w, wr))
            ax, ay, az = a_rot[0], a_rot[1], a_rot[2] + xdd[0]
        # g - a in inertial axes, then rotate into the base: R^T v, R = Rx(roll) Ry(pitch)
        vx, vy, vz = -ax, -ay, -G - az
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        # Rx^T v
        y1 = cr * vy + sr * vz
        z1 = -sr * vy + cr * vz
        # Ry^T (.)
        out[0] = cp * vx - sp * z1
        out[1] = y1
        out[2] = sp * vx + cp * z1


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
