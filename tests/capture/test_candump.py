"""candump log -> MCAP -> candump log, bit exact, in every layout can-utils writes."""

import re
from pathlib import Path

import pytest

from heavylift.gateway.capture import CaptureReader
from heavylift.gateway.capture.candump import (CandumpFormatError, InvalidLinesError, LogStyle, format_frame,
                                              parse_frame)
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
    # a line that does not start with '(' is skipped, as canplayer skips it (issue 21): one that does, but is
    # not a frame line, is named
    ("(1.0) vcan0", "expected '(seconds.fraction) device frame'"),
    ("(1.000000) vcan0 123##9AA", "CAN FD flags digit '9' sets 0x8, which is no CAN FD flag"),
])
def test_bad_lines_are_named(tmp_path, line, expected):
    src = tmp_path / "bad.log"
    src.write_text("(1.000000) vcan0 123#00\n" + line + "\n")
    with pytest.raises(CandumpFormatError, match=re.escape(expected)) as err:
        import_candump(src, tmp_path / "x.mcap")
    assert "line 2" in str(err.value)
    assert not (tmp_path / "x.mcap").exists()


# -- as can-utils reads and writes logs (issue 21, defects 4 and 5) ------------------------------------

def test_lines_canplayer_skips_are_skipped(tmp_path):
    """canplayer reads a line as a frame only if it starts with '(' (canplayer.c: `buf[0] != '('`)."""
    src = tmp_path / "in.log"
    src.write_bytes(b"# candump -L vcan0 \xc2\xb7 recorded on the bench\n\n(1436509052.249713) vcan0 123#DEADBEEF\n"
                    b"   (1436509052.249800) vcan0 124#00\nvcan0 125#00\n\r\n(1436509052.249900) vcan0 126#01\n")
    stats = import_candump(src, tmp_path / "x.mcap")
    assert stats.frames == 2 and stats.skipped_lines == 5 and stats.invalid_lines == []
    assert "5 skipped (not frames: comments, blank), 0 invalid" in stats.report()
    export_candump(tmp_path / "x.mcap", tmp_path / "out.log")
    assert (tmp_path / "out.log").read_text() == ("(1436509052.249713) vcan0 123#DEADBEEF\n"
                                                  "(1436509052.249900) vcan0 126#01\n")


BAD_LINES = """\
(1.000000) vcan0 123#00
(1.000100) vcan0 12#00
(1.000200) vcan0 124#01
(1.000300) vcan0 125#0
(1.000400) vcan0 126##9AA
(1.000500) vcan0 127#02
"""
BAD_REASONS = [
    (2, "line 2: expected 3 or 8 hex digits then '#', got '12#00'"),
    (4, "line 4: odd number of hex digits in data '0'"),
    (5, "line 5: CAN FD flags digit '9' sets 0x8, which is no CAN FD flag; expected a digit of BRS 0x1, ESI 0x2, "
        "FDF 0x4 in '126##9AA'"),
]


def test_every_invalid_line_is_named_and_nothing_is_written(tmp_path):
    src = tmp_path / "bad.log"
    src.write_text(BAD_LINES)
    with pytest.raises(InvalidLinesError) as err:
        import_candump(src, tmp_path / "x.mcap")
    assert err.value.lines == BAD_REASONS
    assert str(err.value) == (f"{src}: 3 invalid lines ({'; '.join(r for _, r in BAD_REASONS)}); expected "
                              "'(seconds.fraction) device frame' lines as candump -L writes them; nothing was written "
                              "(--skip-invalid writes the valid frames and counts the rest)")
    assert not (tmp_path / "x.mcap").exists()


