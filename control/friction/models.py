"""Friction models of the paper, vectorised, with exact sgn.

Sign convention: the returned tau_f is the friction torque acting ON the joint
(opposes motion). A compensator adds ``-tau_f``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DirectDriveFrictionParams:
    """Equation (2) parameters: a1 [s/rad], a2 [N*m], a3 [-], a4 [1/(N*m)]."""

    a1: float
    a2: float
    a3: float
    a4: float

    def as_array(self) -> np.ndarray:
        return np.array([self.a1, self.a2, self.a3, self.a4])

    @property
    def is_friction(self) -> bool:
        """A level, load slope and speed factor all >= 0 (a4 may take either sign): a fit that
        is not is no friction at all, and is not adopted as a model."""
        return min(self.a1, self.a2, self.a3) >= 0.0

    @classmethod
    def from_array(cls, values) -> "DirectDriveFrictionParams":
        a1, a2, a3, a4 = (float(v) for v in values)
        return cls(a1, a2, a3, a4)


# Table I, joint 6, light payload task ("actual" row).
TABLE_I_ACTUAL = DirectDriveFrictionParams(a1=10.0, a2=350.0, a3=0.187, a4=-1e-6)


def direct_drive_friction_magnitude(params: DirectDriveFrictionParams, qd, tau_motor):
    """|tau_f| of eq. (2): (1 + a1|qd|)(a2 + a3|tau_m| + a4 tau_m^2)."""
    v = np.abs(qd)
    t = np.asarray(tau_motor, dtype=float)
    return (1.0 + params.a1 * v) * (params.a2 + params.a3 * np.abs(t) + params.a4 * t * t)


def direct_drive_friction(params: DirectDriveFrictionParams, qd, tau_motor):
    """Equation (2): tau_f = -(1 + a1|qd|)(a2 + a3|tau_m| + a4 tau_m^2) sgn(qd)."""
    return -direct_drive_friction_magnitude(params, qd, tau_motor) * np.sign(qd)


@dataclass(frozen=True)
class LinearActuatorFrictionParams:
    """Equation (1) parameters (joints 1-3): a1 [-/N] load slope, a2 [N] base level,
    a3 [N*s/m] viscous, b1, b2, b3 shaping s(v) = b1 + b2 (1 - exp(-b3 v)); b2 < 0
    makes the static level b1 exceed the sliding level b1 + b2 (Stribeck drop)."""

    a1: float
    a2: float
    a3: float
    b1: float = 1.0
    b2: float = 0.0
    b3: float = 1.0


def linear_actuator_friction(params: LinearActuatorFrictionParams, qd, load):
    """Equation (1): tau_f = -[(a2 + a1 F_load) s(|qd|) + a3 |qd|] sgn(qd)."""
    v = np.abs(qd)
    shaping = params.b1 + params.b2 * (1.0 - np.exp(-params.b3 * v))
    magnitude = (params.a2 + params.a1 * np.abs(load)) * shaping + params.a3 * v
    return -magnitude * np.sign(qd)
