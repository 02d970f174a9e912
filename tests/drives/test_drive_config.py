from pathlib import Path

import pytest

from heavylift.drives.direct_drive_drive import DirectDriveConfig
from heavylift.drives.linear_actuator import LinearActuatorConfig

MJCF = Path(__file__).parents[2] / "virtual_bus" / "plant" / "model" / "manipulator_heavy.xml"


def test_configs_from_mjcf_custom_numerics():
    mujoco = pytest.importorskip("mujoco")
    if not MJCF.exists():
        pytest.skip("plant MJCF not written yet")
    model = mujoco.MjModel.from_xml_path(str(MJCF))
    la = LinearActuatorConfig.from_mujoco(model, "LA_A", load_mass=40_000.0)
    lead = float(model.numeric("la_a_lead").data[0])
    ratio = float(model.numeric("la_a_gear_ratio").data[0])
    assert la.force_loop.lead_m == lead and la.force_loop.gear_ratio == ratio
    assert la.force_loop.max_force == float(model.numeric("la_a_max_force").data[0])
    assert la.force_loop.plant_gain == pytest.approx(40_000.0 / (40_000.0 + la.reflected_mass))
    dd = DirectDriveConfig.from_mujoco(model, "DD_J6")
    assert dd.motor.max_torque == float(model.numeric("j6_max_torque").data[0])
    with pytest.raises(KeyError, match="la_x_lead"):
        LinearActuatorConfig.from_mujoco(model, "LA_X")
