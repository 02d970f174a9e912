"""The light task with the machine commissioned (docs/commissioned/light.toml, written by
`heavylift commission friction --payload light` on the nominal plant, seed 0), run on another seed:
compensated tracking within 1.25x of frictionless (the friction issue's bound on the median over
seeds; `docs/results.md` has the ten-seed campaign), and inserted."""
from pathlib import Path

import pytest

from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.rig.experiments.paper import TRACKING_SPEC_M
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation, maneuver_errors

COMMISSIONED = Path(__file__).resolve().parents[2] / "docs" / "commissioned" / "light.toml"
SEED = 3  # not the commissioning's seed


def _run(friction: str, friction_file: str | None):
    spec = TASKS["light"]()
    sim = Simulation(SimSetup(payload="light", friction=friction, seed=SEED, friction_file=friction_file),
                     operator=None)
    task = RepresentativeTask(spec, sim.plant)
    sim.attach_operator(task)
    sim.run(spec.duration_s)
    sim.close()
    return maneuver_errors(sim.trace)[0], task.insertion_error(sim.plant)


@pytest.mark.slow
def test_commissioned_light_tracks_like_frictionless_and_inserts():
    frictionless, _ = _run("none", None)
    commissioned, insertion = _run("compensated", str(COMMISSIONED))
    print(f"light seed {SEED}: frictionless {frictionless * 1e3:.2f} mm, commissioned {commissioned * 1e3:.2f} mm")
    assert commissioned < TRACKING_SPEC_M
    assert commissioned <= 1.25 * frictionless
    assert insertion["inserted"], insertion
