"""The campaign's grid: expansion, keys, and the command's input checks (no Dask, no simulation)."""

import argparse

import pytest

from heavylift.virtual_bus.commands import SEA_STATES
from heavylift.virtual_bus.rig.campaign.grid import AXES, NameList, Run, expand, seed_range
from heavylift.virtual_bus.rig.cases import FRICTION_CASES


def test_the_grid_is_every_combination_with_the_seed_slowest():
    runs = expand(range(3, 5), {"payload": ("heavy", "light"), "sea_state": ("calm", "rough")})
    assert len(runs) == 2 * 2 * 2
    assert [r.key for r in runs[:4]] == ["heavy-compensated-calm-nominal-seed3", "heavy-compensated-rough-nominal-seed3",
                                         "light-compensated-calm-nominal-seed3", "light-compensated-rough-nominal-seed3"]
    assert {r.seed for r in runs[4:]} == {4}
    assert len({r.key for r in runs}) == len(runs)  # a key per run: its folder


def test_an_axis_not_chosen_takes_its_default_and_the_config_carries_every_axis():
    (run,) = expand(range(7, 8), {})
    assert run.as_dict() == {"payload": "heavy", "friction": "compensated", "sea_state": "calm",
                              "plant_variation": "nominal", "seed": 7}
    config = run.config(1.5)
    assert (config.payload, config.friction, config.sea_state, config.seed, config.duration_s) == \
        ("heavy", "compensated", "calm", 7, 1.5)


def test_the_axes_are_the_sims_options():
    axes = {a.name: a for a in AXES}
    assert axes["friction"].choices == tuple(FRICTION_CASES)
    assert axes["sea_state"].choices == SEA_STATES
    assert axes["payload"].choices == ("heavy", "light")
    # each axis sets a field of the sim's configuration
    from dataclasses import fields

    from heavylift.virtual_bus.commands.sim import SimConfig
    assert {a.field for a in AXES} <= {f.name for f in fields(SimConfig)}


def test_a_run_rebuilt_from_its_dict_has_the_same_key():
    for run in expand(range(2), {"friction": tuple(FRICTION_CASES)}):
        spec = run.as_dict()
        assert Run(spec["seed"], tuple((a.name, spec[a.name]) for a in AXES)).key == run.key


def test_seed_ranges_and_name_lists():
    assert seed_range("3-9") == (3, 9) and seed_range("5") == (5, 5)
    for bad in ("9-3", "-1", "a-b", "1-", str(2**32)):
        with pytest.raises(argparse.ArgumentTypeError, match="expected A-B"):
            seed_range(bad)
    names = NameList("--payload", ("heavy", "light"))
    assert names("light,heavy") == ("light", "heavy")
    with pytest.raises(argparse.ArgumentTypeError, match="expected a comma-separated list"):
        names("heavy,medium")
    with pytest.raises(argparse.ArgumentTypeError, match="each once"):
        names("heavy,heavy")


def test_plant_variation_is_an_axis_of_nominal_seeds_and_ranges():
    from heavylift.virtual_bus.rig.campaign.grid import variation_list

    assert variation_list("nominal,3,5-7") == ("nominal", "plant3", "plant5", "plant6", "plant7")
    runs = expand(range(1), {"plant_variation": variation_list("0-1,nominal")})
    assert [r.key for r in runs] == ["heavy-compensated-calm-plant0-seed0", "heavy-compensated-calm-plant1-seed0",
                                     "heavy-compensated-calm-nominal-seed0"]
    assert [r.config(1.0).plant_variation for r in runs] == [0, 1, None]
    # a campaign's own options reach every run's configuration
    assert runs[0].config(1.0, plant_friction_file="a file").plant_friction_file == "a file"
    for bad, why in (("3,3", "each once"), ("nominal,x", "'x' is not a variation"), ("9-3", "not a variation"),
                     ("", "not a variation")):
        with pytest.raises(argparse.ArgumentTypeError, match=why):
            variation_list(bad)
