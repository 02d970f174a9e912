"""The one path from the gateway's configuration to its control law.

`heavylift gateway`, `heavylift sim` and every other runner of the gateway build
their controller here, so a configured limit, gain or payload reaches the control
law the same way on the vessel and in simulation.
"""

from __future__ import annotations

import dataclasses

from heavylift.control.controller import Controller, ControllerConfig
from heavylift.dbc.machine import Machine
from heavylift.gateway.config import GatewayConfig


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
    )
    return dataclasses.replace(built, **overrides)


def build_controller(config: GatewayConfig, machine: Machine, **overrides) -> Controller:
    return Controller(controller_config(config, machine, **overrides))
