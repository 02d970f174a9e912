"""The gateway's configuration: one TOML file, validated at start-up.

Every key is declared once below with its type, default and allowed range, so
an error can name the offending key (`supervision.heartbeat_timeout_s`) and say
what was expected, and an unknown key is an error that lists the known ones, not
a silently ignored typo.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

FRICTION_MODES = ("none", "compensated")
LOGICAL_BUSES = ("base", "end", "tool")


class ConfigError(ValueError):
    """A configuration value is wrong: names the key and what was expected."""

    def __init__(self, key: str, detail: str, source: str | None = None):
        self.key = key
        where = f"{source}: " if source else ""
        super().__init__(f"{where}{key}: {detail}")


def _r(value: Any, limit: int = 200) -> str:
    """repr for an error message: bounded, and safe for ints past Python's 4300-digit str limit."""
    try:
        text = repr(value)
    except ValueError:
        return f"<{type(value).__name__} too large to print>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


@dataclass(frozen=True)
class Limits:
    joint_speed: tuple[float, ...] | None = None  # rad/s (m/s for J3), J1..J6; None: the machine's
    cartesian_speed_m_s: float = 0.25  # the payload's speed in Cartesian motion and insertion
    cartesian_rate_rad_s: float = 0.3  # ... and its turn rate
    force_setpoint_n: float = 250_000.0  # the linear actuators' setpoints are clamped to this
    torque_setpoint_nm: float = 40_000.0  # the direct drives' setpoints are clamped to this


@dataclass(frozen=True)
class Supervision:
    heartbeat_timeout_s: float = 0.35  # 3.5 heartbeat periods of 100 ms
    feedback_stale_cycles: int = 5
    hold_before_disable_s: float = 0.5
    startup_timeout_s: float = 10.0  # the start-up says what it still waits for after this long


@dataclass(frozen=True)
class Controller:
    payload: str = "heavy"  # a payload of the machine description: its robot model and gain schedule
    rate_hz: float = 1000.0
    friction: str = "compensated"
    bandwidth_hz: float | None = None  # joint loops; None: the payload's (a decade below its structural mode)
    damping_ratio: float | None = None  # joint loops; None: the payload's
    model: str | None = None  # robot model (MJCF) path; None: the payload's


@dataclass(frozen=True)
class Friction:
    # the machine's commissioned friction (`heavylift commission friction --out FILE.toml`), a path
    # relative to the configuration file; None: the observer learns from zero as the machine runs
    file: str | None = None


@dataclass(frozen=True)
class Capture:
    path: str | None = None  # None: no capture
    # rotation, as `heavylift capture --max-size MB / --rotate-seconds S`: a new file <stem>-0002.mcap ... at
    # this size (MB, 10^6 bytes) or after this many seconds, whichever comes first; both None: one file
    max_size_mb: float | None = None
    rotate_seconds: float | None = None

    @property
    def max_bytes(self) -> int | None:
        return None if self.max_size_mb is None else int(self.max_size_mb * 1e6)


@dataclass(frozen=True)
class GatewayConfig:
    buses: dict[str, str] = field(default_factory=lambda: {b: f"heavylift:{b}" for b in LOGICAL_BUSES})
    controller: Controller = field(default_factory=Controller)
    limits: Limits = field(default_factory=Limits)
    supervision: Supervision = field(default_factory=Supervision)
    capture: Capture = field(default_factory=Capture)
    friction: Friction = field(default_factory=Friction)
    source: str | None = None


_RANGES: dict[str, tuple[float, float]] = {
    "controller.rate_hz": (10.0, 10_000.0),
    "controller.bandwidth_hz": (0.05, 5.0),
    "controller.damping_ratio": (0.3, 2.0),
    "limits.cartesian_speed_m_s": (0.0, 2.0),
    "limits.cartesian_rate_rad_s": (0.0, 3.0),
    "limits.force_setpoint_n": (1.0, 400_000.0),
    "limits.torque_setpoint_nm": (1.0, 50_000.0),
    "supervision.heartbeat_timeout_s": (0.01, 60.0),
    "supervision.feedback_stale_cycles": (1, 1000),
    "supervision.hold_before_disable_s": (0.0, 60.0),
    "supervision.startup_timeout_s": (0.1, 600.0),
    # the capture writer needs at least four 128 KiB chunks per file; a week is the longest sensible file
    "capture.max_size_mb": (1.0, 1e6),
    "capture.rotate_seconds": (1.0, 7 * 24 * 3600.0),
}
# keys whose default is None: the type a given value must have
_OPTIONAL = {"controller.bandwidth_hz": float, "controller.damping_ratio": float, "controller.model": str,
             "capture.path": str, "friction.file": str, "capture.max_size_mb": float, "capture.rotate_seconds": float,
             "limits.joint_speed": tuple}
