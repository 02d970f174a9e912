"""The machine description (`machine.toml`): joints, drives, buses, sensors, payloads.

`load_machine()` reads and validates it into frozen dataclasses; callers keep
the returned `Machine` and pass the parts they need to what they build (there is
no module-level instance). `Machine.check_protocol(protocol)` ties it to the DBC:
every drive and sensor is a node, every named message and signal exists, and
each message is on the bus the description puts its node on.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

DEFAULT_MACHINE = Path(__file__).with_name("machine.toml")
JOINT_MOTIONS = ("revolute", "prismatic")
DRIVE_KINDS = ("linear_actuator", "direct_drive")
SENSOR_KINDS = ("accelerometer", "joystick", "wrench")


class MachineError(ValueError):
    """The machine description is wrong: names the entry and what was expected."""


@dataclass(frozen=True)
class Joint:
    name: str  # J1..J6
    motion: str  # revolute (rad) | prismatic (m)
    model_joint: str
    encoder: str  # the drive whose feedback carries this joint's encoder
    max_speed: float  # rad/s (m/s for a prismatic joint): the fastest it is commanded


@dataclass(frozen=True)
class Drive:
    name: str  # its DBC node
    kind: str
    bus: str
    moves: tuple[str, ...]  # joints it moves
    model_actuator: str
    model_tendon: str | None  # a spatial tendon, base to boom (the base pair), else None
    model_attachments: tuple[str, str] | None  # the tendon's (base, boom) sites
    setpoint_signal: str
    reference_signal: str | None  # the motion reference sent beside the setpoint, if the kind takes one
    effort_signal: str  # the force or torque its feedback reports

    @property
    def setpoint(self) -> str:
        return f"SP_{self.name}"

    @property
    def feedback(self) -> str:
        return f"FB_{self.name}"

    @property
    def command(self) -> str:
        return f"DRIVE_CMD_{self.name}"


@dataclass(frozen=True)
class Sensor:
    name: str  # its DBC node
    kind: str
    bus: str
    message: str
    model_site: str | None


@dataclass(frozen=True)
class Payload:
    name: str
    model: Path  # the robot model (MJCF) with this payload on the forks
    mass_kg: float
    size_m: tuple[float, float, float]  # box edges along the fork (x), across (y), up (z)
    slot_clearance_m: float
    structural_mode_hz: float  # the lowest structural resonance with this payload
    damping_ratio: float  # of the joint loops
    admittance_damping: tuple[float, float]  # translation N s/m, rotation N m s/rad
    contact_deadband: tuple[float, float]  # N, N m

    @property
    def inertia_kg_m2(self) -> tuple[float, float, float]:
        """Principal moments of the solid box about its centre."""
        x, y, z = self.size_m
        m = self.mass_kg / 12.0
        return (m * (y * y + z * z), m * (x * x + z * z), m * (x * x + y * y))

    @property
    def bandwidth_hz(self) -> float:
        """The joint loops' bandwidth: a decade below the structural mode (the paper's rule)."""
        return self.structural_mode_hz / 10.0


@dataclass(frozen=True)
class ModelNames:
    """Names in the robot model that are not a joint's, a drive's or a sensor's."""

    payload_site: str  # the payload's centre: where tracking error is measured
    payload_body: str
    tool_body: str  # the fork carriage, carrying the operator's handle
    flex_prefix: str  # passive structural joints


@dataclass(frozen=True)
class Machine:
    buses: tuple[str, ...]
    model: ModelNames
    joints: tuple[Joint, ...]
    drives: tuple[Drive, ...]
    sensors: tuple[Sensor, ...]
    payloads: dict[str, Payload]
    source: Path

    @property
    def drive_names(self) -> tuple[str, ...]:
        return tuple(d.name for d in self.drives)

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.name for j in self.joints)

    @property
    def model_joints(self) -> tuple[str, ...]:
        return tuple(j.model_joint for j in self.joints)

    def drive(self, name: str) -> Drive:
        for d in self.drives:
            if d.name == name:
                return d
        raise KeyError(f"no drive {name!r}; the machine has {list(self.drive_names)}")

    def drives_of_kind(self, kind: str) -> tuple[Drive, ...]:
        return tuple(d for d in self.drives if d.kind == kind)

    def sensor(self, name: str) -> Sensor:
        for s in self.sensors:
            if s.name == name:
                return s
        raise KeyError(f"no sensor {name!r}; the machine has {[s.name for s in self.sensors]}")

    def payload(self, name: str) -> Payload:
        try:
            return self.payloads[name]
        except KeyError:
            raise KeyError(f"no payload {name!r}; the machine has {sorted(self.payloads)}") from None

    @property
    def encoder_feedback(self) -> tuple[str, ...]:
        """The feedback message carrying each joint's encoder, J1..J6."""
        return tuple(self.drive(j.encoder).feedback for j in self.joints)

    def check_protocol(self, protocol) -> None:
        """Raise MachineError unless every node, message, signal and bus named here is the DBC's."""
        for node in (*self.drive_names, *(s.name for s in self.sensors)):
            if node not in protocol.nodes:
                raise MachineError(f"{self.source.name}: {node} is not a node of {protocol.path.name}")

        def message(name: str, bus: str, signals=()):
            try:
                codec = protocol.by_name(name)
            except KeyError:
                raise MachineError(f"{self.source.name}: no message {name} in {protocol.path.name}") from None
            if bus not in codec.buses:
                raise MachineError(f"{self.source.name}: {name} is on {list(codec.buses)} in "
                                   f"{protocol.path.name}, the description puts it on {bus!r}")
            for signal in signals:
                if signal is not None and signal not in {s.name for s in codec.signals}:
                    raise MachineError(f"{self.source.name}: {name} has no signal {signal}")

        for d in self.drives:
            message(d.setpoint, d.bus, (d.setpoint_signal, d.reference_signal))
            message(d.feedback, d.bus, (d.effort_signal, "Position", "Velocity"))
            message(d.command, d.bus)
        for s in self.sensors:
            message(s.message, s.bus)


