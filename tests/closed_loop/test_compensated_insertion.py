"""The full heavy task, friction compensated, on a seed where the insertion used to fail.

Seed 1 with no deadband on the heavy payload's contact estimate: not inserted, 0.36 m
deep, 6.9 mm off axis. Where that was traced (seed 0 after a 0.7 mrad change in J4's
approach), the J1/J2 screws slipped in the slot, the F/T read the jolt as kilonewtons
of contact, and the admittance and J4 fed each other. With
control.controller.CONTACT_DEADBAND's 200 N / 100 N m: inserted 0.448 m, 2.3 mm off
axis (0.85 mm since the narrow zone of s(v_ref) on J4). The reduced tests insert
frictionless on seed 0 only, where this never showed.
"""
from heavylift.virtual_bus.plant.tasks import TASKS
from heavylift.virtual_bus.rig.experiments.paper import TRACKING_SPEC_M


def test_heavy_compensated_insertion_on_seed_1_is_within_tolerance(closed_loop):
    result = closed_loop(TASKS["heavy"](), "heavy", "compensated", seed=1)
    assert result.max_error < TRACKING_SPEC_M, f"max tracking error {result.max_error * 1e3:.1f} mm"
    ins = result.insertion
    assert ins["inserted"], ins
    assert ins["lateral_m"] <= ins["clearance_m"] / 2, ins
