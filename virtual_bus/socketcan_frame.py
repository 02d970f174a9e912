"""python-can Messages to and from Linux SocketCAN frame structs.

Layouts (linux/can.h), in host byte order like the kernel's own:

    struct can_frame   { u32 can_id; u8 len; u8 __pad; u8 __res0; u8 len8_dlc; u8 data[8];  }  16 bytes
    struct canfd_frame { u32 can_id; u8 len; u8 flags; u8 __res0; u8 __res1; u8 data[64]; }  72 bytes

`can_id` carries the identifier in its low 29 bits and the EFF/RTR/ERR flags on top.
Since Linux 6.0 `CANFD_FDF` marks an FD frame inside a `canfd_frame`; a
`canfd_frame` without it is a classic frame carried in the larger struct (which is
how the bus server's wire format carries every frame, one record size for all).

Validation is strict in both directions: a field that is out of range raises
`FrameFormatError` naming the field, the value and what was expected, so a bad
frame fails where it was made rather than somewhere down the bus.
"""

from __future__ import annotations

import struct

from can import Message

from heavylift.dbc.frame_time import FD_LENGTHS

CAN_EFF_FLAG = 0x80000000  # 29-bit extended identifier
CAN_RTR_FLAG = 0x40000000  # remote transmission request
CAN_ERR_FLAG = 0x20000000  # error message frame
CAN_SFF_MASK = 0x000007FF
CAN_EFF_MASK = 0x1FFFFFFF
CAN_ERR_MASK = 0x1FFFFFFF

CANFD_BRS = 0x01  # bit rate switch: data phase at the data bitrate
CANFD_ESI = 0x02  # error state indicator of the transmitting node
CANFD_FDF = 0x04  # this canfd_frame is a CAN FD frame

# error classes in the can_id of an error frame (linux/can/error.h)
CAN_ERR_TX_TIMEOUT = 0x00000001
CAN_ERR_LOSTARB = 0x00000002
CAN_ERR_CRTL = 0x00000004
CAN_ERR_PROT = 0x00000008
CAN_ERR_TRX = 0x00000010
CAN_ERR_ACK = 0x00000020
CAN_ERR_BUSOFF = 0x00000040
CAN_ERR_BUSERROR = 0x00000080
CAN_ERR_RESTARTED = 0x00000100
CAN_ERR_DLC = 8  # error frames always carry 8 data bytes

CAN_MTU = 16
CANFD_MTU = 72

_CAN_FRAME = struct.Struct("=IBBBB8s")
_CANFD_FRAME = struct.Struct("=IBBBB64s")
_FD_LENGTH_SET = frozenset(FD_LENGTHS)
_KNOWN_FD_FLAGS = CANFD_BRS | CANFD_ESI | CANFD_FDF


class FrameFormatError(ValueError):
    """A frame field is out of range; `field` names it."""

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}")
        self.field = field


def _can_id_of(msg: Message) -> int:
    arbitration_id = msg.arbitration_id
    if msg.is_error_frame:
        if not 0 <= arbitration_id <= CAN_ERR_MASK:
            raise FrameFormatError(
                "arbitration_id", f"error class 0x{arbitration_id:X} does not fit CAN_ERR_MASK 0x{CAN_ERR_MASK:X}"
            )
        return CAN_ERR_FLAG | arbitration_id
    if msg.is_extended_id:
        if not 0 <= arbitration_id <= CAN_EFF_MASK:
            raise FrameFormatError(
                "arbitration_id", f"0x{arbitration_id:X} is not a 29-bit identifier (0..0x{CAN_EFF_MASK:X})"
            )
        can_id = CAN_EFF_FLAG | arbitration_id
    else:
        if not 0 <= arbitration_id <= CAN_SFF_MASK:
            raise FrameFormatError(
                "arbitration_id",
                f"0x{arbitration_id:X} is not an 11-bit identifier (0..0x{CAN_SFF_MASK:X}); "
                "set is_extended_id=True for 29-bit identifiers",
            )
        can_id = arbitration_id
    if msg.is_remote_frame:
        can_id |= CAN_RTR_FLAG
    return can_id


