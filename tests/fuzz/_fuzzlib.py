"""The invariants ("oracles") every decoder must keep, shared by the hypothesis
property tests (`test_prop_*.py`) and the atheris targets (`fuzz_*.py`).

Each `check_*` function takes one input, runs the code under test and asserts
what must hold; an exception of any type other than the documented error
escapes, which is the failure both harnesses look for.
"""

from __future__ import annotations

import math
import os
import re
import tempfile
from functools import lru_cache
from pathlib import Path

from hypothesis import HealthCheck, settings

# Fixed derandomized settings: every run of the suite tries the same examples.
FUZZ_SETTINGS = settings(max_examples=300, derandomize=True, deadline=None, database=None,
                         suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                                HealthCheck.data_too_large])
FILE_SETTINGS = settings(FUZZ_SETTINGS, max_examples=60)  # examples that write and read files


@lru_cache(maxsize=1)
def protocol():
    from heavylift.dbc import load_protocol

    return load_protocol()


# -- DBC codec --------------------------------------------------------------------

def used_mask(codec) -> bytes:
    """The bits of the frame some signal covers (the rest encode as zero)."""
    mask = 0
    for s in codec.signals:
        mask |= ((1 << s.length) - 1) << s.start
    return mask.to_bytes(codec.length, "little")


def raw_bounds(s) -> tuple[int, int]:
    """Raw values whose physical value is inside the DBC [minimum, maximum]."""
    lo = max(s.raw_minimum, math.ceil((s.minimum - s.offset) / s.scale - 1e-9))
    hi = min(s.raw_maximum, math.floor((s.maximum - s.offset) / s.scale + 1e-9))
    return lo, hi


def pack_raw(codec, raws: dict[str, int]) -> bytes:
    """Frame bytes for raw signal values, by plain bit arithmetic (independent of the codec)."""
    word = 0
    for s in codec.signals:
        word |= (raws[s.name] & ((1 << s.length) - 1)) << s.start
    return word.to_bytes(codec.length, "little")


def check_decode_frame(frame_id, data, extended, is_fd) -> None:
    from heavylift.dbc import Decoded, DecodeStatus

    proto = protocol()
    d = proto.decode_frame(frame_id, data, extended=extended, is_fd=is_fd)  # must never raise
    assert isinstance(d, Decoded) and isinstance(d.status, DecodeStatus)
    if not d.ok:
        assert d.values is None and isinstance(d.error, str) and d.error
        return
    codec = d.codec
    assert codec is proto.by_id(frame_id, extended) and len(data) == codec.length
    assert tuple(d.values) == codec.signal_names
    in_range = True
    for s in codec.signals:
        v = d.values[s.name]
        lo = s.raw_minimum * s.scale + s.offset
        hi = s.raw_maximum * s.scale + s.offset
        tol = abs(s.scale) * 1e-6
        assert lo - tol <= v <= hi + tol, (s.name, v)
        in_range &= s.minimum - tol <= v <= s.maximum + tol
    mask = used_mask(codec)
    canonical = all(b & ~m == 0 for b, m in zip(bytes(data), mask))
    if in_range and canonical:
        assert codec.encode(d.values) == bytes(data)


def check_decode(codec, data) -> None:
    """codec.decode: a dict of every signal for the right length, ValueError otherwise."""
    if len(data) != codec.length:
        try:
            codec.decode(data)
        except ValueError as e:
            assert codec.name in str(e)
            return
        raise AssertionError(f"{codec.name}.decode accepted {len(data)} bytes")
    values = codec.decode(data)
    assert tuple(values) == codec.signal_names


def check_encode(codec, values) -> bytes | None:
    """codec.encode: bytes, or an EncodeError naming the message (and the signal if one is at fault)."""
    from heavylift.dbc import EncodeError

    try:
        data = codec.encode(values)
    except EncodeError as e:
        assert e.message_name == codec.name and str(e).startswith(codec.name), str(e)
        if e.signal_name is not None:
            keys = set(values) if hasattr(values, "keys") else set()
            assert e.signal_name in codec.signal_names or e.signal_name in keys, str(e)
        return None
    assert isinstance(data, bytes) and len(data) == codec.length
    back = codec.decode(data)
    for s in codec.signals:
        v = float(values[s.name])
        assert abs(back[s.name] - v) <= abs(s.scale) / 2 + abs(s.scale) * 1e-6 + abs(v) * 1e-12, (s.name, v)
    return data


# -- SocketCAN frames -------------------------------------------------------------

FRAME_FIELDS = ("arbitration_id", "is_extended_id", "is_remote_frame", "is_error_frame", "is_fd",
                "bitrate_switch", "error_state_indicator", "dlc")


def same_frame(a, b) -> bool:
    return all(getattr(a, f) == getattr(b, f) for f in FRAME_FIELDS) and bytes(a.data) == bytes(b.data)


