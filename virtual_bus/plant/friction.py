"""True friction models of the plant (the paper's equations and alternatives).

Pure, vectorisable functions of velocity and load; no MuJoCo here. Applying them
to the simulation is `friction_actuation.py`'s job.

Units are those of each drive channel: N and m/s along a linear actuator
(friction acts inside the actuator, before the load cell), N m and rad/s at a
direct-drive joint. All functions return the signed friction force/torque
(opposing motion).

Equation (1), linear actuators (J1-J3), with the velocity shaping function
    tau_f = -[(a2 + a1*|F_load|) * s(|v|) + a3*|v|] * sgn(v)
    s(v)  = b1 + b2*(1 - exp(-b3*v)),  b2 < 0: static level b1 above sliding b1+b2
Equation (2), direct drives (J4-J6), linear in speed, quadratic in motor load
    tau_f = -(1 + a1*|qd|) * (a2 + a3*|tau_m| + a4*tau_m^2) * sgn(qd)
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Smooth sign used when the equations are evaluated explicitly: tanh(v / V_SMOOTH).
# Far from zero (|v| > 5*V_SMOOTH) it equals sgn to 1e-4. The simulation itself
# does not use it: there the Coulomb part is a MuJoCo frictionloss constraint
# (true stiction), see friction_actuation.py.
V_SMOOTH = 1e-4

FORMS = ("paper", "none", "stribeck", "lugre")


@dataclass(frozen=True)
class Eq1Params:
    """Equation (1) parameters, linear actuator, N and m/s."""

    a1: float  # Coulomb increase per N of static load (dimensionless)
    a2: float  # Coulomb level at zero load, N
    a3: float  # viscous, N s/m
    b1: float = 1.0   # shaping at rest (static / breakaway factor)
    b2: float = -0.3  # change to sliding: sliding factor = b1 + b2
    b3: float = 200.0  # 1/(Stribeck speed), s/m

    def shaping(self, speed):
        return self.b1 + self.b2 * (1.0 - np.exp(-self.b3 * speed))

    def coulomb(self, speed, f_load):
        """Velocity-shaped Coulomb level (>= 0) at |v| = speed."""
        return (self.a2 + self.a1 * np.abs(f_load)) * self.shaping(speed)


@dataclass(frozen=True)
class Eq2Params:
    """Equation (2) parameters, direct drive, N m and rad/s."""

    a1: float  # velocity factor, s/rad
    a2: float  # zero-speed zero-load level, N m
    a3: float  # linear load dependence (dimensionless)
    a4: float  # quadratic load dependence, 1/(N m)

    def level(self, tau_m):
        """Zero-speed level (>= 0) at motor torque tau_m."""
        return self.a2 + self.a3 * np.abs(tau_m) + self.a4 * np.square(tau_m)


@dataclass(frozen=True)
class StribeckShape:
    """Beyond-the-paper J4-J6 variant: eq. (2) with a Stribeck breakaway.

    Coulomb level C(tau_m) * (1 + (static_ratio - 1) * exp(-(v/v_stribeck)^2)).
    """

    static_ratio: float = 1.5
    v_stribeck: float = 0.01  # rad/s


@dataclass(frozen=True)
class LuGreParams:
    """Beyond-the-paper J4-J6 variant: LuGre dynamic friction.

    Bristle state z: dz/dt = v - sigma0*|v|*z/g(v), g(v) = C + (Cs - C) exp(-(v/vs)^2),
    friction = -(sigma0*z + sigma1*dz/dt) - (viscous a1*C*v of eq. (2)), with C the
    eq. (2) load-dependent level. sigma0 sets the pre-sliding stiffness (N m/rad);
    sigma1 the bristle damping (N m s/rad). The force is explicit in the 1 ms step,
    so sigma1 dt / J < 2 bounds sigma1 by the smallest joint inertia J (light J6
    11.8 kg m^2: 0.85 here). sigma1 was 2e3: the pre-sliding mode sqrt(sigma0 / J)
    of the light J4 (166 kg m^2 at the start pose, ~1000 extended: 12-5 Hz) then
    had a damping ratio sigma1 / (2 sqrt(sigma0 J)) of 0.08-0.03 once the controller
    cancels the viscous sigma2 = a1 C, where the literature damps the bristles near
    critically (Canudas de Wit et al. 1995: sigma1 ~ sqrt(sigma0 m)); it rang at
    4-5 Hz on J4 and J5 at every hold (0.05 rad/s RMS). 1e4: 0.39-0.16.
    """

    sigma0: float = 1.0e6
    sigma1: float = 1.0e4
    static_ratio: float = 1.3
    v_stribeck: float = 0.01


def default_eq1() -> dict[str, Eq1Params]:
    """Plausible J1-J3 actuator friction: ~1-2 % of max force Coulomb, 2 % load slope."""
    return {
        "LA_A": Eq1Params(a1=0.02, a2=1500.0, a3=2.0e4),
        "LA_B": Eq1Params(a1=0.02, a2=1500.0, a3=2.0e4),
        "LA_J3": Eq1Params(a1=0.02, a2=600.0, a3=8.0e3),
    }


# Table I ("actual", joint 6).
TABLE_I_J6 = Eq2Params(a1=10.0, a2=350.0, a3=0.187, a4=-1e-6)


def default_eq2() -> dict[str, Eq2Params]:
    """J6 from Table I; J5 has the same 8 kN m motor; J4 (the larger end-pitch motor) scaled by 2.5:
    a2 x 2.5 and a4 / 2.5 keep the load-curve shape relative to the torque range."""
    return {
        "DD_J4": Eq2Params(a1=10.0, a2=875.0, a3=0.187, a4=-4e-7),
        "DD_J5": TABLE_I_J6,
        "DD_J6": TABLE_I_J6,
    }


@dataclass(frozen=True)
class FrictionConfig:
    """Which true friction the plant has.

    form: 'paper' (eq. 1 for J1-J3, eq. 2 for J4-J6), 'none' (frictionless),
    'stribeck' (eq. 1, and eq. 2 with a Stribeck breakaway on J4-J6),
    'lugre' (eq. 1, and LuGre on J4-J6). `drift` (friction_drift.DriftConfig)
    makes the levels change during a run; None = constant.
    """

    form: str = "paper"
    linear: dict = field(default_factory=default_eq1)
    direct: dict = field(default_factory=default_eq2)
    stribeck: StribeckShape = field(default_factory=StribeckShape)
    lugre: LuGreParams = field(default_factory=LuGreParams)
    drift: object = None

    def __post_init__(self):
        if self.form not in FORMS:
            raise ValueError(f"friction form must be one of {FORMS}, got {self.form!r}")


def eq1_friction(v, f_load, p: Eq1Params, v_smooth: float = V_SMOOTH):
    """Equation (1) with the smooth sign tanh(v/v_smooth)."""
    speed = np.abs(v)
    return -(p.coulomb(speed, f_load) + p.a3 * speed) * np.tanh(np.asarray(v) / v_smooth)


def eq2_friction(qd, tau_m, p: Eq2Params, v_smooth: float = V_SMOOTH):
    """Equation (2) with the smooth sign tanh(qd/v_smooth)."""
    return -(1.0 + p.a1 * np.abs(qd)) * p.level(tau_m) * np.tanh(np.asarray(qd) / v_smooth)


def stribeck_friction(qd, tau_m, p: Eq2Params, s: StribeckShape, v_smooth: float = V_SMOOTH):
    """Stribeck variant of equation (2), smooth sign."""
    c = p.level(tau_m)
    coul = c * (1.0 + (s.static_ratio - 1.0) * np.exp(-np.square(np.asarray(qd) / s.v_stribeck)))
    return -(coul + p.a1 * c * np.abs(qd)) * np.tanh(np.asarray(qd) / v_smooth)


class LuGreState:
    """Bristle states of the LuGre model for n channels (vectorised, preallocated)."""

    def __init__(self, n: int):
        self.z = np.zeros(n)
        self.force = np.zeros(n)  # last signed friction force (excluding viscous)
        self._a = np.zeros(n)
        self._g = np.zeros(n)
        self._zss = np.zeros(n)
        self._e = np.zeros(n)

    def reset(self):
        self.z[:] = 0.0
        self.force[:] = 0.0

    def update(self, v: np.ndarray, c_level: np.ndarray, p: LuGreParams, dt: float) -> np.ndarray:
        """Advance z over dt at constant v (exact exponential solution, so the stiff
        bristle ODE is integrated stably) and return the signed friction force."""
        g, a, zss, e = self._g, self._a, self._zss, self._e
        # g(v) = C (1 + (r-1) exp(-(v/vs)^2)), floored to avoid division by 0
        np.divide(v, p.v_stribeck, out=g)
        np.square(g, out=g)
        np.negative(g, out=g)
        np.exp(g, out=g)
        g *= (p.static_ratio - 1.0)
        g += 1.0
        g *= c_level
        np.maximum(g, 1e-9, out=g)
        np.abs(v, out=a)
        a *= p.sigma0
        a /= g                      # a = sigma0 |v| / g
        np.sign(v, out=zss)
        zss *= g
        zss /= p.sigma0             # steady state z = g sgn(v) / sigma0
        np.multiply(a, -dt, out=e)
        np.exp(e, out=e)
        z_old = self.force          # reuse as scratch: old z
        np.copyto(z_old, self.z)
        # z_new = zss + (z - zss) e ; at v == 0: zss = 0, e = 1, so z stays
        np.subtract(self.z, zss, out=self.z)
        self.z *= e
        self.z += zss
        # force = -(sigma0 z + sigma1 dz/dt)
        np.subtract(self.z, z_old, out=z_old)
        z_old *= p.sigma1 / dt
        np.multiply(self.z, p.sigma0, out=e)
        e += z_old
        np.negative(e, out=self.force)
        return self.force
