"""Friction commissioning from zero on a plant that is not Table I's (docs/plants/eq2_shifted.toml):
the passes, the fit against the plant's truth, and the files the gateway loads.

The accuracy is checked on J4, which carries load (about 2 kN m of gravity with the light payload),
so that the data resolve a3. An unloaded J5/J6 sees a few hundred N m, where a4 tau^2 is ~0.1 % of
the level, and a3 trades off against a4 there (docs/commissioning.md)."""
import json
from pathlib import Path

import pytest

from heavylift.dbc.machine import load_machine
from heavylift.gateway.cli import main
from heavylift.gateway.friction_file import load_friction_file
from heavylift.virtual_bus.plant.plant_friction import load_plant_friction
from heavylift.virtual_bus.rig.commissioning import CommissionSetup, commission_joint
from heavylift.virtual_bus.rig.experiments import paper

PLANT = Path(__file__).resolve().parents[2] / "docs" / "plants" / "eq2_shifted.toml"
MACHINE = load_machine()
J4 = 0


@pytest.fixture(scope="module")
def commissioned_j4():
    plant = load_plant_friction(PLANT, MACHINE)
    setup = CommissionSetup(payload="light", seed=7, joints=(J4,), peaks=(0.1, 0.1, 0.1), max_passes=4,
                            sim_options={"plant_friction_file": plant})
    return commission_joint(setup, J4), plant


def test_the_truth_is_the_plant_files_not_table_i(commissioned_j4):
    done, plant = commissioned_j4
    p = plant.direct["DD_J4"]
    assert done.truth == {"a1": p.a1, "a2": p.a2, "a3": p.a3, "a4": p.a4}
    assert done.truth["a2"] == 1050.0  # the plant's default J4 is 875


def test_from_zero_the_passes_reach_the_papers_accuracy(commissioned_j4):
    done, _ = commissioned_j4
    final, truth = done.final, done.truth
    assert final.usable, final.reason
    for k in ("a1", "a2", "a3"):  # the paper's 2 % on a1..a3
        assert abs(final.fit[k] - truth[k]) / abs(truth[k]) <= paper.FIT_PARAM_TOLERANCE, (k, final.fit, truth)
    assert final.max_error <= paper.FIT_MAX_PERCENT / 100 and final.mean_error <= paper.FIT_MEAN_PERCENT / 100
    assert final.truth_max_error < 0.01  # the model against the plant's true friction at the fit points
    # the passes matter: the first, with a1 = 0 in the observer, is several times further off
    first = done.passes[0]
    assert len(done.passes) >= 2 and first.max_error > 3 * final.max_error


def test_the_command_writes_the_friction_file_and_its_record(tmp_path, capsys):
    out = tmp_path / "light.toml"
    code = main(["commission", "friction", "--payload", "light", "--joints", "J6", "--passes", "1",
                 "--plant-friction", str(PLANT), "--out", str(out), "--progress", "none"])
    assert code == 0, capsys.readouterr()
    commissioned = load_friction_file(out, MACHINE)
    assert set(commissioned.direct) == {"DD_J6"} and not commissioned.linear
    record = json.loads(out.with_suffix(".json").read_text())
    j6 = record["joints"]["J6"]
    assert set(j6["fit"]) == {"a1", "a2", "a3", "a4"} and j6["fit"]["a2"] == commissioned.direct["DD_J6"].a2
    assert j6["truth"]["a2"] == 420.0 and record["plant_friction_file"] == str(PLANT)
    assert 0 < j6["mean_error"] <= j6["max_error"] < 1 and len(j6["passes"]) == 1
    assert "J6: a1" in capsys.readouterr().out
