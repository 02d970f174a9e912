"""candump log -> MCAP -> candump log, bit exact, in every layout can-utils writes."""

import re
from pathlib import Path

import pytest

from heavylift.gateway.capture import CaptureReader
from heavylift.gateway.capture.candump import CandumpFormatError, LogStyle, format_frame, parse_frame
from heavylift.gateway.capture.candump_convert import export_candump, import_candump

GOLDEN = Path(__file__).with_name("data") / "golden_candump.log"

# can-utils before 2023 (no CANFD_FDF in the flags digit), candump -x direction
# suffixes, two devices right-aligned to the longer name, unpadded relative seconds
LEGACY_MULTI_DEVICE = """\
(0.000100)  vcan0 123#DEADBEEF R
(0.000200) vcan10 191##1000102030405060708090A0B0C0D0E0F T
(1.500000)  vcan0 191##3000102030405060708090A0B0C0D0E0F R
(12.000001) vcan10 7FF##0 R
(12.000002)  vcan0 20000080#0000000000000000 R
"""

PADDED_RELATIVE = """\
(0000000000.000100) can0 0C8#01
(0000000001.250000) can0 12345678##500
"""


def _round_trip(tmp_path, text: str, **kw) -> str:
    src = tmp_path / "in.log"
    src.write_text(text)
    import_candump(src, tmp_path / "x.mcap", **kw)
    export_candump(tmp_path / "x.mcap", tmp_path / "out.log")
    return (tmp_path / "out.log").read_text()


def test_golden_log_round_trips_bit_exact(tmp_path):
    text = GOLDEN.read_text()
    assert _round_trip(tmp_path, text, bus_map={"vcan0": "base"}) == text


# CAN FD frames of no FD length, as candump prints them from vcan (and parse_canframe reads them)
ODD_FD_LENGTHS = """\
(1700000000.000100) vcan0 191##5000102030405060708
(1700000000.000200) vcan0 191##500010203040506070809
(1700000000.000300) vcan0 12345678##4""" + "AB" * 63 + """
"""


@pytest.mark.parametrize("text", [LEGACY_MULTI_DEVICE, PADDED_RELATIVE, ODD_FD_LENGTHS],
                         ids=["legacy-multi", "padded", "odd-fd-lengths"])
def test_other_layouts_round_trip(tmp_path, text):
    assert _round_trip(tmp_path, text) == text


def test_fd_frames_of_no_fd_length_import_with_their_real_length(tmp_path):
    src = tmp_path / "in.log"
    src.write_text(ODD_FD_LENGTHS)
    stats = import_candump(src, tmp_path / "x.mcap")
    assert stats.frames == 3 and stats.irregular_by_reason == {"fd_length": 3} and stats.unwritable_frames == 0
    with CaptureReader(tmp_path / "x.mcap") as reader:
        frames = [m for _b, m in reader.iter_frames(log_time_order=False)]
    assert [(m.is_fd, m.dlc, bytes(m.data)) for m in frames] == [
        (True, 9, bytes(range(9))), (True, 10, bytes(range(10))), (True, 63, b"\xab" * 63)]


def test_import_names_buses_and_keeps_flags(tmp_path):
    src = tmp_path / "in.log"
    src.write_text(GOLDEN.read_text())
    import_candump(src, tmp_path / "x.mcap", bus_map={"vcan0": "base"})
    with CaptureReader(tmp_path / "x.mcap") as reader:
        assert reader.buses == ["base"]
        frames = [m for _b, m in reader.iter_frames(log_time_order=False)]
    brs_esi = frames[2]
    assert brs_esi.is_fd and brs_esi.bitrate_switch and brs_esi.error_state_indicator
    assert frames[9].is_error_frame and frames[9].arbitration_id == 0x80
    assert frames[7].is_remote_frame and frames[7].dlc == 8
    assert frames[5].is_extended_id and len(frames[5].data) == 64


def test_frame_syntax_matches_can_utils():
    style = LogStyle(fd_flags_fdf=False)
    assert format_frame(parse_frame("123##1" + "11" * 12), style) == "123##1" + "11" * 12
    assert parse_frame("00000123#R3")["extended"] and parse_frame("00000123#R3")["dlc"] == 3
    assert parse_frame("20000080#0000000000000000")["error"]
    assert not parse_frame("20000080#0000000000000000")["extended"]


@pytest.mark.parametrize("line, expected", [
    ("(1.0) vcan0 12#00", "3 or 8 hex digits"),
    ("(1.0) vcan0 123#0", "odd number"),
    ("(1.0) vcan0 123#000102030405060708", "at most 8 bytes"),
    ("(1.0) vcan0 123##1" + "00" * 65, "CAN FD frame carries at most 64 bytes, not 65"),
    ("vcan0 123#00", "expected '(seconds.fraction) device frame'"),
])
def test_bad_lines_are_named(tmp_path, line, expected):
    src = tmp_path / "bad.log"
    src.write_text("(1.000000) vcan0 123#00\n" + line + "\n")
    with pytest.raises(CandumpFormatError, match=re.escape(expected)) as err:
        import_candump(src, tmp_path / "x.mcap")
    assert "line 2" in str(err.value)
    assert not (tmp_path / "x.mcap").exists()
