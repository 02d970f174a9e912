import pytest

from heavylift.dbc import load_protocol


@pytest.fixture(scope="session")
def protocol():
    return load_protocol()
