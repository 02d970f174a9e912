"""MCAP capture and replay of bus traffic.

`CaptureWriter` records raw frames per bus, decoded DBC messages and controller
telemetry without blocking its caller; `CaptureReader` reads them back;
`recover_file` finalises a file whose writer was killed; `candump_convert`
translates to and from can-utils logs. The `.mcap` python-can plugin lives in
`can_plugin`; `mcap_file.McapFileWriter` writes the files (mcap's record classes
and a lean chunk builder for the messages).
"""

from heavylift.gateway.capture.reader import CaptureReader, NotFinalisedError, RawRecord, read_frames
from heavylift.gateway.capture.recover import RecoveryReport, recover_file
from heavylift.gateway.capture.writer import CaptureError, CaptureStats, CaptureWriter

__all__ = [
    "CaptureError", "CaptureReader", "CaptureStats", "CaptureWriter", "NotFinalisedError", "RawRecord",
    "RecoveryReport", "read_frames", "recover_file",
]
