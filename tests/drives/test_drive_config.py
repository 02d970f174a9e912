import mujoco
import pytest

from heavylift.dbc.machine import load_machine
from heavylift.drives.direct_drive_drive import DirectDriveConfig
from heavylift.drives.linear_actuator import LinearActuatorConfig


def test_configs_from_the_robot_models_custom_numerics():
    machine = load_machine()
    model = mujoco.MjModel.from_xml_path(str(machine.payload("heavy").model))
    la = LinearActuatorConfig.from_mujoco(model, machine.drive("LA_A").model_actuator, load_mass=40_000.0)
    lead = float(model.numeric("la_a_lead").data[0])
    ratio = float(model.numeric("la_a_gear_ratio").data[0])
    assert la.force_loop.lead_m == lead and la.force_loop.gear_ratio == ratio
    assert la.force_loop.max_force == float(model.numeric("la_a_max_force").data[0])
    assert la.force_loop.plant_gain == pytest.approx(40_000.0 / (40_000.0 + la.reflected_mass))
    dd = DirectDriveConfig.from_mujoco(model, machine.drive("DD_J6").model_actuator)
    assert dd.motor.max_torque == float(model.numeric("dd_j6_max_torque").data[0])
    with pytest.raises(KeyError, match="la_x_lead"):
        LinearActuatorConfig.from_mujoco(model, "la_x")
