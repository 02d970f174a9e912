"""One test per bug the property tests and fuzz targets found (each failed before its fix)."""

import math

import pytest
from can import Message

from _fuzzlib import check_capture_bytes, protocol, tmp_dir, write_base_capture
from heavylift.dbc import EncodeError
from heavylift.gateway.capture import candump
from heavylift.gateway.capture.reader import CaptureReader, CorruptCaptureError, NotFinalisedError
from heavylift.gateway.config import ConfigError, load_config, parse_config
from heavylift.virtual_bus.socketcan_frame import FrameFormatError, pack_can_frame

SP = {"ForceSetpoint": 1.0, "StateRequest": 1, "StrokeVelocityRef": 0.0, "Counter": 0, "CRC": 0}


# -- dbc/codec.py: a TypeError leaked out of encode for non-numbers -------------------

@pytest.mark.parametrize("bad", ["x", None, [1], 1j, b"1", {"a": 1}])
def test_regression_encode_non_number_is_encode_error_naming_signal(bad):
    codec = protocol().by_name("SP_LA_A")
    with pytest.raises(EncodeError) as err:
        codec.encode({**SP, "StateRequest": bad})
    assert err.value.message_name == "SP_LA_A" and err.value.signal_name == "StateRequest"
    assert "expected a number" in str(err.value)


@pytest.mark.parametrize("bad", [None, [1, 2, 3, 4], "abcd", 7])
def test_regression_encode_non_mapping_is_encode_error(bad):
    with pytest.raises(EncodeError, match="expected a mapping"):
        protocol().by_name("SP_LA_A").encode(bad)


def test_regression_encode_unknown_keys_of_mixed_types():
    # sorted() of {1, "X"} raised TypeError while building the message
    with pytest.raises(EncodeError, match="unknown signal"):
        protocol().by_name("SP_LA_A").encode({**SP, 1: 1, "X": 2})


def test_regression_encode_huge_int_message_does_not_fail_to_print():
    # repr() of a > 4300-digit int raises ValueError inside the error path
    with pytest.raises(EncodeError, match="too large to print") as err:
        protocol().by_name("SP_LA_A").encode({**SP, "ForceSetpoint": 10**5000})
    assert err.value.signal_name == "ForceSetpoint"


@pytest.mark.parametrize("counter", ["a", None, 1.5])
def test_regression_encode_e2e_bad_counter_is_encode_error(counter):
    with pytest.raises(EncodeError) as err:
        protocol().by_name("SP_LA_A").encode_e2e({"ForceSetpoint": 1.0, "StateRequest": 1, "StrokeVelocityRef": 0.0},
                                                 counter)
    assert err.value.signal_name == "Counter"


# -- gateway/capture/candump.py: bare ValueError from int(), unchecked values ----------

@pytest.mark.parametrize("frame", ["123#R_9", "123#Rz", "123##Z00", "123#0011223344556677_ZZ",
                                   "123#R99", "123#R8_FF", "123#0011223344556677_FF", "123#0011223344556677_3",
                                   "123#R3_9"])
def test_regression_candump_bad_digits_are_format_errors_naming_the_line(frame):
    with pytest.raises(candump.CandumpFormatError, match=r"^line 2: "):
        list(candump.parse_log(["(1.0) can0 123#00", f"(1.0) can0 {frame}"]))


@pytest.mark.parametrize("frame", ["-01#00", "+1F#00", "0x1#00", "1_2#00", "FFF#00", "800#00", "-0000001#00"])
def test_regression_candump_id_must_be_plain_hex_within_11_bits(frame):
    # int(x, 16) accepted signs, '0x' and '_'; a 3-digit ID above 7FF was kept
    with pytest.raises(candump.CandumpFormatError, match=r"^line 1: .*CAN ID"):
        list(candump.parse_log([f"(1.0) can0 {frame}"]))


def test_regression_candump_non_ascii_digits_rejected():
    with pytest.raises(candump.CandumpFormatError, match="^line 1: expected"):
        list(candump.parse_log(["(\u0661.\u0660) can0 123#00"]))


@pytest.mark.parametrize("seconds", ["9" * 5000, "18446744074"])
def test_regression_candump_timestamp_beyond_u64_ns(seconds):
    # 5000 digits made int() raise a bare ValueError; 2**64 ns does not fit MCAP's log_time
    with pytest.raises(candump.CandumpFormatError, match="^line 1: timestamp"):
        list(candump.parse_log([f"({seconds}.0) can0 123#00"]))


