"""Per-message codecs: the generated straight-line functions behind one interface.

cantools parses the DBC (the one definition of the protocol); codegen.py
turns each message into straight-line decode and encode functions, checked in as
generated_codec.py and compiled. A `MessageCodec` is one message's functions plus
its schedule attributes. Nothing here is hand-copied from the DBC: a message whose
layout differs from the generated module's (another DBC, an edited one not yet
regenerated) is generated from the same text at load, uncompiled.

Supported layouts: little-endian (Intel) integer signals up to 62 bits, not
multiplexed. Anything else is refused at load with the message and signal named.

The arithmetic is cantools' own (`raw * scale + offset` to decode, `round((value -
offset) / scale)` to encode, the same range tolerance), so the bytes agree with
cantools bit for bit; the test suite checks that on random values.
"""

from __future__ import annotations

import numbers
from collections.abc import Mapping
from dataclasses import dataclass

from heavylift.dbc import codegen, generated_codec
from heavylift.dbc.codec_errors import EncodeError, LayoutError, show

__all__ = ["COUNTER_SIGNAL", "CRC_SIGNAL", "EncodeError", "LayoutError", "MessageCodec", "SignalSpec", "signal_spec"]

COUNTER_SIGNAL = "Counter"
CRC_SIGNAL = "CRC"


@dataclass(frozen=True)
class SignalSpec:
    name: str
    start: int
    length: int
    is_signed: bool
    scale: float
    offset: float
    minimum: float
    maximum: float
    unit: str
    choices: dict[int, str] | None
    comment: str | None

    @property
    def is_integer_valued(self) -> bool:
        """True when decoded values are Python ints (unit scale, integer offset)."""
        return float(self.scale).is_integer() and float(self.offset).is_integer()

    @property
    def raw_minimum(self) -> int:
        return -(1 << (self.length - 1)) if self.is_signed else 0

    @property
    def raw_maximum(self) -> int:
        return (1 << (self.length - 1)) - 1 if self.is_signed else (1 << self.length) - 1


def signal_spec(signal) -> SignalSpec:
    """A SignalSpec from a cantools Signal."""
    choices = {int(k): str(v) for k, v in signal.choices.items()} if signal.choices else None
    minimum = signal.minimum
    maximum = signal.maximum
    lo = -(1 << (signal.length - 1)) if signal.is_signed else 0
    hi = (1 << (signal.length - 1)) - 1 if signal.is_signed else (1 << signal.length) - 1
    if minimum is None:
        minimum = lo * signal.scale + signal.offset
    if maximum is None:
        maximum = hi * signal.scale + signal.offset
    return SignalSpec(
        name=signal.name,
        start=signal.start,
        length=signal.length,
        is_signed=signal.is_signed,
        scale=signal.scale,
        offset=signal.offset,
        minimum=minimum,
        maximum=maximum,
        unit=signal.unit or "",
        choices=choices,
        comment=signal.comment,
    )


def _functions(name: str, frame_id: int, length: int, signals: tuple[SignalSpec, ...]) -> dict:
    """The message's generated functions: the compiled module's when its layout is this one, else generated now."""
    if generated_codec.LAYOUTS.get(name) == codegen.layout(frame_id, length, signals):
        return vars(generated_codec)
    source, _ = codegen.message_source(name, frame_id, length, signals)
    namespace = dict(vars(generated_codec))  # crc16, seal, the error helpers
    exec(compile(source, f"<codec {name}>", "exec"), namespace)
    return namespace


