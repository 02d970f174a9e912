"""The friction file: one TOML format for commissioned friction (the daemon) and a plant's true
friction (the simulated machine). The format is described in docs/friction_files.md.

    [drives.LA_A]        # eq. (1): (a2 + a1 |F_load|) s(|v|) + a3 |v|, s(v) = b1 + b2 (1 - exp(-b3 v))
    model = "eq1"
    a1 = 0.02
    a2 = 1500.0
    a3 = 2.0e4
    [drives.DD_J4]       # eq. (2): (1 + a1 |qd|) (a2 + a3 |tau_m| + a4 tau_m^2)
    model = "eq2"
    a1 = 10.0
    ...
    [plant]              # optional, plant files only
    form = "paper"       # paper | stribeck | lugre | none
    [plant.stribeck] / [plant.lugre] / [plant.drift]   # tables of numbers

Drives are keyed by the machine description's drive names; a linear actuator takes eq1, a direct
drive eq2. The [plant] tables are read here as tables of numbers; which keys they may hold is the
plant's business (the gateway never imports the simulated vessel), checked where the plant builds
its friction from them. Floats are written with `repr`, so a written file reads back bit for bit.
"""

from __future__ import annotations

import math
import os
import tempfile
import tomllib
from collections.abc import Iterable
from dataclasses import MISSING, dataclass, field, fields
from pathlib import Path

PLANT_FORMS = ("paper", "stribeck", "lugre", "none")
PLANT_TABLES = ("stribeck", "lugre", "drift")
MODEL_OF_KIND = {"linear_actuator": "eq1", "direct_drive": "eq2"}


class FrictionFileError(ValueError):
    """A friction file is wrong: one line naming the file, the key and what was expected."""


@dataclass(frozen=True)
class LinearFriction:
    """Eq. (1), a linear actuator (N, m/s). b2 = 0: no Stribeck shaping."""

    a1: float  # Coulomb increase per N of load
    a2: float  # Coulomb level at zero load, N
    a3: float  # viscous, N s/m
    b1: float = 1.0
    b2: float = 0.0
    b3: float = 0.0  # 1/(Stribeck speed), s/m


@dataclass(frozen=True)
class DirectFriction:
    """Eq. (2), a direct drive (N m, rad/s)."""

    a1: float  # velocity factor, s/rad
    a2: float  # zero-speed zero-load level, N m
    a3: float  # linear load dependence
    a4: float  # quadratic load dependence, 1/(N m); may be negative


@dataclass(frozen=True)
class PlantSection:
    """The [plant] table: the J4-J6 form (None: the run's own) and its tables of numbers."""

    form: str | None = None
    stribeck: dict[str, float] | None = None
    lugre: dict[str, float] | None = None
    drift: dict[str, float] | None = None


@dataclass(frozen=True)
class FrictionFile:
    linear: dict[str, LinearFriction]
    direct: dict[str, DirectFriction]
    plant: PlantSection | None = None
    source: Path | None = field(default=None, compare=False)  # where it was read, for messages

    @property
    def where(self) -> str:
        """The file it was read from, for messages and records."""
        return str(self.source) if self.source is not None else "<friction file>"


# The keys that may not be negative (levels and slopes); a4 and the shaping b1..b3 keep their sign
# because the paper's a4 is negative and b2 < 0 is a breakaway above the sliding level.
_NON_NEGATIVE = {"eq1": ("a1", "a2", "a3"), "eq2": ("a1", "a2", "a3")}
_CLASSES = {"eq1": LinearFriction, "eq2": DirectFriction}


