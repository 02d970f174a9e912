"""JSON schemas for decoded DBC messages, so Foxglove can plot any signal by name.

One schema per DBC message: a property per signal with its unit, comment and
DBC range; signals with value tables also get a `<Signal>_label` string property
holding the choice name (only present when the raw value has one), so a state
panel can show "FAULT" while a plot uses the number.
"""

from __future__ import annotations

import json
import math
import operator

SCHEMA_PREFIX = "heavylift.dbc."
LABEL_SUFFIX = "_label"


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


class DecodedEncoder:
    """Turns a codec's decoded values into the JSON bytes of its channel.

    A format string per message rather than json.dumps (three times cheaper on
    the writer thread): `%r` of a finite float is its shortest round-trip repr,
    which is valid JSON; the codec decodes integer raws, so NaN cannot occur.
    """

    def __init__(self, codec):
        names = tuple(s.name for s in codec.signals)
        parts = [f'"{s.name}":' + ("%d" if s.is_integer_valued else "%r") for s in codec.signals]
        self._format = "{" + ",".join(parts)
        self._get = operator.itemgetter(*names) if len(names) > 1 else (lambda v, n=names[0]: (v[n],))
        self._labels = tuple((s.name, s.name + LABEL_SUFFIX, {k: json.dumps(str(v)) for k, v in s.choices.items()})
                             for s in codec.signals if s.choices)

    def encode(self, values: dict) -> bytes:
        text = self._format % self._get(values)
        for name, label, choices in self._labels:
            quoted = choices.get(values[name])
            if quoted is not None:
                text += f',"{label}":{quoted}'
        return (text + "}").encode()
