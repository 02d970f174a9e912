"""The controller's telemetry record of one cycle, for the capture's /controller/state channel."""

from __future__ import annotations

from heavylift.gateway.cycle import CycleResult

TOPIC = "/controller/state"
_VECTOR = {"type": "array", "items": {"type": "number"}}
# every record has the supervisor's four fields; a cycle that computed commands has all of the rest
_ALWAYS = ("cycle", "phase", "mode", "faults")
_COMMANDS = ("q", "q_des", "joint_error", "tracking_error_m", "joint_torque", "friction_torque", "friction_source",
             "a_hat", "in_contact")
SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "heavylift controller state",
    "type": "object",
    "required": list(_ALWAYS),
    "dependentRequired": {"q": [k for k in _COMMANDS if k != "q"]},
    "additionalProperties": False,  # a reader's validation catches a field renamed on one side only
    "properties": {
        "cycle": {"type": "integer", "description": "SYNC cycle computed"},
        "phase": {"type": "string", "description": "supervisor phase"},
        "mode": {"type": "string", "description": "control mode: hold, position, insertion"},
        "faults": {"type": "array", "items": {"type": "string"}},
        "q": {**_VECTOR, "description": "measured joints j1..j6 (rad, m for j3)"},
        "q_des": {**_VECTOR, "description": "desired joints j1..j6 (rad, m for j3)"},
        "joint_error": {**_VECTOR, "description": "q_des - q"},
        "tracking_error_m": {"type": "number", "description": "payload position error, m"},
        "joint_torque": {**_VECTOR, "description": "commanded joint torques (N*m, N for j3)"},
        "friction_torque": {**_VECTOR, "description": "friction compensation torques j1..j6"},
        "friction_source": {"type": "array", "items": {"type": "string"}, "description": "j4..j6: observer/feedforward"},
        "a_hat": {**_VECTOR, "description": "Friedland-Park friction estimates j4..j6, N*m"},
        "in_contact": {"type": "boolean"},
    },
}


def telemetry_values(result: CycleResult, cycle: int) -> dict:
    sup, c = result.supervisor, result.commands
    values = {"cycle": cycle, "phase": sup.phase.value, "mode": sup.mode.value, "faults": sorted(sup.faults)}
    if c is not None:
        values.update(
            q=result.measurements.q.tolist(), q_des=list(map(float, c.q_des)), joint_error=list(map(float, c.joint_error)),
            tracking_error_m=float(c.tracking_error), joint_torque=list(map(float, c.joint_torque)),
            friction_torque=list(map(float, c.friction_torque)), friction_source=[str(s) for s in c.friction_source],
            a_hat=list(map(float, c.a_hat)), in_contact=bool(c.in_contact))
    return values