def check_unpack_frame(buf: bytes) -> None:
    """Any bytes: FrameFormatError or a Message that packs back and unpacks to itself."""
    from can import Message

    from heavylift.virtual_bus import socketcan_frame as sf

    for unpack, pack in ((sf.unpack_frame, sf.pack_frame), (sf.unpack_can_frame, sf.pack_can_frame),
                         (sf.unpack_canfd_frame, sf.pack_canfd_frame)):
        try:
            msg = unpack(buf)
        except sf.FrameFormatError as e:
            assert e.field and str(e).startswith(e.field)
            continue
        assert isinstance(msg, Message)
        if unpack is sf.unpack_frame and len(buf) == sf.CANFD_MTU and not msg.is_fd:
            pack = sf.pack_canfd_frame  # a classic frame carried in a canfd_frame
        again = pack(msg)
        assert len(again) == len(buf)
        assert same_frame(unpack(again), msg)
        assert pack(unpack(again)) == again


def check_pack_message(msg) -> None:
    """Any Message: FrameFormatError, or bytes that unpack to the same frame."""
    from heavylift.virtual_bus import socketcan_frame as sf

    for pack, unpack in ((sf.pack_frame, sf.unpack_frame), (sf.pack_can_frame, sf.unpack_can_frame),
                         (sf.pack_canfd_frame, sf.unpack_canfd_frame)):
        try:
            buf = pack(msg)
        except sf.FrameFormatError as e:
            assert e.field
            continue
        back = unpack(buf)
        want_data = b"" if msg.is_remote_frame else bytes(msg.data)
        assert (back.arbitration_id, back.is_extended_id, back.is_remote_frame, back.is_error_frame,
                back.bitrate_switch, back.error_state_indicator, bytes(back.data)) == (
            msg.arbitration_id, bool(msg.is_extended_id) and not msg.is_error_frame, bool(msg.is_remote_frame),
            bool(msg.is_error_frame), bool(msg.bitrate_switch), bool(msg.error_state_indicator), want_data)


# -- candump ----------------------------------------------------------------------

_LINE_ERROR = re.compile(r"^line \d+: ")


def check_parse_log(text: str) -> None:
    """Any text: CandumpFormatError naming the line, or frames that format and parse back identically."""
    from heavylift.gateway.capture import candump

    lines = text.split("\n")
    try:
        frames = list(candump.parse_log(lines))
    except candump.CandumpFormatError as e:
        assert _LINE_ERROR.match(str(e)), str(e)
        return
    style = candump.LogStyle(seconds_width=0, fraction_digits=9, device_width=0, direction_suffix=True)
    for fr in frames:
        assert 0 <= fr.timestamp_ns < 1 << 64
        assert 0 <= fr.id <= (0x1FFFFFFF if fr.extended or fr.error else 0x7FF)
        assert 0 <= fr.dlc <= 15 and len(fr.data) <= 64
        assert len(fr.data) <= 8 or fr.fd
        line = candump.format_line(fr.timestamp_ns, fr.device, fr.fields(), style)
        (again,) = candump.parse_log([line])
        assert again == fr, (line, fr, again)


def check_parse_frame(text: str) -> None:
    from heavylift.gateway.capture import candump

    try:
        fields = candump.parse_frame(text, "frame")
    except candump.CandumpFormatError as e:
        assert str(e).startswith("frame: ")
        return
    fields.pop("_flags", None)
    assert 0 <= fields["id"] <= 0x1FFFFFFF and 0 <= fields["dlc"] <= 15


# -- MCAP capture files -----------------------------------------------------------

def tmp_dir() -> Path:
    """A scratch directory, in RAM when /dev/shm exists; removed at exit."""
    import atexit
    import shutil

    base = "/dev/shm" if os.path.isdir("/dev/shm") else None
    path = tempfile.mkdtemp(prefix="heavylift-fuzz-", dir=base)
    atexit.register(shutil.rmtree, path, True)
    return Path(path)


def write_base_capture(path: Path, compression: str = "zstd") -> list:
    """A small finalised capture of several chunks; returns its frames in file order."""
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "capture"))
    from capture_frames import edge_case_frames

    from heavylift.gateway.capture.writer import CaptureWriter

    w = CaptureWriter(path, ["base"], protocol=protocol(), chunk_size=512, compression=compression, durable=False)
    msgs = edge_case_frames() * 4
    for m in msgs:
        w.write_frame("base", m)
    w.close()
    return read_capture(path)


def read_capture(path) -> list:
    """Everything a reader of a finalised file looks at; raises only NotFinalisedError."""
    from heavylift.gateway.capture.reader import CaptureReader

    with CaptureReader(path) as r:
        r.metadata()
        r.attachments()
        r.message_counts()
        _ = r.buses
        return [(bus, m) for bus, m in r.iter_frames(log_time_order=False)]


