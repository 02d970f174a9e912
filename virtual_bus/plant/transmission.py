"""Transmission numbers read from the model's <custom><numeric> entries.

The robot model holds the leads, gear ratios, inertias and limits; the plant reads
them through this module, keyed by drive channel (the machine's drive names), each
drive's numerics prefixed with its model actuator's name.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco

from .names import PlantNames


@dataclass(frozen=True)
class LinearTransmission:
    """Gear-motor + roller screw: nut force F = tau_m * 2*pi*R_g / L."""

    lead: float           # m per screw revolution
    gear_ratio: float     # motor rev per screw rev
    rotor_inertia: float  # kg m^2, motor shaft
    screw_inertia: float  # kg m^2, screw shaft
    max_force: float      # N at the nut

    @property
    def force_per_torque(self) -> float:
        """N at the nut per N m at the motor shaft."""
        return 2.0 * math.pi * self.gear_ratio / self.lead

    @property
    def reflected_mass(self) -> float:
        """Motor + screw inertia seen as a mass at the nut, kg."""
        return (self.rotor_inertia * self.gear_ratio ** 2 + self.screw_inertia) * (
            2.0 * math.pi / self.lead) ** 2

    def force_from_torque(self, tau_motor: float) -> float:
        return tau_motor * self.force_per_torque

    def torque_from_force(self, force: float) -> float:
        return force / self.force_per_torque

    @property
    def max_motor_torque(self) -> float:
        return self.max_force / self.force_per_torque


@dataclass(frozen=True)
class DirectDrive:
    max_torque: float     # N m
    rotor_inertia: float  # kg m^2 (the joint armature)


def _num(model: mujoco.MjModel, name: str) -> float:
    return float(model.numeric(name).data[0])


def linear_transmissions(model: mujoco.MjModel, names: PlantNames) -> dict[str, LinearTransmission]:
    """{drive: transmission} of the linear actuators, from the model's custom numerics."""
    out = {}
    for drive in names.linear:
        n = names.actuator(drive)
        out[drive] = LinearTransmission(lead=_num(model, f"{n}_lead"), gear_ratio=_num(model, f"{n}_gear_ratio"),
                                        rotor_inertia=_num(model, f"{n}_rotor_inertia"),
                                        screw_inertia=_num(model, f"{n}_screw_inertia"),
                                        max_force=_num(model, f"{n}_max_force"))
    return out


def direct_drives(model: mujoco.MjModel, names: PlantNames) -> dict[str, DirectDrive]:
    """{drive: motor} of the direct drives, from the model's custom numerics."""
    return {drive: DirectDrive(max_torque=_num(model, f"{names.actuator(drive)}_max_torque"),
                               rotor_inertia=_num(model, f"{names.actuator(drive)}_rotor_inertia"))
            for drive in names.direct}


def nominal_q(model: mujoco.MjModel) -> tuple[float, ...]:
    """Nominal active-joint pose (j1..j6) the model was tuned and cambered at."""
    return tuple(float(v) for v in model.numeric("nominal_q").data)
