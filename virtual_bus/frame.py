"""A frame queued on a bus: the immutable snapshot the medium arbitrates and delivers.

A python-can Message is mutable and senders often reuse one; the medium therefore
snapshots every submitted frame into a `Frame`, with the facts arbitration and
delivery need (priority, SocketCAN can_id and flags, duration) derived once.
Derived fields depend only on a frame's "shape" (ID, flags, length), so they are
derived once per shape: the medium keeps a prototype Frame per shape and copies it
(`with_data`); the bus server and the window faults keep template tuples
(`template_of`, `frame_from_template`).

`flags` is the raw frame's kind (heavylift.dbc.frame_flags, re-exported here): what
receivers read as `(timestamp, arbitration_id, flags, data)`.
"""

from __future__ import annotations

from heavylift.dbc.frame_flags import FLAG_BRS, FLAG_ERROR, FLAG_ESI, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE, flags_of
from heavylift.virtual_bus.socketcan_frame import CAN_ERR_FLAG

__all__ = [
    "ERROR_PRIORITY", "EXTENDED_KEY", "FLAG_BRS", "FLAG_ERROR", "FLAG_ESI", "FLAG_EXTENDED", "FLAG_FD", "FLAG_REMOTE",
    "TEMPLATE_IS_REMOTE", "Frame", "error_frame", "flags_of", "frame_from_template", "priority_of", "template_of",
]

EXTENDED_KEY = 1 << 29  # filter keys: identifier | (extended << 29)
ERROR_PRIORITY = -1  # an error frame needs no arbitration


def priority_of(arbitration_id: int, extended: bool, remote: bool) -> int:
    """The arbitration field as one integer; lower wins, as dominant 0 bits do on the wire.

    Field order: 11 base-ID bits, RTR (standard) or SRR (extended, always 1), IDE,
    18 ID-extension bits, RTR (extended).
    """
    if extended:
        return ((arbitration_id >> 18) << 21) | (1 << 20) | (1 << 19) | ((arbitration_id & 0x3FFFF) << 1) | remote
    return (arbitration_id << 21) | (remote << 20)


class Frame:
    """A submitted frame: an immutable snapshot of the Message plus its bus facts."""

    __slots__ = (
        "priority",
        "filter_key",
        "can_id",  # SocketCAN can_id word (flags included), for the wire
        "fd_flags",  # SocketCAN canfd_frame flags
        "arbitration_id",
        "flags",  # heavylift.dbc.frame_flags bits: the raw frame's kind
        "is_extended_id",
        "is_remote_frame",
        "is_error_frame",
        "is_fd",
        "bitrate_switch",
        "error_state_indicator",
        "data",  # bytes: a sender mutating its Message later changes nothing here
        "dlc",
        "duration",
        "submit_time",
        "port",
    )

    def __init__(self, priority, filter_key, can_id, fd_flags, arbitration_id, extended, remote, error, fd, brs, esi, data, dlc, duration, submit_time):
        self.priority = priority
        self.filter_key = filter_key
        self.can_id = can_id
        self.fd_flags = fd_flags
        self.arbitration_id = arbitration_id
        self.flags = flags_of(extended, fd, brs, esi, error, remote)
        self.is_extended_id = extended
        self.is_remote_frame = remote
        self.is_error_frame = error
        self.is_fd = fd
        self.bitrate_switch = brs
        self.error_state_indicator = esi
        self.data = data
        self.dlc = dlc
        self.duration = duration
        self.submit_time = submit_time
        self.port = None

    def with_data(self, data, submit_time):
        """A frame of this one's shape carrying `data`, submitted at `submit_time` (no port yet)."""
        frame = Frame.__new__(Frame)
        frame.priority = self.priority
        frame.filter_key = self.filter_key
        frame.can_id = self.can_id
        frame.fd_flags = self.fd_flags
        frame.arbitration_id = self.arbitration_id
        frame.flags = self.flags
        frame.is_extended_id = self.is_extended_id
        frame.is_remote_frame = self.is_remote_frame
        frame.is_error_frame = self.is_error_frame
        frame.is_fd = self.is_fd
        frame.bitrate_switch = self.bitrate_switch
        frame.error_state_indicator = self.error_state_indicator
        frame.data = data
        frame.dlc = self.dlc
        frame.duration = self.duration
        frame.submit_time = submit_time
        frame.port = None
        return frame


def error_frame(error_class: int, data: bytes, duration: float, submit_time: float) -> Frame:
    """An error frame of SocketCAN class bits `error_class` (checked by the caller)."""
    return Frame(
        ERROR_PRIORITY, error_class, CAN_ERR_FLAG | error_class, 0, error_class,
        False, False, True, False, False, False, data, len(data), duration, submit_time,
    )


TEMPLATE_IS_REMOTE = 6  # index of is_remote_frame in a template


def template_of(frame: Frame) -> tuple:
    """The fields a frame's shape determines, in frame_from_template's unpacking order."""
    return (
        frame.priority, frame.filter_key, frame.can_id, frame.fd_flags, frame.arbitration_id,
        frame.is_extended_id, frame.is_remote_frame, frame.is_error_frame, frame.is_fd,
        frame.bitrate_switch, frame.error_state_indicator, frame.dlc, frame.duration,
    )


def frame_from_template(template: tuple, data: bytes, submit_time: float) -> Frame:
    """A Frame from a validated shape's template: no re-validation, no re-derivation."""
    frame = Frame.__new__(Frame)
    (
        frame.priority, frame.filter_key, frame.can_id, frame.fd_flags, frame.arbitration_id,
        frame.is_extended_id, frame.is_remote_frame, frame.is_error_frame, frame.is_fd,
        frame.bitrate_switch, frame.error_state_indicator, frame.dlc, frame.duration,
    ) = template
    frame.flags = flags_of(frame.is_extended_id, frame.is_fd, frame.bitrate_switch, frame.error_state_indicator,
                           frame.is_error_frame, frame.is_remote_frame)
    frame.data = data
    frame.submit_time = submit_time
    frame.port = None
    return frame
