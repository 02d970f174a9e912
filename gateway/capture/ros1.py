"""ROS 1 message definitions and wire format: the compact encoding of capture channels.

A capture's raw frames, decoded DBC messages and controller state are MCAP
messages in ROS 1 serialisation (message encoding `ros1`) described by a ROS 1
message definition (schema encoding `ros1msg`, the `.msg` text). Foxglove, the
`mcap` CLI and mcap-ros1-support decode them from that text alone; numeric
fields plot by name. The wire format is the simplest of the encodings Foxglove
opens: fields in order, little-endian, packed with no alignment; a `string` or a
variable-length array is a uint32 count then its elements; `T[N]` is N elements.

This module builds the definitions (`Field`, `MessageSchema`) and decodes any
message from its definition (`Layout`), which is how the readers turn records
back into dicts. The writers encode with fixed layouts of their own
(raw_frame, signal_plan, gateway.telemetry).
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass

SCHEMA_ENCODING = "ros1msg"
MESSAGE_ENCODING = "ros1"

# primitive type -> struct code (little-endian)
PRIMITIVES = {"bool": "?", "int8": "b", "uint8": "B", "int16": "h", "uint16": "H", "int32": "i", "uint32": "I",
              "int64": "q", "uint64": "Q", "float32": "f", "float64": "d"}
_U32 = struct.Struct("<I")
_FIELD_LINE = re.compile(r"([a-z0-9]+)(\[(\d*)\])?\s+([A-Za-z][A-Za-z0-9_]*)\s*(?:#.*)?")


@dataclass(frozen=True)
class Field:
    type: str  # a primitive, "string", either with "[]" or "[N]" for arrays
    name: str
    comment: str = ""

    def line(self) -> str:
        return f"{self.type} {self.name}" + (f"  # {self.comment}" if self.comment else "")


@dataclass(frozen=True)
class MessageSchema:
    """A channel schema: `name` as ROS spells types (`package/Type`) and the definition text."""

    name: str
    text: str
    encoding: str = SCHEMA_ENCODING

    @property
    def data(self) -> bytes:
        return self.text.encode()


def definition(fields, comment: str = "") -> str:
    """The `.msg` text of `fields` (Field), with a leading comment block."""
    head = [f"# {line}" if line else "#" for line in comment.splitlines()]
    return "\n".join(head + [f.line() for f in fields]) + "\n"


class Layout:
    """Decodes messages of one ROS 1 definition of primitive, string and array fields into dicts
    (uint8[] as bytes). Raises ValueError for a payload that does not match the definition exactly."""

    def __init__(self, text: str):
        self.fields: list[tuple[str, str, int | None]] = []  # (element type, name, None | -1 (variable) | N)
        for raw in text.splitlines():
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            if "=" in line.split("#", 1)[0]:
                continue  # a constant: not on the wire
            m = _FIELD_LINE.fullmatch(line)
            if m is None or (m.group(1) not in PRIMITIVES and m.group(1) != "string"):
                raise ValueError(f"unsupported ROS 1 definition line {line!r}")
            kind, array, n, name = m.group(1), m.group(2), m.group(3), m.group(4)
            self.fields.append((kind, name, None if array is None else (int(n) if n else -1)))

    def decode(self, payload: bytes) -> dict:
        view = memoryview(payload)
        out = {}
        pos = 0
        try:
            for kind, name, count in self.fields:
                n = 1 if count is None else count
                if count == -1:
                    (n,) = _U32.unpack_from(view, pos)
                    pos += 4
                if kind == "string":
                    items = []
                    for _ in range(n):
                        (length,) = _U32.unpack_from(view, pos)
                        if pos + 4 + length > len(view):
                            raise ValueError("a string runs past the end")
                        items.append(bytes(view[pos + 4:pos + 4 + length]).decode())
                        pos += 4 + length
                    out[name] = items[0] if count is None else items
                elif kind == "uint8" and count is not None:
                    if pos + n > len(view):
                        raise ValueError("a byte array runs past the end")
                    out[name] = bytes(view[pos:pos + n])
                    pos += n
                else:
                    code = PRIMITIVES[kind]
                    items = struct.unpack_from(f"<{n}{code}", view, pos)
                    pos += struct.calcsize(f"<{n}{code}")
                    out[name] = items[0] if count is None else list(items)
        except struct.error as exc:
            raise ValueError(f"payload too short for its definition: {exc}") from None
        if pos != len(view):
            raise ValueError(f"payload has {len(view) - pos} bytes beyond its definition")
        return out
