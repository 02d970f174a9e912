"""The controller's telemetry record of one cycle, for the capture's /controller/state channel.

A record is written compact: ROS 1 (`heavylift/ControllerState`, schema `SCHEMA`),
built on the cycle's thread by `telemetry_values` in one pass of struct packing
(a few microseconds; the capture's writer thread then copies it as it is).
Foxglove plots its fields by name (`/controller/state.q[3]`).

Read back (`CaptureReader.values`, then `state_record`), a record is the dict
`JSON_SCHEMA` describes: the supervisor's four fields always, and the rest when
the cycle computed commands (in ROS 1 every field is always there: `computed`
says whether the others hold anything).
"""

from __future__ import annotations

import functools
import struct
from typing import TYPE_CHECKING

import numpy as np

from heavylift.gateway.capture import ros1

if TYPE_CHECKING:
    from heavylift.gateway.cycle import CycleResult

TOPIC = "/controller/state"
_VECTOR = {"type": "array", "items": {"type": "number"}}
# every record has the supervisor's four fields; a cycle that computed commands has all of the rest
_ALWAYS = ("cycle", "phase", "mode", "faults")
_COMMANDS = ("q", "q_des", "joint_error", "tracking_error_m", "joint_torque", "friction_torque", "friction_source",
             "a_hat", "in_contact")
JSON_SCHEMA = {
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

# the wire layout: JSON_SCHEMA's fields in its order, `computed` before the ones it guards
_ROS1_TYPES = {"integer": "int64", "number": "float64", "string": "string", "boolean": "bool"}


def _field(name: str) -> ros1.Field:
    prop = JSON_SCHEMA["properties"][name]
    kind = prop["type"]
    ros_type = _ROS1_TYPES[prop["items"]["type"]] + "[]" if kind == "array" else _ROS1_TYPES[kind]
    return ros1.Field(ros_type, name, prop.get("description", ""))


FIELDS = (*(_field(n) for n in _ALWAYS),
          ros1.Field("bool", "computed", "the cycle computed commands; otherwise the fields below are empty, 0, false"),
          *(_field(n) for n in _COMMANDS))
SCHEMA = ros1.MessageSchema("heavylift/ControllerState", ros1.definition(
    FIELDS, "The gateway's controller state after one SYNC cycle (heavylift /controller/state)."))

_HEAD = struct.Struct("<q")
_U32 = struct.Struct("<I")
_F64 = struct.Struct("<d")
_TRUE, _FALSE = b"\x01", b"\x00"
# a cycle without commands: computed false, then each field empty (a count of 0), 0.0 or false
_NOT_COMPUTED = b"".join({"bool": _FALSE, "float64": bytes(8)}.get(f.type, bytes(4)) for f in FIELDS[len(_ALWAYS):])


@functools.lru_cache(maxsize=1024)  # phases, modes, faults and friction sources are a few names
def _string(text: str) -> bytes:
    """A ROS 1 string: its UTF-8 length, then the bytes."""
    raw = str(text).encode()
    return _U32.pack(len(raw)) + raw


def _strings_of(items) -> bytes:
    return _U32.pack(len(items)) + b"".join(_string(s) for s in items)


def _vector(values) -> bytes:
    a = np.asarray(values, dtype="<f8")
    return _U32.pack(a.size) + a.tobytes()


def telemetry_values(result: CycleResult, cycle: int) -> bytes:
    """The /controller/state record of one cycle, encoded (`SCHEMA`)."""
    sup, c = result.supervisor, result.commands
    head = b"".join((_HEAD.pack(cycle), _string(sup.phase.value), _string(sup.mode.value),
                     _strings_of(sorted(sup.faults))))
    if c is None:
        return head + _NOT_COMPUTED
    return b"".join((head, _TRUE, _vector(result.measurements.q), _vector(c.q_des), _vector(c.joint_error),
                     _F64.pack(float(c.tracking_error)), _vector(c.joint_torque), _vector(c.friction_torque),
                     _strings_of([str(s) for s in c.friction_source]), _vector(c.a_hat),
                     _TRUE if c.in_contact else _FALSE))


def state_record(values: dict) -> dict:
    """A /controller/state record read back (`CaptureReader.values`) as `JSON_SCHEMA` describes it.
    Records of captures that wrote them as JSON are that already."""
    if "computed" not in values:
        return values
    record = {k: values[k] for k in _ALWAYS}
    if values["computed"]:
        record.update((k, values[k]) for k in _COMMANDS)
    return record
