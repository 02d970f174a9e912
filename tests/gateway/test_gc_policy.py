"""The daemon's garbage-collector policy: freeze at start, collect only in idle time, restore at stop."""

import gc

import pytest

from heavylift.gateway.daemon import GcPolicy


class _Node:
    def __init__(self):
        self.me = self  # a reference cycle: only the cyclic collector frees it


@pytest.fixture
def collector_as_it_was():
    enabled = gc.isenabled()
    yield
    gc.unfreeze()
    gc.enable() if enabled else gc.disable()


def test_start_freezes_and_disables_stop_restores(collector_as_it_was):
    gc.enable()
    policy = GcPolicy()
    policy.start()
    assert not gc.isenabled()
    assert gc.get_freeze_count() > 0  # start-up's objects moved to the permanent generation
    policy.stop()
    assert gc.isenabled()
    assert gc.get_freeze_count() == 0


def test_idle_collects_only_past_the_young_threshold(collector_as_it_was):
    policy = GcPolicy(young_threshold=500, older_every=3, clock=iter(range(10**6)).__next__)
    policy.start()
    try:
        policy.idle()
        assert policy.collections == [0, 0, 0]  # nothing allocated since the freeze
        garbage = [_Node() for _ in range(600)]
        del garbage
        policy.idle()
        assert sum(policy.collections) == 1
        assert not gc.isenabled()  # collecting in idle time does not switch the automatic collector back on
        # every older_every-th collection goes one generation older, as CPython's thresholds do
        for _ in range(8):
            garbage = [_Node() for _ in range(600)]
            del garbage
            policy.idle()
        assert policy.collections[0] > 0 and policy.collections[1] > 0
        assert policy.summary()["collections_by_generation"] == policy.collections
    finally:
        policy.stop()


def test_reference_cycles_are_freed_by_idle_collections(collector_as_it_was):
    policy = GcPolicy(young_threshold=100)
    policy.start()
    try:
        import weakref

        node = _Node()
        alive = weakref.ref(node)
        del node
        filler = [_Node() for _ in range(200)]
        del filler
        policy.idle()
        assert alive() is None  # the policy still frees cycles, only at a time of the cycle's choosing
    finally:
        policy.stop()


def test_thresholds_must_be_positive():
    with pytest.raises(ValueError, match="thresholds must be >= 1"):
        GcPolicy(young_threshold=0)