class MessageCodec:
    """Encoder and decoder of one DBC message, plus its schedule attributes."""

    def __init__(self, message, *, buses: tuple[str, ...], send_type: str, cycle_ms: int | None, brs: bool):
        self.name: str = message.name
        self.frame_id: int = message.frame_id
        self.is_extended: bool = message.is_extended_frame
        self.length: int = message.length
        self.is_fd: bool = bool(message.is_fd)
        self.brs = brs
        self.buses = buses
        self.send_type = send_type
        self.cycle_ms = cycle_ms
        self.senders: tuple[str, ...] = tuple(message.senders)
        self.comment: str | None = message.comment
        if message.is_multiplexed():
            raise LayoutError(f"{self.name} is multiplexed; the generated codec does not support that")
        for s in message.signals:
            if s.byte_order != "little_endian" or s.is_float:
                kind = "float" if s.is_float else "big-endian"
                raise LayoutError(f"{self.name}.{s.name} is a {kind} signal; the codec expects little-endian integers")
        self.signals: tuple[SignalSpec, ...] = tuple(signal_spec(s) for s in message.signals)
        self.signal_names: tuple[str, ...] = tuple(s.name for s in self.signals)
        self.receivers: tuple[str, ...] = tuple(sorted({r for s in message.signals for r in s.receivers}))
        names = set(self.signal_names)
        self.e2e = COUNTER_SIGNAL in names and CRC_SIGNAL in names
        self._spec = {s.name: s for s in self.signals}
        if self.e2e:
            counter, crc = self._spec[COUNTER_SIGNAL], self._spec[CRC_SIGNAL]
            if counter.start != 8 * (self.length - 3) or counter.length != 8 or crc.start != 8 * (self.length - 2) or crc.length != 16:
                raise LayoutError(f"{self.name}: E2E needs Counter in byte {self.length - 3} and CRC in the last two bytes")
        self.layout = codegen.layout(self.frame_id, self.length, self.signals)
        self.crc_seed = codegen.data_id_seed(self.frame_id)  # the CRC of the data ID: where a frame's starts
        functions = _functions(self.name, self.frame_id, self.length, self.signals)
        self.decode = functions[f"decode_{self.name}"]
        self.encode = functions[f"encode_{self.name}"]
        self._encode_buf = functions[f"encode_buf_{self.name}"]
        # encode_args(*values) with the values in `encode_order` (the DBC's): encode() without the
        # mapping, into a fresh bytearray
        self.encode_args = functions[f"encode_args_{self.name}"]
        self.encode_order: tuple[str, ...] = self.signal_names
        if self.e2e:
            self.crc_ok = functions[f"crc_ok_{self.name}"]
        self._crc16 = generated_codec.crc16
        self._seal = generated_codec.seal

    def signal(self, name: str) -> SignalSpec:
        try:
            return self._spec[name]
        except KeyError:
            raise KeyError(f"{self.name} has no signal {name!r}; it has {list(self.signal_names)}") from None

    # -- end-to-end protection -------------------------------------------------
    def crc(self, data: bytes) -> int:
        """CRC-16/CCITT-FALSE over the data ID (frame ID, 2 bytes LE) and bytes 0..L-3."""
        return self._crc16(data, min(len(data), self.length - 2), self.crc_seed)

    def crc_ok(self, data: bytes) -> bool:
        # an E2E message's instance has its generated crc_ok_<name> in place of this
        return len(data) == self.length and self.crc(data) == int.from_bytes(data[-2:], "little")

    def counter_of(self, data: bytes) -> int:
        return data[self.length - 3]

    def encode_e2e(self, values: Mapping[str, float], counter: int) -> bytes:
        """Encode with the given alive counter and a freshly computed CRC.

        `values` holds every signal except Counter and CRC.
        """
        if not self.e2e:
            raise EncodeError(self.name, None, "has no Counter/CRC signals; use encode()")
        # exact-type checks first: the abc isinstance checks cost more than the encoding
        if type(values) is not dict and not isinstance(values, Mapping):
            raise EncodeError(self.name, None, f"expected a mapping of signal values, got {type(values).__name__}")
        if type(counter) is not int and (isinstance(counter, bool) or not isinstance(counter, numbers.Integral)):
            raise EncodeError(self.name, COUNTER_SIGNAL, f"the alive counter must be an integer, got {show(counter)}")
        full = dict(values)
        full[COUNTER_SIGNAL] = int(counter) & 0xFF
        full[CRC_SIGNAL] = 0
        return bytes(self._seal(self._encode_buf(full), self.length - 2, self.crc_seed))

    def encoder(self, names: tuple[str, ...]):
        """A straight-line encoder for callers that always send the same signals.

        Returns f(*values) -> bytearray with the values of `names` in that order
        (every signal; for an E2E message every signal but Counter and CRC, and
        then f(counter, *values), the CRC computed). Same checks, errors and bytes
        as encode() / encode_e2e(), without building or reading a mapping.
        """
        names = tuple(names)
        given = set(names)
        auto = {COUNTER_SIGNAL, CRC_SIGNAL} if self.e2e else set()
        if len(given) != len(names) or given & auto or given | auto != set(self.encode_order):
            raise ValueError(f"{self.name}: encoder needs each of {sorted(set(self.encode_order) - auto)} once, "
                             f"got {list(names)}")
        params = [f"a{i}" for i in range(len(names))]
        args = ", ".join("counter & 255" if n == COUNTER_SIGNAL else "0" if n == CRC_SIGNAL else params[names.index(n)]
                         for n in self.encode_order)
        namespace = {"_args": self.encode_args, "_seal": self._seal}
        if self.e2e:
            src = (f"def encoder(counter, {', '.join(params)}):\n"
                   f"    return _seal(_args({args}), {self.length - 2}, {self.crc_seed})")
        else:
            src = f"def encoder({', '.join(params)}):\n    return _args({args})"
        exec(compile(src, f"<codec {self.name}.encoder>", "exec"), namespace)
        return namespace["encoder"]

    def __repr__(self) -> str:
        return f"MessageCodec({self.name}, id=0x{self.frame_id:03X}, {self.length} B, buses={self.buses})"
