"""DBC codec properties: decode_frame never raises, decode/encode raise only their
documented errors, and encode(decode(x)) == x for every in-range frame."""

from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import (FUZZ_SETTINGS, check_decode, check_decode_frame, check_encode, pack_raw, protocol,
                      raw_bounds)

PROTO = protocol()
CODECS = PROTO.messages
KNOWN_IDS = sorted({c.frame_id for c in CODECS})

frame_ids = st.one_of(st.sampled_from(KNOWN_IDS), st.integers(0, 0x1FFFFFFF), st.integers())
payloads = st.one_of(st.binary(max_size=72), st.sampled_from(CODECS).flatmap(lambda c: st.binary(min_size=c.length,
                                                                                                  max_size=c.length)))
bytes_like = st.sampled_from([bytes, bytearray, memoryview])


@FUZZ_SETTINGS
@given(frame_ids, payloads, st.booleans(), st.sampled_from([None, True, False]), bytes_like)
def test_decode_frame_never_raises(frame_id, data, extended, is_fd, kind):
    check_decode_frame(frame_id, kind(data), extended, is_fd)


@st.composite
def in_range_frames(draw):
    codec = draw(st.sampled_from(CODECS))
    raws = {s.name: draw(st.integers(*raw_bounds(s))) for s in codec.signals}
    data = pack_raw(codec, raws)
    if codec.e2e:  # give it a valid CRC so decode_frame accepts it
        data = data[:-2] + codec.crc(data).to_bytes(2, "little")
    return codec, raws, data


@FUZZ_SETTINGS
@given(in_range_frames())
def test_in_range_frames_round_trip(frame):
    codec, raws, data = frame
    values = codec.decode(data)
    for s in codec.signals:
        if s.name != "CRC":  # the CRC was recomputed after packing
            assert abs(values[s.name] - (raws[s.name] * s.scale + s.offset)) <= abs(s.scale) * 1e-6
    assert codec.encode(values) == data
    d = PROTO.decode_frame(codec.frame_id, data, extended=codec.is_extended, is_fd=codec.is_fd)
    assert d.ok and d.values == values


@FUZZ_SETTINGS
@given(st.sampled_from(CODECS), st.binary(max_size=72))
def test_decode_raises_only_value_error_on_wrong_length(codec, data):
    check_decode(codec, data)


# every kind of value an operator, a config file or a bug could hand the encoder
anything = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(), st.integers(-(10**5000), 10**5000),
    st.booleans(), st.none(), st.text(max_size=5), st.binary(max_size=4), st.complex_numbers(),
    st.lists(st.floats(), max_size=2), st.fractions(), st.decimals(allow_nan=True),
)


@st.composite
def encode_inputs(draw):
    codec = draw(st.sampled_from(CODECS))
    values = {}
    for s in codec.signals:
        choice = draw(st.integers(0, 9))
        if choice == 0:
            continue  # missing
        if choice <= 5:  # in or near the range
            lo, hi = s.minimum, s.maximum
            span = hi - lo
            values[s.name] = draw(st.floats(lo - span * 0.01, hi + span * 0.01, allow_nan=False))
        else:
            values[s.name] = draw(anything)
    if draw(st.integers(0, 9)) == 0:
        values[draw(st.one_of(st.text(max_size=6), st.integers()))] = draw(anything)  # unknown key
    return codec, values


@FUZZ_SETTINGS
@given(encode_inputs())
def test_encode_raises_only_encode_error_naming_the_signal(inputs):
    codec, values = inputs
    check_encode(codec, values)


@FUZZ_SETTINGS
@given(st.sampled_from(CODECS), st.one_of(st.none(), st.lists(st.integers(), max_size=3), st.text(max_size=3),
                                          st.integers(), st.tuples(st.text(max_size=3))))
def test_encode_of_a_non_mapping_is_an_encode_error(codec, values):
    from heavylift.dbc import EncodeError

    try:
        codec.encode(values)
    except EncodeError as e:
        assert e.message_name == codec.name
    else:
        raise AssertionError("encode accepted a non-mapping")


E2E_CODECS = [c for c in CODECS if c.e2e]


@FUZZ_SETTINGS
@given(st.sampled_from(E2E_CODECS), st.one_of(st.integers(), st.floats(), st.text(max_size=3), st.none()),
       st.data())
def test_encode_e2e_counter_and_values(codec, counter, data):
    from heavylift.dbc import EncodeError

    values = {s.name: draw_in_range(data, s) for s in codec.signals if s.name not in ("Counter", "CRC")}
    try:
        out = codec.encode_e2e(values, counter)
    except EncodeError as e:
        assert e.message_name == codec.name and e.signal_name == "Counter"
        assert not isinstance(counter, int) or isinstance(counter, bool)
        return
    assert codec.crc_ok(out) and codec.counter_of(out) == counter & 0xFF
    assert PROTO.decode_frame(codec.frame_id, out, is_fd=codec.is_fd).ok


def draw_in_range(data, s):
    lo, hi = raw_bounds(s)
    return data.draw(st.integers(lo, hi)) * s.scale + s.offset
