"""Short form of the bus soak (`heavylift soak bus`): a few simulated seconds of the base bus's schedule
plus a lowest-priority filler at 100 % load, checked frame by frame against the timing model."""

import pytest

from heavylift.virtual_bus.rig.soak.bus_soak import FILLER_ID, soak_bus

SIM_SECONDS = 3.0


@pytest.fixture(scope="module")
def report():
    return soak_bus(SIM_SECONDS, samples=30)


def test_the_bus_is_fully_loaded_and_loses_nothing(report):
    assert report.load > 0.999
    assert report.lost == 0 and report.out_of_order == 0 and report.corrupted == 0
    # every periodic frame of the schedule was delivered, at its rate
    for entry in report.ids:
        if entry.frame_id != FILLER_ID:
            assert entry.frames == round(SIM_SECONDS / entry.period_s), entry.name
    assert report.filler_frames > 0  # the filler took the rest of the bus


def test_arbitration_and_timing_follow_the_model(report):
    assert report.arbitration_violations == 0
    assert report.duration_mismatches == 0
    assert report.busy_time_s == pytest.approx(report.model_busy_time_s, rel=1e-12)
    assert report.latency_over_bound == 0
    # every Sync-triggered frame is released at the same instant each cycle with the filler
    # on the wire: the critical instant happens, so the analysis bound is met, not just respected
    for entry in report.ids:
        if entry.frame_id != FILLER_ID and entry.period_s == 0.001:
            assert entry.max_latency_s == pytest.approx(entry.bound_s, abs=1e-6), entry.name


def test_memory_and_queues_stay_flat(report):
    assert report.memory_growth_mib < 8.0
    for name, limit in report.queue_limits.items():
        assert report.queue_high_water[name] <= limit, name
    assert report.passed


def test_the_soak_catches_a_lossy_bus():
    lossy = soak_bus(0.5, faults=["drop:ids=0x191:p=0.01"], seed=1, samples=5)
    assert lossy.lost > 0 and not lossy.passed
    late = soak_bus(0.5, faults=["delay:ids=0x112:p=0.05:seconds=0.0005"], seed=1, samples=5)
    # a frame delivered late is seen to have waited longer than the analysis allows
    assert late.latency_over_bound > 0 and late.lost == 0 and not late.passed
