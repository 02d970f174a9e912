"""The source of `generated_codec.py` and its `.pxd`: straight-line encoders and decoders of every DBC message.

Per message M the generated module has

    decode_M(data) -> dict            the physical values, in the DBC's signal order
    encode_args_M(v0, ..., vn) -> bytearray   every signal's value, in the DBC's order
    encode_buf_M(values) -> bytearray the same from a mapping; encode_M(values) -> bytes
    crc_ok_M(data) -> bool            (E2E messages) the CRC over the data ID and the payload
    LAYOUTS["M"]                      the layout it was generated from (MessageCodec compares it)

and, once, the CRC-16/CCITT-FALSE by a 256-entry table (`crc16`, `seal`). The
.pxd types every raw value as a C integer and every frame as its bytes, so the
compiled module works on the bytes in C; the .py is the same code, readable.

The arithmetic is cantools': `raw * scale + offset` to decode, `round((value -
offset) / scale)` with the same range tolerance to encode. A float or int value
takes the C path, anything else (an IntEnum, a numpy scalar, a Fraction) the
generic Python path with the same result and the same errors.

Run after editing the DBC: `python -m heavylift.dbc.generate_codec` (the script, apart so that
this module needs neither the protocol nor the codec); a test fails while the files and the DBC disagree. MessageCodec generates a message that does
not match (another DBC) from this same text at load, uncompiled.
"""

from __future__ import annotations

import math
from pathlib import Path

from heavylift.dbc.codec_errors import LayoutError

MODULE = Path(__file__).with_name("generated_codec.py")
PXD = MODULE.with_suffix(".pxd")
COUNTER_SIGNAL = "Counter"
CRC_SIGNAL = "CRC"
MAX_BITS = 62  # a raw value is a C long long, with room for the sign
FAST_FLOAT_BITS = 52  # raw values a double holds exactly: round((value - offset) / scale) in C

HEADER = '''"""Encoders and decoders of every message of heavylift.dbc, straight-line, one set per message.

Generated from heavylift.dbc by `python -m heavylift.dbc.generate_codec`: do not edit by hand.
Compiled with generated_codec.pxd (setup.py); MessageCodec (codec.py) is its interface.
"""

from heavylift.dbc.codec_errors import EncodeError as _EncodeError
from heavylift.dbc.codec_errors import missing as _missing
from heavylift.dbc.codec_errors import not_a_mapping as _not_a_mapping
from heavylift.dbc.codec_errors import not_a_number as _not_a_number
from heavylift.dbc.codec_errors import out_of_range as _out_of_range
from heavylift.dbc.codec_errors import unknown as _unknown

'''

SUPPORT = '''

def crc16(data, n, crc):
    """CRC-16/CCITT-FALSE (poly 0x1021, MSB first) of data[:n], continued from crc (0xFFFF to start)."""
    if type(data) is not bytes and type(data) is not bytearray:
        data = bytes(data)
    if not 0 <= n <= len(data):
        raise ValueError(f"crc16 of {n} bytes of a {len(data)}-byte frame")
    b = data
    for i in range(n):
        crc = ((crc << 8) & 0xFFFF) ^ CRC_TABLE[((crc >> 8) ^ b[i]) & 0xFF]
    return crc


def seal(buf, n, seed):
    """The E2E CRC of buf[:n] (after the data ID, whose CRC is `seed`) into buf[n], buf[n + 1], little-endian."""
    crc = crc16(buf, n, seed)
    buf[n] = crc & 0xFF
    buf[n + 1] = crc >> 8
    return buf


def round_half_even(x):
    """round(x) of a float x with |x| < 2**52, as Python rounds: halves to even."""
    i = int(x)
    f = x - i  # exact: i is x truncated
    if f > 0.5 or (f == 0.5 and i & 1):
        i += 1
    elif f < -0.5 or (f == -0.5 and i & 1):
        i -= 1
    return i


def int_raw(value, scale, offset):
    """round((value - offset) / scale) for an integer-valued signal, exact for ints."""
    raw = value - offset
    quotient, remainder = divmod(raw, scale)
    return round(quotient if remainder == 0 else raw / scale)
'''

