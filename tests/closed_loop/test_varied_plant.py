"""A plant nobody tuned against: the light maneuver with the compensation on a plausible machine (variation 7:
friction levels +-30 %, payload mass +-5 %, stiffness +-10 %) on top of a non-Table-I friction file, under a
seed the suite uses nowhere else. The controller's model stays nominal. It must track inside the 2.5 cm
specification and insert (measured on a first run: 2.5 mm maximum, 1.1 mm RMS, inserted 0.98 mm off axis).
"""

from pathlib import Path

from heavylift.dbc.machine import load_machine
from heavylift.virtual_bus.plant.plant_friction import load_plant_friction
from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.plant.variation import PlantVariation
from heavylift.virtual_bus.rig.experiments.paper import TRACKING_SPEC_M
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation, maneuver_errors

PLANT = Path(__file__).parents[2] / "docs" / "plants" / "eq2_shifted.toml"


def test_light_task_on_a_varied_plant_tracks_and_inserts():
    machine = load_machine()
    variation = PlantVariation.draw(7, machine)
    sim = Simulation(SimSetup(payload="light", friction="compensated", seed=4,
                              plant_friction_file=load_plant_friction(PLANT, machine), plant_variation=variation),
                     None, machine=machine)
    assert sim.plant.friction.config.direct["DD_J6"].a2 == 420.0 * dict(variation.friction)["DD_J6"][1]
    spec = TASKS["light"]()
    task = RepresentativeTask(spec, sim.plant)
    sim.attach_operator(task)
    sim.run(spec.duration_s)
    worst, rms = maneuver_errors(sim.trace)
    assert worst < TRACKING_SPEC_M, f"max tracking error {worst * 1e3:.1f} mm, RMS {rms * 1e3:.1f} mm"
    insertion = task.insertion_error(sim.plant)
    assert insertion["inserted"], insertion