def _require(table: dict, key: str, kind: type, where: str):
    if key not in table:
        raise MachineError(f"{where}: missing {key!r}")
    value = table[key]
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if not isinstance(value, kind) or isinstance(value, bool):
        raise MachineError(f"{where}.{key}: expected {kind.__name__}, got {value!r}")
    return value


def _numbers(table: dict, key: str, n: int, where: str) -> tuple[float, ...]:
    value = _require(table, key, list, where)
    if len(value) != n or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise MachineError(f"{where}.{key}: expected {n} numbers, got {value!r}")
    return tuple(float(v) for v in value)


def _choice(table: dict, key: str, choices: tuple[str, ...], where: str) -> str:
    value = _require(table, key, str, where)
    if value not in choices:
        raise MachineError(f"{where}.{key}: expected one of {list(choices)}, got {value!r}")
    return value


def parse_machine(data: dict, source: Path) -> Machine:
    buses = tuple(_require(data, "buses", list, source.name))
    kinds = _require(data, "drive_kinds", dict, source.name)
    joints = []
    for i, t in enumerate(_require(data, "joints", list, source.name)):
        where = f"{source.name}: joints[{i}]"
        joint = Joint(_require(t, "name", str, where), _choice(t, "motion", JOINT_MOTIONS, where),
                      _require(t, "model_joint", str, where), _require(t, "encoder", str, where),
                      _require(t, "max_speed", float, where))
        if not joint.max_speed > 0:
            raise MachineError(f"{where}.max_speed: expected a positive speed, got {joint.max_speed}")
        joints.append(joint)
    joint_names = [j.name for j in joints]
    drives = []
    for i, t in enumerate(_require(data, "drives", list, source.name)):
        where = f"{source.name}: drives[{i}]"
        kind = _choice(t, "kind", DRIVE_KINDS, where)
        if kind not in kinds:
            raise MachineError(f"{where}.kind: {kind!r} has no [drive_kinds.{kind}] table")
        signals = kinds[kind]
        bus = _choice(t, "bus", buses, where)
        moves = tuple(_require(t, "moves", list, where))
        unknown = [j for j in moves if j not in joint_names]
        if unknown or not moves:
            raise MachineError(f"{where}.moves: expected joints of {joint_names}, got {list(moves)}")
        tendon = t.get("model_tendon")
        attachments = tuple(_require(t, "model_attachments", list, where)) if tendon is not None else None
        if attachments is not None and len(attachments) != 2:
            raise MachineError(f"{where}.model_attachments: expected the tendon's [base, boom] sites")
        drives.append(Drive(_require(t, "name", str, where), kind, bus, moves, _require(t, "model_actuator", str, where),
                            tendon, attachments, _require(signals, "setpoint_signal", str, f"drive_kinds.{kind}"),
                            signals.get("reference_signal"), _require(signals, "effort_signal", str, f"drive_kinds.{kind}")))
    drive_names = [d.name for d in drives]
    for j in joints:
        if j.encoder not in drive_names:
            raise MachineError(f"{source.name}: joint {j.name}'s encoder is on {j.encoder!r}, not a drive of {drive_names}")
    sensors = []
    for i, t in enumerate(_require(data, "sensors", list, source.name)):
        where = f"{source.name}: sensors[{i}]"
        sensors.append(Sensor(_require(t, "name", str, where), _choice(t, "kind", SENSOR_KINDS, where),
                              _choice(t, "bus", buses, where), _require(t, "message", str, where), t.get("model_site")))
    payloads = {}
    for name, t in _require(data, "payloads", dict, source.name).items():
        where = f"{source.name}: payloads.{name}"
        payload = Payload(
            name=name, model=source.parent / _require(t, "model", str, where),
            mass_kg=_require(t, "mass_kg", float, where), size_m=_numbers(t, "size_m", 3, where),
            slot_clearance_m=_require(t, "slot_clearance_m", float, where),
            structural_mode_hz=_require(t, "structural_mode_hz", float, where),
            damping_ratio=_require(t, "damping_ratio", float, where),
            admittance_damping=_numbers(t, "admittance_damping", 2, where),
            contact_deadband=_numbers(t, "contact_deadband", 2, where))
        if not (payload.mass_kg > 0 and payload.structural_mode_hz > 0 and 0 < payload.damping_ratio < 2):
            raise MachineError(f"{where}: mass, structural mode and damping ratio must be positive (damping < 2)")
        payloads[name] = payload
    model = _require(data, "model", dict, source.name)
    names = ModelNames(*(_require(model, k, str, f"{source.name}: model")
                         for k in ("payload_site", "payload_body", "tool_body", "flex_prefix")))
    return Machine(buses, names, tuple(joints), tuple(drives), tuple(sensors), payloads, source)


def load_machine(path: str | Path | None = None) -> Machine:
    """Read and validate the machine description (default: the packaged machine.toml)."""
    path = Path(path) if path is not None else DEFAULT_MACHINE
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise MachineError(f"cannot read machine description {path}: {e.strerror}") from None
    except tomllib.TOMLDecodeError as e:
        raise MachineError(f"{path} is not valid TOML: {e}") from None
    return parse_machine(data, path)