PXD_HEADER = '''# Types for the compiled form of generated_codec.py (Cython pure-Python mode; see setup.py).
# Generated with it by `python -m heavylift.dbc.generate_codec`: do not edit by hand.

cimport cython

cdef unsigned int CRC_TABLE[256]

@cython.locals(b="const unsigned char *", i=Py_ssize_t)
cpdef unsigned int crc16(object data, Py_ssize_t n, unsigned int crc) except? 0xFFFFFFFF
@cython.locals(crc="unsigned int")
cpdef bytearray seal(bytearray buf, Py_ssize_t n, unsigned int seed)
@cython.locals(i="long long", f=double)
cpdef long long round_half_even(double x)
'''


def crc_table() -> tuple[int, ...]:
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
        table.append(crc & 0xFFFF)
    return tuple(table)


def data_id_seed(frame_id: int) -> int:
    """The CRC of the data ID (the frame ID, 2 bytes little-endian) from 0xFFFF: where a frame's CRC starts."""
    crc = 0xFFFF
    table = crc_table()
    for byte in (frame_id & 0xFF, (frame_id >> 8) & 0xFF):
        crc = ((crc << 8) & 0xFFFF) ^ table[((crc >> 8) ^ byte) & 0xFF]
    return crc


def layout(frame_id: int, length: int, signals) -> str:
    """Everything the generated functions of a message depend on, as one string."""
    parts = [f"{frame_id}:{length}"]
    parts += [f"{s.name},{s.start},{s.length},{int(s.is_signed)},{s.scale!r},{s.offset!r},{s.minimum!r},{s.maximum!r},"
              f"{s.unit}" for s in signals]
    return ";".join(parts)


def check_layout(name: str, length: int, signals) -> None:
    taken = [None] * (8 * length)
    for s in signals:
        if s.start + s.length > 8 * length:
            raise LayoutError(f"{name}.{s.name} ends at bit {s.start + s.length}, beyond the {length}-byte frame")
        if not 1 <= s.length <= MAX_BITS:
            raise LayoutError(f"{name}.{s.name} is {s.length} bits; the generated codec takes 1..{MAX_BITS}")
        for bit in range(s.start, s.start + s.length):
            if taken[bit] is not None:
                raise LayoutError(f"{name}: signals {[taken[bit], s.name]} overlap")
            taken[bit] = s.name


def _integer_valued(s) -> bool:
    return float(s.scale).is_integer() and float(s.offset).is_integer()


def _raw_expr(s, var: str) -> list[str]:
    """Lines that leave signal s's raw value (sign-extended) in `var`, read from the bytes `b`."""
    first, last = s.start // 8, (s.start + s.length - 1) // 8
    shift, mask = s.start % 8, (1 << s.length) - 1
    if first == last:
        expr = f"(b[{first}] >> {shift})" if shift else f"b[{first}]"
        lines = [f"    {var} = {expr} & {mask}" if shift + s.length < 8 else f"    {var} = {expr}"]
    else:
        # little-endian: the most significant byte first, each step in the raw's own (C: 64-bit) type
        lines = [f"    {var} = b[{last}]"]
        expr = var
        for k in range(last - 1, first - 1, -1):
            expr = f"({expr} << 8 | b[{k}])" if k > first else f"{expr} << 8 | b[{k}]"
        lines.append(f"    {var} = {expr}")
        if shift or 8 * (last - first + 1) != s.length:
            lines.append(f"    {var} = ({var} >> {shift}) & {mask}" if shift else f"    {var} = {var} & {mask}")
    if s.is_signed:
        m = 1 << (s.length - 1)
        lines.append(f"    {var} = ({var} ^ {m}) - {m}")
    return lines


def _physical(s, var: str) -> str:
    if _integer_valued(s):
        scale, offset = int(s.scale), int(s.offset)
        if scale == 1 and offset == 0:
            return var
        return f"({var} * {scale} + {offset})"
    if s.offset == 0:
        return f"{var} * {float(s.scale)!r}"  # raw * scale is never -0.0, so + 0.0 would change nothing
    return f"({var} * {float(s.scale)!r} + {float(s.offset)!r})"


