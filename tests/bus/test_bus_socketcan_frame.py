import sys

import pytest
from can import Message
from hypothesis import given
from hypothesis import strategies as st

from heavylift.dbc.frame_time import FD_LENGTHS
from heavylift.virtual_bus.socketcan_frame import (
    CAN_MTU,
    CANFD_MTU,
    FrameFormatError,
    pack_can_frame,
    pack_canfd_frame,
    pack_frame,
    unpack_can_frame,
    unpack_canfd_frame,
    unpack_frame,
)

little_endian = pytest.mark.skipif(sys.byteorder != "little", reason="golden bytes are for a little-endian host")


def same_frame(a: Message, b: Message) -> bool:
    fields = ("arbitration_id", "is_extended_id", "is_remote_frame", "is_error_frame", "is_fd", "bitrate_switch",
              "error_state_indicator", "dlc")
    return all(getattr(a, f) == getattr(b, f) for f in fields) and bytes(a.data) == bytes(b.data)


@little_endian
def test_golden_can_frame_standard():
    msg = Message(arbitration_id=0x123, data=b"\x01\x02\x03", is_extended_id=False)
    assert pack_can_frame(msg) == bytes.fromhex("23010000" "03000000" "0102030000000000")


@little_endian
def test_golden_can_frame_extended_remote():
    msg = Message(arbitration_id=0x12345678, is_extended_id=True, is_remote_frame=True, dlc=4)
    # EFF | RTR | id, len 4, no data
    assert pack_can_frame(msg) == bytes.fromhex("785634d2" "04000000" "0000000000000000")


@little_endian
def test_golden_canfd_frame_brs():
    msg = Message(arbitration_id=0x7FF, data=bytes(range(12)), is_extended_id=False, is_fd=True, bitrate_switch=True)
    packed = pack_canfd_frame(msg)
    assert len(packed) == CANFD_MTU
    assert packed[:8] == bytes.fromhex("ff070000" "0c050000")  # len 12, flags FDF|BRS
    assert packed[8:20] == bytes(range(12)) and packed[20:] == bytes(52)


@little_endian
def test_golden_error_frame():
    msg = Message(arbitration_id=0x88, is_error_frame=True, data=bytes(8), is_extended_id=False)
    assert pack_can_frame(msg)[:4] == bytes.fromhex("88000020")


def test_classic_frame_in_canfd_layout_has_no_fdf_and_keeps_rtr():
    msg = Message(arbitration_id=0x10, is_extended_id=False, is_remote_frame=True, dlc=2)
    packed = pack_canfd_frame(msg)
    assert packed[5] == 0
    back = unpack_canfd_frame(packed)
    assert back.is_remote_frame and not back.is_fd and back.dlc == 2


classic_messages = st.builds(
    lambda ext, ident, data, remote: Message(
        arbitration_id=ident & (0x1FFFFFFF if ext else 0x7FF),
        is_extended_id=ext,
        is_remote_frame=remote,
        data=None if remote else data,
        dlc=len(data),
    ),
    st.booleans(),
    st.integers(0, 0x1FFFFFFF),
    st.binary(max_size=8),
    st.booleans(),
)

fd_messages = st.builds(
    lambda ext, ident, length, fill, brs, esi: Message(
        arbitration_id=ident & (0x1FFFFFFF if ext else 0x7FF),
        is_extended_id=ext,
        is_fd=True,
        bitrate_switch=brs,
        error_state_indicator=esi,
        data=bytes([fill]) * length,
    ),
    st.booleans(),
    st.integers(0, 0x1FFFFFFF),
    st.sampled_from(FD_LENGTHS),
    st.integers(0, 255),
    st.booleans(),
    st.booleans(),
)


@given(classic_messages)
def test_classic_round_trips_both_layouts(msg):
    assert len(pack_can_frame(msg)) == CAN_MTU
    assert same_frame(unpack_can_frame(pack_can_frame(msg)), msg)
    assert same_frame(unpack_canfd_frame(pack_canfd_frame(msg)), msg)
    assert same_frame(unpack_frame(pack_frame(msg)), msg)


@given(fd_messages)
def test_fd_round_trips(msg):
    assert same_frame(unpack_frame(pack_frame(msg)), msg)


def test_unpack_carries_timestamp_and_channel():
    msg = unpack_frame(pack_frame(Message(arbitration_id=1, is_extended_id=False, data=b"x")), timestamp=1.5, channel="base")
    assert msg.timestamp == 1.5 and msg.channel == "base" and msg.is_rx


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(arbitration_id=0x800, is_extended_id=False), "arbitration_id"),
        (dict(arbitration_id=0x20000000, is_extended_id=True), "arbitration_id"),
        (dict(arbitration_id=1, is_extended_id=False, data=bytes(9)), "data"),
        (dict(arbitration_id=1, is_extended_id=False, data=bytes(2), dlc=3), "dlc"),
        (dict(arbitration_id=1, is_extended_id=False, bitrate_switch=True), "bitrate_switch"),
    ],
)
def test_pack_rejects_naming_the_field(kwargs, field):
    with pytest.raises(FrameFormatError) as raised:
        pack_canfd_frame(Message(**kwargs))
    assert raised.value.field == field


def test_pack_rejects_bad_fd_length_and_fd_remote():
    with pytest.raises(FrameFormatError, match="one of"):
        pack_canfd_frame(Message(arbitration_id=1, is_fd=True, data=bytes(9)))
    with pytest.raises(FrameFormatError) as raised:
        pack_canfd_frame(Message(arbitration_id=1, is_fd=True, is_remote_frame=True))
    assert raised.value.field == "is_remote_frame"
    with pytest.raises(FrameFormatError) as raised:
        pack_can_frame(Message(arbitration_id=1, is_fd=True, data=bytes(8)))
    assert raised.value.field == "is_fd"


def test_unpack_rejects_reserved_bytes_bad_sizes_and_flags():
    good = bytearray(pack_canfd_frame(Message(arbitration_id=1, is_extended_id=False, is_fd=True, data=bytes(8))))
    for index, field in ((6, "__res0"), (7, "__res1")):
        bad = bytearray(good)
        bad[index] = 1
        with pytest.raises(FrameFormatError) as raised:
            unpack_canfd_frame(bytes(bad))
        assert raised.value.field == field
    bad = bytearray(good)
    bad[5] |= 0x80
    with pytest.raises(FrameFormatError, match="CANFD_BRS") as raised:
        unpack_canfd_frame(bytes(bad))
    bad = bytearray(good)
    bad[4] = 9  # not an FD length
    with pytest.raises(FrameFormatError) as raised:
        unpack_canfd_frame(bytes(bad))
    assert raised.value.field == "len"
    with pytest.raises(FrameFormatError, match="16 .* or 72") as raised:
        unpack_frame(bytes(20))
    classic = bytearray(pack_can_frame(Message(arbitration_id=1, is_extended_id=False)))
    classic[4] = 9
    with pytest.raises(FrameFormatError) as raised:
        unpack_can_frame(bytes(classic))
    assert raised.value.field == "len"
    standard_with_high_bits = bytes(classic[:0]) + (0x1000).to_bytes(4, sys.byteorder) + bytes(12)
    with pytest.raises(FrameFormatError) as raised:
        unpack_can_frame(standard_with_high_bits)
    assert raised.value.field == "can_id"
