"""Fixed names of the MJCF model and where the model files live.

One place for the strings that drive firmware, controller and plant all code
against, so a rename breaks loudly in one module instead of silently in many.
"""
from __future__ import annotations

from pathlib import Path

MODEL_DIR = Path(__file__).resolve().parent / "model"

PAYLOADS = ("heavy", "light", "none")

# Active joints, in the controller's order (j1..j6). NOTE: qpos order differs
# (flex_boom sits between j2 and j3 in the tree); always index by name.
ACTIVE_JOINTS = ("j1_yaw", "j2_pitch", "j3_extend", "j4_pitch", "j5_yaw", "j6_roll")
FLEX_PREFIX = "flex_"

# Drive channels, i.e. the six things a drive commands and friction acts in:
# two base linear actuators (tendons), the j3 linear actuator, three direct drives.
LINEAR_ACTUATORS = ("la_a", "la_b", "la_j3")
DIRECT_DRIVES = ("j4", "j5", "j6")
DRIVES = LINEAR_ACTUATORS + DIRECT_DRIVES
# MuJoCo actuator names, in DRIVES order.
ACTUATORS = ("la_a", "la_b", "la_j3", "dd_j4", "dd_j5", "dd_j6")
# Tendons of the base actuators; la_j3 acts directly on j3_extend.
TENDONS = ("la_a", "la_b")
DRIVE_JOINT = {"la_j3": "j3_extend", "j4": "j4_pitch", "j5": "j5_yaw", "j6": "j6_roll"}

SITES = ("payload_site", "ft_site", "handle_site", "imu_site",
         "la_a_base", "la_a_boom", "la_b_base", "la_b_boom")
PAYLOAD_BODY = "payload"
HANDLE_BODY = "tool"  # body carrying handle_site


def model_path(payload: str = "heavy") -> Path:
    """Path of the complete MJCF file for a payload variant."""
    if payload not in PAYLOADS:
        raise ValueError(f"payload must be one of {PAYLOADS}, got {payload!r}")
    return MODEL_DIR / f"manipulator_{payload}.xml"
