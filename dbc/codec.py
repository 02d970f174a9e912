"""Per-message codecs generated from the DBC at load time.

cantools parses the DBC (the one definition of the protocol); this module turns
each parsed message into a pair of straight-line Python functions around one
precompiled `struct.Struct`, so the hot path costs one `unpack_from` plus the
scaling instead of cantools' generic bit walking. Nothing here is hand-copied from
the DBC: change a signal there and the codec follows at the next start.

Supported layouts: little-endian (Intel) integer signals, not multiplexed. Byte-
aligned 8/16/32/64-bit signals map to struct codes, other byte-aligned widths to
`Ns` fields, and sub-byte signals share "carrier" fields that are masked and
shifted. Anything else is refused at load with the message and signal named.

The arithmetic is cantools' own (`raw * scale + offset` to decode, `round((value -
offset) / scale)` to encode, the same range tolerance), so the bytes agree with
cantools bit for bit; the test suite checks that on random values.
"""

from __future__ import annotations

import binascii
import numbers
import struct
from collections.abc import Mapping
from dataclasses import dataclass

COUNTER_SIGNAL = "Counter"
CRC_SIGNAL = "CRC"

_STRUCT_CODES = {(8, False): "B", (8, True): "b", (16, False): "H", (16, True): "h",
                 (32, False): "I", (32, True): "i", (64, False): "Q", (64, True): "q"}
_CARRIER_CODES = {1: "B", 2: "H", 4: "I", 8: "Q"}
# odd widths as an unsigned low part plus a (signed) high part: two struct fields
# and a shift are cheaper than int.from_bytes
_SPLIT_CODES = {(24, False): "HB", (24, True): "Hb", (40, False): "IB", (40, True): "Ib",
                (48, False): "IH", (48, True): "Ih"}
_SPLIT_SHIFT = {"H": 16, "I": 32}


class EncodeError(ValueError):
    """A value cannot be encoded: names the message, the signal and what is allowed."""

    def __init__(self, message: str, signal: str | None, detail: str):
        self.message_name = message
        self.signal_name = signal
        where = f"{message}.{signal}" if signal else message
        super().__init__(f"{where}: {detail}")


class LayoutError(ValueError):
    """The DBC uses a signal layout the generated codec does not support."""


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


@dataclass(frozen=True)
class _Field:
    """One struct field: a whole signal, or a carrier shared by sub-byte signals."""

    byte: int
    size: int
    code: str
    signals: tuple[SignalSpec, ...]
    direct: bool  # the field is exactly one signal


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


