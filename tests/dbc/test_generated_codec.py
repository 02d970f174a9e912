"""The generated codec module: what the generator writes from the DBC, its CRC table, and the
fallback for a message whose layout is not the generated one."""

import binascii

import pytest

from heavylift.dbc import EncodeError, generated_codec, load_protocol
from heavylift.dbc.codec import MessageCodec
from heavylift.dbc.codegen import MODULE, PXD, crc_table, render
from heavylift.dbc.generate_codec import dbc_messages
from heavylift.dbc.protocol import load_database


@pytest.fixture(scope="module")
def proto():
    return load_protocol()


def crc16_reference(data: bytes, crc: int = 0xFFFF) -> int:
    """An implementation independent of the table: the standard library's CRC-CCITT (poly 0x1021, MSB first)."""
    return binascii.crc_hqx(data, crc)


def test_the_generated_module_and_its_pxd_are_what_the_generator_writes_from_the_dbc():
    py, pxd = render(dbc_messages(load_database()))
    assert MODULE.read_text(encoding="utf-8") == py, "dbc/generated_codec.py is stale: run python -m heavylift.dbc.generate_codec"
    assert PXD.read_text(encoding="utf-8") == pxd, "dbc/generated_codec.pxd is stale: run python -m heavylift.dbc.generate_codec"


def test_the_crc_table_is_crc16_ccitt_false():
    assert crc_table() == tuple(crc16_reference(bytes([b]), 0) for b in range(256))  # one byte from a zero register
    assert crc16_reference(b"123456789") == 0x29B1
    assert generated_codec.crc16(b"123456789", 9, 0xFFFF) == 0x29B1  # the check value
    data = bytes(range(40, 80))
    for n in (0, 1, 7, 40):
        for kind in (bytes, bytearray, memoryview):
            assert generated_codec.crc16(kind(data), n, 0x1D0F) == crc16_reference(data[:n], 0x1D0F)
    with pytest.raises(ValueError):
        generated_codec.crc16(data, 41, 0xFFFF)


def test_every_message_of_the_packaged_dbc_uses_the_generated_functions(proto):
    for codec in proto.messages:
        assert codec.decode is getattr(generated_codec, f"decode_{codec.name}")
        assert codec.encode_args is getattr(generated_codec, f"encode_args_{codec.name}")
        assert generated_codec.LAYOUTS[codec.name] == codec.layout
        if codec.e2e:
            assert codec.crc_ok is getattr(generated_codec, f"crc_ok_{codec.name}")
            assert codec.crc_seed == crc16_reference(codec.frame_id.to_bytes(2, "little"))


def test_a_message_the_module_was_not_generated_from_is_generated_at_load(proto):
    """An edited DBC before regenerating (or another DBC): the same generator, at load, uncompiled."""
    message = proto.db.get_message_by_name("SP_DD_J4")
    edited = message.__class__.__new__(message.__class__)
    edited.__dict__.update(message.__dict__)
    signals = [s for s in message.signals]
    torque = signals[0]
    wide = torque.__class__.__new__(torque.__class__)
    wide.__dict__.update(torque.__dict__)
    wide.maximum = 60000  # a wider range than the generated module's
    edited._signals = [wide] + signals[1:]
    codec = MessageCodec(edited, buses=("end",), send_type="Sync", cycle_ms=None, brs=True)
    assert codec.decode is not generated_codec.decode_SP_DD_J4
    data = codec.encode_e2e({"TorqueSetpoint": 55000.0, "StateRequest": 1}, 3)
    assert codec.decode(data)["TorqueSetpoint"] == 55000.0 and codec.crc_ok(data)
    with pytest.raises(EncodeError, match="outside"):
        proto.by_name("SP_DD_J4").encode_e2e({"TorqueSetpoint": 55000.0, "StateRequest": 1}, 3)


def test_float_and_int_values_take_the_same_bytes_and_errors_as_any_other_number(proto):
    """The C path (float, int) and the generic one (numpy scalars, IntEnum, bool, Fraction) agree."""
    import fractions

    import numpy as np

    from heavylift.dbc.enums import StateRequest

    codec = proto.by_name("SP_LA_A")
    for force in (1234.56, -0.005, 0.005, 0.015, -399999.995, 400000.0, 12.345, -0.0):
        for ref in (0.0, -0.0000005, 0.0000015, 8.388607, -8.388608):
            plain = codec.encode_args(force, 1, ref, 7, 0)
            assert codec.encode_args(np.float64(force), StateRequest.OPERATE, np.float64(ref), True * 7, 0) == plain
            assert codec.encode_args(np.float64(force), np.int64(1), fractions.Fraction(ref), 7, False) == plain
    for bad in (400000.02, float("nan"), float("inf"), 10 ** 400):
        with pytest.raises(EncodeError, match=r"SP_LA_A\.ForceSetpoint: .* outside the allowed range"):
            codec.encode_args(bad, 1, 0.0, 0, 0)
        with pytest.raises(EncodeError, match=r"SP_LA_A\.ForceSetpoint: .* outside the allowed range"):
            codec.encode_args(np.float64(bad) if not isinstance(bad, int) else bad, 1, 0.0, 0, 0)
    for bad in (3, -1, 2 ** 70):
        with pytest.raises(EncodeError, match=r"SP_LA_A\.StateRequest"):
            codec.encode_args(0.0, bad, 0.0, 0, 0)
