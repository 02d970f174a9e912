"""The bus budget: frame lengths, and the 1 kHz design within 60 % on every bus."""

import pytest

from heavylift.dbc import load_protocol
from heavylift.dbc.busload import bus_loads
from heavylift.dbc.frame_time import frame_bits, frame_seconds


def test_classic_frame_lengths_match_canframelen():
    for n in range(9):
        assert frame_bits(n).nominal == 55 + 10 * n
        assert frame_bits(n, stuffing=False).nominal == 47 + 8 * n
        assert frame_bits(n, extended=True).nominal == 80 + 10 * n
        assert frame_bits(n, extended=True, stuffing=False).nominal == 67 + 8 * n
    # an 8-byte classic frame at 1 Mbit/s occupies the bus 111..135 us
    assert frame_seconds(8, bitrate=1e6, stuffing=False) == pytest.approx(111e-6)
    assert frame_seconds(8, bitrate=1e6) == pytest.approx(135e-6)


def test_fd_frame_phases():
    bits = frame_bits(64, fd=True, brs=True)
    # arbitration 17 + 4 stuff + tail 13 at nominal; ESI+DLC+512 data+stuff+SC+CRC21+fixed stuff at data rate
    assert bits.nominal == 34
    assert bits.data == 5 + 512 + (5 + 512) // 4 + 4 + 21 + 7
    slow = frame_bits(64, fd=True, brs=False)
    assert slow.data == 0 and slow.nominal == bits.nominal + bits.data
    with pytest.raises(ValueError, match="one of"):
        frame_bits(9, fd=True)


def test_every_bus_within_sixty_percent_at_one_kilohertz():
    loads = bus_loads(load_protocol(), 1000.0)
    assert {b.bus for b in loads} == {"base", "end", "tool"}
    for b in loads:
        assert b.worst_case_load <= 0.60, (b.bus, b.worst_case_load)
        assert b.cycle_seconds < 1e-3


def test_load_scales_with_the_control_rate():
    slow, fast = bus_loads(load_protocol(), 500.0), bus_loads(load_protocol(), 2000.0)
    for a, b in zip(slow, fast):
        assert b.periodic_load > a.periodic_load


def test_classic_can_cannot_carry_the_drives_on_one_bus():
    proto = load_protocol()
    cyclic = [c for c in proto.messages if c.send_type == "Sync"]
    # every 1 kHz frame on a single 1 Mbit/s classic bus, data split into 8-byte frames
    seconds = sum(-(-c.length // 8) * frame_seconds(min(c.length, 8), bitrate=1e6) for c in cyclic)
    assert seconds * 1000 > 1.0
