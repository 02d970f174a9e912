"""Frames covering every flag combination the raw channel must keep, a pipe-like stream, and a sender
that waits for a capture command to open its bus."""

import io
import threading
import time

import can

T0 = 1_700_000_000.0


def edge_case_frames() -> list[can.Message]:
    t = T0
    msgs = [
        can.Message(timestamp=t + 0.000001, arbitration_id=0x123, is_extended_id=False, data=b"\xde\xad\xbe\xef"),
        can.Message(timestamp=t + 0.000002, arbitration_id=0x000, is_extended_id=False, data=b""),
        can.Message(timestamp=t + 0.000003, arbitration_id=0x1FFFFFFF, is_extended_id=True, data=bytes(range(8))),
        can.Message(timestamp=t + 0.000004, arbitration_id=0x191, is_extended_id=False, is_fd=True,
                    bitrate_switch=True, data=bytes(range(16))),
        can.Message(timestamp=t + 0.000005, arbitration_id=0x191, is_extended_id=False, is_fd=True,
                    bitrate_switch=True, error_state_indicator=True, data=bytes(range(16))),
        can.Message(timestamp=t + 0.000006, arbitration_id=0x7FF, is_extended_id=False, is_fd=True, data=b""),
        can.Message(timestamp=t + 0.000007, arbitration_id=0x1ABCDEF, is_extended_id=True, is_fd=True,
                    bitrate_switch=True, data=bytes(255 - i for i in range(64))),
        can.Message(timestamp=t + 0.000008, arbitration_id=0x100, is_extended_id=False, is_remote_frame=True, dlc=8),
        can.Message(timestamp=t + 0.000009, arbitration_id=0x101, is_extended_id=True, is_remote_frame=True, dlc=0),
        can.Message(timestamp=t + 0.000010, arbitration_id=0x080, is_extended_id=False, is_error_frame=True,
                    data=bytes([0, 4, 0, 0, 0, 0, 0x12, 0x34])),
        can.Message(timestamp=t + 0.000011, arbitration_id=0x222, is_extended_id=False, is_rx=False, data=b"\x01"),
        can.Message(timestamp=t + 123.456789123, arbitration_id=0x333, is_extended_id=False, is_fd=True,
                    data=bytes(12)),
    ]
    return msgs


def frame_key(m: can.Message) -> tuple:
    return (m.timestamp, m.arbitration_id, m.is_extended_id, m.is_fd, m.bitrate_switch, m.error_state_indicator,
            m.is_error_frame, m.is_remote_frame, m.is_rx, m.dlc, bytes(m.data))


class NonSeekable(io.RawIOBase):
    """A pipe-like stream: mcap's make_reader picks its NonSeekingReader for it."""

    def __init__(self, data: bytes):
        self._inner = io.BytesIO(data)

    def readable(self) -> bool:
        return True

    def seekable(self) -> bool:
        return False

    def readinto(self, b) -> int:
        chunk = self._inner.read(len(b))
        b[: len(chunk)] = chunk
        return len(chunk)


def send_when_exists(path, channel: str, frames) -> threading.Thread:
    """Send `frames` on python-can's virtual `channel` once `path` exists (the capture command creates its
    file after it opened the bus, so the frames reach it); returns the started thread."""
    def run():
        deadline = time.monotonic() + 10
        while not path.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        with can.Bus(interface="virtual", channel=channel) as tx:
            for m in frames:
                tx.send(m)
    t = threading.Thread(target=run)
    t.start()
    return t
