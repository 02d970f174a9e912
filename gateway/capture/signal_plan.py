"""Decoded DBC messages as ROS 1 records, decoded straight into the open chunk.

One `MessagePlan` per DBC message: its channel schema (`heavylift_dbc/<MESSAGE>`,
a field per signal with unit, range and value table in the comment, and a
`<Signal>_label` string after each signal with a value table: the table's name
for the value, empty when it has none) and the decoding of its data bytes.

The values are the codec's own (`MessageCodec.decode`), bit for bit: the raw
bits, sign-extended, then `raw * scale + offset` in integers for integer-valued
signals and in IEEE doubles for the others, `+ offset` left out where the codec
leaves it out (offset 0: raw * scale may be -0.0, and -0.0 + 0.0 is +0.0).
Integer-valued signals go on the wire in the narrowest ROS 1 integer type that
holds their range, the others as float64.

The frame checks are `Protocol.decode_frame`'s: length, FD or classic, the E2E CRC.
Compiled (signal_plan.pxd); the same code runs as plain Python with HEAVYLIFT_PURE=1.
"""

from __future__ import annotations

import math
from array import array

from heavylift.dbc.generated_codec import crc16
from heavylift.gateway.capture import ros1
from heavylift.gateway.capture.chunk import ChunkBuffer

SCHEMA_PREFIX = "heavylift_dbc/"
LABEL_SUFFIX = "_label"

# Protocol.DecodeStatus values of the checks (OK: decodable)
OK, WRONG_LENGTH, WRONG_FORMAT, CRC_ERROR = 0, 1, 2, 3
STATUS_NAMES = ("ok", "wrong_length", "wrong_format", "crc_error")
UNKNOWN_ID = "unknown_id"

KIND_INT, KIND_FLOAT = 0, 1
_OK, _KIND_INT = OK, KIND_INT  # typed copies for the compiled module
# ROS 1 integer types by preference: the first that holds a signal's physical range
_INT_TYPES = (("uint8", 1, 0, 0xFF), ("int8", 1, -0x80, 0x7F), ("uint16", 2, 0, 0xFFFF), ("int16", 2, -0x8000, 0x7FFF),
              ("uint32", 4, 0, 0xFFFFFFFF), ("int32", 4, -0x80000000, 0x7FFFFFFF),
              ("int64", 8, -(1 << 63), (1 << 63) - 1))


class PlanError(ValueError):
    """A signal this plan cannot decode exactly (its values do not fit an int64)."""


def _comment(spec) -> str:
    text = spec.comment or spec.name
    unit = spec.unit or ""
    parts = [f"{text} [{unit}]" if unit and unit not in ("enum", "bool") else text]
    if spec.minimum is not None and math.isfinite(spec.minimum):
        parts.append(f"min {spec.minimum:g}")
    if spec.maximum is not None and math.isfinite(spec.maximum):
        parts.append(f"max {spec.maximum:g}")
    if spec.choices:
        parts.append(", ".join(f"{k}={v}" for k, v in sorted(spec.choices.items())))
    return "; ".join(parts).replace("\n", " ")


class SignalPlan:
    """Where one signal's bits are and how its value is computed and written."""

    def __init__(self, spec):
        self.name = spec.name
        self.first = spec.start // 8
        self.shift = spec.start % 8
        last = (spec.start + spec.length - 1) // 8
        self.span = min(8, last - self.first + 1)  # bytes read into a 64-bit word
        self.extra = last - self.first + 1 > 8  # a ninth byte holds the top bits
        self.length = spec.length
        self.mask = (1 << spec.length) - 1
        self.signed = bool(spec.is_signed)
        raw_lo = -(1 << (spec.length - 1)) if spec.is_signed else 0
        raw_hi = (1 << (spec.length - 1)) - 1 if spec.is_signed else (1 << spec.length) - 1
        if raw_hi > (1 << 63) - 1:
            raise PlanError(f"{spec.name}: {spec.length}-bit unsigned raw values do not fit an int64")
        if spec.is_integer_valued:
            self.kind = KIND_INT
            self.iscale, self.ioffset = int(spec.scale), int(spec.offset)
            ends = (raw_lo * self.iscale + self.ioffset, raw_hi * self.iscale + self.ioffset)
            lo, hi = min(ends), max(ends)
            fits = [t for t in _INT_TYPES if t[2] <= lo and hi <= t[3]]
            if not fits:
                raise PlanError(f"{spec.name}: values {lo}..{hi} do not fit an int64")
            self.type, self.size = fits[0][0], fits[0][1]
            self.scale = self.offset = 0.0
        else:
            self.kind = KIND_FLOAT
            self.iscale = self.ioffset = 0
            self.type, self.size = "float64", 8
            self.scale, self.offset = float(spec.scale), float(spec.offset)
        self.add_offset = spec.offset != 0  # the codec's rule: see the module docstring
        # the value table's name (UTF-8) by value; None: no label field
        self.labels = ({k: str(v).encode() for k, v in spec.choices.items()} if spec.choices else None)
        self.fields = [ros1.Field(self.type, spec.name, _comment(spec))]
        if self.labels is not None:
            self.fields.append(ros1.Field("string", spec.name + LABEL_SUFFIX,
                                          f"value table name of {spec.name}, empty when the value has none"))


