"""Encoders and decoders of every message of heavylift.dbc, straight-line, one set per message.

Generated from heavylift.dbc by `python -m heavylift.dbc.generate_codec`: do not edit by hand.
Compiled with generated_codec.pxd (setup.py); MessageCodec (codec.py) is its interface.
"""

from heavylift.dbc.codec_errors import EncodeError as _EncodeError
from heavylift.dbc.codec_errors import missing as _missing
from heavylift.dbc.codec_errors import not_a_mapping as _not_a_mapping
from heavylift.dbc.codec_errors import not_a_number as _not_a_number
from heavylift.dbc.codec_errors import out_of_range as _out_of_range
from heavylift.dbc.codec_errors import unknown as _unknown

# CRC-16/CCITT-FALSE, one entry per value of the byte entering the register
CRC_TABLE = (
    0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7,
    0x8108, 0x9129, 0xA14A, 0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
    0x1231, 0x0210, 0x3273, 0x2252, 0x52B5, 0x4294, 0x72F7, 0x62D6,
    0x9339, 0x8318, 0xB37B, 0xA35A, 0xD3BD, 0xC39C, 0xF3FF, 0xE3DE,
    0x2462, 0x3443, 0x0420, 0x1401, 0x64E6, 0x74C7, 0x44A4, 0x5485,
    0xA56A, 0xB54B, 0x8528, 0x9509, 0xE5EE, 0xF5CF, 0xC5AC, 0xD58D,
    0x3653, 0x2672, 0x1611, 0x0630, 0x76D7, 0x66F6, 0x5695, 0x46B4,
    0xB75B, 0xA77A, 0x9719, 0x8738, 0xF7DF, 0xE7FE, 0xD79D, 0xC7BC,
    0x48C4, 0x58E5, 0x6886, 0x78A7, 0x0840, 0x1861, 0x2802, 0x3823,
    0xC9CC, 0xD9ED, 0xE98E, 0xF9AF, 0x8948, 0x9969, 0xA90A, 0xB92B,
    0x5AF5, 0x4AD4, 0x7AB7, 0x6A96, 0x1A71, 0x0A50, 0x3A33, 0x2A12,
    0xDBFD, 0xCBDC, 0xFBBF, 0xEB9E, 0x9B79, 0x8B58, 0xBB3B, 0xAB1A,
    0x6CA6, 0x7C87, 0x4CE4, 0x5CC5, 0x2C22, 0x3C03, 0x0C60, 0x1C41,
    0xEDAE, 0xFD8F, 0xCDEC, 0xDDCD, 0xAD2A, 0xBD0B, 0x8D68, 0x9D49,
    0x7E97, 0x6EB6, 0x5ED5, 0x4EF4, 0x3E13, 0x2E32, 0x1E51, 0x0E70,
    0xFF9F, 0xEFBE, 0xDFDD, 0xCFFC, 0xBF1B, 0xAF3A, 0x9F59, 0x8F78,
    0x9188, 0x81A9, 0xB1CA, 0xA1EB, 0xD10C, 0xC12D, 0xF14E, 0xE16F,
    0x1080, 0x00A1, 0x30C2, 0x20E3, 0x5004, 0x4025, 0x7046, 0x6067,
    0x83B9, 0x9398, 0xA3FB, 0xB3DA, 0xC33D, 0xD31C, 0xE37F, 0xF35E,
    0x02B1, 0x1290, 0x22F3, 0x32D2, 0x4235, 0x5214, 0x6277, 0x7256,
    0xB5EA, 0xA5CB, 0x95A8, 0x8589, 0xF56E, 0xE54F, 0xD52C, 0xC50D,
    0x34E2, 0x24C3, 0x14A0, 0x0481, 0x7466, 0x6447, 0x5424, 0x4405,
    0xA7DB, 0xB7FA, 0x8799, 0x97B8, 0xE75F, 0xF77E, 0xC71D, 0xD73C,
    0x26D3, 0x36F2, 0x0691, 0x16B0, 0x6657, 0x7676, 0x4615, 0x5634,
    0xD94C, 0xC96D, 0xF90E, 0xE92F, 0x99C8, 0x89E9, 0xB98A, 0xA9AB,
    0x5844, 0x4865, 0x7806, 0x6827, 0x18C0, 0x08E1, 0x3882, 0x28A3,
    0xCB7D, 0xDB5C, 0xEB3F, 0xFB1E, 0x8BF9, 0x9BD8, 0xABBB, 0xBB9A,
    0x4A75, 0x5A54, 0x6A37, 0x7A16, 0x0AF1, 0x1AD0, 0x2AB3, 0x3A92,
    0xFD2E, 0xED0F, 0xDD6C, 0xCD4D, 0xBDAA, 0xAD8B, 0x9DE8, 0x8DC9,
    0x7C26, 0x6C07, 0x5C64, 0x4C45, 0x3CA2, 0x2C83, 0x1CE0, 0x0CC1,
    0xEF1F, 0xFF3E, 0xCF5D, 0xDF7C, 0xAF9B, 0xBFBA, 0x8FD9, 0x9FF8,
    0x6E17, 0x7E36, 0x4E55, 0x5E74, 0x2E93, 0x3EB2, 0x0ED1, 0x1EF0,
)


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


# -- ESTOP: ID 0x000, 5 bytes, E2E -------------------------------------------------------


