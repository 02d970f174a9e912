"""The gateway's commissioned friction: `[friction] file` reaches the controller's J4-J6 models, and
without it the controller knows nothing of the plant's friction (the observer starts from zero)."""
import pytest

from heavylift.control.friction.models import DirectDriveFrictionParams
from heavylift.dbc.machine import load_machine
from heavylift.gateway.config import ConfigError, GatewayConfig, load_config, parse_config
from heavylift.gateway.controller_setup import commissioned_friction, controller_config
from heavylift.gateway.friction_file import DirectFriction, FrictionFile, FrictionFileError, write_friction_file

MACHINE = load_machine()


def _file(tmp_path, direct):
    return write_friction_file(tmp_path / "commissioned.toml", FrictionFile({}, direct))


def test_without_a_file_the_controller_has_no_friction_model():
    config = controller_config(GatewayConfig(), MACHINE)
    assert config.friction_prior is None


def test_the_file_gives_each_direct_drive_its_model_in_the_machines_order(tmp_path):
    j4, j6 = DirectFriction(11.0, 900.5, 0.2, -3e-7), DirectFriction(9.5, 340.25, 0.17, -2e-6)
    path = _file(tmp_path, {"DD_J6": j6, "DD_J4": j4})
    (tmp_path / "gw.toml").write_text('[friction]\nfile = "commissioned.toml"\n')
    config = load_config(tmp_path / "gw.toml")  # relative to the configuration file
    assert config.friction.file == str(path)
    prior = commissioned_friction(config, MACHINE)
    assert prior == (DirectDriveFrictionParams(11.0, 900.5, 0.2, -3e-7), None,
                     DirectDriveFrictionParams(9.5, 340.25, 0.17, -2e-6))
    assert controller_config(config, MACHINE).friction_prior == prior


def test_a_file_with_only_linear_actuators_leaves_the_direct_drives_learning_from_zero(tmp_path):
    from heavylift.gateway.friction_file import LinearFriction

    path = write_friction_file(tmp_path / "f.toml", FrictionFile({"LA_A": LinearFriction(0.02, 1500.0, 2e4)}, {}))
    assert commissioned_friction(parse_config({"friction": {"file": str(path)}}), MACHINE) is None


def test_a_bad_friction_file_is_one_line_naming_it(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[drives.DD_J4]\nmodel = "eq2"\na1 = 10.0\na2 = 800.0\na3 = 0.2\n')
    with pytest.raises(FrictionFileError, match=r"bad.toml: drives.DD_J4.a4: missing"):
        commissioned_friction(parse_config({"friction": {"file": str(bad)}}), MACHINE)


def test_the_friction_section_takes_a_file_only():
    with pytest.raises(ConfigError, match=r"friction.path"):
        parse_config({"friction": {"path": "x.toml"}})
    with pytest.raises(ConfigError, match=r"friction.file.*expected a string"):
        parse_config({"friction": {"file": 3}})
