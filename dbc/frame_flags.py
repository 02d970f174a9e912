"""A frame's kind as one int: the flags of a raw frame `(timestamp, arbitration_id, flags, data)`.

Inside the lockstep simulation frames move as these raw fields rather than as
python-can Messages; the virtual bus, the gateway and the capture read the same
bits. They live here, beneath both the gateway and the simulated vessel, because
the gateway never imports the virtual bus (`heavylift.virtual_bus.frame` re-exports them).

A raw frame has no DLC of its own: it is `len(data)`. A remote frame carries no
data, so its requested length is not in its raw form: sent raw it requests 0
bytes (send a Message to request more); received raw its request is dropped.
"""

from __future__ import annotations

from can import Message

FLAG_EXTENDED = 1 << 0  # 29-bit identifier
FLAG_FD = 1 << 1  # CAN FD frame
FLAG_BRS = 1 << 2  # CAN FD bit-rate switch
FLAG_ESI = 1 << 3  # CAN FD error state indicator
FLAG_ERROR = 1 << 4  # error frame: arbitration_id holds the SocketCAN error class
FLAG_REMOTE = 1 << 5  # remote transmission request

_new_message = Message.__new__  # message_of fills the slots directly: a third of Message(...)'s cost


def flags_of(extended: bool, fd: bool, brs: bool, esi: bool, error: bool, remote: bool) -> int:
    return ((FLAG_EXTENDED if extended else 0) | (FLAG_FD if fd else 0) | (FLAG_BRS if brs else 0)
            | (FLAG_ESI if esi else 0) | (FLAG_ERROR if error else 0) | (FLAG_REMOTE if remote else 0))


def message_flags(msg: Message) -> int:
    """The flags of a python-can Message."""
    return flags_of(msg.is_extended_id, msg.is_fd, msg.bitrate_switch, msg.error_state_indicator,
                    msg.is_error_frame, msg.is_remote_frame)


def message_of(timestamp: float, arbitration_id: int, flags: int, data, *, dlc: int | None = None,
               channel=None, is_rx: bool = True) -> Message:
    """The python-can Message of a raw frame (a fresh bytearray of `data`; dlc defaults to its length)."""
    msg = _new_message(Message)
    msg.timestamp = timestamp
    msg.arbitration_id = arbitration_id
    msg.is_extended_id = bool(flags & FLAG_EXTENDED)
    msg.is_remote_frame = bool(flags & FLAG_REMOTE)
    msg.is_error_frame = bool(flags & FLAG_ERROR)
    msg.channel = channel
    msg.data = bytearray(data)
    msg.dlc = len(msg.data) if dlc is None else dlc
    msg.is_fd = bool(flags & FLAG_FD)
    msg.is_rx = is_rx
    msg.bitrate_switch = bool(flags & FLAG_BRS)
    msg.error_state_indicator = bool(flags & FLAG_ESI)
    return msg