_LIST_LENGTH = {"limits.joint_speed": 6}
_CHOICES = {"controller.friction": FRICTION_MODES}


def _choices(key: str) -> tuple[str, ...] | None:
    if key == "controller.payload":
        from heavylift.dbc.machine import load_machine

        return tuple(load_machine().payloads)
    return _CHOICES.get(key)


def _check_value(key: str, value: Any, default: Any, source: str | None) -> Any:
    expected = type(default) if default is not None else _OPTIONAL.get(key)
    if expected is tuple:
        n = _LIST_LENGTH[key]
        if not isinstance(value, list) or len(value) != n:
            raise ConfigError(key, f"expected a list of {n} numbers, got {_r(value)}", source)
        out = []
        for i, v in enumerate(value):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < math.inf:
                raise ConfigError(f"{key}[{i}]", f"expected a positive number, got {_r(v)}", source)
            try:
                out.append(float(v))
            except OverflowError:  # an integer beyond float range (TOML integers are unbounded here)
                raise ConfigError(f"{key}[{i}]", f"{_r(v)} is too large; expected a positive number", source) from None
        return tuple(out)
    if expected is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(key, f"expected a number, got {_r(value)}", source)
        try:
            value = float(value)
        except OverflowError:  # an integer beyond float range
            raise ConfigError(key, f"{_r(value)} is too large; expected a number", source) from None
    elif expected is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(key, f"expected an integer, got {_r(value)}", source)
    elif expected is str:
        if not isinstance(value, str):
            raise ConfigError(key, f"expected a string, got {_r(value)}", source)
    choices = _choices(key)
    if choices is not None and value not in choices:
        raise ConfigError(key, f"expected one of {list(choices)}, got {_r(value)}", source)
    if key in _RANGES:
        lo, hi = _RANGES[key]
        if not lo <= value <= hi:
            raise ConfigError(key, f"{_r(value)} is outside [{lo}, {hi}]; expected a value in that range", source)
    return value


def _section(cls, table: Mapping[str, Any], prefix: str, source: str | None):
    if not isinstance(table, Mapping):
        raise ConfigError(prefix, f"expected a table, got {_r(table)}", source)
    known = {f.name: f for f in fields(cls)}
    for key in table:
        if key not in known:
            raise ConfigError(f"{prefix}.{key}", f"unknown key; [{prefix}] takes {sorted(known)} (expected one of them)",
                              source)
    defaults = cls()
    values = {name: _check_value(f"{prefix}.{name}", table[name], getattr(defaults, name), source)
              for name in known if name in table}
    return cls(**values)


def parse_config(data: Mapping[str, Any], source: str | None = None) -> GatewayConfig:
    """Validate a parsed TOML document into a GatewayConfig."""
    sections = {"buses", "controller", "limits", "supervision", "capture", "friction"}
    if not isinstance(data, Mapping):
        raise ConfigError("file", f"expected a table of sections, got {type(data).__name__}", source)
    for key in data:
        if key not in sections:
            raise ConfigError(key, f"unknown section; the file takes {sorted(sections)} (expected one of them)", source)
    buses = dict(GatewayConfig().buses)
    bus_table = data.get("buses", {})
    if not isinstance(bus_table, Mapping):
        raise ConfigError("buses", f"expected a table of NAME = 'INTERFACE:CHANNEL', got {_r(bus_table)}", source)
    for name, spec in bus_table.items():
        if name not in LOGICAL_BUSES:
            raise ConfigError(f"buses.{name}", f"unknown bus; the protocol has {list(LOGICAL_BUSES)} (expected one of "
                                               "them)", source)
        parse_bus_spec(spec, key=f"buses.{name}", source=source)
        buses[name] = spec
    check_separate_channels(buses, source)
    capture = _section(Capture, data.get("capture", {}), "capture", source)
    if capture.path == "":  # as no path: no capture
        capture = replace(capture, path=None)
    friction = _section(Friction, data.get("friction", {}), "friction", source)
    if friction.file == "":
        friction = Friction()
    elif friction.file is not None and source is not None:  # relative to the configuration file
        friction = Friction(str(Path(source).parent / Path(friction.file).expanduser()))
    return GatewayConfig(
        buses=buses,
        controller=_section(Controller, data.get("controller", {}), "controller", source),
        limits=_section(Limits, data.get("limits", {}), "limits", source),
        supervision=_section(Supervision, data.get("supervision", {}), "supervision", source),
        capture=capture,
        friction=friction,
        source=source,
    )


CAPTURE_OPTIONS = {"path": "--capture", "max_size_mb": "--capture-max-size", "rotate_seconds": "--capture-rotate-seconds"}