def decode_ESTOP(data):
    """The 5 data bytes of ESTOP as physical values."""
    if len(data) != 5:
        raise ValueError(f'ESTOP is 5 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0] & 1
    r1 = b[1]
    r2 = b[2]
    r3 = b[4]
    r3 = r3 << 8 | b[3]
    return {'EStopActive': r0, 'EStopSource': r1, 'Counter': r2, 'CRC': r3}


def encode_args_ESTOP(v0, v1, v2, v3, values=None):
    """ESTOP from the values of EStopActive, EStopSource, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 1:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 1.000001):
                _out_of_range('ESTOP', 'EStopActive', v0, 0, 1, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 1):
                _out_of_range('ESTOP', 'EStopActive', v0, 0, 1, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('ESTOP', 'EStopSource', v1, 0, 255, 'node')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('ESTOP', 'EStopSource', v1, 0, 255, 'node')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 255:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 255.000001):
                _out_of_range('ESTOP', 'Counter', v2, 0, 255, 'count')
            o2 = round(v2)
            if not (0 <= o2 <= 255):
                _out_of_range('ESTOP', 'Counter', v2, 0, 255, 'count')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 65535:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 65535.000001):
                _out_of_range('ESTOP', 'CRC', v3, 0, 65535, 'crc16')
            o3 = round(v3)
            if not (0 <= o3 <= 65535):
                _out_of_range('ESTOP', 'CRC', v3, 0, 65535, 'crc16')
            r3 = o3
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('EStopActive', 'EStopSource', 'Counter', 'CRC'), (v0, v1, v2, v3, )))
        _not_a_number('ESTOP', values, ('EStopActive', 'EStopSource', 'Counter', 'CRC'), exc)
    buf = bytearray(5)
    buf[0] = ((r0 & 1)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 255)) & 0xFF
    buf[3] = ((r3 & 65535)) & 0xFF
    buf[4] = (((r3 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_ESTOP(values):
    """ESTOP from a mapping of every signal's value."""
    try:
        v0 = values['EStopActive']
        v1 = values['EStopSource']
        v2 = values['Counter']
        v3 = values['CRC']
    except KeyError as missing:
        raise _missing('ESTOP', missing.args[0], ('EStopActive', 'EStopSource', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('ESTOP', values) from None
    if len(values) != 4:
        _unknown('ESTOP', values, ('EStopActive', 'EStopSource', 'Counter', 'CRC'))
    return encode_args_ESTOP(v0, v1, v2, v3, values)


def encode_ESTOP(values):
    """ESTOP from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_ESTOP(values))


def crc_ok_ESTOP(data):
    """The CRC in the last two bytes is that of the data ID 0x000 and the payload."""
    return len(data) == 5 and crc16(data, 3, 7439) == (data[3] | data[4] << 8)


# -- SYNC: ID 0x080, 4 bytes --------------------------------------------------------


def decode_SYNC(data):
    """The 4 data bytes of SYNC as physical values."""
    if len(data) != 4:
        raise ValueError(f'SYNC is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    return {'SyncCycle': r0}


def encode_args_SYNC(v0, values=None):
    """SYNC from the values of SyncCycle, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 4294967295:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 4294967295.000001):
                _out_of_range('SYNC', 'SyncCycle', v0, 0, 4294967295, 'cycle')
            o0 = round(v0)
            if not (0 <= o0 <= 4294967295):
                _out_of_range('SYNC', 'SyncCycle', v0, 0, 4294967295, 'cycle')
            r0 = o0
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('SyncCycle',), (v0, )))
        _not_a_number('SYNC', values, ('SyncCycle',), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    return buf


def encode_buf_SYNC(values):
    """SYNC from a mapping of every signal's value."""
    try:
        v0 = values['SyncCycle']
    except KeyError as missing:
        raise _missing('SYNC', missing.args[0], ('SyncCycle',)) from None
    except TypeError:
        raise _not_a_mapping('SYNC', values) from None
    if len(values) != 1:
        _unknown('SYNC', values, ('SyncCycle',))
    return encode_args_SYNC(v0, values)


def encode_SYNC(values):
    """SYNC from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SYNC(values))


# -- SP_LA_A: ID 0x111, 12 bytes, E2E -----------------------------------------------------


def decode_SP_LA_A(data):
    """The 12 data bytes of SP_LA_A as physical values."""
    if len(data) != 12:
        raise ValueError(f'SP_LA_A is 12 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[4]
    r2 = b[7]
    r2 = (r2 << 8 | b[6]) << 8 | b[5]
    r2 = (r2 ^ 8388608) - 8388608
    r3 = b[9]
    r4 = b[11]
    r4 = r4 << 8 | b[10]
    return {'ForceSetpoint': r0 * 0.01, 'StateRequest': r1, 'StrokeVelocityRef': r2 * 1e-06, 'Counter': r3, 'CRC': r4}


def encode_args_SP_LA_A(v0, v1, v2, v3, v4, values=None):
    """SP_LA_A from the values of ForceSetpoint, StateRequest, StrokeVelocityRef, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-400000.00000001 <= x0 <= 400000.00000001):
                _out_of_range('SP_LA_A', 'ForceSetpoint', v0, -400000, 400000, 'N')
            r0 = round_half_even((x0 - 0.0) / 0.01)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('SP_LA_A', 'ForceSetpoint', v0, -400000, 400000, 'N')
        else:
            if not (-400000.00000001 <= v0 <= 400000.00000001):
                _out_of_range('SP_LA_A', 'ForceSetpoint', v0, -400000, 400000, 'N')
            o0 = round((v0 - 0.0) / 0.01)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('SP_LA_A', 'ForceSetpoint', v0, -400000, 400000, 'N')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 2:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 2.000001):
                _out_of_range('SP_LA_A', 'StateRequest', v1, 0, 2, 'enum')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('SP_LA_A', 'StateRequest', v1, 0, 2, 'enum')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-8.388608000001 <= x2 <= 8.388607000001):
                _out_of_range('SP_LA_A', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            r2 = round_half_even((x2 - 0.0) / 1e-06)
            if not (-8388608 <= r2 <= 8388607):
                _out_of_range('SP_LA_A', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
        else:
            if not (-8.388608000001 <= v2 <= 8.388607000001):
                _out_of_range('SP_LA_A', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            o2 = round((v2 - 0.0) / 1e-06)
            if not (-8388608 <= o2 <= 8388607):
                _out_of_range('SP_LA_A', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 255:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 255.000001):
                _out_of_range('SP_LA_A', 'Counter', v3, 0, 255, 'count')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('SP_LA_A', 'Counter', v3, 0, 255, 'count')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 65535:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 65535.000001):
                _out_of_range('SP_LA_A', 'CRC', v4, 0, 65535, 'crc16')
            o4 = round(v4)
            if not (0 <= o4 <= 65535):
                _out_of_range('SP_LA_A', 'CRC', v4, 0, 65535, 'crc16')
            r4 = o4
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, )))
        _not_a_number('SP_LA_A', values, ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'), exc)
    buf = bytearray(12)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 255)) & 0xFF
    buf[5] = ((r2 & 16777215)) & 0xFF
    buf[6] = (((r2 & 16777215) >> 8)) & 0xFF
    buf[7] = (((r2 & 16777215) >> 16)) & 0xFF
    buf[9] = ((r3 & 255)) & 0xFF
    buf[10] = ((r4 & 65535)) & 0xFF
    buf[11] = (((r4 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_SP_LA_A(values):
    """SP_LA_A from a mapping of every signal's value."""
    try:
        v0 = values['ForceSetpoint']
        v1 = values['StateRequest']
        v2 = values['StrokeVelocityRef']
        v3 = values['Counter']
        v4 = values['CRC']
    except KeyError as missing:
        raise _missing('SP_LA_A', missing.args[0], ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('SP_LA_A', values) from None
    if len(values) != 5:
        _unknown('SP_LA_A', values, ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'))
    return encode_args_SP_LA_A(v0, v1, v2, v3, v4, values)


def encode_SP_LA_A(values):
    """SP_LA_A from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SP_LA_A(values))


def crc_ok_SP_LA_A(data):
    """The CRC in the last two bytes is that of the data ID 0x111 and the payload."""
    return len(data) == 12 and crc16(data, 10, 15724) == (data[10] | data[11] << 8)


# -- FB_LA_A: ID 0x191, 16 bytes, E2E -----------------------------------------------------


def decode_FB_LA_A(data):
    """The 16 data bytes of FB_LA_A as physical values."""
    if len(data) != 16:
        raise ValueError(f'FB_LA_A is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[6]
    r1 = (r1 << 8 | b[5]) << 8 | b[4]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[10]
    r2 = ((r2 << 8 | b[9]) << 8 | b[8]) << 8 | b[7]
    r2 = (r2 ^ 2147483648) - 2147483648
    r3 = b[11]
    r4 = b[12] & 1
    r5 = (b[12] >> 1) & 1
    r6 = (b[12] >> 2) & 1
    r7 = (b[12] >> 3) & 1
    r8 = (b[12] >> 4) & 1
    r9 = (b[12] >> 5) & 1
    r10 = (b[12] >> 6) & 1
    r11 = (b[12] >> 7)
    r12 = b[13]
    r13 = b[15]
    r13 = r13 << 8 | b[14]
    return {'Position': r0 * 1e-06, 'Velocity': r1 * 1e-06, 'LoadCellForce': r2 * 0.01, 'DriveState': r3, 'FaultWatchdog': r4, 'FaultE2E': r5, 'FaultOverload': r6, 'FaultRateLimit': r7, 'FaultSensor': r8, 'FaultEStop': r9, 'FaultOverTemp': r10, 'FaultInternal': r11, 'Counter': r12, 'CRC': r13}


def encode_args_FB_LA_A(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """FB_LA_A from the values of Position, Velocity, LoadCellForce, DriveState, FaultWatchdog, FaultE2E, FaultOverload, FaultRateLimit, FaultSensor, FaultEStop, FaultOverTemp, FaultInternal, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-10.000000000001 <= x0 <= 10.000000000001):
                _out_of_range('FB_LA_A', 'Position', v0, -10, 10, 'rad')
            r0 = round_half_even((x0 - 0.0) / 1e-06)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('FB_LA_A', 'Position', v0, -10, 10, 'rad')
        else:
            if not (-10.000000000001 <= v0 <= 10.000000000001):
                _out_of_range('FB_LA_A', 'Position', v0, -10, 10, 'rad')
            o0 = round((v0 - 0.0) / 1e-06)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('FB_LA_A', 'Position', v0, -10, 10, 'rad')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-8.388608000001 <= x1 <= 8.388607000001):
                _out_of_range('FB_LA_A', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = round_half_even((x1 - 0.0) / 1e-06)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FB_LA_A', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
        else:
            if not (-8.388608000001 <= v1 <= 8.388607000001):
                _out_of_range('FB_LA_A', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            o1 = round((v1 - 0.0) / 1e-06)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FB_LA_A', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-400000.00000001 <= x2 <= 400000.00000001):
                _out_of_range('FB_LA_A', 'LoadCellForce', v2, -400000, 400000, 'N')
            r2 = round_half_even((x2 - 0.0) / 0.01)
            if not (-2147483648 <= r2 <= 2147483647):
                _out_of_range('FB_LA_A', 'LoadCellForce', v2, -400000, 400000, 'N')
        else:
            if not (-400000.00000001 <= v2 <= 400000.00000001):
                _out_of_range('FB_LA_A', 'LoadCellForce', v2, -400000, 400000, 'N')
            o2 = round((v2 - 0.0) / 0.01)
            if not (-2147483648 <= o2 <= 2147483647):
                _out_of_range('FB_LA_A', 'LoadCellForce', v2, -400000, 400000, 'N')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 4:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 4.000001):
                _out_of_range('FB_LA_A', 'DriveState', v3, 0, 4, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('FB_LA_A', 'DriveState', v3, 0, 4, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultWatchdog', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('FB_LA_A', 'FaultWatchdog', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('FB_LA_A', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultOverload', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('FB_LA_A', 'FaultOverload', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultRateLimit', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('FB_LA_A', 'FaultRateLimit', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultSensor', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('FB_LA_A', 'FaultSensor', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultEStop', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('FB_LA_A', 'FaultEStop', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 1:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultOverTemp', v10, 0, 1, 'bool')
            o10 = round(v10)
            if not (0 <= o10 <= 1):
                _out_of_range('FB_LA_A', 'FaultOverTemp', v10, 0, 1, 'bool')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 1:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 1.000001):
                _out_of_range('FB_LA_A', 'FaultInternal', v11, 0, 1, 'bool')
            o11 = round(v11)
            if not (0 <= o11 <= 1):
                _out_of_range('FB_LA_A', 'FaultInternal', v11, 0, 1, 'bool')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('FB_LA_A', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('FB_LA_A', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('FB_LA_A', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('FB_LA_A', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('FB_LA_A', values, ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 16777215)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[6] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[7] = ((r2 & 4294967295)) & 0xFF
    buf[8] = (((r2 & 4294967295) >> 8)) & 0xFF
    buf[9] = (((r2 & 4294967295) >> 16)) & 0xFF
    buf[10] = (((r2 & 4294967295) >> 24)) & 0xFF
    buf[11] = ((r3 & 255)) & 0xFF
    buf[12] = ((r4 & 1) | ((r5 & 1) << 1) | ((r6 & 1) << 2) | ((r7 & 1) << 3) | ((r8 & 1) << 4) | ((r9 & 1) << 5) | ((r10 & 1) << 6) | ((r11 & 1) << 7)) & 0xFF
    buf[13] = ((r12 & 255)) & 0xFF
    buf[14] = ((r13 & 65535)) & 0xFF
    buf[15] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FB_LA_A(values):
    """FB_LA_A from a mapping of every signal's value."""
    try:
        v0 = values['Position']
        v1 = values['Velocity']
        v2 = values['LoadCellForce']
        v3 = values['DriveState']
        v4 = values['FaultWatchdog']
        v5 = values['FaultE2E']
        v6 = values['FaultOverload']
        v7 = values['FaultRateLimit']
        v8 = values['FaultSensor']
        v9 = values['FaultEStop']
        v10 = values['FaultOverTemp']
        v11 = values['FaultInternal']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('FB_LA_A', missing.args[0], ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FB_LA_A', values) from None
    if len(values) != 14:
        _unknown('FB_LA_A', values, ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'))
    return encode_args_FB_LA_A(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_FB_LA_A(values):
    """FB_LA_A from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FB_LA_A(values))


def crc_ok_FB_LA_A(data):
    """The CRC in the last two bytes is that of the data ID 0x191 and the payload."""
    return len(data) == 16 and crc16(data, 14, 9972) == (data[14] | data[15] << 8)


# -- SP_LA_B: ID 0x112, 12 bytes, E2E -----------------------------------------------------


def decode_SP_LA_B(data):
    """The 12 data bytes of SP_LA_B as physical values."""
    if len(data) != 12:
        raise ValueError(f'SP_LA_B is 12 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[4]
    r2 = b[7]
    r2 = (r2 << 8 | b[6]) << 8 | b[5]
    r2 = (r2 ^ 8388608) - 8388608
    r3 = b[9]
    r4 = b[11]
    r4 = r4 << 8 | b[10]
    return {'ForceSetpoint': r0 * 0.01, 'StateRequest': r1, 'StrokeVelocityRef': r2 * 1e-06, 'Counter': r3, 'CRC': r4}


def encode_args_SP_LA_B(v0, v1, v2, v3, v4, values=None):
    """SP_LA_B from the values of ForceSetpoint, StateRequest, StrokeVelocityRef, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-400000.00000001 <= x0 <= 400000.00000001):
                _out_of_range('SP_LA_B', 'ForceSetpoint', v0, -400000, 400000, 'N')
            r0 = round_half_even((x0 - 0.0) / 0.01)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('SP_LA_B', 'ForceSetpoint', v0, -400000, 400000, 'N')
        else:
            if not (-400000.00000001 <= v0 <= 400000.00000001):
                _out_of_range('SP_LA_B', 'ForceSetpoint', v0, -400000, 400000, 'N')
            o0 = round((v0 - 0.0) / 0.01)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('SP_LA_B', 'ForceSetpoint', v0, -400000, 400000, 'N')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 2:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 2.000001):
                _out_of_range('SP_LA_B', 'StateRequest', v1, 0, 2, 'enum')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('SP_LA_B', 'StateRequest', v1, 0, 2, 'enum')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-8.388608000001 <= x2 <= 8.388607000001):
                _out_of_range('SP_LA_B', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            r2 = round_half_even((x2 - 0.0) / 1e-06)
            if not (-8388608 <= r2 <= 8388607):
                _out_of_range('SP_LA_B', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
        else:
            if not (-8.388608000001 <= v2 <= 8.388607000001):
                _out_of_range('SP_LA_B', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            o2 = round((v2 - 0.0) / 1e-06)
            if not (-8388608 <= o2 <= 8388607):
                _out_of_range('SP_LA_B', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 255:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 255.000001):
                _out_of_range('SP_LA_B', 'Counter', v3, 0, 255, 'count')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('SP_LA_B', 'Counter', v3, 0, 255, 'count')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 65535:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 65535.000001):
                _out_of_range('SP_LA_B', 'CRC', v4, 0, 65535, 'crc16')
            o4 = round(v4)
            if not (0 <= o4 <= 65535):
                _out_of_range('SP_LA_B', 'CRC', v4, 0, 65535, 'crc16')
            r4 = o4
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, )))
        _not_a_number('SP_LA_B', values, ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'), exc)
    buf = bytearray(12)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 255)) & 0xFF
    buf[5] = ((r2 & 16777215)) & 0xFF
    buf[6] = (((r2 & 16777215) >> 8)) & 0xFF
    buf[7] = (((r2 & 16777215) >> 16)) & 0xFF
    buf[9] = ((r3 & 255)) & 0xFF
    buf[10] = ((r4 & 65535)) & 0xFF
    buf[11] = (((r4 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_SP_LA_B(values):
    """SP_LA_B from a mapping of every signal's value."""
    try:
        v0 = values['ForceSetpoint']
        v1 = values['StateRequest']
        v2 = values['StrokeVelocityRef']
        v3 = values['Counter']
        v4 = values['CRC']
    except KeyError as missing:
        raise _missing('SP_LA_B', missing.args[0], ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('SP_LA_B', values) from None
    if len(values) != 5:
        _unknown('SP_LA_B', values, ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'))
    return encode_args_SP_LA_B(v0, v1, v2, v3, v4, values)


def encode_SP_LA_B(values):
    """SP_LA_B from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SP_LA_B(values))


def crc_ok_SP_LA_B(data):
    """The CRC in the last two bytes is that of the data ID 0x112 and the payload."""
    return len(data) == 12 and crc16(data, 10, 26687) == (data[10] | data[11] << 8)


# -- FB_LA_B: ID 0x192, 16 bytes, E2E -----------------------------------------------------


def decode_FB_LA_B(data):
    """The 16 data bytes of FB_LA_B as physical values."""
    if len(data) != 16:
        raise ValueError(f'FB_LA_B is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[6]
    r1 = (r1 << 8 | b[5]) << 8 | b[4]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[10]
    r2 = ((r2 << 8 | b[9]) << 8 | b[8]) << 8 | b[7]
    r2 = (r2 ^ 2147483648) - 2147483648
    r3 = b[11]
    r4 = b[12] & 1
    r5 = (b[12] >> 1) & 1
    r6 = (b[12] >> 2) & 1
    r7 = (b[12] >> 3) & 1
    r8 = (b[12] >> 4) & 1
    r9 = (b[12] >> 5) & 1
    r10 = (b[12] >> 6) & 1
    r11 = (b[12] >> 7)
    r12 = b[13]
    r13 = b[15]
    r13 = r13 << 8 | b[14]
    return {'Position': r0 * 1e-06, 'Velocity': r1 * 1e-06, 'LoadCellForce': r2 * 0.01, 'DriveState': r3, 'FaultWatchdog': r4, 'FaultE2E': r5, 'FaultOverload': r6, 'FaultRateLimit': r7, 'FaultSensor': r8, 'FaultEStop': r9, 'FaultOverTemp': r10, 'FaultInternal': r11, 'Counter': r12, 'CRC': r13}


def encode_args_FB_LA_B(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """FB_LA_B from the values of Position, Velocity, LoadCellForce, DriveState, FaultWatchdog, FaultE2E, FaultOverload, FaultRateLimit, FaultSensor, FaultEStop, FaultOverTemp, FaultInternal, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-10.000000000001 <= x0 <= 10.000000000001):
                _out_of_range('FB_LA_B', 'Position', v0, -10, 10, 'rad')
            r0 = round_half_even((x0 - 0.0) / 1e-06)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('FB_LA_B', 'Position', v0, -10, 10, 'rad')
        else:
            if not (-10.000000000001 <= v0 <= 10.000000000001):
                _out_of_range('FB_LA_B', 'Position', v0, -10, 10, 'rad')
            o0 = round((v0 - 0.0) / 1e-06)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('FB_LA_B', 'Position', v0, -10, 10, 'rad')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-8.388608000001 <= x1 <= 8.388607000001):
                _out_of_range('FB_LA_B', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = round_half_even((x1 - 0.0) / 1e-06)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FB_LA_B', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
        else:
            if not (-8.388608000001 <= v1 <= 8.388607000001):
                _out_of_range('FB_LA_B', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            o1 = round((v1 - 0.0) / 1e-06)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FB_LA_B', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-400000.00000001 <= x2 <= 400000.00000001):
                _out_of_range('FB_LA_B', 'LoadCellForce', v2, -400000, 400000, 'N')
            r2 = round_half_even((x2 - 0.0) / 0.01)
            if not (-2147483648 <= r2 <= 2147483647):
                _out_of_range('FB_LA_B', 'LoadCellForce', v2, -400000, 400000, 'N')
        else:
            if not (-400000.00000001 <= v2 <= 400000.00000001):
                _out_of_range('FB_LA_B', 'LoadCellForce', v2, -400000, 400000, 'N')
            o2 = round((v2 - 0.0) / 0.01)
            if not (-2147483648 <= o2 <= 2147483647):
                _out_of_range('FB_LA_B', 'LoadCellForce', v2, -400000, 400000, 'N')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 4:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 4.000001):
                _out_of_range('FB_LA_B', 'DriveState', v3, 0, 4, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('FB_LA_B', 'DriveState', v3, 0, 4, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultWatchdog', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('FB_LA_B', 'FaultWatchdog', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('FB_LA_B', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultOverload', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('FB_LA_B', 'FaultOverload', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultRateLimit', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('FB_LA_B', 'FaultRateLimit', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultSensor', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('FB_LA_B', 'FaultSensor', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultEStop', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('FB_LA_B', 'FaultEStop', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 1:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultOverTemp', v10, 0, 1, 'bool')
            o10 = round(v10)
            if not (0 <= o10 <= 1):
                _out_of_range('FB_LA_B', 'FaultOverTemp', v10, 0, 1, 'bool')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 1:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 1.000001):
                _out_of_range('FB_LA_B', 'FaultInternal', v11, 0, 1, 'bool')
            o11 = round(v11)
            if not (0 <= o11 <= 1):
                _out_of_range('FB_LA_B', 'FaultInternal', v11, 0, 1, 'bool')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('FB_LA_B', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('FB_LA_B', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('FB_LA_B', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('FB_LA_B', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('FB_LA_B', values, ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 16777215)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[6] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[7] = ((r2 & 4294967295)) & 0xFF
    buf[8] = (((r2 & 4294967295) >> 8)) & 0xFF
    buf[9] = (((r2 & 4294967295) >> 16)) & 0xFF
    buf[10] = (((r2 & 4294967295) >> 24)) & 0xFF
    buf[11] = ((r3 & 255)) & 0xFF
    buf[12] = ((r4 & 1) | ((r5 & 1) << 1) | ((r6 & 1) << 2) | ((r7 & 1) << 3) | ((r8 & 1) << 4) | ((r9 & 1) << 5) | ((r10 & 1) << 6) | ((r11 & 1) << 7)) & 0xFF
    buf[13] = ((r12 & 255)) & 0xFF
    buf[14] = ((r13 & 65535)) & 0xFF
    buf[15] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FB_LA_B(values):
    """FB_LA_B from a mapping of every signal's value."""
    try:
        v0 = values['Position']
        v1 = values['Velocity']
        v2 = values['LoadCellForce']
        v3 = values['DriveState']
        v4 = values['FaultWatchdog']
        v5 = values['FaultE2E']
        v6 = values['FaultOverload']
        v7 = values['FaultRateLimit']
        v8 = values['FaultSensor']
        v9 = values['FaultEStop']
        v10 = values['FaultOverTemp']
        v11 = values['FaultInternal']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('FB_LA_B', missing.args[0], ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FB_LA_B', values) from None
    if len(values) != 14:
        _unknown('FB_LA_B', values, ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'))
    return encode_args_FB_LA_B(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_FB_LA_B(values):
    """FB_LA_B from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FB_LA_B(values))


def crc_ok_FB_LA_B(data):
    """The CRC in the last two bytes is that of the data ID 0x192 and the payload."""
    return len(data) == 16 and crc16(data, 14, 29607) == (data[14] | data[15] << 8)


# -- SP_LA_J3: ID 0x113, 12 bytes, E2E ----------------------------------------------------


def decode_SP_LA_J3(data):
    """The 12 data bytes of SP_LA_J3 as physical values."""
    if len(data) != 12:
        raise ValueError(f'SP_LA_J3 is 12 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[4]
    r2 = b[7]
    r2 = (r2 << 8 | b[6]) << 8 | b[5]
    r2 = (r2 ^ 8388608) - 8388608
    r3 = b[9]
    r4 = b[11]
    r4 = r4 << 8 | b[10]
    return {'ForceSetpoint': r0 * 0.01, 'StateRequest': r1, 'StrokeVelocityRef': r2 * 1e-06, 'Counter': r3, 'CRC': r4}


def encode_args_SP_LA_J3(v0, v1, v2, v3, v4, values=None):
    """SP_LA_J3 from the values of ForceSetpoint, StateRequest, StrokeVelocityRef, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-400000.00000001 <= x0 <= 400000.00000001):
                _out_of_range('SP_LA_J3', 'ForceSetpoint', v0, -400000, 400000, 'N')
            r0 = round_half_even((x0 - 0.0) / 0.01)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('SP_LA_J3', 'ForceSetpoint', v0, -400000, 400000, 'N')
        else:
            if not (-400000.00000001 <= v0 <= 400000.00000001):
                _out_of_range('SP_LA_J3', 'ForceSetpoint', v0, -400000, 400000, 'N')
            o0 = round((v0 - 0.0) / 0.01)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('SP_LA_J3', 'ForceSetpoint', v0, -400000, 400000, 'N')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 2:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 2.000001):
                _out_of_range('SP_LA_J3', 'StateRequest', v1, 0, 2, 'enum')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('SP_LA_J3', 'StateRequest', v1, 0, 2, 'enum')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-8.388608000001 <= x2 <= 8.388607000001):
                _out_of_range('SP_LA_J3', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            r2 = round_half_even((x2 - 0.0) / 1e-06)
            if not (-8388608 <= r2 <= 8388607):
                _out_of_range('SP_LA_J3', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
        else:
            if not (-8.388608000001 <= v2 <= 8.388607000001):
                _out_of_range('SP_LA_J3', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            o2 = round((v2 - 0.0) / 1e-06)
            if not (-8388608 <= o2 <= 8388607):
                _out_of_range('SP_LA_J3', 'StrokeVelocityRef', v2, -8.388608, 8.388607, 'm/s')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 255:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 255.000001):
                _out_of_range('SP_LA_J3', 'Counter', v3, 0, 255, 'count')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('SP_LA_J3', 'Counter', v3, 0, 255, 'count')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 65535:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 65535.000001):
                _out_of_range('SP_LA_J3', 'CRC', v4, 0, 65535, 'crc16')
            o4 = round(v4)
            if not (0 <= o4 <= 65535):
                _out_of_range('SP_LA_J3', 'CRC', v4, 0, 65535, 'crc16')
            r4 = o4
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, )))
        _not_a_number('SP_LA_J3', values, ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'), exc)
    buf = bytearray(12)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 255)) & 0xFF
    buf[5] = ((r2 & 16777215)) & 0xFF
    buf[6] = (((r2 & 16777215) >> 8)) & 0xFF
    buf[7] = (((r2 & 16777215) >> 16)) & 0xFF
    buf[9] = ((r3 & 255)) & 0xFF
    buf[10] = ((r4 & 65535)) & 0xFF
    buf[11] = (((r4 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_SP_LA_J3(values):
    """SP_LA_J3 from a mapping of every signal's value."""
    try:
        v0 = values['ForceSetpoint']
        v1 = values['StateRequest']
        v2 = values['StrokeVelocityRef']
        v3 = values['Counter']
        v4 = values['CRC']
    except KeyError as missing:
        raise _missing('SP_LA_J3', missing.args[0], ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('SP_LA_J3', values) from None
    if len(values) != 5:
        _unknown('SP_LA_J3', values, ('ForceSetpoint', 'StateRequest', 'StrokeVelocityRef', 'Counter', 'CRC'))
    return encode_args_SP_LA_J3(v0, v1, v2, v3, v4, values)


def encode_SP_LA_J3(values):
    """SP_LA_J3 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SP_LA_J3(values))


def crc_ok_SP_LA_J3(data):
    """The CRC in the last two bytes is that of the data ID 0x113 and the payload."""
    return len(data) == 12 and crc16(data, 10, 23310) == (data[10] | data[11] << 8)


# -- FB_LA_J3: ID 0x193, 16 bytes, E2E ----------------------------------------------------


def decode_FB_LA_J3(data):
    """The 16 data bytes of FB_LA_J3 as physical values."""
    if len(data) != 16:
        raise ValueError(f'FB_LA_J3 is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[6]
    r1 = (r1 << 8 | b[5]) << 8 | b[4]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[10]
    r2 = ((r2 << 8 | b[9]) << 8 | b[8]) << 8 | b[7]
    r2 = (r2 ^ 2147483648) - 2147483648
    r3 = b[11]
    r4 = b[12] & 1
    r5 = (b[12] >> 1) & 1
    r6 = (b[12] >> 2) & 1
    r7 = (b[12] >> 3) & 1
    r8 = (b[12] >> 4) & 1
    r9 = (b[12] >> 5) & 1
    r10 = (b[12] >> 6) & 1
    r11 = (b[12] >> 7)
    r12 = b[13]
    r13 = b[15]
    r13 = r13 << 8 | b[14]
    return {'Position': r0 * 1e-06, 'Velocity': r1 * 1e-06, 'LoadCellForce': r2 * 0.01, 'DriveState': r3, 'FaultWatchdog': r4, 'FaultE2E': r5, 'FaultOverload': r6, 'FaultRateLimit': r7, 'FaultSensor': r8, 'FaultEStop': r9, 'FaultOverTemp': r10, 'FaultInternal': r11, 'Counter': r12, 'CRC': r13}


def encode_args_FB_LA_J3(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """FB_LA_J3 from the values of Position, Velocity, LoadCellForce, DriveState, FaultWatchdog, FaultE2E, FaultOverload, FaultRateLimit, FaultSensor, FaultEStop, FaultOverTemp, FaultInternal, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-10.000000000001 <= x0 <= 10.000000000001):
                _out_of_range('FB_LA_J3', 'Position', v0, -10, 10, 'm')
            r0 = round_half_even((x0 - 0.0) / 1e-06)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('FB_LA_J3', 'Position', v0, -10, 10, 'm')
        else:
            if not (-10.000000000001 <= v0 <= 10.000000000001):
                _out_of_range('FB_LA_J3', 'Position', v0, -10, 10, 'm')
            o0 = round((v0 - 0.0) / 1e-06)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('FB_LA_J3', 'Position', v0, -10, 10, 'm')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-8.388608000001 <= x1 <= 8.388607000001):
                _out_of_range('FB_LA_J3', 'Velocity', v1, -8.388608, 8.388607, 'm/s')
            r1 = round_half_even((x1 - 0.0) / 1e-06)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FB_LA_J3', 'Velocity', v1, -8.388608, 8.388607, 'm/s')
        else:
            if not (-8.388608000001 <= v1 <= 8.388607000001):
                _out_of_range('FB_LA_J3', 'Velocity', v1, -8.388608, 8.388607, 'm/s')
            o1 = round((v1 - 0.0) / 1e-06)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FB_LA_J3', 'Velocity', v1, -8.388608, 8.388607, 'm/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-400000.00000001 <= x2 <= 400000.00000001):
                _out_of_range('FB_LA_J3', 'LoadCellForce', v2, -400000, 400000, 'N')
            r2 = round_half_even((x2 - 0.0) / 0.01)
            if not (-2147483648 <= r2 <= 2147483647):
                _out_of_range('FB_LA_J3', 'LoadCellForce', v2, -400000, 400000, 'N')
        else:
            if not (-400000.00000001 <= v2 <= 400000.00000001):
                _out_of_range('FB_LA_J3', 'LoadCellForce', v2, -400000, 400000, 'N')
            o2 = round((v2 - 0.0) / 0.01)
            if not (-2147483648 <= o2 <= 2147483647):
                _out_of_range('FB_LA_J3', 'LoadCellForce', v2, -400000, 400000, 'N')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 4:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 4.000001):
                _out_of_range('FB_LA_J3', 'DriveState', v3, 0, 4, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('FB_LA_J3', 'DriveState', v3, 0, 4, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultWatchdog', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('FB_LA_J3', 'FaultWatchdog', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('FB_LA_J3', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultOverload', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('FB_LA_J3', 'FaultOverload', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultRateLimit', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('FB_LA_J3', 'FaultRateLimit', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultSensor', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('FB_LA_J3', 'FaultSensor', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultEStop', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('FB_LA_J3', 'FaultEStop', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 1:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultOverTemp', v10, 0, 1, 'bool')
            o10 = round(v10)
            if not (0 <= o10 <= 1):
                _out_of_range('FB_LA_J3', 'FaultOverTemp', v10, 0, 1, 'bool')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 1:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 1.000001):
                _out_of_range('FB_LA_J3', 'FaultInternal', v11, 0, 1, 'bool')
            o11 = round(v11)
            if not (0 <= o11 <= 1):
                _out_of_range('FB_LA_J3', 'FaultInternal', v11, 0, 1, 'bool')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('FB_LA_J3', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('FB_LA_J3', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('FB_LA_J3', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('FB_LA_J3', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('FB_LA_J3', values, ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 16777215)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[6] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[7] = ((r2 & 4294967295)) & 0xFF
    buf[8] = (((r2 & 4294967295) >> 8)) & 0xFF
    buf[9] = (((r2 & 4294967295) >> 16)) & 0xFF
    buf[10] = (((r2 & 4294967295) >> 24)) & 0xFF
    buf[11] = ((r3 & 255)) & 0xFF
    buf[12] = ((r4 & 1) | ((r5 & 1) << 1) | ((r6 & 1) << 2) | ((r7 & 1) << 3) | ((r8 & 1) << 4) | ((r9 & 1) << 5) | ((r10 & 1) << 6) | ((r11 & 1) << 7)) & 0xFF
    buf[13] = ((r12 & 255)) & 0xFF
    buf[14] = ((r13 & 65535)) & 0xFF
    buf[15] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FB_LA_J3(values):
    """FB_LA_J3 from a mapping of every signal's value."""
    try:
        v0 = values['Position']
        v1 = values['Velocity']
        v2 = values['LoadCellForce']
        v3 = values['DriveState']
        v4 = values['FaultWatchdog']
        v5 = values['FaultE2E']
        v6 = values['FaultOverload']
        v7 = values['FaultRateLimit']
        v8 = values['FaultSensor']
        v9 = values['FaultEStop']
        v10 = values['FaultOverTemp']
        v11 = values['FaultInternal']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('FB_LA_J3', missing.args[0], ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FB_LA_J3', values) from None
    if len(values) != 14:
        _unknown('FB_LA_J3', values, ('Position', 'Velocity', 'LoadCellForce', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'))
    return encode_args_FB_LA_J3(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_FB_LA_J3(values):
    """FB_LA_J3 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FB_LA_J3(values))


def crc_ok_FB_LA_J3(data):
    """The CRC in the last two bytes is that of the data ID 0x193 and the payload."""
    return len(data) == 16 and crc16(data, 14, 16534) == (data[14] | data[15] << 8)


# -- SP_DD_J4: ID 0x114, 8 bytes, E2E ----------------------------------------------------


def decode_SP_DD_J4(data):
    """The 8 data bytes of SP_DD_J4 as physical values."""
    if len(data) != 8:
        raise ValueError(f'SP_DD_J4 is 8 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[4]
    r2 = b[5]
    r3 = b[7]
    r3 = r3 << 8 | b[6]
    return {'TorqueSetpoint': r0 * 0.001, 'StateRequest': r1, 'Counter': r2, 'CRC': r3}


def encode_args_SP_DD_J4(v0, v1, v2, v3, values=None):
    """SP_DD_J4 from the values of TorqueSetpoint, StateRequest, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-50000.000000001 <= x0 <= 50000.000000001):
                _out_of_range('SP_DD_J4', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            r0 = round_half_even((x0 - 0.0) / 0.001)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('SP_DD_J4', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
        else:
            if not (-50000.000000001 <= v0 <= 50000.000000001):
                _out_of_range('SP_DD_J4', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            o0 = round((v0 - 0.0) / 0.001)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('SP_DD_J4', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 2:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 2.000001):
                _out_of_range('SP_DD_J4', 'StateRequest', v1, 0, 2, 'enum')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('SP_DD_J4', 'StateRequest', v1, 0, 2, 'enum')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 255:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 255.000001):
                _out_of_range('SP_DD_J4', 'Counter', v2, 0, 255, 'count')
            o2 = round(v2)
            if not (0 <= o2 <= 255):
                _out_of_range('SP_DD_J4', 'Counter', v2, 0, 255, 'count')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 65535:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 65535.000001):
                _out_of_range('SP_DD_J4', 'CRC', v3, 0, 65535, 'crc16')
            o3 = round(v3)
            if not (0 <= o3 <= 65535):
                _out_of_range('SP_DD_J4', 'CRC', v3, 0, 65535, 'crc16')
            r3 = o3
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'), (v0, v1, v2, v3, )))
        _not_a_number('SP_DD_J4', values, ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'), exc)
    buf = bytearray(8)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 255)) & 0xFF
    buf[5] = ((r2 & 255)) & 0xFF
    buf[6] = ((r3 & 65535)) & 0xFF
    buf[7] = (((r3 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_SP_DD_J4(values):
    """SP_DD_J4 from a mapping of every signal's value."""
    try:
        v0 = values['TorqueSetpoint']
        v1 = values['StateRequest']
        v2 = values['Counter']
        v3 = values['CRC']
    except KeyError as missing:
        raise _missing('SP_DD_J4', missing.args[0], ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('SP_DD_J4', values) from None
    if len(values) != 4:
        _unknown('SP_DD_J4', values, ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'))
    return encode_args_SP_DD_J4(v0, v1, v2, v3, values)


def encode_SP_DD_J4(values):
    """SP_DD_J4 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SP_DD_J4(values))


def crc_ok_SP_DD_J4(data):
    """The CRC in the last two bytes is that of the data ID 0x114 and the payload."""
    return len(data) == 8 and crc16(data, 6, 49817) == (data[6] | data[7] << 8)


# -- FB_DD_J4: ID 0x194, 16 bytes, E2E ----------------------------------------------------


def decode_FB_DD_J4(data):
    """The 16 data bytes of FB_DD_J4 as physical values."""
    if len(data) != 16:
        raise ValueError(f'FB_DD_J4 is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[6]
    r1 = (r1 << 8 | b[5]) << 8 | b[4]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[10]
    r2 = ((r2 << 8 | b[9]) << 8 | b[8]) << 8 | b[7]
    r2 = (r2 ^ 2147483648) - 2147483648
    r3 = b[11]
    r4 = b[12] & 1
    r5 = (b[12] >> 1) & 1
    r6 = (b[12] >> 2) & 1
    r7 = (b[12] >> 3) & 1
    r8 = (b[12] >> 4) & 1
    r9 = (b[12] >> 5) & 1
    r10 = (b[12] >> 6) & 1
    r11 = (b[12] >> 7)
    r12 = b[13]
    r13 = b[15]
    r13 = r13 << 8 | b[14]
    return {'Position': r0 * 1e-06, 'Velocity': r1 * 1e-06, 'MotorTorque': r2 * 0.001, 'DriveState': r3, 'FaultWatchdog': r4, 'FaultE2E': r5, 'FaultOverload': r6, 'FaultRateLimit': r7, 'FaultSensor': r8, 'FaultEStop': r9, 'FaultOverTemp': r10, 'FaultInternal': r11, 'Counter': r12, 'CRC': r13}


def encode_args_FB_DD_J4(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """FB_DD_J4 from the values of Position, Velocity, MotorTorque, DriveState, FaultWatchdog, FaultE2E, FaultOverload, FaultRateLimit, FaultSensor, FaultEStop, FaultOverTemp, FaultInternal, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-10.000000000001 <= x0 <= 10.000000000001):
                _out_of_range('FB_DD_J4', 'Position', v0, -10, 10, 'rad')
            r0 = round_half_even((x0 - 0.0) / 1e-06)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('FB_DD_J4', 'Position', v0, -10, 10, 'rad')
        else:
            if not (-10.000000000001 <= v0 <= 10.000000000001):
                _out_of_range('FB_DD_J4', 'Position', v0, -10, 10, 'rad')
            o0 = round((v0 - 0.0) / 1e-06)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('FB_DD_J4', 'Position', v0, -10, 10, 'rad')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-8.388608000001 <= x1 <= 8.388607000001):
                _out_of_range('FB_DD_J4', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = round_half_even((x1 - 0.0) / 1e-06)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FB_DD_J4', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
        else:
            if not (-8.388608000001 <= v1 <= 8.388607000001):
                _out_of_range('FB_DD_J4', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            o1 = round((v1 - 0.0) / 1e-06)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FB_DD_J4', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-50000.000000001 <= x2 <= 50000.000000001):
                _out_of_range('FB_DD_J4', 'MotorTorque', v2, -50000, 50000, 'Nm')
            r2 = round_half_even((x2 - 0.0) / 0.001)
            if not (-2147483648 <= r2 <= 2147483647):
                _out_of_range('FB_DD_J4', 'MotorTorque', v2, -50000, 50000, 'Nm')
        else:
            if not (-50000.000000001 <= v2 <= 50000.000000001):
                _out_of_range('FB_DD_J4', 'MotorTorque', v2, -50000, 50000, 'Nm')
            o2 = round((v2 - 0.0) / 0.001)
            if not (-2147483648 <= o2 <= 2147483647):
                _out_of_range('FB_DD_J4', 'MotorTorque', v2, -50000, 50000, 'Nm')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 4:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 4.000001):
                _out_of_range('FB_DD_J4', 'DriveState', v3, 0, 4, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('FB_DD_J4', 'DriveState', v3, 0, 4, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultWatchdog', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('FB_DD_J4', 'FaultWatchdog', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('FB_DD_J4', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultOverload', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('FB_DD_J4', 'FaultOverload', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultRateLimit', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('FB_DD_J4', 'FaultRateLimit', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultSensor', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('FB_DD_J4', 'FaultSensor', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultEStop', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('FB_DD_J4', 'FaultEStop', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 1:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultOverTemp', v10, 0, 1, 'bool')
            o10 = round(v10)
            if not (0 <= o10 <= 1):
                _out_of_range('FB_DD_J4', 'FaultOverTemp', v10, 0, 1, 'bool')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 1:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 1.000001):
                _out_of_range('FB_DD_J4', 'FaultInternal', v11, 0, 1, 'bool')
            o11 = round(v11)
            if not (0 <= o11 <= 1):
                _out_of_range('FB_DD_J4', 'FaultInternal', v11, 0, 1, 'bool')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('FB_DD_J4', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('FB_DD_J4', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('FB_DD_J4', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('FB_DD_J4', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('FB_DD_J4', values, ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 16777215)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[6] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[7] = ((r2 & 4294967295)) & 0xFF
    buf[8] = (((r2 & 4294967295) >> 8)) & 0xFF
    buf[9] = (((r2 & 4294967295) >> 16)) & 0xFF
    buf[10] = (((r2 & 4294967295) >> 24)) & 0xFF
    buf[11] = ((r3 & 255)) & 0xFF
    buf[12] = ((r4 & 1) | ((r5 & 1) << 1) | ((r6 & 1) << 2) | ((r7 & 1) << 3) | ((r8 & 1) << 4) | ((r9 & 1) << 5) | ((r10 & 1) << 6) | ((r11 & 1) << 7)) & 0xFF
    buf[13] = ((r12 & 255)) & 0xFF
    buf[14] = ((r13 & 65535)) & 0xFF
    buf[15] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FB_DD_J4(values):
    """FB_DD_J4 from a mapping of every signal's value."""
    try:
        v0 = values['Position']
        v1 = values['Velocity']
        v2 = values['MotorTorque']
        v3 = values['DriveState']
        v4 = values['FaultWatchdog']
        v5 = values['FaultE2E']
        v6 = values['FaultOverload']
        v7 = values['FaultRateLimit']
        v8 = values['FaultSensor']
        v9 = values['FaultEStop']
        v10 = values['FaultOverTemp']
        v11 = values['FaultInternal']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('FB_DD_J4', missing.args[0], ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FB_DD_J4', values) from None
    if len(values) != 14:
        _unknown('FB_DD_J4', values, ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'))
    return encode_args_FB_DD_J4(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_FB_DD_J4(values):
    """FB_DD_J4 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FB_DD_J4(values))


def crc_ok_FB_DD_J4(data):
    """The CRC in the last two bytes is that of the data ID 0x194 and the payload."""
    return len(data) == 16 and crc16(data, 14, 55553) == (data[14] | data[15] << 8)


# -- SP_DD_J5: ID 0x115, 8 bytes, E2E ----------------------------------------------------


def decode_SP_DD_J5(data):
    """The 8 data bytes of SP_DD_J5 as physical values."""
    if len(data) != 8:
        raise ValueError(f'SP_DD_J5 is 8 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[4]
    r2 = b[5]
    r3 = b[7]
    r3 = r3 << 8 | b[6]
    return {'TorqueSetpoint': r0 * 0.001, 'StateRequest': r1, 'Counter': r2, 'CRC': r3}


def encode_args_SP_DD_J5(v0, v1, v2, v3, values=None):
    """SP_DD_J5 from the values of TorqueSetpoint, StateRequest, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-50000.000000001 <= x0 <= 50000.000000001):
                _out_of_range('SP_DD_J5', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            r0 = round_half_even((x0 - 0.0) / 0.001)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('SP_DD_J5', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
        else:
            if not (-50000.000000001 <= v0 <= 50000.000000001):
                _out_of_range('SP_DD_J5', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            o0 = round((v0 - 0.0) / 0.001)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('SP_DD_J5', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 2:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 2.000001):
                _out_of_range('SP_DD_J5', 'StateRequest', v1, 0, 2, 'enum')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('SP_DD_J5', 'StateRequest', v1, 0, 2, 'enum')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 255:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 255.000001):
                _out_of_range('SP_DD_J5', 'Counter', v2, 0, 255, 'count')
            o2 = round(v2)
            if not (0 <= o2 <= 255):
                _out_of_range('SP_DD_J5', 'Counter', v2, 0, 255, 'count')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 65535:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 65535.000001):
                _out_of_range('SP_DD_J5', 'CRC', v3, 0, 65535, 'crc16')
            o3 = round(v3)
            if not (0 <= o3 <= 65535):
                _out_of_range('SP_DD_J5', 'CRC', v3, 0, 65535, 'crc16')
            r3 = o3
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'), (v0, v1, v2, v3, )))
        _not_a_number('SP_DD_J5', values, ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'), exc)
    buf = bytearray(8)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 255)) & 0xFF
    buf[5] = ((r2 & 255)) & 0xFF
    buf[6] = ((r3 & 65535)) & 0xFF
    buf[7] = (((r3 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_SP_DD_J5(values):
    """SP_DD_J5 from a mapping of every signal's value."""
    try:
        v0 = values['TorqueSetpoint']
        v1 = values['StateRequest']
        v2 = values['Counter']
        v3 = values['CRC']
    except KeyError as missing:
        raise _missing('SP_DD_J5', missing.args[0], ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('SP_DD_J5', values) from None
    if len(values) != 4:
        _unknown('SP_DD_J5', values, ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'))
    return encode_args_SP_DD_J5(v0, v1, v2, v3, values)


def encode_SP_DD_J5(values):
    """SP_DD_J5 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SP_DD_J5(values))


def crc_ok_SP_DD_J5(data):
    """The CRC in the last two bytes is that of the data ID 0x115 and the payload."""
    return len(data) == 8 and crc16(data, 6, 61864) == (data[6] | data[7] << 8)


# -- FB_DD_J5: ID 0x195, 16 bytes, E2E ----------------------------------------------------


def decode_FB_DD_J5(data):
    """The 16 data bytes of FB_DD_J5 as physical values."""
    if len(data) != 16:
        raise ValueError(f'FB_DD_J5 is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[6]
    r1 = (r1 << 8 | b[5]) << 8 | b[4]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[10]
    r2 = ((r2 << 8 | b[9]) << 8 | b[8]) << 8 | b[7]
    r2 = (r2 ^ 2147483648) - 2147483648
    r3 = b[11]
    r4 = b[12] & 1
    r5 = (b[12] >> 1) & 1
    r6 = (b[12] >> 2) & 1
    r7 = (b[12] >> 3) & 1
    r8 = (b[12] >> 4) & 1
    r9 = (b[12] >> 5) & 1
    r10 = (b[12] >> 6) & 1
    r11 = (b[12] >> 7)
    r12 = b[13]
    r13 = b[15]
    r13 = r13 << 8 | b[14]
    return {'Position': r0 * 1e-06, 'Velocity': r1 * 1e-06, 'MotorTorque': r2 * 0.001, 'DriveState': r3, 'FaultWatchdog': r4, 'FaultE2E': r5, 'FaultOverload': r6, 'FaultRateLimit': r7, 'FaultSensor': r8, 'FaultEStop': r9, 'FaultOverTemp': r10, 'FaultInternal': r11, 'Counter': r12, 'CRC': r13}


def encode_args_FB_DD_J5(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """FB_DD_J5 from the values of Position, Velocity, MotorTorque, DriveState, FaultWatchdog, FaultE2E, FaultOverload, FaultRateLimit, FaultSensor, FaultEStop, FaultOverTemp, FaultInternal, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-10.000000000001 <= x0 <= 10.000000000001):
                _out_of_range('FB_DD_J5', 'Position', v0, -10, 10, 'rad')
            r0 = round_half_even((x0 - 0.0) / 1e-06)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('FB_DD_J5', 'Position', v0, -10, 10, 'rad')
        else:
            if not (-10.000000000001 <= v0 <= 10.000000000001):
                _out_of_range('FB_DD_J5', 'Position', v0, -10, 10, 'rad')
            o0 = round((v0 - 0.0) / 1e-06)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('FB_DD_J5', 'Position', v0, -10, 10, 'rad')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-8.388608000001 <= x1 <= 8.388607000001):
                _out_of_range('FB_DD_J5', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = round_half_even((x1 - 0.0) / 1e-06)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FB_DD_J5', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
        else:
            if not (-8.388608000001 <= v1 <= 8.388607000001):
                _out_of_range('FB_DD_J5', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            o1 = round((v1 - 0.0) / 1e-06)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FB_DD_J5', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-50000.000000001 <= x2 <= 50000.000000001):
                _out_of_range('FB_DD_J5', 'MotorTorque', v2, -50000, 50000, 'Nm')
            r2 = round_half_even((x2 - 0.0) / 0.001)
            if not (-2147483648 <= r2 <= 2147483647):
                _out_of_range('FB_DD_J5', 'MotorTorque', v2, -50000, 50000, 'Nm')
        else:
            if not (-50000.000000001 <= v2 <= 50000.000000001):
                _out_of_range('FB_DD_J5', 'MotorTorque', v2, -50000, 50000, 'Nm')
            o2 = round((v2 - 0.0) / 0.001)
            if not (-2147483648 <= o2 <= 2147483647):
                _out_of_range('FB_DD_J5', 'MotorTorque', v2, -50000, 50000, 'Nm')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 4:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 4.000001):
                _out_of_range('FB_DD_J5', 'DriveState', v3, 0, 4, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('FB_DD_J5', 'DriveState', v3, 0, 4, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultWatchdog', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('FB_DD_J5', 'FaultWatchdog', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('FB_DD_J5', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultOverload', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('FB_DD_J5', 'FaultOverload', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultRateLimit', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('FB_DD_J5', 'FaultRateLimit', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultSensor', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('FB_DD_J5', 'FaultSensor', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultEStop', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('FB_DD_J5', 'FaultEStop', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 1:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultOverTemp', v10, 0, 1, 'bool')
            o10 = round(v10)
            if not (0 <= o10 <= 1):
                _out_of_range('FB_DD_J5', 'FaultOverTemp', v10, 0, 1, 'bool')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 1:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 1.000001):
                _out_of_range('FB_DD_J5', 'FaultInternal', v11, 0, 1, 'bool')
            o11 = round(v11)
            if not (0 <= o11 <= 1):
                _out_of_range('FB_DD_J5', 'FaultInternal', v11, 0, 1, 'bool')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('FB_DD_J5', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('FB_DD_J5', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('FB_DD_J5', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('FB_DD_J5', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('FB_DD_J5', values, ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 16777215)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[6] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[7] = ((r2 & 4294967295)) & 0xFF
    buf[8] = (((r2 & 4294967295) >> 8)) & 0xFF
    buf[9] = (((r2 & 4294967295) >> 16)) & 0xFF
    buf[10] = (((r2 & 4294967295) >> 24)) & 0xFF
    buf[11] = ((r3 & 255)) & 0xFF
    buf[12] = ((r4 & 1) | ((r5 & 1) << 1) | ((r6 & 1) << 2) | ((r7 & 1) << 3) | ((r8 & 1) << 4) | ((r9 & 1) << 5) | ((r10 & 1) << 6) | ((r11 & 1) << 7)) & 0xFF
    buf[13] = ((r12 & 255)) & 0xFF
    buf[14] = ((r13 & 65535)) & 0xFF
    buf[15] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FB_DD_J5(values):
    """FB_DD_J5 from a mapping of every signal's value."""
    try:
        v0 = values['Position']
        v1 = values['Velocity']
        v2 = values['MotorTorque']
        v3 = values['DriveState']
        v4 = values['FaultWatchdog']
        v5 = values['FaultE2E']
        v6 = values['FaultOverload']
        v7 = values['FaultRateLimit']
        v8 = values['FaultSensor']
        v9 = values['FaultEStop']
        v10 = values['FaultOverTemp']
        v11 = values['FaultInternal']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('FB_DD_J5', missing.args[0], ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FB_DD_J5', values) from None
    if len(values) != 14:
        _unknown('FB_DD_J5', values, ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'))
    return encode_args_FB_DD_J5(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_FB_DD_J5(values):
    """FB_DD_J5 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FB_DD_J5(values))


def crc_ok_FB_DD_J5(data):
    """The CRC in the last two bytes is that of the data ID 0x195 and the payload."""
    return len(data) == 16 and crc16(data, 14, 59952) == (data[14] | data[15] << 8)


# -- SP_DD_J6: ID 0x116, 8 bytes, E2E ----------------------------------------------------


def decode_SP_DD_J6(data):
    """The 8 data bytes of SP_DD_J6 as physical values."""
    if len(data) != 8:
        raise ValueError(f'SP_DD_J6 is 8 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[4]
    r2 = b[5]
    r3 = b[7]
    r3 = r3 << 8 | b[6]
    return {'TorqueSetpoint': r0 * 0.001, 'StateRequest': r1, 'Counter': r2, 'CRC': r3}


def encode_args_SP_DD_J6(v0, v1, v2, v3, values=None):
    """SP_DD_J6 from the values of TorqueSetpoint, StateRequest, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-50000.000000001 <= x0 <= 50000.000000001):
                _out_of_range('SP_DD_J6', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            r0 = round_half_even((x0 - 0.0) / 0.001)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('SP_DD_J6', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
        else:
            if not (-50000.000000001 <= v0 <= 50000.000000001):
                _out_of_range('SP_DD_J6', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            o0 = round((v0 - 0.0) / 0.001)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('SP_DD_J6', 'TorqueSetpoint', v0, -50000, 50000, 'Nm')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 2:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 2.000001):
                _out_of_range('SP_DD_J6', 'StateRequest', v1, 0, 2, 'enum')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('SP_DD_J6', 'StateRequest', v1, 0, 2, 'enum')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 255:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 255.000001):
                _out_of_range('SP_DD_J6', 'Counter', v2, 0, 255, 'count')
            o2 = round(v2)
            if not (0 <= o2 <= 255):
                _out_of_range('SP_DD_J6', 'Counter', v2, 0, 255, 'count')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 65535:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 65535.000001):
                _out_of_range('SP_DD_J6', 'CRC', v3, 0, 65535, 'crc16')
            o3 = round(v3)
            if not (0 <= o3 <= 65535):
                _out_of_range('SP_DD_J6', 'CRC', v3, 0, 65535, 'crc16')
            r3 = o3
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'), (v0, v1, v2, v3, )))
        _not_a_number('SP_DD_J6', values, ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'), exc)
    buf = bytearray(8)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 255)) & 0xFF
    buf[5] = ((r2 & 255)) & 0xFF
    buf[6] = ((r3 & 65535)) & 0xFF
    buf[7] = (((r3 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_SP_DD_J6(values):
    """SP_DD_J6 from a mapping of every signal's value."""
    try:
        v0 = values['TorqueSetpoint']
        v1 = values['StateRequest']
        v2 = values['Counter']
        v3 = values['CRC']
    except KeyError as missing:
        raise _missing('SP_DD_J6', missing.args[0], ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('SP_DD_J6', values) from None
    if len(values) != 4:
        _unknown('SP_DD_J6', values, ('TorqueSetpoint', 'StateRequest', 'Counter', 'CRC'))
    return encode_args_SP_DD_J6(v0, v1, v2, v3, values)


def encode_SP_DD_J6(values):
    """SP_DD_J6 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_SP_DD_J6(values))


def crc_ok_SP_DD_J6(data):
    """The CRC in the last two bytes is that of the data ID 0x116 and the payload."""
    return len(data) == 8 and crc16(data, 6, 42235) == (data[6] | data[7] << 8)


# -- FB_DD_J6: ID 0x196, 16 bytes, E2E ----------------------------------------------------


def decode_FB_DD_J6(data):
    """The 16 data bytes of FB_DD_J6 as physical values."""
    if len(data) != 16:
        raise ValueError(f'FB_DD_J6 is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[3]
    r0 = ((r0 << 8 | b[2]) << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 2147483648) - 2147483648
    r1 = b[6]
    r1 = (r1 << 8 | b[5]) << 8 | b[4]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[10]
    r2 = ((r2 << 8 | b[9]) << 8 | b[8]) << 8 | b[7]
    r2 = (r2 ^ 2147483648) - 2147483648
    r3 = b[11]
    r4 = b[12] & 1
    r5 = (b[12] >> 1) & 1
    r6 = (b[12] >> 2) & 1
    r7 = (b[12] >> 3) & 1
    r8 = (b[12] >> 4) & 1
    r9 = (b[12] >> 5) & 1
    r10 = (b[12] >> 6) & 1
    r11 = (b[12] >> 7)
    r12 = b[13]
    r13 = b[15]
    r13 = r13 << 8 | b[14]
    return {'Position': r0 * 1e-06, 'Velocity': r1 * 1e-06, 'MotorTorque': r2 * 0.001, 'DriveState': r3, 'FaultWatchdog': r4, 'FaultE2E': r5, 'FaultOverload': r6, 'FaultRateLimit': r7, 'FaultSensor': r8, 'FaultEStop': r9, 'FaultOverTemp': r10, 'FaultInternal': r11, 'Counter': r12, 'CRC': r13}


def encode_args_FB_DD_J6(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """FB_DD_J6 from the values of Position, Velocity, MotorTorque, DriveState, FaultWatchdog, FaultE2E, FaultOverload, FaultRateLimit, FaultSensor, FaultEStop, FaultOverTemp, FaultInternal, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-10.000000000001 <= x0 <= 10.000000000001):
                _out_of_range('FB_DD_J6', 'Position', v0, -10, 10, 'rad')
            r0 = round_half_even((x0 - 0.0) / 1e-06)
            if not (-2147483648 <= r0 <= 2147483647):
                _out_of_range('FB_DD_J6', 'Position', v0, -10, 10, 'rad')
        else:
            if not (-10.000000000001 <= v0 <= 10.000000000001):
                _out_of_range('FB_DD_J6', 'Position', v0, -10, 10, 'rad')
            o0 = round((v0 - 0.0) / 1e-06)
            if not (-2147483648 <= o0 <= 2147483647):
                _out_of_range('FB_DD_J6', 'Position', v0, -10, 10, 'rad')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-8.388608000001 <= x1 <= 8.388607000001):
                _out_of_range('FB_DD_J6', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = round_half_even((x1 - 0.0) / 1e-06)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FB_DD_J6', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
        else:
            if not (-8.388608000001 <= v1 <= 8.388607000001):
                _out_of_range('FB_DD_J6', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            o1 = round((v1 - 0.0) / 1e-06)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FB_DD_J6', 'Velocity', v1, -8.388608, 8.388607, 'rad/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-50000.000000001 <= x2 <= 50000.000000001):
                _out_of_range('FB_DD_J6', 'MotorTorque', v2, -50000, 50000, 'Nm')
            r2 = round_half_even((x2 - 0.0) / 0.001)
            if not (-2147483648 <= r2 <= 2147483647):
                _out_of_range('FB_DD_J6', 'MotorTorque', v2, -50000, 50000, 'Nm')
        else:
            if not (-50000.000000001 <= v2 <= 50000.000000001):
                _out_of_range('FB_DD_J6', 'MotorTorque', v2, -50000, 50000, 'Nm')
            o2 = round((v2 - 0.0) / 0.001)
            if not (-2147483648 <= o2 <= 2147483647):
                _out_of_range('FB_DD_J6', 'MotorTorque', v2, -50000, 50000, 'Nm')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 4:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 4.000001):
                _out_of_range('FB_DD_J6', 'DriveState', v3, 0, 4, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('FB_DD_J6', 'DriveState', v3, 0, 4, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultWatchdog', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('FB_DD_J6', 'FaultWatchdog', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('FB_DD_J6', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultOverload', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('FB_DD_J6', 'FaultOverload', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultRateLimit', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('FB_DD_J6', 'FaultRateLimit', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultSensor', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('FB_DD_J6', 'FaultSensor', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultEStop', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('FB_DD_J6', 'FaultEStop', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 1:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultOverTemp', v10, 0, 1, 'bool')
            o10 = round(v10)
            if not (0 <= o10 <= 1):
                _out_of_range('FB_DD_J6', 'FaultOverTemp', v10, 0, 1, 'bool')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 1:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 1.000001):
                _out_of_range('FB_DD_J6', 'FaultInternal', v11, 0, 1, 'bool')
            o11 = round(v11)
            if not (0 <= o11 <= 1):
                _out_of_range('FB_DD_J6', 'FaultInternal', v11, 0, 1, 'bool')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('FB_DD_J6', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('FB_DD_J6', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('FB_DD_J6', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('FB_DD_J6', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('FB_DD_J6', values, ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 4294967295)) & 0xFF
    buf[1] = (((r0 & 4294967295) >> 8)) & 0xFF
    buf[2] = (((r0 & 4294967295) >> 16)) & 0xFF
    buf[3] = (((r0 & 4294967295) >> 24)) & 0xFF
    buf[4] = ((r1 & 16777215)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[6] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[7] = ((r2 & 4294967295)) & 0xFF
    buf[8] = (((r2 & 4294967295) >> 8)) & 0xFF
    buf[9] = (((r2 & 4294967295) >> 16)) & 0xFF
    buf[10] = (((r2 & 4294967295) >> 24)) & 0xFF
    buf[11] = ((r3 & 255)) & 0xFF
    buf[12] = ((r4 & 1) | ((r5 & 1) << 1) | ((r6 & 1) << 2) | ((r7 & 1) << 3) | ((r8 & 1) << 4) | ((r9 & 1) << 5) | ((r10 & 1) << 6) | ((r11 & 1) << 7)) & 0xFF
    buf[13] = ((r12 & 255)) & 0xFF
    buf[14] = ((r13 & 65535)) & 0xFF
    buf[15] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FB_DD_J6(values):
    """FB_DD_J6 from a mapping of every signal's value."""
    try:
        v0 = values['Position']
        v1 = values['Velocity']
        v2 = values['MotorTorque']
        v3 = values['DriveState']
        v4 = values['FaultWatchdog']
        v5 = values['FaultE2E']
        v6 = values['FaultOverload']
        v7 = values['FaultRateLimit']
        v8 = values['FaultSensor']
        v9 = values['FaultEStop']
        v10 = values['FaultOverTemp']
        v11 = values['FaultInternal']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('FB_DD_J6', missing.args[0], ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FB_DD_J6', values) from None
    if len(values) != 14:
        _unknown('FB_DD_J6', values, ('Position', 'Velocity', 'MotorTorque', 'DriveState', 'FaultWatchdog', 'FaultE2E', 'FaultOverload', 'FaultRateLimit', 'FaultSensor', 'FaultEStop', 'FaultOverTemp', 'FaultInternal', 'Counter', 'CRC'))
    return encode_args_FB_DD_J6(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_FB_DD_J6(values):
    """FB_DD_J6 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FB_DD_J6(values))


def crc_ok_FB_DD_J6(data):
    """The CRC in the last two bytes is that of the data ID 0x196 and the payload."""
    return len(data) == 16 and crc16(data, 14, 48995) == (data[14] | data[15] << 8)


# -- IMU_ACCEL: ID 0x221, 12 bytes, E2E ---------------------------------------------------


def decode_IMU_ACCEL(data):
    """The 12 data bytes of IMU_ACCEL as physical values."""
    if len(data) != 12:
        raise ValueError(f'IMU_ACCEL is 12 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[1]
    r0 = r0 << 8 | b[0]
    r0 = (r0 ^ 32768) - 32768
    r1 = b[3]
    r1 = r1 << 8 | b[2]
    r1 = (r1 ^ 32768) - 32768
    r2 = b[5]
    r2 = r2 << 8 | b[4]
    r2 = (r2 ^ 32768) - 32768
    r3 = b[6]
    r4 = b[9]
    r5 = b[11]
    r5 = r5 << 8 | b[10]
    return {'AccelX': r0 * 0.001, 'AccelY': r1 * 0.001, 'AccelZ': r2 * 0.001, 'SensorStatus': r3, 'Counter': r4, 'CRC': r5}


def encode_args_IMU_ACCEL(v0, v1, v2, v3, v4, v5, values=None):
    """IMU_ACCEL from the values of AccelX, AccelY, AccelZ, SensorStatus, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-32.768000001 <= x0 <= 32.767000001):
                _out_of_range('IMU_ACCEL', 'AccelX', v0, -32.768, 32.767, 'm/s^2')
            r0 = round_half_even((x0 - 0.0) / 0.001)
            if not (-32768 <= r0 <= 32767):
                _out_of_range('IMU_ACCEL', 'AccelX', v0, -32.768, 32.767, 'm/s^2')
        else:
            if not (-32.768000001 <= v0 <= 32.767000001):
                _out_of_range('IMU_ACCEL', 'AccelX', v0, -32.768, 32.767, 'm/s^2')
            o0 = round((v0 - 0.0) / 0.001)
            if not (-32768 <= o0 <= 32767):
                _out_of_range('IMU_ACCEL', 'AccelX', v0, -32.768, 32.767, 'm/s^2')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-32.768000001 <= x1 <= 32.767000001):
                _out_of_range('IMU_ACCEL', 'AccelY', v1, -32.768, 32.767, 'm/s^2')
            r1 = round_half_even((x1 - 0.0) / 0.001)
            if not (-32768 <= r1 <= 32767):
                _out_of_range('IMU_ACCEL', 'AccelY', v1, -32.768, 32.767, 'm/s^2')
        else:
            if not (-32.768000001 <= v1 <= 32.767000001):
                _out_of_range('IMU_ACCEL', 'AccelY', v1, -32.768, 32.767, 'm/s^2')
            o1 = round((v1 - 0.0) / 0.001)
            if not (-32768 <= o1 <= 32767):
                _out_of_range('IMU_ACCEL', 'AccelY', v1, -32.768, 32.767, 'm/s^2')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-32.768000001 <= x2 <= 32.767000001):
                _out_of_range('IMU_ACCEL', 'AccelZ', v2, -32.768, 32.767, 'm/s^2')
            r2 = round_half_even((x2 - 0.0) / 0.001)
            if not (-32768 <= r2 <= 32767):
                _out_of_range('IMU_ACCEL', 'AccelZ', v2, -32.768, 32.767, 'm/s^2')
        else:
            if not (-32.768000001 <= v2 <= 32.767000001):
                _out_of_range('IMU_ACCEL', 'AccelZ', v2, -32.768, 32.767, 'm/s^2')
            o2 = round((v2 - 0.0) / 0.001)
            if not (-32768 <= o2 <= 32767):
                _out_of_range('IMU_ACCEL', 'AccelZ', v2, -32.768, 32.767, 'm/s^2')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 2:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 2.000001):
                _out_of_range('IMU_ACCEL', 'SensorStatus', v3, 0, 2, 'enum')
            o3 = round(v3)
            if not (0 <= o3 <= 255):
                _out_of_range('IMU_ACCEL', 'SensorStatus', v3, 0, 2, 'enum')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 255:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 255.000001):
                _out_of_range('IMU_ACCEL', 'Counter', v4, 0, 255, 'count')
            o4 = round(v4)
            if not (0 <= o4 <= 255):
                _out_of_range('IMU_ACCEL', 'Counter', v4, 0, 255, 'count')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 65535:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 65535.000001):
                _out_of_range('IMU_ACCEL', 'CRC', v5, 0, 65535, 'crc16')
            o5 = round(v5)
            if not (0 <= o5 <= 65535):
                _out_of_range('IMU_ACCEL', 'CRC', v5, 0, 65535, 'crc16')
            r5 = o5
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('AccelX', 'AccelY', 'AccelZ', 'SensorStatus', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, )))
        _not_a_number('IMU_ACCEL', values, ('AccelX', 'AccelY', 'AccelZ', 'SensorStatus', 'Counter', 'CRC'), exc)
    buf = bytearray(12)
    buf[0] = ((r0 & 65535)) & 0xFF
    buf[1] = (((r0 & 65535) >> 8)) & 0xFF
    buf[2] = ((r1 & 65535)) & 0xFF
    buf[3] = (((r1 & 65535) >> 8)) & 0xFF
    buf[4] = ((r2 & 65535)) & 0xFF
    buf[5] = (((r2 & 65535) >> 8)) & 0xFF
    buf[6] = ((r3 & 255)) & 0xFF
    buf[9] = ((r4 & 255)) & 0xFF
    buf[10] = ((r5 & 65535)) & 0xFF
    buf[11] = (((r5 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_IMU_ACCEL(values):
    """IMU_ACCEL from a mapping of every signal's value."""
    try:
        v0 = values['AccelX']
        v1 = values['AccelY']
        v2 = values['AccelZ']
        v3 = values['SensorStatus']
        v4 = values['Counter']
        v5 = values['CRC']
    except KeyError as missing:
        raise _missing('IMU_ACCEL', missing.args[0], ('AccelX', 'AccelY', 'AccelZ', 'SensorStatus', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('IMU_ACCEL', values) from None
    if len(values) != 6:
        _unknown('IMU_ACCEL', values, ('AccelX', 'AccelY', 'AccelZ', 'SensorStatus', 'Counter', 'CRC'))
    return encode_args_IMU_ACCEL(v0, v1, v2, v3, v4, v5, values)


def encode_IMU_ACCEL(values):
    """IMU_ACCEL from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_IMU_ACCEL(values))


def crc_ok_IMU_ACCEL(data):
    """The CRC in the last two bytes is that of the data ID 0x221 and the payload."""
    return len(data) == 12 and crc16(data, 10, 2202) == (data[10] | data[11] << 8)


# -- JOYSTICK: ID 0x222, 16 bytes, E2E ----------------------------------------------------


def decode_JOYSTICK(data):
    """The 16 data bytes of JOYSTICK as physical values."""
    if len(data) != 16:
        raise ValueError(f'JOYSTICK is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[1]
    r0 = r0 << 8 | b[0]
    r0 = (r0 ^ 32768) - 32768
    r1 = b[3]
    r1 = r1 << 8 | b[2]
    r1 = (r1 ^ 32768) - 32768
    r2 = b[5]
    r2 = r2 << 8 | b[4]
    r2 = (r2 ^ 32768) - 32768
    r3 = b[7]
    r3 = r3 << 8 | b[6]
    r3 = (r3 ^ 32768) - 32768
    r4 = b[9]
    r4 = r4 << 8 | b[8]
    r4 = (r4 ^ 32768) - 32768
    r5 = b[11]
    r5 = r5 << 8 | b[10]
    r5 = (r5 ^ 32768) - 32768
    r6 = b[12] & 3
    r7 = (b[12] >> 2) & 1
    r8 = (b[12] >> 3) & 1
    r9 = (b[12] >> 4) & 1
    r10 = b[13]
    r11 = b[15]
    r11 = r11 << 8 | b[14]
    return {'LinVelX': r0 * 0.0001, 'LinVelY': r1 * 0.0001, 'LinVelZ': r2 * 0.0001, 'AngVelX': r3 * 0.0001, 'AngVelY': r4 * 0.0001, 'AngVelZ': r5 * 0.0001, 'ModeRequest': r6, 'ControlSpace': r7, 'DeadMan': r8, 'EStopButton': r9, 'Counter': r10, 'CRC': r11}


def encode_args_JOYSTICK(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, values=None):
    """JOYSTICK from the values of LinVelX, LinVelY, LinVelZ, AngVelX, AngVelY, AngVelZ, ModeRequest, ControlSpace, DeadMan, EStopButton, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-3.2768000001 <= x0 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'LinVelX', v0, -3.2768, 3.2767, 'm/s')
            r0 = round_half_even((x0 - 0.0) / 0.0001)
            if not (-32768 <= r0 <= 32767):
                _out_of_range('JOYSTICK', 'LinVelX', v0, -3.2768, 3.2767, 'm/s')
        else:
            if not (-3.2768000001 <= v0 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'LinVelX', v0, -3.2768, 3.2767, 'm/s')
            o0 = round((v0 - 0.0) / 0.0001)
            if not (-32768 <= o0 <= 32767):
                _out_of_range('JOYSTICK', 'LinVelX', v0, -3.2768, 3.2767, 'm/s')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-3.2768000001 <= x1 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'LinVelY', v1, -3.2768, 3.2767, 'm/s')
            r1 = round_half_even((x1 - 0.0) / 0.0001)
            if not (-32768 <= r1 <= 32767):
                _out_of_range('JOYSTICK', 'LinVelY', v1, -3.2768, 3.2767, 'm/s')
        else:
            if not (-3.2768000001 <= v1 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'LinVelY', v1, -3.2768, 3.2767, 'm/s')
            o1 = round((v1 - 0.0) / 0.0001)
            if not (-32768 <= o1 <= 32767):
                _out_of_range('JOYSTICK', 'LinVelY', v1, -3.2768, 3.2767, 'm/s')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-3.2768000001 <= x2 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'LinVelZ', v2, -3.2768, 3.2767, 'm/s')
            r2 = round_half_even((x2 - 0.0) / 0.0001)
            if not (-32768 <= r2 <= 32767):
                _out_of_range('JOYSTICK', 'LinVelZ', v2, -3.2768, 3.2767, 'm/s')
        else:
            if not (-3.2768000001 <= v2 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'LinVelZ', v2, -3.2768, 3.2767, 'm/s')
            o2 = round((v2 - 0.0) / 0.0001)
            if not (-32768 <= o2 <= 32767):
                _out_of_range('JOYSTICK', 'LinVelZ', v2, -3.2768, 3.2767, 'm/s')
            r2 = o2
        if type(v3) is float:
            x3 = v3
            if not (-3.2768000001 <= x3 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'AngVelX', v3, -3.2768, 3.2767, 'rad/s')
            r3 = round_half_even((x3 - 0.0) / 0.0001)
            if not (-32768 <= r3 <= 32767):
                _out_of_range('JOYSTICK', 'AngVelX', v3, -3.2768, 3.2767, 'rad/s')
        else:
            if not (-3.2768000001 <= v3 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'AngVelX', v3, -3.2768, 3.2767, 'rad/s')
            o3 = round((v3 - 0.0) / 0.0001)
            if not (-32768 <= o3 <= 32767):
                _out_of_range('JOYSTICK', 'AngVelX', v3, -3.2768, 3.2767, 'rad/s')
            r3 = o3
        if type(v4) is float:
            x4 = v4
            if not (-3.2768000001 <= x4 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'AngVelY', v4, -3.2768, 3.2767, 'rad/s')
            r4 = round_half_even((x4 - 0.0) / 0.0001)
            if not (-32768 <= r4 <= 32767):
                _out_of_range('JOYSTICK', 'AngVelY', v4, -3.2768, 3.2767, 'rad/s')
        else:
            if not (-3.2768000001 <= v4 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'AngVelY', v4, -3.2768, 3.2767, 'rad/s')
            o4 = round((v4 - 0.0) / 0.0001)
            if not (-32768 <= o4 <= 32767):
                _out_of_range('JOYSTICK', 'AngVelY', v4, -3.2768, 3.2767, 'rad/s')
            r4 = o4
        if type(v5) is float:
            x5 = v5
            if not (-3.2768000001 <= x5 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'AngVelZ', v5, -3.2768, 3.2767, 'rad/s')
            r5 = round_half_even((x5 - 0.0) / 0.0001)
            if not (-32768 <= r5 <= 32767):
                _out_of_range('JOYSTICK', 'AngVelZ', v5, -3.2768, 3.2767, 'rad/s')
        else:
            if not (-3.2768000001 <= v5 <= 3.2767000001):
                _out_of_range('JOYSTICK', 'AngVelZ', v5, -3.2768, 3.2767, 'rad/s')
            o5 = round((v5 - 0.0) / 0.0001)
            if not (-32768 <= o5 <= 32767):
                _out_of_range('JOYSTICK', 'AngVelZ', v5, -3.2768, 3.2767, 'rad/s')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 3:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 3.000001):
                _out_of_range('JOYSTICK', 'ModeRequest', v6, 0, 3, 'enum')
            o6 = round(v6)
            if not (0 <= o6 <= 3):
                _out_of_range('JOYSTICK', 'ModeRequest', v6, 0, 3, 'enum')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('JOYSTICK', 'ControlSpace', v7, 0, 1, 'enum')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('JOYSTICK', 'ControlSpace', v7, 0, 1, 'enum')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('JOYSTICK', 'DeadMan', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('JOYSTICK', 'DeadMan', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('JOYSTICK', 'EStopButton', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('JOYSTICK', 'EStopButton', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 255:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 255.000001):
                _out_of_range('JOYSTICK', 'Counter', v10, 0, 255, 'count')
            o10 = round(v10)
            if not (0 <= o10 <= 255):
                _out_of_range('JOYSTICK', 'Counter', v10, 0, 255, 'count')
            r10 = o10
        if type(v11) is int and 0 <= v11 <= 65535:
            r11 = v11
        else:
            if not (-1e-06 <= v11 <= 65535.000001):
                _out_of_range('JOYSTICK', 'CRC', v11, 0, 65535, 'crc16')
            o11 = round(v11)
            if not (0 <= o11 <= 65535):
                _out_of_range('JOYSTICK', 'CRC', v11, 0, 65535, 'crc16')
            r11 = o11
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('LinVelX', 'LinVelY', 'LinVelZ', 'AngVelX', 'AngVelY', 'AngVelZ', 'ModeRequest', 'ControlSpace', 'DeadMan', 'EStopButton', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, )))
        _not_a_number('JOYSTICK', values, ('LinVelX', 'LinVelY', 'LinVelZ', 'AngVelX', 'AngVelY', 'AngVelZ', 'ModeRequest', 'ControlSpace', 'DeadMan', 'EStopButton', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 65535)) & 0xFF
    buf[1] = (((r0 & 65535) >> 8)) & 0xFF
    buf[2] = ((r1 & 65535)) & 0xFF
    buf[3] = (((r1 & 65535) >> 8)) & 0xFF
    buf[4] = ((r2 & 65535)) & 0xFF
    buf[5] = (((r2 & 65535) >> 8)) & 0xFF
    buf[6] = ((r3 & 65535)) & 0xFF
    buf[7] = (((r3 & 65535) >> 8)) & 0xFF
    buf[8] = ((r4 & 65535)) & 0xFF
    buf[9] = (((r4 & 65535) >> 8)) & 0xFF
    buf[10] = ((r5 & 65535)) & 0xFF
    buf[11] = (((r5 & 65535) >> 8)) & 0xFF
    buf[12] = ((r6 & 3) | ((r7 & 1) << 2) | ((r8 & 1) << 3) | ((r9 & 1) << 4)) & 0xFF
    buf[13] = ((r10 & 255)) & 0xFF
    buf[14] = ((r11 & 65535)) & 0xFF
    buf[15] = (((r11 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_JOYSTICK(values):
    """JOYSTICK from a mapping of every signal's value."""
    try:
        v0 = values['LinVelX']
        v1 = values['LinVelY']
        v2 = values['LinVelZ']
        v3 = values['AngVelX']
        v4 = values['AngVelY']
        v5 = values['AngVelZ']
        v6 = values['ModeRequest']
        v7 = values['ControlSpace']
        v8 = values['DeadMan']
        v9 = values['EStopButton']
        v10 = values['Counter']
        v11 = values['CRC']
    except KeyError as missing:
        raise _missing('JOYSTICK', missing.args[0], ('LinVelX', 'LinVelY', 'LinVelZ', 'AngVelX', 'AngVelY', 'AngVelZ', 'ModeRequest', 'ControlSpace', 'DeadMan', 'EStopButton', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('JOYSTICK', values) from None
    if len(values) != 12:
        _unknown('JOYSTICK', values, ('LinVelX', 'LinVelY', 'LinVelZ', 'AngVelX', 'AngVelY', 'AngVelZ', 'ModeRequest', 'ControlSpace', 'DeadMan', 'EStopButton', 'Counter', 'CRC'))
    return encode_args_JOYSTICK(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, values)


def encode_JOYSTICK(values):
    """JOYSTICK from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_JOYSTICK(values))


def crc_ok_JOYSTICK(data):
    """The CRC in the last two bytes is that of the data ID 0x222 and the payload."""
    return len(data) == 16 and crc16(data, 14, 24009) == (data[14] | data[15] << 8)


# -- HANDLE_WRENCH: ID 0x223, 16 bytes, E2E -----------------------------------------------


def decode_HANDLE_WRENCH(data):
    """The 16 data bytes of HANDLE_WRENCH as physical values."""
    if len(data) != 16:
        raise ValueError(f'HANDLE_WRENCH is 16 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[1]
    r0 = r0 << 8 | b[0]
    r0 = (r0 ^ 32768) - 32768
    r1 = b[3]
    r1 = r1 << 8 | b[2]
    r1 = (r1 ^ 32768) - 32768
    r2 = b[5]
    r2 = r2 << 8 | b[4]
    r2 = (r2 ^ 32768) - 32768
    r3 = b[7]
    r3 = r3 << 8 | b[6]
    r3 = (r3 ^ 32768) - 32768
    r4 = b[9]
    r4 = r4 << 8 | b[8]
    r4 = (r4 ^ 32768) - 32768
    r5 = b[11]
    r5 = r5 << 8 | b[10]
    r5 = (r5 ^ 32768) - 32768
    r6 = b[12]
    r7 = b[13]
    r8 = b[15]
    r8 = r8 << 8 | b[14]
    return {'ForceX': r0 * 0.02, 'ForceY': r1 * 0.02, 'ForceZ': r2 * 0.02, 'TorqueX': r3 * 0.002, 'TorqueY': r4 * 0.002, 'TorqueZ': r5 * 0.002, 'SensorStatus': r6, 'Counter': r7, 'CRC': r8}


def encode_args_HANDLE_WRENCH(v0, v1, v2, v3, v4, v5, v6, v7, v8, values=None):
    """HANDLE_WRENCH from the values of ForceX, ForceY, ForceZ, TorqueX, TorqueY, TorqueZ, SensorStatus, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-655.36000002 <= x0 <= 655.34000002):
                _out_of_range('HANDLE_WRENCH', 'ForceX', v0, -655.36, 655.34, 'N')
            r0 = round_half_even((x0 - 0.0) / 0.02)
            if not (-32768 <= r0 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'ForceX', v0, -655.36, 655.34, 'N')
        else:
            if not (-655.36000002 <= v0 <= 655.34000002):
                _out_of_range('HANDLE_WRENCH', 'ForceX', v0, -655.36, 655.34, 'N')
            o0 = round((v0 - 0.0) / 0.02)
            if not (-32768 <= o0 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'ForceX', v0, -655.36, 655.34, 'N')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-655.36000002 <= x1 <= 655.34000002):
                _out_of_range('HANDLE_WRENCH', 'ForceY', v1, -655.36, 655.34, 'N')
            r1 = round_half_even((x1 - 0.0) / 0.02)
            if not (-32768 <= r1 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'ForceY', v1, -655.36, 655.34, 'N')
        else:
            if not (-655.36000002 <= v1 <= 655.34000002):
                _out_of_range('HANDLE_WRENCH', 'ForceY', v1, -655.36, 655.34, 'N')
            o1 = round((v1 - 0.0) / 0.02)
            if not (-32768 <= o1 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'ForceY', v1, -655.36, 655.34, 'N')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-655.36000002 <= x2 <= 655.34000002):
                _out_of_range('HANDLE_WRENCH', 'ForceZ', v2, -655.36, 655.34, 'N')
            r2 = round_half_even((x2 - 0.0) / 0.02)
            if not (-32768 <= r2 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'ForceZ', v2, -655.36, 655.34, 'N')
        else:
            if not (-655.36000002 <= v2 <= 655.34000002):
                _out_of_range('HANDLE_WRENCH', 'ForceZ', v2, -655.36, 655.34, 'N')
            o2 = round((v2 - 0.0) / 0.02)
            if not (-32768 <= o2 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'ForceZ', v2, -655.36, 655.34, 'N')
            r2 = o2
        if type(v3) is float:
            x3 = v3
            if not (-65.536000002 <= x3 <= 65.534000002):
                _out_of_range('HANDLE_WRENCH', 'TorqueX', v3, -65.536, 65.534, 'Nm')
            r3 = round_half_even((x3 - 0.0) / 0.002)
            if not (-32768 <= r3 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'TorqueX', v3, -65.536, 65.534, 'Nm')
        else:
            if not (-65.536000002 <= v3 <= 65.534000002):
                _out_of_range('HANDLE_WRENCH', 'TorqueX', v3, -65.536, 65.534, 'Nm')
            o3 = round((v3 - 0.0) / 0.002)
            if not (-32768 <= o3 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'TorqueX', v3, -65.536, 65.534, 'Nm')
            r3 = o3
        if type(v4) is float:
            x4 = v4
            if not (-65.536000002 <= x4 <= 65.534000002):
                _out_of_range('HANDLE_WRENCH', 'TorqueY', v4, -65.536, 65.534, 'Nm')
            r4 = round_half_even((x4 - 0.0) / 0.002)
            if not (-32768 <= r4 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'TorqueY', v4, -65.536, 65.534, 'Nm')
        else:
            if not (-65.536000002 <= v4 <= 65.534000002):
                _out_of_range('HANDLE_WRENCH', 'TorqueY', v4, -65.536, 65.534, 'Nm')
            o4 = round((v4 - 0.0) / 0.002)
            if not (-32768 <= o4 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'TorqueY', v4, -65.536, 65.534, 'Nm')
            r4 = o4
        if type(v5) is float:
            x5 = v5
            if not (-65.536000002 <= x5 <= 65.534000002):
                _out_of_range('HANDLE_WRENCH', 'TorqueZ', v5, -65.536, 65.534, 'Nm')
            r5 = round_half_even((x5 - 0.0) / 0.002)
            if not (-32768 <= r5 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'TorqueZ', v5, -65.536, 65.534, 'Nm')
        else:
            if not (-65.536000002 <= v5 <= 65.534000002):
                _out_of_range('HANDLE_WRENCH', 'TorqueZ', v5, -65.536, 65.534, 'Nm')
            o5 = round((v5 - 0.0) / 0.002)
            if not (-32768 <= o5 <= 32767):
                _out_of_range('HANDLE_WRENCH', 'TorqueZ', v5, -65.536, 65.534, 'Nm')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 2:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 2.000001):
                _out_of_range('HANDLE_WRENCH', 'SensorStatus', v6, 0, 2, 'enum')
            o6 = round(v6)
            if not (0 <= o6 <= 255):
                _out_of_range('HANDLE_WRENCH', 'SensorStatus', v6, 0, 2, 'enum')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 255:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 255.000001):
                _out_of_range('HANDLE_WRENCH', 'Counter', v7, 0, 255, 'count')
            o7 = round(v7)
            if not (0 <= o7 <= 255):
                _out_of_range('HANDLE_WRENCH', 'Counter', v7, 0, 255, 'count')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 65535:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 65535.000001):
                _out_of_range('HANDLE_WRENCH', 'CRC', v8, 0, 65535, 'crc16')
            o8 = round(v8)
            if not (0 <= o8 <= 65535):
                _out_of_range('HANDLE_WRENCH', 'CRC', v8, 0, 65535, 'crc16')
            r8 = o8
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, )))
        _not_a_number('HANDLE_WRENCH', values, ('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC'), exc)
    buf = bytearray(16)
    buf[0] = ((r0 & 65535)) & 0xFF
    buf[1] = (((r0 & 65535) >> 8)) & 0xFF
    buf[2] = ((r1 & 65535)) & 0xFF
    buf[3] = (((r1 & 65535) >> 8)) & 0xFF
    buf[4] = ((r2 & 65535)) & 0xFF
    buf[5] = (((r2 & 65535) >> 8)) & 0xFF
    buf[6] = ((r3 & 65535)) & 0xFF
    buf[7] = (((r3 & 65535) >> 8)) & 0xFF
    buf[8] = ((r4 & 65535)) & 0xFF
    buf[9] = (((r4 & 65535) >> 8)) & 0xFF
    buf[10] = ((r5 & 65535)) & 0xFF
    buf[11] = (((r5 & 65535) >> 8)) & 0xFF
    buf[12] = ((r6 & 255)) & 0xFF
    buf[13] = ((r7 & 255)) & 0xFF
    buf[14] = ((r8 & 65535)) & 0xFF
    buf[15] = (((r8 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_HANDLE_WRENCH(values):
    """HANDLE_WRENCH from a mapping of every signal's value."""
    try:
        v0 = values['ForceX']
        v1 = values['ForceY']
        v2 = values['ForceZ']
        v3 = values['TorqueX']
        v4 = values['TorqueY']
        v5 = values['TorqueZ']
        v6 = values['SensorStatus']
        v7 = values['Counter']
        v8 = values['CRC']
    except KeyError as missing:
        raise _missing('HANDLE_WRENCH', missing.args[0], ('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('HANDLE_WRENCH', values) from None
    if len(values) != 9:
        _unknown('HANDLE_WRENCH', values, ('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC'))
    return encode_args_HANDLE_WRENCH(v0, v1, v2, v3, v4, v5, v6, v7, v8, values)


def encode_HANDLE_WRENCH(values):
    """HANDLE_WRENCH from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HANDLE_WRENCH(values))


def crc_ok_HANDLE_WRENCH(data):
    """The CRC in the last two bytes is that of the data ID 0x223 and the payload."""
    return len(data) == 16 and crc16(data, 14, 28408) == (data[14] | data[15] << 8)


# -- FT_WRENCH: ID 0x224, 24 bytes, E2E ---------------------------------------------------


def decode_FT_WRENCH(data):
    """The 24 data bytes of FT_WRENCH as physical values."""
    if len(data) != 24:
        raise ValueError(f'FT_WRENCH is 24 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[2]
    r0 = (r0 << 8 | b[1]) << 8 | b[0]
    r0 = (r0 ^ 8388608) - 8388608
    r1 = b[5]
    r1 = (r1 << 8 | b[4]) << 8 | b[3]
    r1 = (r1 ^ 8388608) - 8388608
    r2 = b[8]
    r2 = (r2 << 8 | b[7]) << 8 | b[6]
    r2 = (r2 ^ 8388608) - 8388608
    r3 = b[11]
    r3 = (r3 << 8 | b[10]) << 8 | b[9]
    r3 = (r3 ^ 8388608) - 8388608
    r4 = b[14]
    r4 = (r4 << 8 | b[13]) << 8 | b[12]
    r4 = (r4 ^ 8388608) - 8388608
    r5 = b[17]
    r5 = (r5 << 8 | b[16]) << 8 | b[15]
    r5 = (r5 ^ 8388608) - 8388608
    r6 = b[18]
    r7 = b[21]
    r8 = b[23]
    r8 = r8 << 8 | b[22]
    return {'ForceX': r0 * 0.02, 'ForceY': r1 * 0.02, 'ForceZ': r2 * 0.02, 'TorqueX': r3 * 0.01, 'TorqueY': r4 * 0.01, 'TorqueZ': r5 * 0.01, 'SensorStatus': r6, 'Counter': r7, 'CRC': r8}


def encode_args_FT_WRENCH(v0, v1, v2, v3, v4, v5, v6, v7, v8, values=None):
    """FT_WRENCH from the values of ForceX, ForceY, ForceZ, TorqueX, TorqueY, TorqueZ, SensorStatus, Counter, CRC, in that order."""
    try:
        if type(v0) is float:
            x0 = v0
            if not (-167772.16000002 <= x0 <= 167772.14000002):
                _out_of_range('FT_WRENCH', 'ForceX', v0, -167772.16, 167772.14, 'N')
            r0 = round_half_even((x0 - 0.0) / 0.02)
            if not (-8388608 <= r0 <= 8388607):
                _out_of_range('FT_WRENCH', 'ForceX', v0, -167772.16, 167772.14, 'N')
        else:
            if not (-167772.16000002 <= v0 <= 167772.14000002):
                _out_of_range('FT_WRENCH', 'ForceX', v0, -167772.16, 167772.14, 'N')
            o0 = round((v0 - 0.0) / 0.02)
            if not (-8388608 <= o0 <= 8388607):
                _out_of_range('FT_WRENCH', 'ForceX', v0, -167772.16, 167772.14, 'N')
            r0 = o0
        if type(v1) is float:
            x1 = v1
            if not (-167772.16000002 <= x1 <= 167772.14000002):
                _out_of_range('FT_WRENCH', 'ForceY', v1, -167772.16, 167772.14, 'N')
            r1 = round_half_even((x1 - 0.0) / 0.02)
            if not (-8388608 <= r1 <= 8388607):
                _out_of_range('FT_WRENCH', 'ForceY', v1, -167772.16, 167772.14, 'N')
        else:
            if not (-167772.16000002 <= v1 <= 167772.14000002):
                _out_of_range('FT_WRENCH', 'ForceY', v1, -167772.16, 167772.14, 'N')
            o1 = round((v1 - 0.0) / 0.02)
            if not (-8388608 <= o1 <= 8388607):
                _out_of_range('FT_WRENCH', 'ForceY', v1, -167772.16, 167772.14, 'N')
            r1 = o1
        if type(v2) is float:
            x2 = v2
            if not (-167772.16000002 <= x2 <= 167772.14000002):
                _out_of_range('FT_WRENCH', 'ForceZ', v2, -167772.16, 167772.14, 'N')
            r2 = round_half_even((x2 - 0.0) / 0.02)
            if not (-8388608 <= r2 <= 8388607):
                _out_of_range('FT_WRENCH', 'ForceZ', v2, -167772.16, 167772.14, 'N')
        else:
            if not (-167772.16000002 <= v2 <= 167772.14000002):
                _out_of_range('FT_WRENCH', 'ForceZ', v2, -167772.16, 167772.14, 'N')
            o2 = round((v2 - 0.0) / 0.02)
            if not (-8388608 <= o2 <= 8388607):
                _out_of_range('FT_WRENCH', 'ForceZ', v2, -167772.16, 167772.14, 'N')
            r2 = o2
        if type(v3) is float:
            x3 = v3
            if not (-83886.08000001 <= x3 <= 83886.07000001):
                _out_of_range('FT_WRENCH', 'TorqueX', v3, -83886.08, 83886.07, 'Nm')
            r3 = round_half_even((x3 - 0.0) / 0.01)
            if not (-8388608 <= r3 <= 8388607):
                _out_of_range('FT_WRENCH', 'TorqueX', v3, -83886.08, 83886.07, 'Nm')
        else:
            if not (-83886.08000001 <= v3 <= 83886.07000001):
                _out_of_range('FT_WRENCH', 'TorqueX', v3, -83886.08, 83886.07, 'Nm')
            o3 = round((v3 - 0.0) / 0.01)
            if not (-8388608 <= o3 <= 8388607):
                _out_of_range('FT_WRENCH', 'TorqueX', v3, -83886.08, 83886.07, 'Nm')
            r3 = o3
        if type(v4) is float:
            x4 = v4
            if not (-83886.08000001 <= x4 <= 83886.07000001):
                _out_of_range('FT_WRENCH', 'TorqueY', v4, -83886.08, 83886.07, 'Nm')
            r4 = round_half_even((x4 - 0.0) / 0.01)
            if not (-8388608 <= r4 <= 8388607):
                _out_of_range('FT_WRENCH', 'TorqueY', v4, -83886.08, 83886.07, 'Nm')
        else:
            if not (-83886.08000001 <= v4 <= 83886.07000001):
                _out_of_range('FT_WRENCH', 'TorqueY', v4, -83886.08, 83886.07, 'Nm')
            o4 = round((v4 - 0.0) / 0.01)
            if not (-8388608 <= o4 <= 8388607):
                _out_of_range('FT_WRENCH', 'TorqueY', v4, -83886.08, 83886.07, 'Nm')
            r4 = o4
        if type(v5) is float:
            x5 = v5
            if not (-83886.08000001 <= x5 <= 83886.07000001):
                _out_of_range('FT_WRENCH', 'TorqueZ', v5, -83886.08, 83886.07, 'Nm')
            r5 = round_half_even((x5 - 0.0) / 0.01)
            if not (-8388608 <= r5 <= 8388607):
                _out_of_range('FT_WRENCH', 'TorqueZ', v5, -83886.08, 83886.07, 'Nm')
        else:
            if not (-83886.08000001 <= v5 <= 83886.07000001):
                _out_of_range('FT_WRENCH', 'TorqueZ', v5, -83886.08, 83886.07, 'Nm')
            o5 = round((v5 - 0.0) / 0.01)
            if not (-8388608 <= o5 <= 8388607):
                _out_of_range('FT_WRENCH', 'TorqueZ', v5, -83886.08, 83886.07, 'Nm')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 2:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 2.000001):
                _out_of_range('FT_WRENCH', 'SensorStatus', v6, 0, 2, 'enum')
            o6 = round(v6)
            if not (0 <= o6 <= 255):
                _out_of_range('FT_WRENCH', 'SensorStatus', v6, 0, 2, 'enum')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 255:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 255.000001):
                _out_of_range('FT_WRENCH', 'Counter', v7, 0, 255, 'count')
            o7 = round(v7)
            if not (0 <= o7 <= 255):
                _out_of_range('FT_WRENCH', 'Counter', v7, 0, 255, 'count')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 65535:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 65535.000001):
                _out_of_range('FT_WRENCH', 'CRC', v8, 0, 65535, 'crc16')
            o8 = round(v8)
            if not (0 <= o8 <= 65535):
                _out_of_range('FT_WRENCH', 'CRC', v8, 0, 65535, 'crc16')
            r8 = o8
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, )))
        _not_a_number('FT_WRENCH', values, ('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC'), exc)
    buf = bytearray(24)
    buf[0] = ((r0 & 16777215)) & 0xFF
    buf[1] = (((r0 & 16777215) >> 8)) & 0xFF
    buf[2] = (((r0 & 16777215) >> 16)) & 0xFF
    buf[3] = ((r1 & 16777215)) & 0xFF
    buf[4] = (((r1 & 16777215) >> 8)) & 0xFF
    buf[5] = (((r1 & 16777215) >> 16)) & 0xFF
    buf[6] = ((r2 & 16777215)) & 0xFF
    buf[7] = (((r2 & 16777215) >> 8)) & 0xFF
    buf[8] = (((r2 & 16777215) >> 16)) & 0xFF
    buf[9] = ((r3 & 16777215)) & 0xFF
    buf[10] = (((r3 & 16777215) >> 8)) & 0xFF
    buf[11] = (((r3 & 16777215) >> 16)) & 0xFF
    buf[12] = ((r4 & 16777215)) & 0xFF
    buf[13] = (((r4 & 16777215) >> 8)) & 0xFF
    buf[14] = (((r4 & 16777215) >> 16)) & 0xFF
    buf[15] = ((r5 & 16777215)) & 0xFF
    buf[16] = (((r5 & 16777215) >> 8)) & 0xFF
    buf[17] = (((r5 & 16777215) >> 16)) & 0xFF
    buf[18] = ((r6 & 255)) & 0xFF
    buf[21] = ((r7 & 255)) & 0xFF
    buf[22] = ((r8 & 65535)) & 0xFF
    buf[23] = (((r8 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_FT_WRENCH(values):
    """FT_WRENCH from a mapping of every signal's value."""
    try:
        v0 = values['ForceX']
        v1 = values['ForceY']
        v2 = values['ForceZ']
        v3 = values['TorqueX']
        v4 = values['TorqueY']
        v5 = values['TorqueZ']
        v6 = values['SensorStatus']
        v7 = values['Counter']
        v8 = values['CRC']
    except KeyError as missing:
        raise _missing('FT_WRENCH', missing.args[0], ('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('FT_WRENCH', values) from None
    if len(values) != 9:
        _unknown('FT_WRENCH', values, ('ForceX', 'ForceY', 'ForceZ', 'TorqueX', 'TorqueY', 'TorqueZ', 'SensorStatus', 'Counter', 'CRC'))
    return encode_args_FT_WRENCH(v0, v1, v2, v3, v4, v5, v6, v7, v8, values)


def encode_FT_WRENCH(values):
    """FT_WRENCH from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_FT_WRENCH(values))


def crc_ok_FT_WRENCH(data):
    """The CRC in the last two bytes is that of the data ID 0x224 and the payload."""
    return len(data) == 24 and crc16(data, 22, 63343) == (data[22] | data[23] << 8)


# -- CTRL_STATUS: ID 0x281, 12 bytes, E2E -------------------------------------------------


def decode_CTRL_STATUS(data):
    """The 12 data bytes of CTRL_STATUS as physical values."""
    if len(data) != 12:
        raise ValueError(f'CTRL_STATUS is 12 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[4]
    r1 = ((r1 << 8 | b[3]) << 8 | b[2]) << 8 | b[1]
    r2 = b[5] & 1
    r3 = (b[5] >> 1) & 1
    r4 = (b[5] >> 2) & 1
    r5 = (b[5] >> 3) & 1
    r6 = (b[5] >> 4) & 1
    r7 = (b[5] >> 5) & 1
    r8 = (b[5] >> 6) & 1
    r9 = (b[5] >> 7)
    r10 = b[6]
    r11 = b[8]
    r11 = r11 << 8 | b[7]
    r12 = b[9]
    r13 = b[11]
    r13 = r13 << 8 | b[10]
    return {'Mode': r0, 'Cycle': r1, 'FaultStaleFeedback': r2, 'FaultHeartbeat': r3, 'FaultEStop': r4, 'FaultE2E': r5, 'FaultDrive': r6, 'FaultOverrun': r7, 'FaultLimit': r8, 'FaultContact': r9, 'FrictionMode': r10, 'TrackingError': r11 * 0.0001, 'Counter': r12, 'CRC': r13}


def encode_args_CTRL_STATUS(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values=None):
    """CTRL_STATUS from the values of Mode, Cycle, FaultStaleFeedback, FaultHeartbeat, FaultEStop, FaultE2E, FaultDrive, FaultOverrun, FaultLimit, FaultContact, FrictionMode, TrackingError, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 5:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 5.000001):
                _out_of_range('CTRL_STATUS', 'Mode', v0, 0, 5, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('CTRL_STATUS', 'Mode', v0, 0, 5, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 4294967295:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 4294967295.000001):
                _out_of_range('CTRL_STATUS', 'Cycle', v1, 0, 4294967295, 'cycle')
            o1 = round(v1)
            if not (0 <= o1 <= 4294967295):
                _out_of_range('CTRL_STATUS', 'Cycle', v1, 0, 4294967295, 'cycle')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 1:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultStaleFeedback', v2, 0, 1, 'bool')
            o2 = round(v2)
            if not (0 <= o2 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultStaleFeedback', v2, 0, 1, 'bool')
            r2 = o2
        if type(v3) is int and 0 <= v3 <= 1:
            r3 = v3
        else:
            if not (-1e-06 <= v3 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultHeartbeat', v3, 0, 1, 'bool')
            o3 = round(v3)
            if not (0 <= o3 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultHeartbeat', v3, 0, 1, 'bool')
            r3 = o3
        if type(v4) is int and 0 <= v4 <= 1:
            r4 = v4
        else:
            if not (-1e-06 <= v4 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultEStop', v4, 0, 1, 'bool')
            o4 = round(v4)
            if not (0 <= o4 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultEStop', v4, 0, 1, 'bool')
            r4 = o4
        if type(v5) is int and 0 <= v5 <= 1:
            r5 = v5
        else:
            if not (-1e-06 <= v5 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultE2E', v5, 0, 1, 'bool')
            o5 = round(v5)
            if not (0 <= o5 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultE2E', v5, 0, 1, 'bool')
            r5 = o5
        if type(v6) is int and 0 <= v6 <= 1:
            r6 = v6
        else:
            if not (-1e-06 <= v6 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultDrive', v6, 0, 1, 'bool')
            o6 = round(v6)
            if not (0 <= o6 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultDrive', v6, 0, 1, 'bool')
            r6 = o6
        if type(v7) is int and 0 <= v7 <= 1:
            r7 = v7
        else:
            if not (-1e-06 <= v7 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultOverrun', v7, 0, 1, 'bool')
            o7 = round(v7)
            if not (0 <= o7 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultOverrun', v7, 0, 1, 'bool')
            r7 = o7
        if type(v8) is int and 0 <= v8 <= 1:
            r8 = v8
        else:
            if not (-1e-06 <= v8 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultLimit', v8, 0, 1, 'bool')
            o8 = round(v8)
            if not (0 <= o8 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultLimit', v8, 0, 1, 'bool')
            r8 = o8
        if type(v9) is int and 0 <= v9 <= 1:
            r9 = v9
        else:
            if not (-1e-06 <= v9 <= 1.000001):
                _out_of_range('CTRL_STATUS', 'FaultContact', v9, 0, 1, 'bool')
            o9 = round(v9)
            if not (0 <= o9 <= 1):
                _out_of_range('CTRL_STATUS', 'FaultContact', v9, 0, 1, 'bool')
            r9 = o9
        if type(v10) is int and 0 <= v10 <= 2:
            r10 = v10
        else:
            if not (-1e-06 <= v10 <= 2.000001):
                _out_of_range('CTRL_STATUS', 'FrictionMode', v10, 0, 2, 'enum')
            o10 = round(v10)
            if not (0 <= o10 <= 255):
                _out_of_range('CTRL_STATUS', 'FrictionMode', v10, 0, 2, 'enum')
            r10 = o10
        if type(v11) is float:
            x11 = v11
            if not (-1e-10 <= x11 <= 6.5535000001):
                _out_of_range('CTRL_STATUS', 'TrackingError', v11, 0, 6.5535, 'm')
            r11 = round_half_even((x11 - 0.0) / 0.0001)
            if not (0 <= r11 <= 65535):
                _out_of_range('CTRL_STATUS', 'TrackingError', v11, 0, 6.5535, 'm')
        else:
            if not (-1e-10 <= v11 <= 6.5535000001):
                _out_of_range('CTRL_STATUS', 'TrackingError', v11, 0, 6.5535, 'm')
            o11 = round((v11 - 0.0) / 0.0001)
            if not (0 <= o11 <= 65535):
                _out_of_range('CTRL_STATUS', 'TrackingError', v11, 0, 6.5535, 'm')
            r11 = o11
        if type(v12) is int and 0 <= v12 <= 255:
            r12 = v12
        else:
            if not (-1e-06 <= v12 <= 255.000001):
                _out_of_range('CTRL_STATUS', 'Counter', v12, 0, 255, 'count')
            o12 = round(v12)
            if not (0 <= o12 <= 255):
                _out_of_range('CTRL_STATUS', 'Counter', v12, 0, 255, 'count')
            r12 = o12
        if type(v13) is int and 0 <= v13 <= 65535:
            r13 = v13
        else:
            if not (-1e-06 <= v13 <= 65535.000001):
                _out_of_range('CTRL_STATUS', 'CRC', v13, 0, 65535, 'crc16')
            o13 = round(v13)
            if not (0 <= o13 <= 65535):
                _out_of_range('CTRL_STATUS', 'CRC', v13, 0, 65535, 'crc16')
            r13 = o13
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Mode', 'Cycle', 'FaultStaleFeedback', 'FaultHeartbeat', 'FaultEStop', 'FaultE2E', 'FaultDrive', 'FaultOverrun', 'FaultLimit', 'FaultContact', 'FrictionMode', 'TrackingError', 'Counter', 'CRC'), (v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, )))
        _not_a_number('CTRL_STATUS', values, ('Mode', 'Cycle', 'FaultStaleFeedback', 'FaultHeartbeat', 'FaultEStop', 'FaultE2E', 'FaultDrive', 'FaultOverrun', 'FaultLimit', 'FaultContact', 'FrictionMode', 'TrackingError', 'Counter', 'CRC'), exc)
    buf = bytearray(12)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 4294967295)) & 0xFF
    buf[2] = (((r1 & 4294967295) >> 8)) & 0xFF
    buf[3] = (((r1 & 4294967295) >> 16)) & 0xFF
    buf[4] = (((r1 & 4294967295) >> 24)) & 0xFF
    buf[5] = ((r2 & 1) | ((r3 & 1) << 1) | ((r4 & 1) << 2) | ((r5 & 1) << 3) | ((r6 & 1) << 4) | ((r7 & 1) << 5) | ((r8 & 1) << 6) | ((r9 & 1) << 7)) & 0xFF
    buf[6] = ((r10 & 255)) & 0xFF
    buf[7] = ((r11 & 65535)) & 0xFF
    buf[8] = (((r11 & 65535) >> 8)) & 0xFF
    buf[9] = ((r12 & 255)) & 0xFF
    buf[10] = ((r13 & 65535)) & 0xFF
    buf[11] = (((r13 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_CTRL_STATUS(values):
    """CTRL_STATUS from a mapping of every signal's value."""
    try:
        v0 = values['Mode']
        v1 = values['Cycle']
        v2 = values['FaultStaleFeedback']
        v3 = values['FaultHeartbeat']
        v4 = values['FaultEStop']
        v5 = values['FaultE2E']
        v6 = values['FaultDrive']
        v7 = values['FaultOverrun']
        v8 = values['FaultLimit']
        v9 = values['FaultContact']
        v10 = values['FrictionMode']
        v11 = values['TrackingError']
        v12 = values['Counter']
        v13 = values['CRC']
    except KeyError as missing:
        raise _missing('CTRL_STATUS', missing.args[0], ('Mode', 'Cycle', 'FaultStaleFeedback', 'FaultHeartbeat', 'FaultEStop', 'FaultE2E', 'FaultDrive', 'FaultOverrun', 'FaultLimit', 'FaultContact', 'FrictionMode', 'TrackingError', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('CTRL_STATUS', values) from None
    if len(values) != 14:
        _unknown('CTRL_STATUS', values, ('Mode', 'Cycle', 'FaultStaleFeedback', 'FaultHeartbeat', 'FaultEStop', 'FaultE2E', 'FaultDrive', 'FaultOverrun', 'FaultLimit', 'FaultContact', 'FrictionMode', 'TrackingError', 'Counter', 'CRC'))
    return encode_args_CTRL_STATUS(v0, v1, v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, values)


def encode_CTRL_STATUS(values):
    """CTRL_STATUS from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_CTRL_STATUS(values))


def crc_ok_CTRL_STATUS(data):
    """The CRC in the last two bytes is that of the data ID 0x281 and the payload."""
    return len(data) == 12 and crc16(data, 10, 5604) == (data[10] | data[11] << 8)


# -- DRIVE_CMD_LA_A: ID 0x311, 4 bytes, E2E ----------------------------------------------


def decode_DRIVE_CMD_LA_A(data):
    """The 4 data bytes of DRIVE_CMD_LA_A as physical values."""
    if len(data) != 4:
        raise ValueError(f'DRIVE_CMD_LA_A is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    r2 = b[3]
    r2 = r2 << 8 | b[2]
    return {'Command': r0, 'Counter': r1, 'CRC': r2}


def encode_args_DRIVE_CMD_LA_A(v0, v1, v2, values=None):
    """DRIVE_CMD_LA_A from the values of Command, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 1 <= v0 <= 3:
            r0 = v0
        else:
            if not (0.999999 <= v0 <= 3.000001):
                _out_of_range('DRIVE_CMD_LA_A', 'Command', v0, 1, 3, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('DRIVE_CMD_LA_A', 'Command', v0, 1, 3, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('DRIVE_CMD_LA_A', 'Counter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('DRIVE_CMD_LA_A', 'Counter', v1, 0, 255, 'count')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 65535:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 65535.000001):
                _out_of_range('DRIVE_CMD_LA_A', 'CRC', v2, 0, 65535, 'crc16')
            o2 = round(v2)
            if not (0 <= o2 <= 65535):
                _out_of_range('DRIVE_CMD_LA_A', 'CRC', v2, 0, 65535, 'crc16')
            r2 = o2
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Command', 'Counter', 'CRC'), (v0, v1, v2, )))
        _not_a_number('DRIVE_CMD_LA_A', values, ('Command', 'Counter', 'CRC'), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 65535)) & 0xFF
    buf[3] = (((r2 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_DRIVE_CMD_LA_A(values):
    """DRIVE_CMD_LA_A from a mapping of every signal's value."""
    try:
        v0 = values['Command']
        v1 = values['Counter']
        v2 = values['CRC']
    except KeyError as missing:
        raise _missing('DRIVE_CMD_LA_A', missing.args[0], ('Command', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('DRIVE_CMD_LA_A', values) from None
    if len(values) != 3:
        _unknown('DRIVE_CMD_LA_A', values, ('Command', 'Counter', 'CRC'))
    return encode_args_DRIVE_CMD_LA_A(v0, v1, v2, values)


def encode_DRIVE_CMD_LA_A(values):
    """DRIVE_CMD_LA_A from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_DRIVE_CMD_LA_A(values))


def crc_ok_DRIVE_CMD_LA_A(data):
    """The CRC in the last two bytes is that of the data ID 0x311 and the payload."""
    return len(data) == 4 and crc16(data, 2, 7470) == (data[2] | data[3] << 8)


# -- DRIVE_CMD_LA_B: ID 0x312, 4 bytes, E2E ----------------------------------------------


def decode_DRIVE_CMD_LA_B(data):
    """The 4 data bytes of DRIVE_CMD_LA_B as physical values."""
    if len(data) != 4:
        raise ValueError(f'DRIVE_CMD_LA_B is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    r2 = b[3]
    r2 = r2 << 8 | b[2]
    return {'Command': r0, 'Counter': r1, 'CRC': r2}


def encode_args_DRIVE_CMD_LA_B(v0, v1, v2, values=None):
    """DRIVE_CMD_LA_B from the values of Command, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 1 <= v0 <= 3:
            r0 = v0
        else:
            if not (0.999999 <= v0 <= 3.000001):
                _out_of_range('DRIVE_CMD_LA_B', 'Command', v0, 1, 3, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('DRIVE_CMD_LA_B', 'Command', v0, 1, 3, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('DRIVE_CMD_LA_B', 'Counter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('DRIVE_CMD_LA_B', 'Counter', v1, 0, 255, 'count')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 65535:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 65535.000001):
                _out_of_range('DRIVE_CMD_LA_B', 'CRC', v2, 0, 65535, 'crc16')
            o2 = round(v2)
            if not (0 <= o2 <= 65535):
                _out_of_range('DRIVE_CMD_LA_B', 'CRC', v2, 0, 65535, 'crc16')
            r2 = o2
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Command', 'Counter', 'CRC'), (v0, v1, v2, )))
        _not_a_number('DRIVE_CMD_LA_B', values, ('Command', 'Counter', 'CRC'), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 65535)) & 0xFF
    buf[3] = (((r2 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_DRIVE_CMD_LA_B(values):
    """DRIVE_CMD_LA_B from a mapping of every signal's value."""
    try:
        v0 = values['Command']
        v1 = values['Counter']
        v2 = values['CRC']
    except KeyError as missing:
        raise _missing('DRIVE_CMD_LA_B', missing.args[0], ('Command', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('DRIVE_CMD_LA_B', values) from None
    if len(values) != 3:
        _unknown('DRIVE_CMD_LA_B', values, ('Command', 'Counter', 'CRC'))
    return encode_args_DRIVE_CMD_LA_B(v0, v1, v2, values)


def encode_DRIVE_CMD_LA_B(values):
    """DRIVE_CMD_LA_B from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_DRIVE_CMD_LA_B(values))


def crc_ok_DRIVE_CMD_LA_B(data):
    """The CRC in the last two bytes is that of the data ID 0x312 and the payload."""
    return len(data) == 4 and crc16(data, 2, 18557) == (data[2] | data[3] << 8)


# -- DRIVE_CMD_LA_J3: ID 0x313, 4 bytes, E2E ---------------------------------------------


def decode_DRIVE_CMD_LA_J3(data):
    """The 4 data bytes of DRIVE_CMD_LA_J3 as physical values."""
    if len(data) != 4:
        raise ValueError(f'DRIVE_CMD_LA_J3 is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    r2 = b[3]
    r2 = r2 << 8 | b[2]
    return {'Command': r0, 'Counter': r1, 'CRC': r2}


def encode_args_DRIVE_CMD_LA_J3(v0, v1, v2, values=None):
    """DRIVE_CMD_LA_J3 from the values of Command, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 1 <= v0 <= 3:
            r0 = v0
        else:
            if not (0.999999 <= v0 <= 3.000001):
                _out_of_range('DRIVE_CMD_LA_J3', 'Command', v0, 1, 3, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('DRIVE_CMD_LA_J3', 'Command', v0, 1, 3, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('DRIVE_CMD_LA_J3', 'Counter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('DRIVE_CMD_LA_J3', 'Counter', v1, 0, 255, 'count')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 65535:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 65535.000001):
                _out_of_range('DRIVE_CMD_LA_J3', 'CRC', v2, 0, 65535, 'crc16')
            o2 = round(v2)
            if not (0 <= o2 <= 65535):
                _out_of_range('DRIVE_CMD_LA_J3', 'CRC', v2, 0, 65535, 'crc16')
            r2 = o2
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Command', 'Counter', 'CRC'), (v0, v1, v2, )))
        _not_a_number('DRIVE_CMD_LA_J3', values, ('Command', 'Counter', 'CRC'), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 65535)) & 0xFF
    buf[3] = (((r2 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_DRIVE_CMD_LA_J3(values):
    """DRIVE_CMD_LA_J3 from a mapping of every signal's value."""
    try:
        v0 = values['Command']
        v1 = values['Counter']
        v2 = values['CRC']
    except KeyError as missing:
        raise _missing('DRIVE_CMD_LA_J3', missing.args[0], ('Command', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('DRIVE_CMD_LA_J3', values) from None
    if len(values) != 3:
        _unknown('DRIVE_CMD_LA_J3', values, ('Command', 'Counter', 'CRC'))
    return encode_args_DRIVE_CMD_LA_J3(v0, v1, v2, values)


def encode_DRIVE_CMD_LA_J3(values):
    """DRIVE_CMD_LA_J3 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_DRIVE_CMD_LA_J3(values))


def crc_ok_DRIVE_CMD_LA_J3(data):
    """The CRC in the last two bytes is that of the data ID 0x313 and the payload."""
    return len(data) == 4 and crc16(data, 2, 31564) == (data[2] | data[3] << 8)


# -- DRIVE_CMD_DD_J4: ID 0x314, 4 bytes, E2E ---------------------------------------------


def decode_DRIVE_CMD_DD_J4(data):
    """The 4 data bytes of DRIVE_CMD_DD_J4 as physical values."""
    if len(data) != 4:
        raise ValueError(f'DRIVE_CMD_DD_J4 is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    r2 = b[3]
    r2 = r2 << 8 | b[2]
    return {'Command': r0, 'Counter': r1, 'CRC': r2}


def encode_args_DRIVE_CMD_DD_J4(v0, v1, v2, values=None):
    """DRIVE_CMD_DD_J4 from the values of Command, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 1 <= v0 <= 3:
            r0 = v0
        else:
            if not (0.999999 <= v0 <= 3.000001):
                _out_of_range('DRIVE_CMD_DD_J4', 'Command', v0, 1, 3, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('DRIVE_CMD_DD_J4', 'Command', v0, 1, 3, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('DRIVE_CMD_DD_J4', 'Counter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('DRIVE_CMD_DD_J4', 'Counter', v1, 0, 255, 'count')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 65535:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 65535.000001):
                _out_of_range('DRIVE_CMD_DD_J4', 'CRC', v2, 0, 65535, 'crc16')
            o2 = round(v2)
            if not (0 <= o2 <= 65535):
                _out_of_range('DRIVE_CMD_DD_J4', 'CRC', v2, 0, 65535, 'crc16')
            r2 = o2
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Command', 'Counter', 'CRC'), (v0, v1, v2, )))
        _not_a_number('DRIVE_CMD_DD_J4', values, ('Command', 'Counter', 'CRC'), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 65535)) & 0xFF
    buf[3] = (((r2 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_DRIVE_CMD_DD_J4(values):
    """DRIVE_CMD_DD_J4 from a mapping of every signal's value."""
    try:
        v0 = values['Command']
        v1 = values['Counter']
        v2 = values['CRC']
    except KeyError as missing:
        raise _missing('DRIVE_CMD_DD_J4', missing.args[0], ('Command', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('DRIVE_CMD_DD_J4', values) from None
    if len(values) != 3:
        _unknown('DRIVE_CMD_DD_J4', values, ('Command', 'Counter', 'CRC'))
    return encode_args_DRIVE_CMD_DD_J4(v0, v1, v2, values)


def encode_DRIVE_CMD_DD_J4(values):
    """DRIVE_CMD_DD_J4 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_DRIVE_CMD_DD_J4(values))


def crc_ok_DRIVE_CMD_DD_J4(data):
    """The CRC in the last two bytes is that of the data ID 0x314 and the payload."""
    return len(data) == 4 and crc16(data, 2, 58075) == (data[2] | data[3] << 8)


# -- DRIVE_CMD_DD_J5: ID 0x315, 4 bytes, E2E ---------------------------------------------


def decode_DRIVE_CMD_DD_J5(data):
    """The 4 data bytes of DRIVE_CMD_DD_J5 as physical values."""
    if len(data) != 4:
        raise ValueError(f'DRIVE_CMD_DD_J5 is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    r2 = b[3]
    r2 = r2 << 8 | b[2]
    return {'Command': r0, 'Counter': r1, 'CRC': r2}


def encode_args_DRIVE_CMD_DD_J5(v0, v1, v2, values=None):
    """DRIVE_CMD_DD_J5 from the values of Command, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 1 <= v0 <= 3:
            r0 = v0
        else:
            if not (0.999999 <= v0 <= 3.000001):
                _out_of_range('DRIVE_CMD_DD_J5', 'Command', v0, 1, 3, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('DRIVE_CMD_DD_J5', 'Command', v0, 1, 3, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('DRIVE_CMD_DD_J5', 'Counter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('DRIVE_CMD_DD_J5', 'Counter', v1, 0, 255, 'count')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 65535:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 65535.000001):
                _out_of_range('DRIVE_CMD_DD_J5', 'CRC', v2, 0, 65535, 'crc16')
            o2 = round(v2)
            if not (0 <= o2 <= 65535):
                _out_of_range('DRIVE_CMD_DD_J5', 'CRC', v2, 0, 65535, 'crc16')
            r2 = o2
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Command', 'Counter', 'CRC'), (v0, v1, v2, )))
        _not_a_number('DRIVE_CMD_DD_J5', values, ('Command', 'Counter', 'CRC'), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 65535)) & 0xFF
    buf[3] = (((r2 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_DRIVE_CMD_DD_J5(values):
    """DRIVE_CMD_DD_J5 from a mapping of every signal's value."""
    try:
        v0 = values['Command']
        v1 = values['Counter']
        v2 = values['CRC']
    except KeyError as missing:
        raise _missing('DRIVE_CMD_DD_J5', missing.args[0], ('Command', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('DRIVE_CMD_DD_J5', values) from None
    if len(values) != 3:
        _unknown('DRIVE_CMD_DD_J5', values, ('Command', 'Counter', 'CRC'))
    return encode_args_DRIVE_CMD_DD_J5(v0, v1, v2, values)


def encode_DRIVE_CMD_DD_J5(values):
    """DRIVE_CMD_DD_J5 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_DRIVE_CMD_DD_J5(values))


def crc_ok_DRIVE_CMD_DD_J5(data):
    """The CRC in the last two bytes is that of the data ID 0x315 and the payload."""
    return len(data) == 4 and crc16(data, 2, 53738) == (data[2] | data[3] << 8)


# -- DRIVE_CMD_DD_J6: ID 0x316, 4 bytes, E2E ---------------------------------------------


def decode_DRIVE_CMD_DD_J6(data):
    """The 4 data bytes of DRIVE_CMD_DD_J6 as physical values."""
    if len(data) != 4:
        raise ValueError(f'DRIVE_CMD_DD_J6 is 4 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    r2 = b[3]
    r2 = r2 << 8 | b[2]
    return {'Command': r0, 'Counter': r1, 'CRC': r2}


def encode_args_DRIVE_CMD_DD_J6(v0, v1, v2, values=None):
    """DRIVE_CMD_DD_J6 from the values of Command, Counter, CRC, in that order."""
    try:
        if type(v0) is int and 1 <= v0 <= 3:
            r0 = v0
        else:
            if not (0.999999 <= v0 <= 3.000001):
                _out_of_range('DRIVE_CMD_DD_J6', 'Command', v0, 1, 3, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('DRIVE_CMD_DD_J6', 'Command', v0, 1, 3, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('DRIVE_CMD_DD_J6', 'Counter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('DRIVE_CMD_DD_J6', 'Counter', v1, 0, 255, 'count')
            r1 = o1
        if type(v2) is int and 0 <= v2 <= 65535:
            r2 = v2
        else:
            if not (-1e-06 <= v2 <= 65535.000001):
                _out_of_range('DRIVE_CMD_DD_J6', 'CRC', v2, 0, 65535, 'crc16')
            o2 = round(v2)
            if not (0 <= o2 <= 65535):
                _out_of_range('DRIVE_CMD_DD_J6', 'CRC', v2, 0, 65535, 'crc16')
            r2 = o2
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('Command', 'Counter', 'CRC'), (v0, v1, v2, )))
        _not_a_number('DRIVE_CMD_DD_J6', values, ('Command', 'Counter', 'CRC'), exc)
    buf = bytearray(4)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    buf[2] = ((r2 & 65535)) & 0xFF
    buf[3] = (((r2 & 65535) >> 8)) & 0xFF
    return buf


def encode_buf_DRIVE_CMD_DD_J6(values):
    """DRIVE_CMD_DD_J6 from a mapping of every signal's value."""
    try:
        v0 = values['Command']
        v1 = values['Counter']
        v2 = values['CRC']
    except KeyError as missing:
        raise _missing('DRIVE_CMD_DD_J6', missing.args[0], ('Command', 'Counter', 'CRC')) from None
    except TypeError:
        raise _not_a_mapping('DRIVE_CMD_DD_J6', values) from None
    if len(values) != 3:
        _unknown('DRIVE_CMD_DD_J6', values, ('Command', 'Counter', 'CRC'))
    return encode_args_DRIVE_CMD_DD_J6(v0, v1, v2, values)


def encode_DRIVE_CMD_DD_J6(values):
    """DRIVE_CMD_DD_J6 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_DRIVE_CMD_DD_J6(values))


def crc_ok_DRIVE_CMD_DD_J6(data):
    """The CRC in the last two bytes is that of the data ID 0x316 and the payload."""
    return len(data) == 4 and crc16(data, 2, 33977) == (data[2] | data[3] << 8)


# -- HB_GATEWAY: ID 0x701, 2 bytes --------------------------------------------------


def decode_HB_GATEWAY(data):
    """The 2 data bytes of HB_GATEWAY as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_GATEWAY is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_GATEWAY(v0, v1, values=None):
    """HB_GATEWAY from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_GATEWAY', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_GATEWAY', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_GATEWAY', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_GATEWAY', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_GATEWAY', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_GATEWAY(values):
    """HB_GATEWAY from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_GATEWAY', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_GATEWAY', values) from None
    if len(values) != 2:
        _unknown('HB_GATEWAY', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_GATEWAY(v0, v1, values)


def encode_HB_GATEWAY(values):
    """HB_GATEWAY from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_GATEWAY(values))


# -- HB_SYNC_MASTER: ID 0x702, 2 bytes ----------------------------------------------


def decode_HB_SYNC_MASTER(data):
    """The 2 data bytes of HB_SYNC_MASTER as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_SYNC_MASTER is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_SYNC_MASTER(v0, v1, values=None):
    """HB_SYNC_MASTER from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_SYNC_MASTER', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_SYNC_MASTER', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_SYNC_MASTER', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_SYNC_MASTER', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_SYNC_MASTER', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_SYNC_MASTER(values):
    """HB_SYNC_MASTER from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_SYNC_MASTER', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_SYNC_MASTER', values) from None
    if len(values) != 2:
        _unknown('HB_SYNC_MASTER', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_SYNC_MASTER(v0, v1, values)


def encode_HB_SYNC_MASTER(values):
    """HB_SYNC_MASTER from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_SYNC_MASTER(values))


# -- HB_LA_A: ID 0x711, 2 bytes -----------------------------------------------------


def decode_HB_LA_A(data):
    """The 2 data bytes of HB_LA_A as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_LA_A is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_LA_A(v0, v1, values=None):
    """HB_LA_A from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_LA_A', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_LA_A', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_LA_A', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_LA_A', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_LA_A', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_LA_A(values):
    """HB_LA_A from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_LA_A', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_LA_A', values) from None
    if len(values) != 2:
        _unknown('HB_LA_A', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_LA_A(v0, v1, values)


def encode_HB_LA_A(values):
    """HB_LA_A from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_LA_A(values))


# -- HB_LA_B: ID 0x712, 2 bytes -----------------------------------------------------


def decode_HB_LA_B(data):
    """The 2 data bytes of HB_LA_B as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_LA_B is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_LA_B(v0, v1, values=None):
    """HB_LA_B from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_LA_B', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_LA_B', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_LA_B', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_LA_B', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_LA_B', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_LA_B(values):
    """HB_LA_B from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_LA_B', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_LA_B', values) from None
    if len(values) != 2:
        _unknown('HB_LA_B', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_LA_B(v0, v1, values)


def encode_HB_LA_B(values):
    """HB_LA_B from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_LA_B(values))


# -- HB_LA_J3: ID 0x713, 2 bytes ----------------------------------------------------


def decode_HB_LA_J3(data):
    """The 2 data bytes of HB_LA_J3 as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_LA_J3 is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_LA_J3(v0, v1, values=None):
    """HB_LA_J3 from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_LA_J3', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_LA_J3', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_LA_J3', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_LA_J3', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_LA_J3', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_LA_J3(values):
    """HB_LA_J3 from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_LA_J3', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_LA_J3', values) from None
    if len(values) != 2:
        _unknown('HB_LA_J3', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_LA_J3(v0, v1, values)


def encode_HB_LA_J3(values):
    """HB_LA_J3 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_LA_J3(values))


# -- HB_DD_J4: ID 0x714, 2 bytes ----------------------------------------------------


def decode_HB_DD_J4(data):
    """The 2 data bytes of HB_DD_J4 as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_DD_J4 is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_DD_J4(v0, v1, values=None):
    """HB_DD_J4 from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_DD_J4', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_DD_J4', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_DD_J4', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_DD_J4', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_DD_J4', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_DD_J4(values):
    """HB_DD_J4 from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_DD_J4', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_DD_J4', values) from None
    if len(values) != 2:
        _unknown('HB_DD_J4', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_DD_J4(v0, v1, values)


def encode_HB_DD_J4(values):
    """HB_DD_J4 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_DD_J4(values))


# -- HB_DD_J5: ID 0x715, 2 bytes ----------------------------------------------------


def decode_HB_DD_J5(data):
    """The 2 data bytes of HB_DD_J5 as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_DD_J5 is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_DD_J5(v0, v1, values=None):
    """HB_DD_J5 from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_DD_J5', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_DD_J5', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_DD_J5', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_DD_J5', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_DD_J5', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_DD_J5(values):
    """HB_DD_J5 from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_DD_J5', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_DD_J5', values) from None
    if len(values) != 2:
        _unknown('HB_DD_J5', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_DD_J5(v0, v1, values)


def encode_HB_DD_J5(values):
    """HB_DD_J5 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_DD_J5(values))


# -- HB_DD_J6: ID 0x716, 2 bytes ----------------------------------------------------


def decode_HB_DD_J6(data):
    """The 2 data bytes of HB_DD_J6 as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_DD_J6 is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_DD_J6(v0, v1, values=None):
    """HB_DD_J6 from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_DD_J6', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_DD_J6', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_DD_J6', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_DD_J6', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_DD_J6', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_DD_J6(values):
    """HB_DD_J6 from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_DD_J6', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_DD_J6', values) from None
    if len(values) != 2:
        _unknown('HB_DD_J6', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_DD_J6(v0, v1, values)


def encode_HB_DD_J6(values):
    """HB_DD_J6 from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_DD_J6(values))


# -- HB_IMU: ID 0x721, 2 bytes ------------------------------------------------------


def decode_HB_IMU(data):
    """The 2 data bytes of HB_IMU as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_IMU is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_IMU(v0, v1, values=None):
    """HB_IMU from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_IMU', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_IMU', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_IMU', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_IMU', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_IMU', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_IMU(values):
    """HB_IMU from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_IMU', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_IMU', values) from None
    if len(values) != 2:
        _unknown('HB_IMU', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_IMU(v0, v1, values)


def encode_HB_IMU(values):
    """HB_IMU from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_IMU(values))


# -- HB_JOYSTICK: ID 0x722, 2 bytes -------------------------------------------------


def decode_HB_JOYSTICK(data):
    """The 2 data bytes of HB_JOYSTICK as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_JOYSTICK is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_JOYSTICK(v0, v1, values=None):
    """HB_JOYSTICK from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_JOYSTICK', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_JOYSTICK', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_JOYSTICK', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_JOYSTICK', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_JOYSTICK', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_JOYSTICK(values):
    """HB_JOYSTICK from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_JOYSTICK', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_JOYSTICK', values) from None
    if len(values) != 2:
        _unknown('HB_JOYSTICK', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_JOYSTICK(v0, v1, values)


def encode_HB_JOYSTICK(values):
    """HB_JOYSTICK from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_JOYSTICK(values))


# -- HB_HANDLE: ID 0x723, 2 bytes ---------------------------------------------------


def decode_HB_HANDLE(data):
    """The 2 data bytes of HB_HANDLE as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_HANDLE is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_HANDLE(v0, v1, values=None):
    """HB_HANDLE from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_HANDLE', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_HANDLE', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_HANDLE', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_HANDLE', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_HANDLE', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_HANDLE(values):
    """HB_HANDLE from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_HANDLE', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_HANDLE', values) from None
    if len(values) != 2:
        _unknown('HB_HANDLE', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_HANDLE(v0, v1, values)


def encode_HB_HANDLE(values):
    """HB_HANDLE from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_HANDLE(values))


# -- HB_FTS: ID 0x724, 2 bytes ------------------------------------------------------


def decode_HB_FTS(data):
    """The 2 data bytes of HB_FTS as physical values."""
    if len(data) != 2:
        raise ValueError(f'HB_FTS is 2 bytes, got {len(data)}')
    if type(data) is not bytes:
        data = bytes(data)
    b = data
    r0 = b[0]
    r1 = b[1]
    return {'NodeState': r0, 'HeartbeatCounter': r1}


def encode_args_HB_FTS(v0, v1, values=None):
    """HB_FTS from the values of NodeState, HeartbeatCounter, in that order."""
    try:
        if type(v0) is int and 0 <= v0 <= 127:
            r0 = v0
        else:
            if not (-1e-06 <= v0 <= 127.000001):
                _out_of_range('HB_FTS', 'NodeState', v0, 0, 127, 'enum')
            o0 = round(v0)
            if not (0 <= o0 <= 255):
                _out_of_range('HB_FTS', 'NodeState', v0, 0, 127, 'enum')
            r0 = o0
        if type(v1) is int and 0 <= v1 <= 255:
            r1 = v1
        else:
            if not (-1e-06 <= v1 <= 255.000001):
                _out_of_range('HB_FTS', 'HeartbeatCounter', v1, 0, 255, 'count')
            o1 = round(v1)
            if not (0 <= o1 <= 255):
                _out_of_range('HB_FTS', 'HeartbeatCounter', v1, 0, 255, 'count')
            r1 = o1
    except _EncodeError:
        raise
    except (TypeError, ValueError, ArithmeticError) as exc:
        if values is None:
            values = dict(zip(('NodeState', 'HeartbeatCounter'), (v0, v1, )))
        _not_a_number('HB_FTS', values, ('NodeState', 'HeartbeatCounter'), exc)
    buf = bytearray(2)
    buf[0] = ((r0 & 255)) & 0xFF
    buf[1] = ((r1 & 255)) & 0xFF
    return buf


def encode_buf_HB_FTS(values):
    """HB_FTS from a mapping of every signal's value."""
    try:
        v0 = values['NodeState']
        v1 = values['HeartbeatCounter']
    except KeyError as missing:
        raise _missing('HB_FTS', missing.args[0], ('NodeState', 'HeartbeatCounter')) from None
    except TypeError:
        raise _not_a_mapping('HB_FTS', values) from None
    if len(values) != 2:
        _unknown('HB_FTS', values, ('NodeState', 'HeartbeatCounter'))
    return encode_args_HB_FTS(v0, v1, values)


def encode_HB_FTS(values):
    """HB_FTS from a mapping of every signal's value, as bytes."""
    return bytes(encode_buf_HB_FTS(values))


# what each message's functions were generated from: MessageCodec compares its DBC's with it
LAYOUTS = {
    'ESTOP': '0:5;EStopActive,0,1,0,1,0,0,1,enum;EStopSource,8,8,0,1,0,0,255,node;Counter,16,8,0,1,0,0,255,count;CRC,24,16,0,1,0,0,65535,crc16',
    'SYNC': '128:4;SyncCycle,0,32,0,1,0,0,4294967295,cycle',
    'SP_LA_A': '273:12;ForceSetpoint,0,32,1,0.01,0,-400000,400000,N;StateRequest,32,8,0,1,0,0,2,enum;StrokeVelocityRef,40,24,1,1e-06,0,-8.388608,8.388607,m/s;Counter,72,8,0,1,0,0,255,count;CRC,80,16,0,1,0,0,65535,crc16',
    'FB_LA_A': '401:16;Position,0,32,1,1e-06,0,-10,10,rad;Velocity,32,24,1,1e-06,0,-8.388608,8.388607,rad/s;LoadCellForce,56,32,1,0.01,0,-400000,400000,N;DriveState,88,8,0,1,0,0,4,enum;FaultWatchdog,96,1,0,1,0,0,1,bool;FaultE2E,97,1,0,1,0,0,1,bool;FaultOverload,98,1,0,1,0,0,1,bool;FaultRateLimit,99,1,0,1,0,0,1,bool;FaultSensor,100,1,0,1,0,0,1,bool;FaultEStop,101,1,0,1,0,0,1,bool;FaultOverTemp,102,1,0,1,0,0,1,bool;FaultInternal,103,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'SP_LA_B': '274:12;ForceSetpoint,0,32,1,0.01,0,-400000,400000,N;StateRequest,32,8,0,1,0,0,2,enum;StrokeVelocityRef,40,24,1,1e-06,0,-8.388608,8.388607,m/s;Counter,72,8,0,1,0,0,255,count;CRC,80,16,0,1,0,0,65535,crc16',
    'FB_LA_B': '402:16;Position,0,32,1,1e-06,0,-10,10,rad;Velocity,32,24,1,1e-06,0,-8.388608,8.388607,rad/s;LoadCellForce,56,32,1,0.01,0,-400000,400000,N;DriveState,88,8,0,1,0,0,4,enum;FaultWatchdog,96,1,0,1,0,0,1,bool;FaultE2E,97,1,0,1,0,0,1,bool;FaultOverload,98,1,0,1,0,0,1,bool;FaultRateLimit,99,1,0,1,0,0,1,bool;FaultSensor,100,1,0,1,0,0,1,bool;FaultEStop,101,1,0,1,0,0,1,bool;FaultOverTemp,102,1,0,1,0,0,1,bool;FaultInternal,103,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'SP_LA_J3': '275:12;ForceSetpoint,0,32,1,0.01,0,-400000,400000,N;StateRequest,32,8,0,1,0,0,2,enum;StrokeVelocityRef,40,24,1,1e-06,0,-8.388608,8.388607,m/s;Counter,72,8,0,1,0,0,255,count;CRC,80,16,0,1,0,0,65535,crc16',
    'FB_LA_J3': '403:16;Position,0,32,1,1e-06,0,-10,10,m;Velocity,32,24,1,1e-06,0,-8.388608,8.388607,m/s;LoadCellForce,56,32,1,0.01,0,-400000,400000,N;DriveState,88,8,0,1,0,0,4,enum;FaultWatchdog,96,1,0,1,0,0,1,bool;FaultE2E,97,1,0,1,0,0,1,bool;FaultOverload,98,1,0,1,0,0,1,bool;FaultRateLimit,99,1,0,1,0,0,1,bool;FaultSensor,100,1,0,1,0,0,1,bool;FaultEStop,101,1,0,1,0,0,1,bool;FaultOverTemp,102,1,0,1,0,0,1,bool;FaultInternal,103,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'SP_DD_J4': '276:8;TorqueSetpoint,0,32,1,0.001,0,-50000,50000,Nm;StateRequest,32,8,0,1,0,0,2,enum;Counter,40,8,0,1,0,0,255,count;CRC,48,16,0,1,0,0,65535,crc16',
    'FB_DD_J4': '404:16;Position,0,32,1,1e-06,0,-10,10,rad;Velocity,32,24,1,1e-06,0,-8.388608,8.388607,rad/s;MotorTorque,56,32,1,0.001,0,-50000,50000,Nm;DriveState,88,8,0,1,0,0,4,enum;FaultWatchdog,96,1,0,1,0,0,1,bool;FaultE2E,97,1,0,1,0,0,1,bool;FaultOverload,98,1,0,1,0,0,1,bool;FaultRateLimit,99,1,0,1,0,0,1,bool;FaultSensor,100,1,0,1,0,0,1,bool;FaultEStop,101,1,0,1,0,0,1,bool;FaultOverTemp,102,1,0,1,0,0,1,bool;FaultInternal,103,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'SP_DD_J5': '277:8;TorqueSetpoint,0,32,1,0.001,0,-50000,50000,Nm;StateRequest,32,8,0,1,0,0,2,enum;Counter,40,8,0,1,0,0,255,count;CRC,48,16,0,1,0,0,65535,crc16',
    'FB_DD_J5': '405:16;Position,0,32,1,1e-06,0,-10,10,rad;Velocity,32,24,1,1e-06,0,-8.388608,8.388607,rad/s;MotorTorque,56,32,1,0.001,0,-50000,50000,Nm;DriveState,88,8,0,1,0,0,4,enum;FaultWatchdog,96,1,0,1,0,0,1,bool;FaultE2E,97,1,0,1,0,0,1,bool;FaultOverload,98,1,0,1,0,0,1,bool;FaultRateLimit,99,1,0,1,0,0,1,bool;FaultSensor,100,1,0,1,0,0,1,bool;FaultEStop,101,1,0,1,0,0,1,bool;FaultOverTemp,102,1,0,1,0,0,1,bool;FaultInternal,103,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'SP_DD_J6': '278:8;TorqueSetpoint,0,32,1,0.001,0,-50000,50000,Nm;StateRequest,32,8,0,1,0,0,2,enum;Counter,40,8,0,1,0,0,255,count;CRC,48,16,0,1,0,0,65535,crc16',
    'FB_DD_J6': '406:16;Position,0,32,1,1e-06,0,-10,10,rad;Velocity,32,24,1,1e-06,0,-8.388608,8.388607,rad/s;MotorTorque,56,32,1,0.001,0,-50000,50000,Nm;DriveState,88,8,0,1,0,0,4,enum;FaultWatchdog,96,1,0,1,0,0,1,bool;FaultE2E,97,1,0,1,0,0,1,bool;FaultOverload,98,1,0,1,0,0,1,bool;FaultRateLimit,99,1,0,1,0,0,1,bool;FaultSensor,100,1,0,1,0,0,1,bool;FaultEStop,101,1,0,1,0,0,1,bool;FaultOverTemp,102,1,0,1,0,0,1,bool;FaultInternal,103,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'IMU_ACCEL': '545:12;AccelX,0,16,1,0.001,0,-32.768,32.767,m/s^2;AccelY,16,16,1,0.001,0,-32.768,32.767,m/s^2;AccelZ,32,16,1,0.001,0,-32.768,32.767,m/s^2;SensorStatus,48,8,0,1,0,0,2,enum;Counter,72,8,0,1,0,0,255,count;CRC,80,16,0,1,0,0,65535,crc16',
    'JOYSTICK': '546:16;LinVelX,0,16,1,0.0001,0,-3.2768,3.2767,m/s;LinVelY,16,16,1,0.0001,0,-3.2768,3.2767,m/s;LinVelZ,32,16,1,0.0001,0,-3.2768,3.2767,m/s;AngVelX,48,16,1,0.0001,0,-3.2768,3.2767,rad/s;AngVelY,64,16,1,0.0001,0,-3.2768,3.2767,rad/s;AngVelZ,80,16,1,0.0001,0,-3.2768,3.2767,rad/s;ModeRequest,96,2,0,1,0,0,3,enum;ControlSpace,98,1,0,1,0,0,1,enum;DeadMan,99,1,0,1,0,0,1,bool;EStopButton,100,1,0,1,0,0,1,bool;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'HANDLE_WRENCH': '547:16;ForceX,0,16,1,0.02,0,-655.36,655.34,N;ForceY,16,16,1,0.02,0,-655.36,655.34,N;ForceZ,32,16,1,0.02,0,-655.36,655.34,N;TorqueX,48,16,1,0.002,0,-65.536,65.534,Nm;TorqueY,64,16,1,0.002,0,-65.536,65.534,Nm;TorqueZ,80,16,1,0.002,0,-65.536,65.534,Nm;SensorStatus,96,8,0,1,0,0,2,enum;Counter,104,8,0,1,0,0,255,count;CRC,112,16,0,1,0,0,65535,crc16',
    'FT_WRENCH': '548:24;ForceX,0,24,1,0.02,0,-167772.16,167772.14,N;ForceY,24,24,1,0.02,0,-167772.16,167772.14,N;ForceZ,48,24,1,0.02,0,-167772.16,167772.14,N;TorqueX,72,24,1,0.01,0,-83886.08,83886.07,Nm;TorqueY,96,24,1,0.01,0,-83886.08,83886.07,Nm;TorqueZ,120,24,1,0.01,0,-83886.08,83886.07,Nm;SensorStatus,144,8,0,1,0,0,2,enum;Counter,168,8,0,1,0,0,255,count;CRC,176,16,0,1,0,0,65535,crc16',
    'CTRL_STATUS': '641:12;Mode,0,8,0,1,0,0,5,enum;Cycle,8,32,0,1,0,0,4294967295,cycle;FaultStaleFeedback,40,1,0,1,0,0,1,bool;FaultHeartbeat,41,1,0,1,0,0,1,bool;FaultEStop,42,1,0,1,0,0,1,bool;FaultE2E,43,1,0,1,0,0,1,bool;FaultDrive,44,1,0,1,0,0,1,bool;FaultOverrun,45,1,0,1,0,0,1,bool;FaultLimit,46,1,0,1,0,0,1,bool;FaultContact,47,1,0,1,0,0,1,bool;FrictionMode,48,8,0,1,0,0,2,enum;TrackingError,56,16,0,0.0001,0,0,6.5535,m;Counter,72,8,0,1,0,0,255,count;CRC,80,16,0,1,0,0,65535,crc16',
    'DRIVE_CMD_LA_A': '785:4;Command,0,8,0,1,0,1,3,enum;Counter,8,8,0,1,0,0,255,count;CRC,16,16,0,1,0,0,65535,crc16',
    'DRIVE_CMD_LA_B': '786:4;Command,0,8,0,1,0,1,3,enum;Counter,8,8,0,1,0,0,255,count;CRC,16,16,0,1,0,0,65535,crc16',
    'DRIVE_CMD_LA_J3': '787:4;Command,0,8,0,1,0,1,3,enum;Counter,8,8,0,1,0,0,255,count;CRC,16,16,0,1,0,0,65535,crc16',
    'DRIVE_CMD_DD_J4': '788:4;Command,0,8,0,1,0,1,3,enum;Counter,8,8,0,1,0,0,255,count;CRC,16,16,0,1,0,0,65535,crc16',
    'DRIVE_CMD_DD_J5': '789:4;Command,0,8,0,1,0,1,3,enum;Counter,8,8,0,1,0,0,255,count;CRC,16,16,0,1,0,0,65535,crc16',
    'DRIVE_CMD_DD_J6': '790:4;Command,0,8,0,1,0,1,3,enum;Counter,8,8,0,1,0,0,255,count;CRC,16,16,0,1,0,0,65535,crc16',
    'HB_GATEWAY': '1793:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_SYNC_MASTER': '1794:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_LA_A': '1809:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_LA_B': '1810:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_LA_J3': '1811:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_DD_J4': '1812:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_DD_J5': '1813:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_DD_J6': '1814:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_IMU': '1825:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_JOYSTICK': '1826:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_HANDLE': '1827:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
    'HB_FTS': '1828:2;NodeState,0,8,0,1,0,0,127,enum;HeartbeatCounter,8,8,0,1,0,0,255,count',
}