def _classic_length(msg: Message) -> int:
    if msg.is_remote_frame:
        # a remote frame has no data; its DLC is the length it requests
        if not 0 <= msg.dlc <= 8:
            raise FrameFormatError("dlc", f"a remote frame requests 0..8 bytes, not {msg.dlc}")
        if msg.data:
            raise FrameFormatError("data", f"a remote frame carries no data, got {len(msg.data)} bytes")
        return msg.dlc
    length = len(msg.data)
    if length > 8:
        raise FrameFormatError("data", f"a classic CAN frame carries 0..8 bytes, got {length} (set is_fd=True for more)")
    if msg.dlc != length:
        raise FrameFormatError("dlc", f"dlc {msg.dlc} does not match the {length} data bytes")
    return length


def pack_can_frame(msg: Message) -> bytes:
    """A classic (non-FD) Message as a 16-byte `struct can_frame`."""
    if msg.is_fd:
        raise FrameFormatError("is_fd", "a CAN FD message needs struct canfd_frame (pack_canfd_frame), not can_frame")
    can_id = _can_id_of(msg)
    if msg.is_remote_frame and msg.is_error_frame:
        raise FrameFormatError("is_remote_frame", "a frame is either a remote frame or an error frame, not both")
    if msg.bitrate_switch or msg.error_state_indicator:  # as pack_canfd_frame: refused, not silently dropped
        raise FrameFormatError(
            "bitrate_switch" if msg.bitrate_switch else "error_state_indicator",
            "BRS and ESI exist only in CAN FD frames; set is_fd=True",
        )
    length = _classic_length(msg)
    return _CAN_FRAME.pack(can_id, length, 0, 0, 0, bytes(msg.data))


def pack_canfd_frame(msg: Message) -> bytes:
    """Any Message as a 72-byte `struct canfd_frame`.

    FD messages get CANFD_FDF (plus BRS/ESI); classic messages are carried without
    FDF, keeping their RTR flag, so one layout serves both kinds.
    """
    if msg.is_remote_frame and msg.is_error_frame:
        raise FrameFormatError("is_remote_frame", "a frame is either a remote frame or an error frame, not both")
    can_id = _can_id_of(msg)
    if not msg.is_fd:
        if msg.bitrate_switch or msg.error_state_indicator:
            raise FrameFormatError(
                "bitrate_switch" if msg.bitrate_switch else "error_state_indicator",
                "BRS and ESI exist only in CAN FD frames; set is_fd=True",
            )
        return _CANFD_FRAME.pack(can_id, _classic_length(msg), 0, 0, 0, bytes(msg.data))
    if msg.is_remote_frame:
        raise FrameFormatError("is_remote_frame", "CAN FD has no remote frames")
    length = len(msg.data)
    if length not in _FD_LENGTH_SET:
        raise FrameFormatError("data", f"a CAN FD frame carries one of {FD_LENGTHS} bytes, got {length}")
    if msg.dlc != length:
        raise FrameFormatError("dlc", f"dlc {msg.dlc} does not match the {length} data bytes")
    flags = CANFD_FDF
    if msg.bitrate_switch:
        flags |= CANFD_BRS
    if msg.error_state_indicator:
        flags |= CANFD_ESI
    return _CANFD_FRAME.pack(can_id, length, flags, 0, 0, bytes(msg.data))


def pack_frame(msg: Message) -> bytes:
    """The struct SocketCAN would write for `msg`: can_frame if classic, canfd_frame if FD."""
    return pack_canfd_frame(msg) if msg.is_fd else pack_can_frame(msg)


def split_can_id(can_id: int) -> tuple[int, bool, bool, bool]:
    """(arbitration_id, is_extended, is_remote, is_error) of a can_id word."""
    if can_id & CAN_ERR_FLAG:
        return can_id & CAN_ERR_MASK, False, False, True
    if can_id & CAN_EFF_FLAG:
        return can_id & CAN_EFF_MASK, True, bool(can_id & CAN_RTR_FLAG), False
    if can_id & CAN_EFF_MASK & ~CAN_SFF_MASK:
        raise FrameFormatError(
            "can_id",
            f"0x{can_id:08X} has bits above the 11-bit identifier without CAN_EFF_FLAG 0x{CAN_EFF_FLAG:08X}",
        )
    return can_id & CAN_SFF_MASK, False, bool(can_id & CAN_RTR_FLAG), False


