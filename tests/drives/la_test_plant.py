"""Test plant for the force loop: motor torque -> nut force -> actuator mass with
friction -> load cell (a stiff spring) -> load mass on a spring to ground.

    m_a xdd_a = tau 2 pi R_g / L - F_friction(xd_a) - F_lc
    F_lc      = k_s (x_a - x_l) + c_s (xd_a - xd_l)         (what the load cell reads)
    m_l xdd_l = F_lc - k_l x_l - c_l xd_l

Friction is Karnopp stick-slip (Coulomb + viscous, static level = Coulomb): the
actuator sticks while |v| is below v_stick and the other forces stay under the
Coulomb level, so the integrator really has to break it away. Integrated with
semi-implicit Euler at a substep well below the stiff link's period.
Numbers default to LA_A of the plant's MJCF (reflected mass 10 857 kg); the
load is a share of the boom's reflected inertia on a spring.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class ActuatorLoadModel:
    lead_m: float = 0.02
    gear_ratio: float = 5.0
    actuator_mass: float = 10_857.0
    coulomb: float = 4_000.0
    viscous: float = 2.0e4
    v_stick: float = 1e-5
    link_stiffness: float = 1.0e9  # screw, nut, rod and load cell in series
    link_damping: float = 6.0e5  # ~10 % of critical: drivetrain mode at ~54 Hz
    load_mass: float = 40_000.0
    load_stiffness: float = 4.0e6
    load_damping: float = 4.0e4
    substep: float = 1e-4

    def __post_init__(self):
        self.x_a = self.v_a = self.x_l = self.v_l = 0.0

    @property
    def load_cell_force(self) -> float:
        return self.link_stiffness * (self.x_a - self.x_l) + self.link_damping * (self.v_a - self.v_l)

    def advance(self, dt: float, motor_torque: float) -> None:
        n = max(1, round(dt / self.substep))
        h = dt / n
        f_nut = motor_torque * 2 * math.pi * self.gear_ratio / self.lead_m
        for _ in range(n):
            f_lc = self.load_cell_force
            drive = f_nut - f_lc - self.viscous * self.v_a
            if abs(self.v_a) < self.v_stick and abs(drive) <= self.coulomb:
                self.v_a = 0.0  # stuck: static friction balances the rest
            else:
                direction = math.copysign(1.0, self.v_a if abs(self.v_a) >= self.v_stick else drive)
                v_new = self.v_a + h * (drive - self.coulomb * direction) / self.actuator_mass
                # friction cannot reverse the motion within a step: stop at zero
                self.v_a = 0.0 if (v_new * self.v_a < 0 and abs(self.v_a) >= self.v_stick) else v_new
            acc_l = (f_lc - self.load_stiffness * self.x_l - self.load_damping * self.v_l) / self.load_mass
            self.v_l += h * acc_l
            self.x_a += h * self.v_a
            self.x_l += h * self.v_l
