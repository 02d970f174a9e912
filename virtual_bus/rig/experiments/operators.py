"""Scripted operators beyond the representative tasks (callables `op(now, plant) -> OperatorInput`).

Both run in position mode with the deadman held, the way an operator uses the
joystick away from obstacles; neither touches the handle, so the friction
observer adapts throughout (it is frozen only in insertion mode or contact).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from heavylift.virtual_bus.plant.host import OperatorInput
from heavylift.virtual_bus.plant.physics import Plant
from heavylift.dbc.enums import ModeRequest

STARTUP_S = 0.5  # HOLD while the gateway comes up (as in the representative tasks)


def _min_jerk_rate(s: float) -> float:
    return 30 * s * s - 60 * s ** 3 + 30 * s ** 4


MIN_JERK_PEAK = 1.875  # peak of _min_jerk_rate: peak speed = 1.875 x mean speed


@dataclass(frozen=True)
class Excursion:
    """One out-and-back move: direction (unit, base frame), distance (m), leg duration (s)."""

    direction: tuple[float, float, float]
    distance: float
    leg_s: float


class RepeatedMoves:
    """Figure 9: from a home point, move a random distance in a random direction at
    a set (peak) speed, come back, then hold the stick still for `settle_s`; the
    endpoint is sampled at the end of each settle. Directions are uniform on the
    sphere, distances uniform in [min_m, max_m], both from `rng` (seeded)."""

    def __init__(self, plant: Plant, start_q, rng: np.random.Generator, repetitions: int, *,
                 speed: float = 0.1, min_m: float = 0.05, max_m: float = 0.3, settle_s: float = 2.0):
        plant.set_state(np.asarray(start_q, dtype=float))
        self.settle_s = settle_s
        self.moves = []
        for _ in range(repetitions):
            d = rng.standard_normal(3)
            d /= np.linalg.norm(d)
            dist = float(rng.uniform(min_m, max_m))
            self.moves.append(Excursion(tuple(d), dist, MIN_JERK_PEAK * dist / speed))
        # sample times: end of each settle, and the home point itself before the first move
        t = STARTUP_S + settle_s
        self.sample_times = [t]  # the settled home point: the reference the endpoints are compared with
        self._starts = []
        for m in self.moves:
            self._starts.append(t)
            t += 2 * m.leg_s + settle_s
            self.sample_times.append(t)
        self.first_move_s = STARTUP_S + settle_s
        self.duration_s = t

    def twist(self, now: float) -> np.ndarray:
        for t0, m in zip(self._starts, self.moves):
            if t0 <= now < t0 + 2 * m.leg_s:
                out_leg = now < t0 + m.leg_s
                s = (now - t0) / m.leg_s - (0.0 if out_leg else 1.0)
                speed = _min_jerk_rate(s) * m.distance / m.leg_s * (1.0 if out_leg else -1.0)
                return np.concatenate([np.asarray(m.direction) * speed, np.zeros(3)])
        return np.zeros(6)

    def __call__(self, now: float, plant: Plant) -> OperatorInput:
        if now < STARTUP_S:
            return OperatorInput(axes=np.zeros(6), mode_request=ModeRequest.HOLD)
        return OperatorInput(axes=self.twist(now), mode_request=ModeRequest.POSITION, deadman=True)


class JointSweeps:
    """Identification motion for one direct-drive joint, joystick in joint space.

    Why this shape: eq. (2)'s a1 (speed factor) and a3 (load slope) differ only
    in how friction grows with speed and with motor load, and on an unloaded J6
    the motor load is mostly the friction itself. Each leg carries the joint
    across `excursion` rad with a half-sine velocity profile, so every speed up to
    the leg's peak is visited, slowly (peak acceleration pi*V/T) so that the
    observer (20 ms time constant) tracks it; legs follow each other without a
    stop, reversing through zero, because every restart from rest is a stick-slip
    breakaway whose observer transient would bias the fit. Peaks stay well under
    the speed where eq. (2) friction reaches the motor's torque limit (J6: about
    0.35 rad/s at 8 kN m), beyond which the joint cannot follow and the observer
    winds up against the saturated torque.

    The first leg is a warm-up: J6 starts at rest in stiction with the observer
    at zero, and breaks away only when the PID error has built up (a lurch the
    observer then learns from). `record_from_s` is where that leg ends; the
    identification data are the legs after it."""

    def __init__(self, plant: Plant, start_q, joint: int, peaks, *, excursion: float = 1.0,
                 dwell_s: float = 0.5):
        plant.set_state(np.asarray(start_q, dtype=float))
        self.joint = joint
        self.legs = []  # (t0, duration, signed peak speed)
        t = STARTUP_S + dwell_s
        sign = 1.0
        for v in peaks:
            duration = math.pi * excursion / (2 * v)  # integral of v*sin(pi t/T) over T = 2vT/pi
            self.legs.append((t, duration, sign * v))
            t += duration
            sign = -sign
        self.duration_s = t + dwell_s
        self.record_from_s = self.legs[0][0] + self.legs[0][1] if len(self.legs) > 1 else 0.0

    @staticmethod
    def length(peaks, excursion: float = 1.0, dwell_s: float = 0.5) -> float:
        """The motion's duration in s: start-up, a dwell, the legs, a dwell."""
        return STARTUP_S + 2 * dwell_s + sum(math.pi * excursion / (2 * v) for v in peaks)

    def rate(self, now: float) -> float:
        for t0, duration, v in self.legs:
            if t0 <= now < t0 + duration:
                return v * math.sin(math.pi * (now - t0) / duration)
        return 0.0

    def __call__(self, now: float, plant: Plant) -> OperatorInput:
        if now < STARTUP_S:
            return OperatorInput(axes=np.zeros(6), mode_request=ModeRequest.HOLD)
        axes = np.zeros(6)
        axes[self.joint] = self.rate(now)
        return OperatorInput(axes=axes, mode_request=ModeRequest.POSITION, joint_space=True, deadman=True)
