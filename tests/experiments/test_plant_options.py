"""The experiments on a plant nobody tuned against: every run of the suite gets the friction file and the
plausible machine (`heavylift experiment --plant-friction/--plant-variation`), the plant takes them."""

from pathlib import Path

import pytest

from heavylift.dbc.machine import load_machine
from heavylift.virtual_bus.plant.plant_friction import load_plant_friction
from heavylift.virtual_bus.plant.variation import PlantVariation
from heavylift.virtual_bus.rig.experiments import scenarios, suite
from heavylift.virtual_bus.rig.experiments.scenarios import Scenario, run_scenario

MACHINE = load_machine()
PLANT = Path(__file__).parents[2] / "docs" / "plants" / "eq2_shifted.toml"


class _Planned(Exception):
    pass


def test_every_planned_run_carries_the_plant_file_and_the_variation(monkeypatch, tmp_path):
    ff, var = load_plant_friction(PLANT, MACHINE), PlantVariation.draw(4, MACHINE)
    planned = []

    def run_all(scs, jobs=1, log=None):
        planned.extend(scs)
        raise _Planned

    monkeypatch.setattr(suite, "run_all", run_all)
    with pytest.raises(_Planned):
        suite.run_experiments(("tracking", "fit"), tmp_path, quick=True, plant_friction_file=ff, plant_variation=var)
    assert planned and all(sc.plant_friction_file == ff and sc.plant_variation == var for sc in planned)
    assert len(set(planned)) == len(planned)  # the file stays out of the hash: the runs stay distinct


def test_a_scenarios_plant_is_the_varied_plant_of_the_file(monkeypatch):
    ff, var = load_plant_friction(PLANT, MACHINE), PlantVariation.draw(4, MACHINE)
    built = []
    real = scenarios.Simulation

    def spy(setup, *args, **kwargs):
        built.append(real(setup, *args, **kwargs))
        return built[-1]

    monkeypatch.setattr(scenarios, "Simulation", spy)
    result = run_scenario(Scenario("task", "light", "compensated", seed=3, duration_s=0.2,
                                   plant_friction_file=ff, plant_variation=var))
    plant = built[0].plant
    factors = dict(var.friction)["DD_J5"]
    assert plant.friction.config.direct["DD_J5"].a2 == 290.0 * factors[1]  # the file's level, varied
    body = plant.model.body(MACHINE.model.payload_body).id
    nominal = real(scenarios.SimSetup(payload="light"), None).plant.model.body_mass[body]
    assert plant.model.body_mass[body] == pytest.approx(nominal * var.payload_mass, rel=1e-12)
    assert result.sim_s == pytest.approx(0.2)
