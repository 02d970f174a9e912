"""The JSON schema of a decoded DBC message: what a reader gets for one record.

A decoded channel is written in ROS 1 (`signal_plan`); read back (`CaptureReader.
values`, then `decoded_values`) a record is a dict with a number per signal and,
for signals with value tables, a `<Signal>_label` string holding the choice name
(only present when the raw value has one). This schema describes that dict: per
signal its unit, comment, DBC range and value table, so the dicts can be checked
against the DBC (the tests do) and read by name.
"""

from __future__ import annotations

import json
import math

from heavylift.gateway.capture.signal_plan import LABEL_SUFFIX

SCHEMA_PREFIX = "heavylift.dbc."


def _signal_property(signal) -> dict:
    integer = bool(getattr(signal, "is_integer_valued", False))
    text = signal.comment or signal.name
    unit = signal.unit or ""
    prop: dict = {"type": "integer" if integer else "number",
                  "description": f"{text} [{unit}]" if unit and unit not in ("enum", "bool") else text}
    if unit:
        prop["x-unit"] = unit  # not a JSON Schema keyword; validators ignore it, people read it
    if signal.minimum is not None and math.isfinite(signal.minimum):
        prop["minimum"] = signal.minimum
    if signal.maximum is not None and math.isfinite(signal.maximum):
        prop["maximum"] = signal.maximum
    if signal.choices:
        listing = ", ".join(f"{k}={v}" for k, v in sorted(signal.choices.items()))
        prop["description"] += f" ({listing})"
        prop["x-choices"] = {str(k): str(v) for k, v in sorted(signal.choices.items())}
    return prop


def message_schema(codec, dbc_name: str = "heavylift.dbc") -> dict:
    """The JSON schema of one decoded message."""
    props: dict = {}
    for s in codec.signals:
        props[s.name] = _signal_property(s)
        if s.choices:
            props[s.name + LABEL_SUFFIX] = {
                "type": "string", "enum": sorted({str(v) for v in s.choices.values()}),
                "description": f"value table name of {s.name}"}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": SCHEMA_PREFIX + codec.name,
        "description": f"{codec.comment or codec.name} (ID 0x{codec.frame_id:03X}, {codec.length} bytes, from {dbc_name})",
        "type": "object",
        "properties": props,
        "required": [s.name for s in codec.signals],
        "additionalProperties": False,
    }


def schema_bytes(schema: dict) -> bytes:
    return json.dumps(schema, indent=1).encode()


def decoded_values(values: dict) -> dict:
    """A decoded record as the schema describes it: the ROS 1 record's fields without the empty labels."""
    return {k: v for k, v in values.items() if not (k.endswith(LABEL_SUFFIX) and v == "")}
