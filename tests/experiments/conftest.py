"""One reduced run of every experiment, shared by the tests (the closed-loop runs dominate the cost)."""

import pytest

from heavylift.virtual_bus.rig.experiments.suite import EXPERIMENTS, run_experiments


@pytest.fixture(scope="session")
def quick_results(tmp_path_factory):
    out = tmp_path_factory.mktemp("experiments")
    results = run_experiments(tuple(EXPERIMENTS), out, quick=True, seed=0, jobs=2)
    return out, results
