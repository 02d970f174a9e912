"""SocketCAN can_frame / canfd_frame: arbitrary bytes in -> FrameFormatError or a
Message that packs back to an equal frame; arbitrary Messages out -> FrameFormatError
or bytes that unpack to the same frame."""

import struct

from can import Message
from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import FUZZ_SETTINGS, check_pack_message, check_unpack_frame

FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)


@st.composite
def near_valid_structs(draw):
    """Mostly-valid structs, so the checks past the first field get exercised."""
    fd_struct = draw(st.booleans())
    can_id = draw(st.one_of(st.integers(0, 0x7FF), st.integers(0, 0xFFFFFFFF),
                            st.sampled_from([0x80000000, 0x40000000, 0x20000000, 0xC0000123, 0x60000001])))
    length = draw(st.one_of(st.sampled_from(FD_LENGTHS), st.integers(0, 255)))
    b5 = draw(st.one_of(st.just(0), st.integers(0, 7), st.integers(0, 255)))
    b6, b7 = draw(st.sampled_from([(0, 0), (0, 9), (0, 15), (1, 0), (0, 1)]))
    data = draw(st.binary(min_size=64 if fd_struct else 8, max_size=64 if fd_struct else 8))
    fmt = "=IBBBB64s" if fd_struct else "=IBBBB8s"
    return struct.pack(fmt, can_id, length, b5, b6, b7, data)


@FUZZ_SETTINGS
@given(st.one_of(st.binary(min_size=16, max_size=16), st.binary(min_size=72, max_size=72), st.binary(max_size=80),
                 near_valid_structs()))
def test_unpack_arbitrary_bytes(buf):
    check_unpack_frame(buf)


@FUZZ_SETTINGS
@given(st.builds(
    lambda **kw: Message(check=False, **kw),
    arbitration_id=st.one_of(st.integers(0, 0x7FF), st.integers(0, 0x1FFFFFFF), st.integers(-5, 1 << 33)),
    is_extended_id=st.booleans(), is_remote_frame=st.booleans(), is_error_frame=st.booleans(),
    is_fd=st.booleans(), bitrate_switch=st.booleans(), error_state_indicator=st.booleans(),
    dlc=st.integers(-2, 70), data=st.binary(max_size=70),
))
def test_pack_arbitrary_messages(msg):
    check_pack_message(msg)
