"""inspect: the alive counter must advance by exactly 1 (mod 256) per ID; bus load from frame_time."""

import can
import pytest

from heavylift.dbc.frame_time import frame_seconds
from heavylift.gateway.capture import CaptureWriter
from heavylift.gateway.capture.inspect_summary import summarise


def test_counter_gaps_crc_and_load(tmp_path, protocol):
    codec = protocol.by_name("FB_DD_J6")
    values = {s.name: 0 for s in codec.signals if s.name not in ("Counter", "CRC")}
    counters = [254, 255, 0, 1, 3, 3, 4]  # wrap is fine; a skip and a repeat are two failures
    path = tmp_path / "e2e.mcap"
    with CaptureWriter(path, ["end"], protocol=protocol) as w:
        for i, c in enumerate(counters):
            w.write_frame_ns("end", 10**9 + i * 1_000_000, can.Message(
                arbitration_id=codec.frame_id, is_extended_id=False, is_fd=True, bitrate_switch=True,
                data=codec.encode_e2e(values, c)))
        corrupt = bytearray(codec.encode_e2e(values, 5))
        corrupt[0] ^= 1
        w.write_frame_ns("end", 10**9 + 7_000_000, can.Message(arbitration_id=codec.frame_id, is_extended_id=False,
                                                                is_fd=True, bitrate_switch=True, data=bytes(corrupt)))
    bus = summarise(path, protocol)["end"]
    s = bus.ids[(codec.frame_id, False)]
    assert s.name == "FB_DD_J6" and s.count == 8
    assert s.counter_failures == 2 and s.crc_failures == 1
    assert s.max_gap_ns == 1_000_000 and s.rate_hz == pytest.approx(1000.0)
    one = frame_seconds(16, bitrate=1e6, data_bitrate=5e6, fd=True, brs=True)
    assert bus.busy_s == pytest.approx(8 * one)
