"""Same seed, same frames, bit for bit; another seed, other frames (sensor noise)."""

import hashlib
import struct

from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.plant.variation import PlantVariation
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation


def run_digest(seed: int, seconds: float = 0.6, variation: int | None = None) -> tuple[str, int]:
    digest = hashlib.sha256()
    count = 0

    def sink(bus, msg):
        nonlocal count
        count += 1
        digest.update(bus.encode() + struct.pack("<dI", msg.timestamp, msg.arbitration_id) + bytes(msg.data))

    plant = PlantVariation.draw(variation) if variation is not None else None
    sim = Simulation(SimSetup(payload="light", friction="compensated", seed=seed, plant_variation=plant), None,
                     frame_sink=sink)
    sim.attach_operator(RepresentativeTask(TASKS["light"](), sim.plant))
    sim.run(seconds)
    sim.close()
    return digest.hexdigest(), count


def test_same_seed_gives_identical_frames_and_timestamps():
    first, n = run_digest(3)
    second, m = run_digest(3)
    # per 1 ms cycle: 3 SYNC, 6 feedback, 3 sensor and 6 setpoint frames across the three buses
    assert n == m and n > 0.6 * 1000 * 17
    assert first == second


def test_another_seed_changes_the_frames():
    assert run_digest(3)[0] != run_digest(4)[0]


def test_a_plant_variation_is_as_deterministic_and_changes_the_machine_not_the_seed():
    first, n = run_digest(3, 0.3, variation=6)
    assert run_digest(3, 0.3, variation=6) == (first, n)
    assert first != run_digest(3, 0.3)[0]  # another machine answers otherwise