def unpack_can_frame(buffer: bytes, *, timestamp: float = 0.0, channel: object = None) -> Message:
    """A 16-byte `struct can_frame` as a Message."""
    if len(buffer) != CAN_MTU:
        raise FrameFormatError("buffer", f"struct can_frame is {CAN_MTU} bytes, got {len(buffer)}")
    can_id, length, pad, res0, len8_dlc, data = _CAN_FRAME.unpack(buffer)
    if length > 8:
        raise FrameFormatError("len", f"a classic CAN frame carries 0..8 bytes, got {length}")
    if pad or res0:
        raise FrameFormatError("__pad" if pad else "__res0", "reserved byte must be 0")
    if len8_dlc and not (length == 8 and 9 <= len8_dlc <= 15):
        raise FrameFormatError("len8_dlc", f"must be 0 or 9..15 with len 8, got {len8_dlc} with len {length}")
    arbitration_id, extended, remote, error = split_can_id(can_id)
    return Message(
        timestamp,
        arbitration_id,
        extended,
        remote,
        error,
        channel,
        length,
        None if remote else bytearray(data[:length]),
        False,
        True,
        False,
        False,
    )


def unpack_canfd_frame(buffer: bytes, *, timestamp: float = 0.0, channel: object = None) -> Message:
    """A 72-byte `struct canfd_frame` as a Message (classic if CANFD_FDF is clear)."""
    if len(buffer) != CANFD_MTU:
        raise FrameFormatError("buffer", f"struct canfd_frame is {CANFD_MTU} bytes, got {len(buffer)}")
    can_id, length, flags, res0, res1, data = _CANFD_FRAME.unpack(buffer)
    if res0 or res1:
        raise FrameFormatError("__res0" if res0 else "__res1", "reserved byte must be 0")
    if flags & ~_KNOWN_FD_FLAGS:
        raise FrameFormatError(
            "flags", f"unknown bits 0x{flags & ~_KNOWN_FD_FLAGS:02X}; valid: CANFD_BRS 0x01, CANFD_ESI 0x02, CANFD_FDF 0x04"
        )
    arbitration_id, extended, remote, error = split_can_id(can_id)
    fd = bool(flags & CANFD_FDF)
    if fd:
        if length not in _FD_LENGTH_SET:
            raise FrameFormatError("len", f"a CAN FD frame carries one of {FD_LENGTHS} bytes, got {length}")
        if remote:
            raise FrameFormatError("can_id", "CAN_RTR_FLAG is set, but CAN FD has no remote frames")
    else:
        if flags:
            raise FrameFormatError("flags", f"BRS/ESI (0x{flags:02X}) need CANFD_FDF 0x04; a classic frame has none")
        if length > 8:
            raise FrameFormatError("len", f"a classic frame (CANFD_FDF clear) carries 0..8 bytes, got {length}")
    return Message(
        timestamp,
        arbitration_id,
        extended,
        remote,
        error,
        channel,
        length,
        None if remote else bytearray(data[:length]),
        fd,
        True,
        bool(flags & CANFD_BRS),
        bool(flags & CANFD_ESI),
    )


def unpack_frame(buffer: bytes, *, timestamp: float = 0.0, channel: object = None) -> Message:
    """Either struct, told apart by its size as SocketCAN's read() does (CAN_MTU / CANFD_MTU)."""
    if len(buffer) == CAN_MTU:
        return unpack_can_frame(buffer, timestamp=timestamp, channel=channel)
    if len(buffer) == CANFD_MTU:
        return unpack_canfd_frame(buffer, timestamp=timestamp, channel=channel)
    raise FrameFormatError("buffer", f"expected {CAN_MTU} (can_frame) or {CANFD_MTU} (canfd_frame) bytes, got {len(buffer)}")