def override_capture(config: GatewayConfig, **options: Any) -> GatewayConfig:
    """The command line's capture options over the file's [capture], validated as the file's keys are
    (an error names the option); an option given as None keeps the file's value."""
    given = {k: v for k, v in options.items() if v is not None}
    for name, value in given.items():
        try:
            _check_value(f"capture.{name}", value, None, None)
        except ConfigError as e:
            raise ConfigError(CAPTURE_OPTIONS[name], str(e).split(": ", 1)[1]) from None
    capture = replace(config.capture, **given)
    if capture.path is None and set(given) - {"path"}:
        raise ConfigError("--capture", "--capture-max-size and --capture-rotate-seconds need a capture file; expected "
                                       "--capture FILE.mcap or [capture] path with them")
    return replace(config, capture=capture)


def load_config(path: str | Path) -> GatewayConfig:
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise ConfigError("file", f"cannot read {path}: {e.strerror}; expected a readable TOML file") from None
    try:
        text = raw.decode("utf-8")  # TOML is UTF-8, whatever the locale says
    except UnicodeDecodeError as e:
        raise ConfigError("file", f"{path} is not valid TOML: not UTF-8 ({e.reason} at byte {e.start}); expected a "
                                  "TOML configuration") from None
    try:
        data = tomllib.loads(text)
    except ValueError as e:  # TOMLDecodeError, or an integer literal past Python's 4300-digit limit
        raise ConfigError("file", f"{path} is not valid TOML: {e}; expected a TOML configuration") from None
    except RecursionError:  # tomllib recurses per nested array / inline table
        raise ConfigError("file", f"{path} is not valid TOML: arrays or tables nested too deeply; expected a TOML "
                                  "configuration") from None
    return parse_config(data, source=str(path))


def unknown_interface(name: str) -> str | None:
    """What is wrong with a python-can interface name (None: python-can knows it). The names are
    python-can's own list, its interfaces plus the `can.interface` entry points (heavylift's bus)."""
    from can.interfaces import VALID_INTERFACES

    if name in VALID_INTERFACES:
        return None
    return f"unknown python-can interface {_r(name)}; expected one of {', '.join(sorted(VALID_INTERFACES))}"


def parse_bus_spec(spec: Any, key: str = "--bus", source: str | None = None) -> tuple[str, str]:
    """'interface:channel' -> (interface, channel), e.g. 'socketcan:vcan0'."""
    if not isinstance(spec, str) or ":" not in spec:
        raise ConfigError(key, f"expected 'INTERFACE:CHANNEL' (e.g. 'socketcan:can0', 'heavylift:base'), got {_r(spec)}", source)
    interface, channel = spec.split(":", 1)
    if not interface or not channel:
        raise ConfigError(key, f"expected 'INTERFACE:CHANNEL', got {_r(spec)}", source)
    problem = unknown_interface(interface)
    if problem:
        raise ConfigError(key, problem, source)
    return interface, channel


def check_separate_channels(buses: Mapping[str, str], source: str | None = None, key: str = "buses") -> None:
    """The gateway tells its buses apart by the channel a frame came on: two logical buses on one
    channel would file one's frames under the other (its feedback 'wrong_bus', the start-up timing
    out waiting for it), so each needs a channel of its own."""
    seen: dict[tuple[str, str], str] = {}
    for name, spec in buses.items():
        where = parse_bus_spec(spec, key=f"{key}.{name}", source=source)
        if where in seen:
            raise ConfigError(f"{key}.{name}", f"{_r(spec)} is also the channel of {key}.{seen[where]}; expected "
                                               f"each of {', '.join(buses)} on a channel of its own", source)
        seen[where] = name


def parse_bus_arguments(values: list[str] | None) -> dict[str, str]:
    """`--bus` options: 'NAME=INTERFACE:CHANNEL' each, or one 'INTERFACE:CHANNEL' for all buses.

    A single channel for every logical bus is accepted for bench tests at reduced
    rate; `heavylift busload` shows why the full 1 kHz schedule needs three buses.
    """
    if not values:
        return {}
    if len(values) == 1 and "=" not in values[0]:
        parse_bus_spec(values[0])
        return {b: values[0] for b in LOGICAL_BUSES}
    out = {}
    for v in values:
        name, sep, spec = v.partition("=")
        if not sep:
            raise ConfigError("--bus", f"with several --bus options each must be NAME=INTERFACE:CHANNEL, got {_r(v)}; "
                                       "expected NAME=INTERFACE:CHANNEL")
        if name not in LOGICAL_BUSES:
            raise ConfigError("--bus", f"unknown bus {_r(name)}; expected one of {list(LOGICAL_BUSES)}")
        parse_bus_spec(spec)
        out[name] = spec
    return out
