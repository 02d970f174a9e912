import pytest

from heavylift.virtual_bus.plant.physics import Plant


@pytest.fixture(scope="module")
def heavy_plant():
    return Plant("heavy", friction="none", noise=False)
