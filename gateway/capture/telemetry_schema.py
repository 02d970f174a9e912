"""Telemetry channels: the controller's per-cycle state as JSON.

The gateway passes its own schema; when it passes none, one is inferred from the
first record (numbers, integers, booleans, strings, arrays of numbers) so that
Foxglove still lists every field.
"""

from __future__ import annotations

import json


def _json_default(value):
    tolist = getattr(value, "tolist", None)  # numpy scalars and arrays
    if tolist is not None:
        return tolist()
    raise TypeError(f"telemetry values must be JSON numbers, strings, lists or numpy arrays, "
                    f"not {type(value).__name__}")


def _type_of(value) -> dict:
    if hasattr(value, "tolist") and not isinstance(value, (int, float)):
        value = value.tolist()
    if isinstance(value, bool):
        return {"type": "boolean"}
    if isinstance(value, int):
        return {"type": "integer"}
    if isinstance(value, float):
        return {"type": "number"}
    if isinstance(value, str):
        return {"type": "string"}
    if isinstance(value, (list, tuple)):
        return {"type": "array", "items": _type_of(value[0]) if value else {}}
    if isinstance(value, dict):
        return {"type": "object", "properties": {k: _type_of(v) for k, v in value.items()}}
    return {}


def infer_schema(topic: str, values: dict) -> dict:
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "heavylift.telemetry" + topic.replace("/", "."),
        "description": f"telemetry on {topic} (schema inferred from its first record)",
        "type": "object",
        "properties": {k: _type_of(v) for k, v in values.items()},
    }


class TelemetryEncoder:
    def __init__(self):
        self._encode = json.JSONEncoder(separators=(",", ":"), default=_json_default).encode

    def encode(self, values: dict) -> bytes:
        return self._encode(values).encode()
