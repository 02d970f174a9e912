"""Shared start-up of the atheris targets: put the repo and this folder on sys.path,
instrument the project's modules, then hand over to libFuzzer."""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
for p in (ROOT, HERE):
    if p not in sys.path:
        sys.path.insert(0, p)


def run(load, test_one_input):
    """`load()` imports the code under test (instrumented); `test_one_input(data)` is the target."""
    import atheris

    with atheris.instrument_imports(include=["dbc", "gateway", "virtual_bus"]):
        load()
    atheris.Setup(sys.argv, test_one_input)
    atheris.Fuzz()