def _to_raw_object(s, var: str) -> str:
    # cantools' conversion, verbatim in effect, so the bytes match it exactly
    if _integer_valued(s):
        scale, offset = int(s.scale), int(s.offset)
        if scale == 1 and offset == 0:
            return f"round({var})"
        return f"int_raw({var}, {scale}, {offset})"
    return f"round(({var} - {float(s.offset)!r}) / {float(s.scale)!r})"


def _encode_signal(name: str, s, i: int) -> list[str]:
    """Lines that check value v{i} and leave its raw value in r{i} (a C integer), or raise EncodeError."""
    tol = abs(s.scale) * 1e-6
    lo, hi = s.minimum - tol, s.maximum + tol
    raw_lo = -(1 << (s.length - 1)) if s.is_signed else 0
    raw_hi = (1 << (s.length - 1)) - 1 if s.is_signed else (1 << s.length) - 1
    fail = f"_out_of_range({name!r}, {s.name!r}, v{i}, {s.minimum!r}, {s.maximum!r}, {s.unit!r})"
    generic = [f"if not ({lo!r} <= v{i} <= {hi!r}):", f"    {fail}",
               f"o{i} = {_to_raw_object(s, f'v{i}')}",
               f"if not ({raw_lo} <= o{i} <= {raw_hi}):", f"    {fail}",
               f"r{i} = o{i}"]
    if _integer_valued(s) and int(s.scale) == 1 and int(s.offset) == 0:
        # an int inside both ranges is its own raw value (round(int) is the int)
        ilo, ihi = max(math.ceil(lo), raw_lo), min(math.floor(hi), raw_hi)
        fast = [f"if type(v{i}) is int and {ilo} <= v{i} <= {ihi}:", f"    r{i} = v{i}"]
    elif not _integer_valued(s) and s.length <= FAST_FLOAT_BITS:
        fast = [f"if type(v{i}) is float:", f"    x{i} = v{i}",
                f"    if not ({lo!r} <= x{i} <= {hi!r}):", f"        {fail}",
                f"    r{i} = round_half_even((x{i} - {float(s.offset)!r}) / {float(s.scale)!r})",
                f"    if not ({raw_lo} <= r{i} <= {raw_hi}):", f"        {fail}"]
    else:
        return generic
    return fast + ["else:"] + ["    " + line for line in generic]


