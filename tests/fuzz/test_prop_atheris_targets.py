"""The atheris targets stay runnable: each TestOneInput on a few random inputs
(skipped where atheris is not installed)."""

import importlib

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from _fuzzlib import FUZZ_SETTINGS

atheris = pytest.importorskip("atheris")

TARGETS = ["fuzz_codec", "fuzz_socketcan_frame", "fuzz_candump", "fuzz_config", "fuzz_clamps", "fuzz_mcap"]


@pytest.mark.parametrize("name", TARGETS)
def test_target_runs(name):
    mod = importlib.import_module(name)
    mod.load()

    @settings(FUZZ_SETTINGS, max_examples=10 if name == "fuzz_mcap" else 50)
    @given(st.binary(max_size=300))
    def one(data):
        mod.TestOneInput(data)

    one()
