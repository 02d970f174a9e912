from pathlib import Path

import pytest

MODEL_DIR = Path(__file__).resolve().parents[2] / "virtual_bus" / "plant" / "model"


@pytest.fixture(scope="session")
def heavy_path():
    path = MODEL_DIR / "manipulator_heavy.xml"
    if not path.is_file():
        pytest.skip(f"plant model {path} not written yet")
    return str(path)


@pytest.fixture(scope="session")
def light_path():
    path = MODEL_DIR / "manipulator_light.xml"
    if not path.is_file():
        pytest.skip(f"plant model {path} not written yet")
    return str(path)
