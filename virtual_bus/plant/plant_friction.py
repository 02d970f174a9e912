"""The plant's true friction from a friction file (gateway/friction_file.py), and a plant built with
it and a plausible-machine variation (variation.py).

A file's drives replace the plant's defaults drive by drive (drives not in it keep default_eq1 /
default_eq2); its [plant] form replaces the run's form only if given, and never a frictionless run's; its stribeck / lugre tables
replace the named fields of the defaults (StribeckShape, LuGreParams) and its drift table builds a
DriftConfig. The variation scales the result: it applies on top of the file.
"""

from __future__ import annotations

import dataclasses

from heavylift.gateway.friction_file import FrictionFile, FrictionFileError

from .friction import Eq1Params, Eq2Params, FrictionConfig, LuGreParams, StribeckShape
from .friction_drift import DriftConfig

# Which fields of a [plant] table must be > 0 (a ratio, a speed, a stiffness, a period, a scale) and
# which may be 0 (a damping); drift ramps and walks keep their sign (a ramp < 0 is warming up).
_POSITIVE = {"static_ratio", "v_stribeck", "sigma0", "update_period", "min_scale", "max_scale"}
_NON_NEGATIVE = {"sigma1", "coulomb_walk", "viscous_walk"}


def _table(cls, base, values: dict, ff: FrictionFile, name: str):
    known = [f.name for f in dataclasses.fields(cls)]
    where = f"{ff.where}: plant.{name}"
    for key, value in values.items():
        if key not in known:
            raise FrictionFileError(f"{where}.{key}: unknown key; expected {known}")
        if key in _POSITIVE and not value > 0:
            raise FrictionFileError(f"{where}.{key}: expected a number > 0, got {value!r}")
        if key in _NON_NEGATIVE and value < 0:
            raise FrictionFileError(f"{where}.{key}: expected a number >= 0, got {value!r}")
    result = dataclasses.replace(base, **values)
    if isinstance(result, DriftConfig) and not result.min_scale <= 1.0 <= result.max_scale:
        raise FrictionFileError(f"{where}: expected min_scale <= 1 <= max_scale, got {result.min_scale!r} and "
                                f"{result.max_scale!r}")
    return result


def friction_config(base: str | FrictionConfig, ff: FrictionFile | None = None, variation=None) -> FrictionConfig:
    """The plant's FrictionConfig: the run's form (or config) `base`, with file `ff` and `variation` applied."""
    cfg = base if isinstance(base, FrictionConfig) else FrictionConfig(form=base)
    if ff is not None:
        changes = {
            "linear": {**cfg.linear, **{n: Eq1Params(**dataclasses.asdict(p)) for n, p in ff.linear.items()}},
            "direct": {**cfg.direct, **{n: Eq2Params(**dataclasses.asdict(p)) for n, p in ff.direct.items()}}}
        plant = ff.plant
        if plant is not None:
            # a frictionless run stays frictionless: it is the reference the friction cases are measured against
            if plant.form is not None and cfg.form != "none":
                changes["form"] = plant.form
            if plant.stribeck is not None:
                changes["stribeck"] = _table(StribeckShape, cfg.stribeck, plant.stribeck, ff, "stribeck")
            if plant.lugre is not None:
                changes["lugre"] = _table(LuGreParams, cfg.lugre, plant.lugre, ff, "lugre")
            if plant.drift is not None:
                changes["drift"] = _table(DriftConfig, cfg.drift or DriftConfig(), plant.drift, ff, "drift")
        cfg = dataclasses.replace(cfg, **changes)
    return variation.apply_friction(cfg) if variation is not None else cfg


def build_plant(payload: str, friction: str | FrictionConfig = "paper", *, friction_file: FrictionFile | None = None,
                variation=None, **plant_args):
    """A Plant (physics.py) with `friction` as `friction_file` and `variation` change it, and the
    variation's mass and stiffness in its model. plant_args: the Plant's other arguments."""
    from .physics import Plant

    plant = Plant(payload, friction=friction_config(friction, friction_file, variation), **plant_args)
    if variation is not None:
        variation.apply_plant(plant)
    return plant


def load_plant_friction(path, machine) -> FrictionFile:
    """Read a plant friction file and check its [plant] tables too (FrictionFileError, one line)."""
    from heavylift.gateway.friction_file import load_friction_file

    ff = load_friction_file(path, machine)
    friction_config("paper", ff)  # builds the tables: their keys and ranges are checked here
    return ff