def check_capture_bytes(data: bytes, work: Path, original: list | None = None) -> None:
    """A possibly truncated/garbled capture: reading gives frames or NotFinalisedError;
    recovery always succeeds, and a pure truncation recovers a prefix of `original`."""
    from heavylift.gateway.capture.reader import NotFinalisedError
    from heavylift.gateway.capture.recover import recover_file

    src, out = work / "in.mcap", work / "out.mcap"
    src.write_bytes(data)
    try:
        read_capture(src)
    except NotFinalisedError:
        pass
    report = recover_file(src, out)  # must not raise
    assert report.messages >= 0
    try:
        frames = read_capture(out)
    except NotFinalisedError:
        frames = None
    if original is not None:
        assert frames is not None, "a truncated file must recover to a readable file"
        got = [(b, m.timestamp, m.arbitration_id, bytes(m.data)) for b, m in frames]
        want = [(b, m.timestamp, m.arbitration_id, bytes(m.data)) for b, m in original]
        assert got == want[: len(got)], "recovered frames are not a prefix of the original"


# -- configuration ----------------------------------------------------------------

def check_parse_config(doc) -> None:
    """Any TOML-like document: a GatewayConfig within every declared range, or a ConfigError naming a key."""
    from heavylift.gateway.config import _RANGES, ConfigError, GatewayConfig, parse_config

    try:
        cfg = parse_config(doc, source="fuzz.toml")
    except ConfigError as e:
        assert isinstance(e.key, str) and e.key
        assert str(e).startswith(f"fuzz.toml: {e.key}: ")
        top = re.split(r"[.\[]", e.key, maxsplit=1)[0]
        assert top == "file" or top in doc, (e.key, list(doc))
        return
    assert isinstance(cfg, GatewayConfig)
    for key, (lo, hi) in _RANGES.items():
        section, name = key.split(".")
        v = getattr(getattr(cfg, section), name)
        assert v is None or (math.isfinite(v) and lo <= v <= hi), (key, v)
    speeds = cfg.limits.joint_speed
    assert speeds is None or all(math.isfinite(v) and v > 0 for v in speeds)
    assert all(isinstance(v, str) and ":" in v for v in cfg.buses.values())


def check_load_config(raw: bytes, work: Path) -> None:
    from heavylift.gateway.config import ConfigError, GatewayConfig, load_config

    path = work / "gw.toml"
    path.write_bytes(raw)
    try:
        cfg = load_config(path)
    except ConfigError as e:
        assert e.key
        return
    assert isinstance(cfg, GatewayConfig)


# -- operator inputs and sensor values on the bus -----------------------------------

def check_setpoints(force_limit: float, torque_limit: float, setpoints: dict, state_request: int) -> None:
    """Any float setpoint: a frame that decodes, within the limit and the DBC range."""
    from heavylift.dbc.machine import load_machine
    from heavylift.gateway.frames import FrameBuilder

    proto = protocol()
    machine = load_machine()
    builder = FrameBuilder(proto, machine, force_limit_n=force_limit, torque_limit_nm=torque_limit)
    frames = builder.setpoints(dict(setpoints), state_request)
    assert len(frames) == len(setpoints)
    clamped = 0
    for (drive, value), (_bus, msg) in zip(setpoints.items(), frames):
        codec = proto.by_name(machine.drive(drive).setpoint)
        d = proto.decode_frame(msg.arbitration_id, bytes(msg.data), extended=msg.is_extended_id, is_fd=msg.is_fd)
        assert d.ok, d.error
        signal = codec.signal(machine.drive(drive).setpoint_signal)
        got = d.values[signal.name]
        limit = builder._limits[drive]
        assert signal.minimum <= got <= signal.maximum and -limit - signal.scale <= got <= limit + signal.scale
        if -limit <= value <= limit:
            assert abs(got - value) <= signal.scale / 2 + 1e-9
        else:
            clamped += 1
            assert got == 0.0 if value != value else abs(abs(got) - limit) <= signal.scale / 2 + 1e-9
    assert sum(builder.clamped.values()) == clamped


def check_sensor_node(kind: str, values: list, flags: tuple = (0, False, False, False)) -> None:
    """Any float sensor sample: a frame that decodes with every value within the DBC range."""
    from heavylift.dbc.enums import SensorStatus
    from heavylift.virtual_bus.plant import sensor_nodes as sn

    proto = protocol()
    if kind == "imu":
        node = sn.AccelerometerNode(proto, "IMU_ACCEL", "HB_IMU")
        bus, frame = node.frame(values[:3])
    elif kind == "joystick":
        node = sn.JoystickNode(proto, "JOYSTICK", "HB_JOYSTICK")
        mode, joint_space, deadman, estop = flags
        bus, frame = node.frame(values[:6], mode_request=mode, joint_space=joint_space, deadman=deadman, estop=estop)
    else:
        node = sn.WrenchNode(proto, "FT_WRENCH" if kind == "ft" else "HANDLE_WRENCH",
                             "HB_FTS" if kind == "ft" else "HB_HANDLE")
        bus, frame = node.frame(values[:6])
    d = proto.decode_frame(frame.frame_id, bytes(frame.data))
    assert d.ok, d.error
    for s in d.codec.signals:
        assert s.minimum <= d.values[s.name] <= s.maximum, (s.name, d.values[s.name])
    if "SensorStatus" in d.values:
        assert (d.values["SensorStatus"] >= SensorStatus.DEGRADED) == (node.saturated > 0)