class MessagePlan:
    """The decoded channel of one DBC message: schema, checks, and records (see the module docstring)."""

    def __init__(self, codec, index: int, dbc_name: str = "heavylift.dbc"):
        self.codec = codec
        self.index = index  # the plan's slot in per-bus channel tables
        self.name = codec.name
        self.frame_id = codec.frame_id
        self.extended = bool(codec.is_extended)
        self.length = codec.length
        self.is_fd = bool(codec.is_fd)
        self.e2e = bool(codec.e2e)
        self.crc_seed = codec.crc_seed if codec.e2e else 0  # the codec's: the CRC of the data ID
        self.signals = [SignalPlan(s) for s in codec.signals]
        self.n = len(self.signals)
        self.fixed_size = sum(s.size + (4 if s.labels is not None else 0) for s in self.signals)
        self._ints = array("q", bytes(8 * max(self.n, 1)))
        self._floats = array("d", bytes(8 * max(self.n, 1)))
        self._labels = [b""] * self.n
        fields = [f for s in self.signals for f in s.fields]
        self.schema = ros1.MessageSchema(SCHEMA_PREFIX + codec.name, ros1.definition(
            fields, f"{codec.comment or codec.name} (ID 0x{codec.frame_id:03X}, {codec.length} bytes, from {dbc_name})"))

    def check(self, data: bytes, is_fd: bool) -> int:
        """OK, or why the frame does not decode (Protocol.decode_frame's checks, in its order)."""
        n = len(data)
        if n != self.length:
            return WRONG_LENGTH
        if is_fd != self.is_fd:
            return WRONG_FORMAT
        p = data
        if self.e2e and crc16(data, n - 2, self.crc_seed) != p[n - 2] | (p[n - 1] << 8):
            return CRC_ERROR
        return _OK

    def write(self, chunk: ChunkBuffer, channel_id: int, sequence: int, log_time: int, data: bytes) -> None:
        """The decoded record of `data` (which passed `check`) into `chunk`."""
        p = data
        size = self.fixed_size
        for i in range(self.n):
            s = self.signals[i]
            v = 0
            for b in range(s.first + s.span - 1, s.first - 1, -1):
                v = (v << 8) | p[b]
            v >>= s.shift
            if s.extra:
                v |= p[s.first + 8] << (64 - s.shift)
            v &= s.mask
            sv = v | ~s.mask if s.signed and (v >> (s.length - 1)) & 1 else v
            if s.kind == _KIND_INT:
                iv = sv * s.iscale + s.ioffset
                self._ints[i] = iv
                if s.labels is not None:
                    label = s.labels.get(iv, b"")
                    self._labels[i] = label
                    size += len(label)
            else:
                fv = sv * s.scale + s.offset if s.add_offset else sv * s.scale
                self._floats[i] = fv
                if s.labels is not None:
                    label = s.labels.get(fv, b"")
                    self._labels[i] = label
                    size += len(label)
        pos = chunk.begin(channel_id, sequence, log_time, size)
        for i in range(self.n):
            s = self.signals[i]
            if s.kind == _KIND_INT:
                chunk.put_int(pos, self._ints[i], s.size)
            else:
                chunk.put_f64(pos, self._floats[i])
            pos += s.size
            if s.labels is not None:
                label = self._labels[i]
                chunk.put_u32(pos, len(label))
                chunk.put_bytes(pos + 4, label)
                pos += 4 + len(label)


class Plans:
    """The plans of a protocol's messages, looked up by (ID, extended)."""

    def __init__(self, protocol, dbc_name: str = "heavylift.dbc"):
        self.plans: list = []
        self.unsupported: dict[str, str] = {}  # message name -> why it has no decoded channel
        self._standard = [None] * 0x800  # plans of standard IDs by ID
        self._extended: dict[int, MessagePlan] = {}
        for codec in getattr(protocol, "messages", ()):
            try:
                plan = MessagePlan(codec, len(self.plans), dbc_name)
            except PlanError as exc:
                self.unsupported[codec.name] = str(exc)
                continue
            self.plans.append(plan)
            if plan.extended:
                self._extended[plan.frame_id] = plan
            elif 0 <= plan.frame_id < 0x800:
                self._standard[plan.frame_id] = plan

    def find(self, frame_id: int, extended: bool):
        """The plan of a frame's ID, or None (an unknown ID)."""
        if not extended:
            return self._standard[frame_id] if frame_id < 0x800 else None
        return self._extended.get(frame_id)


__all__ = ["MessagePlan", "PlanError", "Plans", "SignalPlan", "STATUS_NAMES", "UNKNOWN_ID"]
