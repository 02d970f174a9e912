"""What the host exchanges with a drive: sensor samples in, actuator commands and frames out.

Small records so the same drive class runs against the simulated plant or real
I/O: the host reads its sensors into one of these every physics step and applies
the command it gets back. Typed classes when compiled (io.pxd): a drive reads
their fields as C doubles.
"""
from __future__ import annotations

import math
from typing import NamedTuple


class DriveSensors:
    """What every drive reads: its joint encoder, position and velocity (rad, rad/s; m, m/s
    for LA_J3). finite: every reading of the record is a number (decided once, when it is
    made). Records are read-only by contract: a host makes a new one per sample."""

    def __init__(self, position: float, velocity: float):
        self.position = float(position)
        self.velocity = float(velocity)
        self.finite = math.isfinite(self.position) and math.isfinite(self.velocity)


class LinearActuatorSensors(DriveSensors):
    """position/velocity: the joint encoder this drive reports in its FB frame (rad
    for LA_A = J1, LA_B = J2; m for LA_J3); load_cell_force [N, + = extending
    push]; stroke/stroke_velocity: the actuator's own length [m] and rate [m/s]
    (motor encoder through the screw), used by the force loop and the position
    hold; they default to the joint values, right for LA_J3 whose joint is its stroke."""

    def __init__(self, position: float, velocity: float, load_cell_force: float, stroke: float | None = None,
                 stroke_velocity: float | None = None):
        DriveSensors.__init__(self, position, velocity)
        self.load_cell_force = float(load_cell_force)
        self.stroke = self.position if stroke is None else float(stroke)
        self.stroke_velocity = self.velocity if stroke_velocity is None else float(stroke_velocity)
        self.finite = (self.finite and math.isfinite(self.load_cell_force) and math.isfinite(self.stroke)
                       and math.isfinite(self.stroke_velocity))

    def __repr__(self) -> str:
        return (f"LinearActuatorSensors(position={self.position!r}, velocity={self.velocity!r}, "
                f"load_cell_force={self.load_cell_force!r}, stroke={self.stroke!r}, "
                f"stroke_velocity={self.stroke_velocity!r})")


class DirectDriveSensors(DriveSensors):
    """position [rad] and velocity [rad/s] of the joint (= rotor: direct drive) from
    the encoder; motor_velocity [rad/s]: the rotor speed the drive estimates from
    its back-EMF, independent of the encoder (None: not available, no cross-check)."""

    def __init__(self, position: float, velocity: float, motor_velocity: float | None = None):
        DriveSensors.__init__(self, position, velocity)
        self.motor_velocity = None if motor_velocity is None else float(motor_velocity)

    def __repr__(self) -> str:
        return (f"DirectDriveSensors(position={self.position!r}, velocity={self.velocity!r}, "
                f"motor_velocity={self.motor_velocity!r})")


class ActuatorCommand:
    """motor_torque [N m] at the motor shaft (LA: the plant makes F = tau 2 pi R_g / L;
    DD: the torque on the joint, current lag and ripple included); brake_engaged:
    the holding brake is applied (the plant locks the actuator)."""

    def __init__(self, motor_torque: float, brake_engaged: bool):
        self.motor_torque = float(motor_torque)
        self.brake_engaged = bool(brake_engaged)

    def __repr__(self) -> str:
        return f"ActuatorCommand(motor_torque={self.motor_torque!r}, brake_engaged={self.brake_engaged!r})"


class Frame(NamedTuple):
    """One CAN FD frame to send: (frame_id, data). Every heavylift message is a
    standard-ID CAN FD frame with bit-rate switching (DBC VFrameFormat/CANFD_BRS)."""

    frame_id: int
    data: bytes

    def to_message(self, timestamp: float = 0.0):
        import can  # only the host needs python-can; the drive logic does not

        return can.Message(timestamp=timestamp, arbitration_id=self.frame_id, data=self.data,
                           is_extended_id=False, is_fd=True, bitrate_switch=True)