def _number(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise FrictionFileError(f"{where}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise FrictionFileError(f"{where}: expected a finite number, got {value!r}")
    return value


def _table(value, where: str) -> dict:
    if not isinstance(value, dict):
        raise FrictionFileError(f"{where}: expected a table, got {value!r}")
    return value


def _drive(name: str, table: dict, kind: str | None, where: str):
    if kind is None:
        raise FrictionFileError(f"{where}: unknown drive {name!r}; expected one of the machine's drives")
    table = _table(table, where)
    expected_model = MODEL_OF_KIND[kind]
    if "model" not in table:
        raise FrictionFileError(f"{where}.model: missing; expected model = {expected_model!r} for a {kind}")
    model = table["model"]
    if model not in _CLASSES:
        raise FrictionFileError(f"{where}.model: expected one of {list(_CLASSES)}, got {model!r}")
    if model != expected_model:
        raise FrictionFileError(f"{where}.model: {name} is a {kind}, expected model = {expected_model!r}, "
                                f"got {model!r}")
    cls = _CLASSES[model]
    names = [f.name for f in fields(cls)]
    unknown = sorted(set(table) - set(names) - {"model"})
    if unknown:
        raise FrictionFileError(f"{where}.{unknown[0]}: unknown key; expected {names}")
    values = {}
    for f in fields(cls):
        if f.name not in table:
            if f.default is not MISSING:  # optional (b1..b3)
                continue
            raise FrictionFileError(f"{where}.{f.name}: missing; expected a number")
        values[f.name] = _number(table[f.name], f"{where}.{f.name}")
        if f.name in _NON_NEGATIVE[model] and values[f.name] < 0:
            raise FrictionFileError(f"{where}.{f.name}: expected a level >= 0, got {values[f.name]!r}")
    return cls(**values)


def _plant(table, where: str) -> PlantSection:
    table = _table(table, where)
    unknown = sorted(set(table) - {"form", *PLANT_TABLES})
    if unknown:
        raise FrictionFileError(f"{where}.{unknown[0]}: unknown key; expected form or tables {list(PLANT_TABLES)}")
    form = table.get("form")
    if form is not None and form not in PLANT_FORMS:
        raise FrictionFileError(f"{where}.form: expected one of {list(PLANT_FORMS)}, got {form!r}")
    tables = {}
    for name in PLANT_TABLES:
        if name in table:
            sub = _table(table[name], f"{where}.{name}")
            tables[name] = {k: _number(v, f"{where}.{name}.{k}") for k, v in sub.items()}
    return PlantSection(form=form, **tables)


def parse_friction_file(data: dict, machine, source: str | Path = "<friction file>") -> FrictionFile:
    """Validate parsed TOML `data` against `machine` (its drive names and kinds)."""
    src = str(source)
    unknown = sorted(set(data) - {"drives", "plant"})
    if unknown:
        raise FrictionFileError(f"{src}: {unknown[0]}: unknown table; expected [drives.<name>] or [plant]")
    kinds = {d.name: d.kind for d in machine.drives}
    linear, direct = {}, {}
    for name, table in _table(data.get("drives", {}), f"{src}: drives").items():
        params = _drive(name, table, kinds.get(name), f"{src}: drives.{name}")
        (linear if isinstance(params, LinearFriction) else direct)[name] = params
    plant = _plant(data["plant"], f"{src}: plant") if "plant" in data else None
    return FrictionFile(linear, direct, plant, Path(source))


def load_friction_file(path: str | Path, machine) -> FrictionFile:
    """Read and validate a friction file; FrictionFileError (one line) if it is wrong."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise FrictionFileError(f"{path}: cannot read ({e.strerror}); expected a readable friction file") from None
    except UnicodeDecodeError:
        raise FrictionFileError(f"{path}: not UTF-8 text; expected a TOML friction file") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise FrictionFileError(f"{path}: not valid TOML: {e}; expected a TOML friction file") from None
    return parse_friction_file(data, machine, path)


def _float_text(value: float, where: str) -> str:
    value = float(value)
    if not math.isfinite(value):
        raise FrictionFileError(f"{where}: expected a finite number, got {value!r}")
    return repr(value)  # repr round-trips a float exactly, and every repr of a finite float is TOML


def format_friction_file(ff: FrictionFile, header_lines: Iterable[str] = ()) -> str:
    lines = [f"# {line}".rstrip() for line in header_lines]
    for name, params in [*ff.linear.items(), *ff.direct.items()]:
        model = "eq1" if isinstance(params, LinearFriction) else "eq2"
        lines += ["", f"[drives.{name}]", f'model = "{model}"']
        lines += [f"{f.name} = {_float_text(getattr(params, f.name), f'drives.{name}.{f.name}')}"
                  for f in fields(params)]
    if ff.plant is not None:
        lines += ["", "[plant]"]
        if ff.plant.form is not None:
            lines.append(f'form = "{ff.plant.form}"')
        for table in PLANT_TABLES:
            values = getattr(ff.plant, table)
            if values is not None:
                lines += ["", f"[plant.{table}]"]
                lines += [f"{k} = {_float_text(v, f'plant.{table}.{k}')}" for k, v in values.items()]
    return "\n".join(lines).lstrip("\n") + "\n"


def write_friction_file(path: str | Path, ff: FrictionFile, header_lines: Iterable[str] = ()) -> Path:
    """Write `ff` to `path` atomically (a temporary file beside it, then a rename): a reader sees
    the old file or the whole new one, never half of it."""
    path = Path(path)
    text = format_friction_file(ff, header_lines)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