def test_candump_fix_keeps_valid_raw_dlcs():  # guard on the fix above, not a regression
    (fr,) = candump.parse_log(["(1.000000) can0 123#0011223344556677_C"])
    assert fr.dlc == 12
    (rr,) = candump.parse_log(["(1.000000) can0 123#R8_F"])
    assert rr.remote and rr.dlc == 15


# -- gateway/config.py: AttributeError, OverflowError, UnicodeDecodeError, RecursionError --

@pytest.mark.parametrize("doc, key", [
    ({"buses": "socketcan:can0"}, "buses"),
    ({"buses": [1]}, "buses"),
    ({"controller": {"rate_hz": 10**400}}, "controller.rate_hz"),
    ({"controller": {"rate_hz": 10**5000}}, "controller.rate_hz"),
    ({"supervision": {"feedback_stale_cycles": 10**5000}}, "supervision.feedback_stale_cycles"),
    ({"limits": {"joint_speed": [10**400] * 6}}, "limits.joint_speed[0]"),
    ({"limits": {"joint_speed": [0.1, math.inf, 0.1, 0.1, 0.1, 0.1]}}, "limits.joint_speed[1]"),
])
def test_regression_config_bad_values_are_config_errors(doc, key):
    with pytest.raises(ConfigError) as err:
        parse_config(doc)
    assert err.value.key == key


@pytest.mark.parametrize("doc", [None, 5, 1.5])
def test_regression_config_non_table_document(doc):
    with pytest.raises(ConfigError) as err:  # was TypeError: not iterable
        parse_config(doc)
    assert err.value.key == "file"


@pytest.mark.parametrize("raw", [b"\xff\xfe\x00a=1", b"a = " + b"[" * 5000 + b"]" * 5000,
                                 b"a = " + b"{b=" * 3000 + b"1" + b"}" * 3000, b"a = " + b"1" * 5000])
def test_regression_load_config_binary_deep_or_huge_is_config_error(tmp_path, raw):
    path = tmp_path / "gw.toml"
    path.write_bytes(raw)
    with pytest.raises(ConfigError, match="not valid TOML") as err:
        load_config(path)
    assert err.value.key == "file"


# -- virtual_bus/socketcan_frame.py: BRS/ESI silently dropped by pack_can_frame ------------

@pytest.mark.parametrize("flag", ["bitrate_switch", "error_state_indicator"])
def test_regression_pack_can_frame_refuses_brs_esi_like_canfd(flag):
    msg = Message(arbitration_id=0x10, is_extended_id=False, data=b"", check=False, **{flag: True})
    with pytest.raises(FrameFormatError) as err:
        pack_can_frame(msg)
    assert err.value.field == flag


# -- gateway/capture/reader.py: garbled files raised struct/zstd/lz4/json/Unicode/Key errors --

@pytest.fixture(scope="module")
def captures():
    work = tmp_dir()
    out = {}
    for comp in ("zstd", "none", "lz4"):
        write_base_capture(work / f"{comp}.mcap", comp)
        out[comp] = (work / f"{comp}.mcap").read_bytes()
    return out


def _flip_everywhere(data: bytes, count: int):
    """`count` copies of data, each with one byte flipped, spread over the whole file."""
    import random

    rng = random.Random(len(data))
    for i in sorted(rng.sample(range(8, len(data) - 8), count)):
        d = bytearray(data)
        d[i] ^= 0x5A
        yield bytes(d)


@pytest.mark.parametrize("comp", ["zstd", "none", "lz4"])
def test_regression_reader_garbled_file_is_not_finalised_error(captures, comp, tmp_path):
    for i, data in enumerate(_flip_everywhere(captures[comp], 25)):
        path = tmp_path / f"{i}.mcap"
        path.write_bytes(data)
        try:
            with CaptureReader(path) as r:
                r.metadata(), r.attachments(), list(r.iter_frames(log_time_order=False))
        except NotFinalisedError:
            pass
        check_capture_bytes(data, tmp_path)


def test_regression_reader_garbled_payload_names_the_frame(tmp_path):
    from heavylift.gateway.capture.reader import RawRecord

    for payload in (b"\xff", b"[]", b'{"id": 1}', b'{"id":-1,"extended":false,"fd":true,"brs":false,"esi":false,'
                    b'"error":false,"remote":false,"dlc":99,"direction":"rx","data":""}'):
        with pytest.raises(CorruptCaptureError, match="raw frame 3 on bus 'base'"):
            RawRecord("base", 5, 3, payload).message()
