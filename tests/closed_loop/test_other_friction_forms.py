"""Beyond the paper: the same compensation when the plant's friction is dynamic (LuGre), not eq. (2).

LuGre has no true stiction: below its Stribeck level a joint creeps at 0.01-0.02
rad/s, between the breakaway correction's reach and the observer's cut-off. The
light J4 used to creep 35 mrad behind its reference and slip (27.9 mm; 75 mm
before position-mode contact kept the position-mode rules). The maneuver must stay
inside the 2.5 cm specification (measured: 1.8 mm; 50 mm with the narrow zone of
s(v_ref) before the observer stopped learning from stick-slip rebounds against
the reference).
"""

from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.rig.experiments.paper import TRACKING_SPEC_M
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation, maneuver_errors


def test_light_maneuver_on_a_lugre_plant_stays_inside_the_specification():
    sim = Simulation(SimSetup(payload="light", friction="compensated", seed=0, plant_friction="lugre"), None)
    spec = TASKS["light"]()
    sim.attach_operator(RepresentativeTask(spec, sim.plant))
    sim.run(spec.insertion_start_s)
    worst, rms = maneuver_errors(sim.trace)
    assert worst < TRACKING_SPEC_M, f"max tracking error {worst * 1e3:.1f} mm, RMS {rms * 1e3:.1f} mm"
    assert sim.plant.friction.lugre is not None  # the plant really ran LuGre friction
