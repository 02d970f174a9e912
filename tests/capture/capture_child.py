"""A capture process that writes until killed, printing how many frames its
writer thread has put into the MCAP writer (flushed on every line)."""

import sys
import time

import can

from heavylift.gateway.capture import CaptureWriter

path, chunk_size = sys.argv[1], int(sys.argv[2])
writer = CaptureWriter(path, ["base"], decode=False, chunk_size=chunk_size, flush_interval=0.2)
i = 0
t0 = 1_700_000_000.0
while True:
    batch = [can.Message(timestamp=t0 + (i + k) * 1e-4, arbitration_id=0x191, is_extended_id=False, is_fd=True,
                         bitrate_switch=True, data=(i + k).to_bytes(4, "little") * 4) for k in range(20)]
    writer.write_frames("base", batch)
    i += 20
    time.sleep(0.001)
    print(writer.stats.frames, flush=True)
