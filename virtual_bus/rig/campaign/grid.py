"""The campaign's grid: the axes, their expansion into runs, and a run's key.

An axis is one entry of AXES: its command-line option, the values it may take, its default and the
`SimConfig` field it sets. Adding an axis is adding an entry here and the field it sets; the expansion,
the keys, the table and the report follow from the table.
"""

from __future__ import annotations

import argparse
import itertools
from collections.abc import Callable
from dataclasses import dataclass

from heavylift.virtual_bus.commands import NOMINAL, SEA_STATES
from heavylift.virtual_bus.rig.cases import FRICTION_CASES

MAX_RUNS = 100_000  # a grid larger than this is a typing error, not a campaign
VARIATION_PREFIX = "plant"  # a plant variation's value: plant3 (a number alone would read as a seed in a key)


@dataclass(frozen=True)
class Axis:
    name: str  # the column in runs.csv and the key's part
    option: str  # --payload
    choices: tuple[str, ...]
    default: tuple[str, ...]
    field: str  # the SimConfig field it sets
    help: str
    parse: Callable[[str], tuple[str, ...]] | None = None  # the option's type; None: a NameList of choices
    to_config: Callable[[str], object] = str  # a value as the SimConfig field takes it
    metavar: str | None = None  # None: the choices


def variation_list(text: str) -> tuple[str, ...]:
    """--plant-variation: comma-separated `nominal`, seeds N and ranges A-B (`0-9`, `nominal,3,5`);
    the values are `nominal` and `plantN` (the run's key and its column)."""
    expected = "expected a comma-separated list of nominal, seeds N and ranges A-B"
    values: list[str] = []
    for part in (p.strip() for p in text.split(",")):
        if part == NOMINAL:
            values.append(NOMINAL)
            continue
        try:
            first, last = seed_range(part)
        except argparse.ArgumentTypeError:
            raise argparse.ArgumentTypeError(f"{text!r}: {part!r} is not a variation; {expected}") from None
        values += [f"{VARIATION_PREFIX}{v}" for v in range(first, last + 1)]
        if len(values) > MAX_RUNS:
            raise argparse.ArgumentTypeError(f"{text!r} is more than {MAX_RUNS} variations; {expected}")
    if len(set(values)) != len(values):
        raise argparse.ArgumentTypeError(f"{text!r} names one twice; {expected}, each once")
    return tuple(values)


variation_list.__name__ = "variation list"


def variation_seed_of(value: str) -> int | None:
    """`nominal` -> None, `plantN` -> N (SimConfig.plant_variation)."""
    return None if value == NOMINAL else int(value[len(VARIATION_PREFIX):])


AXES: tuple[Axis, ...] = (
    Axis("payload", "--payload", ("heavy", "light"), ("heavy",), "payload", "payloads, comma separated"),
    Axis("friction", "--friction", tuple(FRICTION_CASES), ("compensated",), "friction",
         "friction cases, comma separated (the sim's --friction)"),
    Axis("sea_state", "--sea-state", SEA_STATES, ("calm",), "sea_state", "sea states, comma separated"),
    Axis("plant_variation", "--plant-variation", (NOMINAL,), (NOMINAL,), "plant_variation",
         "plausible machines (the sim's --plant-variation): nominal, seeds and ranges, comma separated",
         parse=variation_list, to_config=variation_seed_of, metavar="nominal,A-B"),
)
GROUP_AXES = tuple(a.name for a in AXES)  # results.md groups by every axis but the seed


@dataclass(frozen=True)
class NameList:
    """An argparse type: a comma-separated list of names out of `choices`, each once."""

    option: str
    choices: tuple[str, ...]

    @property
    def __name__(self) -> str:
        return "list"

    def __call__(self, text: str) -> tuple[str, ...]:
        names = tuple(n.strip() for n in text.split(","))
        expected = f"expected a comma-separated list of {', '.join(self.choices)}"
        bad = [n for n in names if n not in self.choices]
        if not text or bad:
            raise argparse.ArgumentTypeError(f"{text!r}: unknown name {bad[0] if bad else text!r}; {expected}")
        if len(set(names)) != len(names):
            raise argparse.ArgumentTypeError(f"{text!r} names one twice; {expected}, each once")
        return names


def seed_range(text: str) -> tuple[int, int]:
    """`A-B`: the seeds A to B inclusive (`5` alone is 5-5)."""
    expected = "expected A-B, seeds 0 <= A <= B <= 4294967295"
    first, sep, last = text.partition("-")
    try:
        a = int(first, 10)
        b = int(last, 10) if sep else a
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a seed range; {expected}") from None
    if not 0 <= a <= b <= 2**32 - 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a seed range; {expected}")
    if b - a + 1 > MAX_RUNS:
        raise argparse.ArgumentTypeError(f"{text!r} is {b - a + 1} seeds; expected at most {MAX_RUNS}")
    return a, b


seed_range.__name__ = "seed range"


@dataclass(frozen=True)
class Run:
    """One run of the grid: its seed and a value per axis, in AXES order."""

    seed: int
    values: tuple[tuple[str, str], ...]  # ((axis name, value), ...)

    @property
    def key(self) -> str:
        """The run's folder name: the values in AXES order, then the seed (`heavy-compensated-calm-seed3`)."""
        return "-".join(v for _, v in self.values) + f"-seed{self.seed}"

    def as_dict(self) -> dict:
        return {**dict(self.values), "seed": self.seed}

    def config(self, duration_s: float | None, **options):
        """The run's SimConfig; `options`: the campaign's own SimConfig fields (plant_friction_file)."""
        from heavylift.virtual_bus.commands.sim import SimConfig

        fields = {axis.field: axis.to_config(value) for axis, (_, value) in zip(AXES, self.values)}
        return SimConfig(seed=self.seed, duration_s=duration_s, **fields, **options)


def expand(seeds: range, chosen: dict[str, tuple[str, ...]]) -> list[Run]:
    """Every combination of the seeds and the chosen values (an axis not chosen takes its default).
    The seed varies slowest: the first runs to finish cover every group, so a campaign stopped early
    still has a little of each."""
    values = [chosen.get(axis.name) or axis.default for axis in AXES]
    runs = [Run(seed, tuple(zip((a.name for a in AXES), combo)))
            for seed in seeds for combo in itertools.product(*values)]
    if len(runs) > MAX_RUNS:
        raise ValueError(f"{len(runs)} runs; expected at most {MAX_RUNS}")
    return runs
