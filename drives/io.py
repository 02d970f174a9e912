"""What the host exchanges with a drive: sensor samples in, actuator commands and frames out.

Plain frozen dataclasses so the same drive class runs against the simulated plant
or real I/O: the host reads its sensors into one of these every physics step and
applies the command it gets back.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple


@dataclass(frozen=True)
class LinearActuatorSensors:
    """position/velocity: the joint encoder this drive reports in its FB frame (rad
    for LA_A = J1, LA_B = J2; m for LA_J3); load_cell_force [N, + = extending
    push]; stroke/stroke_velocity: the actuator's own length [m] and rate [m/s]
    (motor encoder through the screw), used by the force loop and the position
    hold; they default to the joint values, right for LA_J3 whose joint is its stroke."""

    position: float
    velocity: float
    load_cell_force: float
    stroke: float | None = None
    stroke_velocity: float | None = None

    def __post_init__(self):
        if self.stroke is None:
            object.__setattr__(self, "stroke", self.position)
        if self.stroke_velocity is None:
            object.__setattr__(self, "stroke_velocity", self.velocity)

    @property
    def finite(self) -> bool:
        return all(math.isfinite(v) for v in (self.position, self.velocity, self.load_cell_force,
                                              self.stroke, self.stroke_velocity))


@dataclass(frozen=True)
class DirectDriveSensors:
    """position [rad] and velocity [rad/s] of the joint (= rotor: direct drive) from
    the encoder; motor_velocity [rad/s]: the rotor speed the drive estimates from
    its back-EMF, independent of the encoder (None: not available, no cross-check)."""

    position: float
    velocity: float
    motor_velocity: float | None = None

    @property
    def finite(self) -> bool:
        return math.isfinite(self.position) and math.isfinite(self.velocity)


@dataclass(frozen=True)
class ActuatorCommand:
    """motor_torque [N m] at the motor shaft (LA: the plant makes F = tau 2 pi R_g / L;
    DD: the torque on the joint, current lag and ripple included); brake_engaged:
    the holding brake is applied (the plant locks the actuator)."""

    motor_torque: float
    brake_engaged: bool


class Frame(NamedTuple):
    """One CAN FD frame to send: (frame_id, data). Every heavylift message is a
    standard-ID CAN FD frame with bit-rate switching (DBC VFrameFormat/CANFD_BRS)."""

    frame_id: int
    data: bytes

    def to_message(self, timestamp: float = 0.0):
        import can  # only the host needs python-can; the drive logic does not

        return can.Message(timestamp=timestamp, arbitration_id=self.frame_id, data=self.data,
                           is_extended_id=False, is_fd=True, bitrate_switch=True)