def test_skip_invalid_writes_the_valid_frames_and_counts_the_rest(tmp_path):
    src = tmp_path / "bad.log"
    src.write_text(BAD_LINES)
    stats = import_candump(src, tmp_path / "x.mcap", skip_invalid=True)
    assert stats.frames == 3 and stats.invalid_lines == BAD_REASONS
    assert "0 skipped (not frames: comments, blank), 3 invalid and left out" in stats.report()
    export_candump(tmp_path / "x.mcap", tmp_path / "out.log")
    assert (tmp_path / "out.log").read_text() == "".join(
        line + "\n" for i, line in enumerate(BAD_LINES.splitlines(), 1) if i not in (2, 4, 5))


# as `candump -L any` writes them: every name wider than "any", so none is padded
ANY_DEVICES = """\
(1700000000.000100) vcan0 123#01
(1700000000.000200) vcan10 124#02
(1700000000.000300) can1 125#03
"""
# as `candump -L c0 vcan10` writes them: right-aligned to the longer name
ALIGNED_DEVICES = """\
(1700000000.000100)     c0 123#01
(1700000000.000200) vcan10 124#02
"""
# can-utils before and since 2023 in one file (two captures concatenated): ##0/##1 and ##4/##5
MIXED_FDF = """\
(1700000000.000100) vcan0 191##4AA
(1700000000.000200) vcan0 192##0BB
(1700000000.000300) vcan0 193##1CC
(1700000000.000400) vcan0 194##5DD
(1700000000.000500) vcan0 195##7EE
"""
# canplayer's sscanf takes any white space between the fields; this layout is kept as exceptions
TABS = "(1700000000.000100)\tvcan0\t123#01\n(1700000000.000200) vcan0  124#02 R\n(1700000000.000300) vcan0 125#03\n"
# padding, fraction digits and direction suffixes changing within a file
ODD_LINES = """\
(1700000000.000100) vcan0 123#01 R
(1700000000.000200000) vcan0 124#02 T
(0000000001.000300) vcan0 125#03
(1.000400) vcan0 126#04 R
"""


@pytest.mark.parametrize("text", [ANY_DEVICES, ALIGNED_DEVICES, MIXED_FDF, TABS, ODD_LINES],
                         ids=["candump-any", "aligned", "mixed-fdf", "tabs", "odd-lines"])
def test_every_line_layout_round_trips(tmp_path, text):
    assert _round_trip(tmp_path, text) == text


def test_only_odd_lines_are_recorded_as_exceptions(tmp_path):
    from heavylift.gateway.capture.candump import METADATA_RECORD

    for text, exceptions in ((ANY_DEVICES, None), (ALIGNED_DEVICES, None), (GOLDEN.read_text(), None),
                             (MIXED_FDF, {"vcan0/2": {"F": False}, "vcan0/3": {"F": False}}),
                             (TABS, {"vcan0/1": {"d": "\t", "x": "\t"}, "vcan0/2": {"t": " ", "x": "  "}})):
        src = tmp_path / "in.log"
        src.write_text(text)
        import_candump(src, tmp_path / "x.mcap")
        with CaptureReader(tmp_path / "x.mcap") as reader:
            record = reader.metadata()[METADATA_RECORD]
        assert (None if "exceptions" not in record else __import__("json").loads(record["exceptions"])) == exceptions
        (tmp_path / "x.mcap").unlink()


def test_fd_flag_digits_are_those_linux_defines(tmp_path):
    """linux/can.h: CANFD_BRS 0x01, CANFD_ESI 0x02, CANFD_FDF 0x04; parse_canframe keeps whatever nibble it
    reads in canfd_frame.flags, the raw record holds BRS and ESI only: 0x8 would be lost, so it is refused."""
    for digit in "89ABCDEF":
        with pytest.raises(CandumpFormatError, match=f"flags digit '{digit}' sets 0x8"):
            parse_frame(f"123##{digit}AA")
    for digit, (brs, esi) in zip("01234567", [(0, 0), (1, 0), (0, 1), (1, 1)] * 2):
        fields = parse_frame(f"123##{digit}AA")
        assert (fields["brs"], fields["esi"], fields["_flags"]) == (bool(brs), bool(esi), int(digit))