def _plan_fields(name: str, length: int, signals: tuple[SignalSpec, ...]) -> list[_Field]:
    direct: list[_Field] = []
    loose: list[SignalSpec] = []
    for s in signals:
        if s.start + s.length > 8 * length:
            raise LayoutError(f"{name}.{s.name} ends at bit {s.start + s.length}, beyond the {length}-byte frame")
        if s.start % 8 == 0 and s.length % 8 == 0:
            code = _STRUCT_CODES.get((s.length, s.is_signed)) or _SPLIT_CODES.get((s.length, s.is_signed), f"{s.length // 8}s")
            direct.append(_Field(s.start // 8, s.length // 8, code, (s,), True))
        else:
            loose.append(s)
    # sub-byte signals: merge overlapping byte spans into carriers
    spans: list[list] = []
    for s in sorted(loose, key=lambda s: s.start):
        first, last = s.start // 8, (s.start + s.length - 1) // 8
        if spans and first <= spans[-1][1]:
            spans[-1][1] = max(spans[-1][1], last)
            spans[-1][2].append(s)
        else:
            spans.append([first, last, [s]])
    carriers = [
        _Field(first, last - first + 1, _CARRIER_CODES.get(last - first + 1, f"{last - first + 1}s"), tuple(sigs), False)
        for first, last, sigs in spans
    ]
    fields = sorted(direct + carriers, key=lambda f: f.byte)
    for a, b in zip(fields, fields[1:]):
        if a.byte + a.size > b.byte:
            names = [s.name for s in a.signals + b.signals]
            raise LayoutError(f"{name}: signals {names} overlap")
    return fields


def _struct_format(length: int, fields: list[_Field]) -> str:
    fmt, pos = ["<"], 0
    for f in fields:
        if f.byte > pos:
            fmt.append(f"{f.byte - pos}x")
        fmt.append(f.code)
        pos = f.byte + f.size
    if pos < length:
        fmt.append(f"{length - pos}x")
    return "".join(fmt)


def _scaled(expr: str, s: SignalSpec) -> str:
    if s.is_integer_valued:
        scale, offset = int(s.scale), int(s.offset)
        if scale == 1 and offset == 0:
            return expr
        return f"({expr} * {scale} + {offset})"
    if s.offset == 0:
        # x + 0.0 == x for every product raw * scale (never -0.0), so skip it
        return f"{expr} * {float(s.scale)!r}"
    return f"({expr} * {float(s.scale)!r} + {float(s.offset)!r})"


def _to_raw(var: str, s: SignalSpec) -> str:
    # cantools' conversion, verbatim in effect, so the bytes match it exactly
    if s.is_integer_valued:
        scale, offset = int(s.scale), int(s.offset)
        if scale == 1 and offset == 0:
            return f"round({var})"
        return f"_int_raw({var}, {scale}, {offset})"
    return f"round(({var} - {float(s.offset)!r}) / {float(s.scale)!r})"


def _int_raw(value, scale, offset):
    raw = value - offset
    quotient, remainder = divmod(raw, scale)
    return round(quotient if remainder == 0 else raw / scale)


def _sign_extend(expr: str, bits: int) -> str:
    m = 1 << (bits - 1)
    return f"((({expr}) ^ {m}) - {m})"


def _raw_bits(carrier: int, s: SignalSpec, first_byte: int) -> int:
    raw = (carrier >> (s.start - 8 * first_byte)) & ((1 << s.length) - 1)
    if s.is_signed and raw >> (s.length - 1):
        raw -= 1 << s.length
    return raw


def _generate(name: str, length: int, fields: list[_Field], tables: dict) -> tuple[str, str, str]:
    """Source of `decode(data)`, `encode(values)` and `encode_args(*values)` for one message.

    Lookup tables the decoder needs are added to `tables`.
    """
    dec = ["def decode(data):", f"    if len(data) != {length}:",
           f"        raise ValueError(f'{name} is {length} bytes, got {{len(data)}}')"]
    names = [f"f{i}" for i in range(len(fields))]
    unpacked = []
    for var, f in zip(names, fields):
        unpacked += [f"{var}lo", f"{var}hi"] if f.code in _SPLIT_CODES.values() else [var]
    dec.append(f"    {', '.join(unpacked)}{',' if len(unpacked) == 1 else ''} = _unpack(data)" if fields else "    pass")
    items = []
    for var, f in zip(names, fields):
        if f.direct:
            s = f.signals[0]
            raw = var
            if f.code in _SPLIT_CODES.values():
                raw = f"({var}hi << {_SPLIT_SHIFT[f.code[0]]} | {var}lo)"
            elif f.code.endswith("s"):
                raw = f"_from_bytes({var}, 'little', signed={s.is_signed})"
            items.append(f"{s.name!r}: {_scaled(raw, s)}")
            continue
        if f.size == 1 and len(f.signals) > 2:
            # one lookup of a precomputed 256-entry table beats many shift-and-masks
            table = f"_bits{len(tables)}"
            tables[table] = tuple(
                tuple(_raw_bits(v, s, f.byte) for s in f.signals) for v in range(256))
            bit_vars = [f"{var}_{j}" for j in range(len(f.signals))]
            dec.append(f"    {', '.join(bit_vars)} = {table}[{var}]")
            items += [f"{s.name!r}: {_scaled(b, s)}" for b, s in zip(bit_vars, f.signals)]
            continue
        if f.code.endswith("s"):
            dec.append(f"    {var} = _from_bytes({var}, 'little')")
        for s in f.signals:
            shift = s.start - 8 * f.byte
            raw = f"(({var} >> {shift}) & {(1 << s.length) - 1})" if shift else f"({var} & {(1 << s.length) - 1})"
            if s.is_signed:
                raw = _sign_extend(raw, s.length)
            items.append(f"{s.name!r}: {_scaled(raw, s)}")
    dec.append("    return {" + ", ".join(items) + "}")

    enc = ["def encode(values):", "    try:"]
    signals = [s for f in fields for s in f.signals]
    for i, s in enumerate(signals):
        enc.append(f"        v{i} = values[{s.name!r}]")
    enc += ["    except KeyError as missing:",
            f"        raise _EncodeError({name!r}, missing.args[0], {'missing; ' + name + ' needs all of ' + str([s.name for s in signals])!r}) from None",
            "    except TypeError:",  # not a mapping (a list, None, a string)
            f"        raise _EncodeError({name!r}, None, f'expected a mapping of signal values, got {{type(values).__name__}}') from None",
            f"    if len(values) != {len(signals)}:",
            f"        _unknown({name!r}, values, {tuple(s.name for s in signals)!r})",
            # a value that is not a real number (a string, None, complex, an array)
            # fails the comparison or the rounding; the handler names the signal
            "    try:"]
    body_start = len(enc)
    for i, s in enumerate(signals):
        tol = abs(s.scale) * 1e-6
        lo, hi = s.minimum - tol, s.maximum + tol
        enc.append(f"    if not ({lo!r} <= v{i} <= {hi!r}):")
        enc.append(f"        _out_of_range({name!r}, {s.name!r}, v{i}, {s.minimum!r}, {s.maximum!r}, {s.unit!r})")
        enc.append(f"    r{i} = {_to_raw(f'v{i}', s)}")
        enc.append(f"    if not ({s.raw_minimum} <= r{i} <= {s.raw_maximum}):")
        enc.append(f"        _out_of_range({name!r}, {s.name!r}, v{i}, {s.minimum!r}, {s.maximum!r}, {s.unit!r})")
    enc[body_start:] = ["    " + line for line in enc[body_start:]]
    enc += ["    except _EncodeError:", "        raise",
            "    except (TypeError, ValueError, ArithmeticError) as exc:",
            f"        _not_a_number({name!r}, values, {tuple(s.name for s in signals)!r}, exc)"]
    args, k = [], 0
    for f in fields:
        if f.direct:
            s = f.signals[0]
            if f.code in _SPLIT_CODES.values():
                shift = _SPLIT_SHIFT[f.code[0]]
                args += [f"r{k} & {(1 << shift) - 1}", f"r{k} >> {shift}"]
            elif f.code.endswith("s"):
                args.append(f"(r{k} & {(1 << s.length) - 1}).to_bytes({f.size}, 'little')")
            else:
                args.append(f"r{k}")
            k += 1
            continue
        parts = []
        for s in f.signals:
            shift = s.start - 8 * f.byte
            parts.append(f"((r{k} & {(1 << s.length) - 1}) << {shift})")
            k += 1
        carrier = " | ".join(parts)
        args.append(carrier if not f.code.endswith("s") else f"({carrier}).to_bytes({f.size}, 'little')")
    enc.append(f"    return _pack({', '.join(args)})")
    # the same checks and packing with the values as positional arguments in
    # `signals` order: no mapping to build or look up (the 1 kHz senders' path)
    known = tuple(s.name for s in signals)
    head = [f"def encode_args({', '.join(f'v{i}' for i in range(len(signals)))}):", "    try:"]
    checks = enc[body_start:body_start + 5 * len(signals)] or ["        pass"]
    tail = ["    except _EncodeError:", "        raise",
            "    except (TypeError, ValueError, ArithmeticError) as exc:",
            f"        _not_a_number({name!r}, dict(zip({known!r}, ({''.join(f'v{i}, ' for i in range(len(signals)))}))), "
            f"{known!r}, exc)",
            enc[-1]]
    positional = head + checks + tail
    return "\n".join(dec), "\n".join(enc), "\n".join(positional)


def _show(value, limit: int = 200) -> str:
    """repr for an error message: bounded, and safe for ints past Python's 4300-digit str limit."""
    try:
        text = repr(value)
    except ValueError:
        return f"<{type(value).__name__} too large to print>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _out_of_range(message, signal, value, minimum, maximum, unit):
    unit = f" {unit}" if unit else ""
    raise EncodeError(message, signal, f"{_show(value)} is outside the allowed range [{minimum}, {maximum}]{unit}")


def _not_a_number(message, values, known, exc):
    for name in known:
        v = values[name]
        if not isinstance(v, numbers.Real):
            raise EncodeError(message, name, f"expected a number, got {_show(v)} ({type(v).__name__})") from None
    raise EncodeError(message, None, f"cannot encode {_show(dict(values))}: {type(exc).__name__}: {exc}") from None


def _unknown(message, values, known):
    extra = sorted(set(values) - set(known), key=repr)  # keys need not be strings, nor comparable
    raise EncodeError(message, extra[0] if extra else None, f"unknown signal(s) {_show(extra)}; {message} has {list(known)}")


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

        fields = _plan_fields(self.name, self.length, self.signals)
        self.struct_format = _struct_format(self.length, fields)
        packer = struct.Struct(self.struct_format)
        namespace = {"_unpack": packer.unpack_from, "_pack": packer.pack, "_from_bytes": int.from_bytes,
                     "_EncodeError": EncodeError, "_out_of_range": _out_of_range, "_unknown": _unknown,
                     "_int_raw": _int_raw, "_not_a_number": _not_a_number}
        decode_src, encode_src, args_src = _generate(self.name, self.length, fields, namespace)
        exec(compile(decode_src, f"<codec {self.name}.decode>", "exec"), namespace)
        exec(compile(encode_src, f"<codec {self.name}.encode>", "exec"), namespace)
        exec(compile(args_src, f"<codec {self.name}.encode_args>", "exec"), namespace)
        self.decode = namespace["decode"]
        self.encode = namespace["encode"]
        # encode_args(*values) with the values in `encode_order`: encode() without the mapping
        self.encode_args = namespace["encode_args"]
        self.encode_order: tuple[str, ...] = tuple(s.name for f in fields for s in f.signals)
        self.decode.__doc__ = f"Decode the {self.length} data bytes of {self.name} into physical values."
        self.encode.__doc__ = f"Encode physical values of {self.name}; raises EncodeError naming the signal."

        if self.e2e:
            counter, crc = self._spec[COUNTER_SIGNAL], self._spec[CRC_SIGNAL]
            if counter.start != 8 * (self.length - 3) or counter.length != 8 or crc.start != 8 * (self.length - 2) or crc.length != 16:
                raise LayoutError(f"{self.name}: E2E needs Counter in byte {self.length - 3} and CRC in the last two bytes")
            self._crc_seed = binascii.crc_hqx(self.frame_id.to_bytes(2, "little"), 0xFFFF)

    def signal(self, name: str) -> SignalSpec:
        try:
            return self._spec[name]
        except KeyError:
            raise KeyError(f"{self.name} has no signal {name!r}; it has {list(self.signal_names)}") from None

    # -- end-to-end protection -------------------------------------------------
    def crc(self, data: bytes) -> int:
        """CRC-16/CCITT-FALSE over the data ID (frame ID, 2 bytes LE) and bytes 0..L-3."""
        return binascii.crc_hqx(data[: self.length - 2], self._crc_seed)

    def crc_ok(self, data: bytes) -> bool:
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
            raise EncodeError(self.name, COUNTER_SIGNAL, f"the alive counter must be an integer, got {_show(counter)}")
        full = dict(values)
        full[COUNTER_SIGNAL] = int(counter) & 0xFF
        full[CRC_SIGNAL] = 0
        head = self.encode(full)[: self.length - 2]
        return head + binascii.crc_hqx(head, self._crc_seed).to_bytes(2, "little")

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
        namespace = {"_args": self.encode_args, "_bytearray": bytearray, "_crc": binascii.crc_hqx}
        if self.e2e:
            n = self.length - 2
            src = (f"def encoder(counter, {', '.join(params)}):\n"
                   f"    data = _bytearray(_args({args}))\n"
                   f"    crc = _crc(data[:{n}], {self._crc_seed})\n"
                   f"    data[{n}] = crc & 255\n"
                   f"    data[{n + 1}] = crc >> 8\n"
                   f"    return data")
        else:
            src = f"def encoder({', '.join(params)}):\n    return _bytearray(_args({args}))"
        exec(compile(src, f"<codec {self.name}.encoder>", "exec"), namespace)
        return namespace["encoder"]

    def __repr__(self) -> str:
        return f"MessageCodec({self.name}, id=0x{self.frame_id:03X}, {self.length} B, buses={self.buses})"