def _pack(signals, length: int) -> list[str]:
    """Lines that write every raw value r{i} into the bytearray buf."""
    contributions: list[list[str]] = [[] for _ in range(length)]
    for i, s in enumerate(signals):
        mask = (1 << s.length) - 1
        for byte in range(s.start // 8, (s.start + s.length - 1) // 8 + 1):
            at = 8 * byte - s.start  # bit of the raw value at the byte's bit 0
            part = f"(r{i} & {mask})"
            part = f"({part} >> {at})" if at > 0 else f"({part} << {-at})" if at < 0 else part
            contributions[byte].append(part)
    lines = []
    for byte, parts in enumerate(contributions):
        if parts:
            lines.append(f"    buf[{byte}] = ({' | '.join(parts)}) & 0xFF")
    return lines


def message_source(name: str, frame_id: int, length: int, signals) -> tuple[str, str]:
    """The .py and .pxd text of one message's functions."""
    check_layout(name, length, signals)
    names = tuple(s.name for s in signals)
    n = len(signals)
    args = ", ".join(f"v{i}" for i in range(n))
    e2e = COUNTER_SIGNAL in names and CRC_SIGNAL in names
    py = [f"\n\n# -- {name}: ID 0x{frame_id:03X}, {length} bytes{', E2E' if e2e else ''} " + "-" * max(0, 60 - len(name)),
          "", "", f"def decode_{name}(data):",
          f'    """The {length} data bytes of {name} as physical values."""',
          f"    if len(data) != {length}:",
          f"        raise ValueError(f'{name} is {length} bytes, got {{len(data)}}')",
          "    if type(data) is not bytes:", "        data = bytes(data)", "    b = data"]
    for i, s in enumerate(signals):
        py += _raw_expr(s, f"r{i}")
    py.append("    return {" + ", ".join(f"{s.name!r}: {_physical(s, f'r{i}')}" for i, s in enumerate(signals)) + "}")

    py += ["", "", f"def encode_args_{name}({args}{', ' if n else ''}values=None):",
           f'    """{name} from the values of {", ".join(names)}, in that order."""', "    try:"]
    for i, s in enumerate(signals):
        py += ["        " + line for line in _encode_signal(name, s, i)]
    if not n:
        py.append("        pass")
    py += ["    except _EncodeError:", "        raise",
           "    except (TypeError, ValueError, ArithmeticError) as exc:",
           f"        if values is None:",
           f"            values = dict(zip({names!r}, ({''.join(f'v{i}, ' for i in range(n))})))",
           f"        _not_a_number({name!r}, values, {names!r}, exc)",
           f"    buf = bytearray({length})"]
    py += _pack(signals, length)
    py.append("    return buf")

    py += ["", "", f"def encode_buf_{name}(values):",
           f'    """{name} from a mapping of every signal\'s value."""', "    try:"]
    py += [f"        v{i} = values[{s.name!r}]" for i, s in enumerate(signals)] or ["        len(values)"]
    py += ["    except KeyError as missing:",
           f"        raise _missing({name!r}, missing.args[0], {names!r}) from None",
           "    except TypeError:",  # not a mapping (a list, None, a string)
           f"        raise _not_a_mapping({name!r}, values) from None",
           f"    if len(values) != {n}:", f"        _unknown({name!r}, values, {names!r})",
           f"    return encode_args_{name}({args}{', ' if n else ''}values)"]
    py += ["", "", f"def encode_{name}(values):", f'    """{name} from a mapping of every signal\'s value, as bytes."""',
           f"    return bytes(encode_buf_{name}(values))"]
    if e2e:
        py += ["", "", f"def crc_ok_{name}(data):",
               f'    """The CRC in the last two bytes is that of the data ID 0x{frame_id:03X} and the payload."""',
               f"    return len(data) == {length} and crc16(data, {length - 2}, {data_id_seed(frame_id)}) == "
               f"(data[{length - 2}] | data[{length - 1}] << 8)"]

    fast_locals = [f"r{i}='long long'" for i in range(n)] + [f"x{i}=double" for i, s in enumerate(signals)
                                                              if not _integer_valued(s) and s.length <= FAST_FLOAT_BITS]
    raw_locals = "".join(f", r{i}='long long'" for i in range(n))
    pxd = [f"\n# {name}",
           f"@cython.locals(b='const unsigned char *'{raw_locals})",
           f"cpdef dict decode_{name}(object data)",
           f"@cython.locals({', '.join(fast_locals)}, buf=bytearray)" if n else "@cython.locals(buf=bytearray)",
           f"cpdef bytearray encode_args_{name}({''.join(f'object v{i}, ' for i in range(n))}object values=*)",
           f"cpdef bytearray encode_buf_{name}(object values)",
           f"cpdef bytes encode_{name}(object values)"]
    if e2e:
        pxd.append(f"cpdef bint crc_ok_{name}(object data) except -1")
    return "\n".join(py) + "\n", "\n".join(pxd) + "\n"


def render(messages) -> tuple[str, str]:
    """The module and its .pxd, from (name, frame_id, length, signal specs) of every message."""
    table = crc_table()
    rows = [", ".join(f"0x{v:04X}" for v in table[k:k + 8]) for k in range(0, 256, 8)]
    py = [HEADER, "# CRC-16/CCITT-FALSE, one entry per value of the byte entering the register\n",
          "CRC_TABLE = (\n" + "".join(f"    {row},\n" for row in rows) + ")\n", SUPPORT]
    pxd = [PXD_HEADER]
    layouts = []
    for name, frame_id, length, signals in messages:
        text, types = message_source(name, frame_id, length, signals)
        py.append(text)
        pxd.append(types)
        layouts.append(f"    {name!r}: {layout(frame_id, length, signals)!r},")
    py.append("\n\n# what each message's functions were generated from: MessageCodec compares its DBC's with it\n"
              "LAYOUTS = {\n" + "\n".join(layouts) + "\n}\n")
    return "".join(py), "".join(pxd)

