"""candump log lines: arbitrary text -> CandumpFormatError naming the line, or frames
that format and parse back to themselves."""

from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import FUZZ_SETTINGS, check_parse_frame, check_parse_log

HEX = "0123456789ABCDEFabcdef"
FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)

hex_text = st.text(HEX, max_size=12)
noise = st.text(st.sampled_from(HEX + "#_Rr+-x. ()\t\r٣Zz"), max_size=20)


@st.composite
def frames(draw):
    ident = draw(st.one_of(st.text(HEX, min_size=3, max_size=3), st.text(HEX, min_size=8, max_size=8),
                           st.sampled_from(["7FF", "800", "FFF", "20000080", "1FFFFFFF", "-01", "+1F", "0x1"]),
                           st.text(HEX, max_size=9)))
    kind = draw(st.integers(0, 4))
    if kind == 0:
        n = draw(st.integers(0, 9))
        body = draw(st.binary(min_size=n, max_size=n)).hex()
        if draw(st.booleans()):
            body += "_" + draw(st.one_of(st.text(HEX, max_size=2), noise))
    elif kind == 1:
        body = "R" + draw(st.one_of(st.just(""), st.text(HEX, max_size=1), st.text(HEX + "_", max_size=4), noise))
    elif kind == 2:
        n = draw(st.sampled_from(FD_LENGTHS + (9, 13)))
        body = "#" + draw(st.one_of(st.text(HEX, min_size=1, max_size=1), noise.map(lambda t: t[:1]))) + \
            draw(st.binary(min_size=n, max_size=n)).hex()
    elif kind == 3:
        body = draw(hex_text)
    else:
        body = draw(noise)
    return f"{ident}#{body}"


@st.composite
def lines(draw):
    sec = draw(st.one_of(st.integers(0, 2**34).map(str), st.integers(0, 10).map(lambda n: f"{n:010d}"),
                         st.text("0123456789", min_size=1, max_size=25), st.just("")))
    frac = draw(st.text("0123456789", min_size=0, max_size=11))
    gap = " " * draw(st.integers(0, 3))
    device = draw(st.one_of(st.sampled_from(["vcan0", "can10", "x"]), st.text(max_size=6)))
    suffix = draw(st.sampled_from(["", " R", " T", " X", "  R"]))
    frame = draw(st.one_of(frames(), noise))
    return f"({sec}.{frac}){gap}{device} {frame}{suffix}"


@FUZZ_SETTINGS
@given(st.lists(st.one_of(lines(), st.text(max_size=40), st.just("")), min_size=1, max_size=4))
def test_parse_log_of_arbitrary_lines(text_lines):
    check_parse_log("\n".join(text_lines))


@FUZZ_SETTINGS
@given(st.one_of(frames(), st.text(max_size=30)))
def test_parse_frame_of_arbitrary_text(text):
    check_parse_frame(text)
