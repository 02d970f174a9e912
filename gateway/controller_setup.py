"""The one path from the gateway's configuration to its control law.

`heavylift gateway`, `heavylift sim` and every other runner of the gateway build
their controller here, so a configured limit, gain, payload or commissioned friction
reaches the control law the same way on the vessel and in simulation.
"""

from __future__ import annotations

import dataclasses

from heavylift.control.controller import Controller, ControllerConfig
from heavylift.control.friction.models import DirectDriveFrictionParams
from heavylift.dbc.machine import Machine
from heavylift.gateway.config import GatewayConfig
from heavylift.gateway.friction_file import load_friction_file


def commissioned_friction(config: GatewayConfig, machine: Machine) -> tuple | None:
    """The direct drives' eq. (2) models from the configured friction file, in the machine's
    order (None for a drive the file leaves out: that joint learns from zero); None without a
    file. A wrong file raises FrictionFileError (one line)."""
    if config.friction.file is None:
        return None
    commissioned = load_friction_file(config.friction.file, machine).direct
    prior = []
    for drive in machine.drives_of_kind("direct_drive"):
        p = commissioned.get(drive.name)
        prior.append(None if p is None else DirectDriveFrictionParams(a1=p.a1, a2=p.a2, a3=p.a3, a4=p.a4))
    return tuple(prior) if any(p is not None for p in prior) else None


def controller_config(config: GatewayConfig, machine: Machine, **overrides) -> ControllerConfig:
    """The controller's configuration from the gateway's and the machine description;
    overrides: ControllerConfig fields a caller sets beyond what the file configures."""
    c, limits = config.controller, config.limits
    built = ControllerConfig(
        machine=machine,
        payload=c.payload,
        friction_compensation=c.friction,
        model_path=c.model,
        qd_max=limits.joint_speed,
        cartesian_speed_max=limits.cartesian_speed_m_s,
        cartesian_rate_max=limits.cartesian_rate_rad_s,
        bandwidth_hz=c.bandwidth_hz,
        damping_ratio=c.damping_ratio,
        friction_prior=commissioned_friction(config, machine),
    )
    return dataclasses.replace(built, **overrides)


def build_controller(config: GatewayConfig, machine: Machine, **overrides) -> Controller:
    return Controller(controller_config(config, machine, **overrides))
