"""Learned friction feed-forward of a linear actuator's roller screw, inside its drive.

The PI force loop on the load cell rejects the screw's friction only as fast as its
integrator can move (5 Hz), and not at all while the screw sticks: a stuck screw
holds the arm, the load cell reads what the arm needs, and the loop sees only the
position PID's small error. On the light task the J3 actuator stuck for 0.5 s at a
start from rest and then slipped 2.5 mm past its reference (3.1 mm at the payload,
against 0.7 mm frictionless). A feed-forward of the friction the integrator keeps
finding removes both: its sliding part from the drive's own stroke velocity, its
breakaway part in the direction the gateway means the stroke to move (the stroke
velocity reference in SP_x), since at rest the velocity has no sign.

Model, at the nut, in the direction of motion s:

    F_ff = (c0 + c1 |F_lc|) s + cv v        s = sgn(v) sliding, sat(v_ref / v_lin) at rest

blended by exp(-|v| / v_rest) from the reference's direction at rest to the
velocity's when sliding. The parameters theta = (c0, c1, cv) follow the force
loop's integrator: while sliding steadily the integrator settles on the friction
the feed-forward does not yet cancel, so theta += gamma phi I dt (phi the
regressors, centred and normalised, see ``_learn``) drives the integrator back
toward zero. This is the drive's own version of the paper's idea for J4-J6 (learn
the friction, compensate it), with the load cell as the measurement.

Learning only while sliding (|v| > learn_speed) and while the force loop's output
is not held by a limit (the drive says which), each step bounded (residual_limit_n,
regressor_limit). The integrator also carries the reflected mass's share of an
acceleration; over a move's speed-up and slow-down that averages out, over an
impact it does not. The breakaway ratio is not learned: a stuck screw says only
that the push was too small, never by how much it was too large, so it is a
commissioning value (the breakaway test, tests/plant/test_friction.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class ScrewFrictionConfig:
    """Speeds in m/s (stroke), forces in N at the nut.

    adaptation_time_s: time constant of theta's learning against a steady residual;
    learn_speed: slowest stroke speed learned from (slower, the integrator holds stiction);
    rest_speed: speed scale of the blend from the breakaway push to the sliding friction;
    reference_speed: the reference's linear zone at rest (no relay at a hold);
    centring_time_s: memory of the running means the regressors are centred on;
    force_scale: |F_lc| normalisation of the load-dependent regressor;
    speed_scale: v normalisation of the viscous regressor;
    max_level: bound on c0 + c1 |F_lc| (a fraction of max force is plausible);
    residual_limit_n: the most of the integrator one learning step believes (see _learn);
    regressor_limit: bound on the centred regressors, in units of their scales;
    breakaway_ratio: the level at rest over the sliding level (commissioning value,
    >= 1; 1 = no stiction beyond sliding); coulomb_n, load_slope, viscous_ns_per_m:
    the starting values of (c0, c1, cv), what the drive has stored from its last run
    or its commissioning (0: learn from nothing)."""

    adaptation_time_s: float = 2.0
    learn_speed: float = 0.002
    rest_speed: float = 0.002
    reference_speed: float = 0.0005
    force_scale: float = 50_000.0
    speed_scale: float = 0.02
    max_level: float = 20_000.0
    residual_limit_n: float = 300.0
    regressor_limit: float = 3.0
    breakaway_ratio: float = 1.0
    centring_time_s: float = 10.0
    coulomb_n: float = 0.0
    load_slope: float = 0.0
    viscous_ns_per_m: float = 0.0

    def __post_init__(self):
        for name in ("adaptation_time_s", "learn_speed", "rest_speed", "reference_speed", "force_scale",
                     "speed_scale", "max_level", "centring_time_s", "residual_limit_n", "regressor_limit"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"ScrewFrictionConfig.{name} must be finite and > 0, got {value}")
        if not (math.isfinite(self.breakaway_ratio) and self.breakaway_ratio >= 1.0):
            raise ValueError(f"ScrewFrictionConfig.breakaway_ratio must be >= 1, got {self.breakaway_ratio}")
        for name in ("coulomb_n", "load_slope", "viscous_ns_per_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"ScrewFrictionConfig.{name} must be finite and >= 0, got {value}")


class ScrewFriction:
    """``step(dt, velocity, velocity_ref, load_cell_force, integral_force) -> feed-forward force [N]``."""

    def __init__(self, config: ScrewFrictionConfig):
        self.config = config
        # the configuration's numbers, read once (this runs every physics step)
        self._adaptation_time_s = config.adaptation_time_s
        self._learn_speed = config.learn_speed
        self._rest_speed = config.rest_speed
        self._reference_speed = config.reference_speed
        self._force_scale = config.force_scale
        self._speed_scale = config.speed_scale
        self._max_level = config.max_level
        self._residual_limit_n = config.residual_limit_n
        self._regressor_limit = config.regressor_limit
        self._breakaway_ratio = config.breakaway_ratio
        self._centring_time_s = config.centring_time_s
        self.c0 = config.coulomb_n  # N
        self.c1 = config.load_slope  # N per N of load-cell force
        self.cv = config.viscous_ns_per_m  # N s/m
        # where the sliding data sit (running means of |F_lc| and |v|): see _learn
        self._centred = False  # no sliding data yet
        self._load_centre = 0.0
        self._speed_centre = 0.0

    def level(self, load_cell_force: float) -> float:
        """Sliding Coulomb level at this load (N, >= 0)."""
        return min(max(self.c0 + self.c1 * abs(load_cell_force), 0.0), self._max_level)

    def _learn(self, dt: float, velocity: float, speed: float, load: float, residual: float) -> None:
        """Gradient step on the residual, in centred coordinates.

        Friction = s (m + c1 (|F| - F_c) + cv (|v| - v_c)), m = c0 + c1 F_c + cv v_c the
        level where the data sit (F_c, v_c: running means). Raw regressors s, s|F|, v
        are nearly parallel (|F| on an actuator varies by tens of % around its mean), and
        gradient steps along them split the level between c0 and c1 wrongly for hundreds
        of seconds; centred, the three directions are nearly orthogonal.

        Bounded: the residual to residual_limit_n, each centred regressor to
        regressor_limit of its scale. A friction error is tens to hundreds of N and moves
        slowly; an impact fills the integrator with kN for tens of ms at several times the
        usual speed. Unbounded, a slot-wall contact in the light insertion (integrator
        -3.4 kN in 15 ms, stroke at 0.1-0.3 m/s) took J3's cv from 3.9e3 to 7.3e4 N s/m in
        0.75 s, and that feed-forward then drove the stroke it was learning from."""
        alpha = min(dt / self._centring_time_s, 1.0)
        if not self._centred:
            self._load_centre, self._speed_centre = load, speed
            self._centred = True
        else:
            self._load_centre += alpha * (load - self._load_centre)
            self._speed_centre += alpha * (speed - self._speed_centre)
        fc, vc = self._load_centre, self._speed_centre
        s = 1.0 if velocity > 0 else -1.0
        residual = min(max(residual, -self._residual_limit_n), self._residual_limit_n)
        gain = dt / self._adaptation_time_s * residual * s
        mean_level = self.c0 + self.c1 * fc + self.cv * vc + gain
        bound = self._regressor_limit
        load_x = min(max((load - fc) / self._force_scale, -bound), bound)
        speed_x = min(max((speed - vc) / self._speed_scale, -bound), bound)
        self.c1 = max(self.c1 + gain * load_x / self._force_scale, 0.0)
        self.cv = max(self.cv + gain * speed_x / self._speed_scale, 0.0)
        self.c0 = min(max(mean_level - self.c1 * fc - self.cv * vc, 0.0), self._max_level)

    def step(self, dt: float, velocity: float, velocity_ref: float, load_cell_force: float,
             integral_force: float, learning: bool = True) -> float:
        speed = abs(velocity)
        if learning and speed > self._learn_speed:
            self._learn(dt, velocity, speed, abs(load_cell_force), integral_force)
        level = self.level(load_cell_force)
        sliding = 1.0 if velocity > 0 else (-1.0 if velocity < 0 else 0.0)
        at_rest = math.exp(-speed / self._rest_speed)
        intended = max(-1.0, min(1.0, velocity_ref / self._reference_speed))
        direction = at_rest * self._breakaway_ratio * intended + (1.0 - at_rest) * sliding
        return level * direction + self.cv * velocity
