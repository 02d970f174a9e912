"""Enums of the DBC's value tables. Generated from heavylift.dbc by
`python -m heavylift.dbc.generate_enums`: do not edit by hand."""

import enum


class Command(enum.IntEnum):
    """DRIVE_CMD_* Command."""

    ENABLE = 1
    DISABLE = 2
    RESET_FAULT = 3


class ControlSpace(enum.IntEnum):
    """JOYSTICK ControlSpace."""

    CARTESIAN = 0
    JOINT = 1


class DriveState(enum.IntEnum):
    """FB_* DriveState."""

    DISABLED = 0
    ENABLED = 1
    HOLD = 2
    FAULT = 3
    TIMEOUT = 4


class EStopActive(enum.IntEnum):
    """ESTOP EStopActive."""

    RELEASED = 0
    ACTIVE = 1


class FrictionMode(enum.IntEnum):
    """CTRL_STATUS FrictionMode."""

    NONE = 0
    OBSERVER = 1
    FEEDFORWARD = 2


class Mode(enum.IntEnum):
    """CTRL_STATUS Mode."""

    STARTUP = 0
    POSITION = 1
    INSERTION = 2
    HOLD = 3
    DISABLED = 4
    FAULT = 5


class ModeRequest(enum.IntEnum):
    """JOYSTICK ModeRequest."""

    NONE = 0
    POSITION = 1
    INSERTION = 2
    HOLD = 3


class NodeState(enum.IntEnum):
    """HB_* NodeState."""

    BOOTUP = 0
    STOPPED = 4
    OPERATIONAL = 5
    PRE_OPERATIONAL = 127


class SensorStatus(enum.IntEnum):
    """IMU_ACCEL, HANDLE_WRENCH, FT_WRENCH SensorStatus."""

    OK = 0
    DEGRADED = 1
    FAILED = 2


class StateRequest(enum.IntEnum):
    """SP_* StateRequest."""

    DISABLE = 0
    OPERATE = 1
    HOLD = 2
