import pytest

from heavylift.gateway.config import ConfigError, load_config, parse_bus_arguments, parse_config


def test_defaults_are_valid():
    cfg = parse_config({})
    assert cfg.buses == {"base": "heavylift:base", "end": "heavylift:end", "tool": "heavylift:tool"}
    assert cfg.controller.payload == "heavy" and cfg.controller.rate_hz == 1000.0


def test_full_file(tmp_path):
    path = tmp_path / "gw.toml"
    path.write_text("""
[buses]
base = "socketcan:can0"
end = "socketcan:can1"
tool = "socketcan:can2"
[controller]
payload = "light"
friction = "none"
[limits]
joint_speed = [0.1, 0.1, 0.1, 0.2, 0.2, 0.2]
[supervision]
feedback_stale_cycles = 3
[capture]
path = "/var/log/heavylift/run.mcap"
""")
    cfg = load_config(path)
    assert cfg.buses["end"] == "socketcan:can1"
    assert cfg.controller.payload == "light" and cfg.controller.friction == "none"
    assert cfg.limits.joint_speed == (0.1, 0.1, 0.1, 0.2, 0.2, 0.2)
    assert cfg.supervision.feedback_stale_cycles == 3
    assert cfg.capture.path == "/var/log/heavylift/run.mcap"
    assert cfg.capture.max_size_mb is None and cfg.capture.rotate_seconds is None and cfg.capture.max_bytes is None


@pytest.mark.parametrize("doc, key, words", [
    ({"controller": {"payload": "medium"}}, "controller.payload", "one of ['heavy', 'light', 'none']"),
    ({"controller": {"rate_hz": "fast"}}, "controller.rate_hz", "expected a number"),
    ({"controller": {"rate_hz": 1e6}}, "controller.rate_hz", "outside"),
    ({"controller": {"payloud": "heavy"}}, "controller.payloud", "unknown key"),
    ({"supervision": {"feedback_stale_cycles": 2.5}}, "supervision.feedback_stale_cycles", "expected an integer"),
    ({"limits": {"joint_speed": [0.1, 0.1]}}, "limits.joint_speed", "list of 6"),
    ({"limits": {"joint_speed": [0.1, 0.1, -1, 0.1, 0.1, 0.1]}}, "limits.joint_speed[2]", "positive"),
    ({"buses": {"middle": "socketcan:can0"}}, "buses.middle", "unknown bus"),
    ({"buses": {"base": "can0"}}, "buses.base", "INTERFACE:CHANNEL"),
    ({"gains": {}}, "gains", "unknown section"),
    ({"capture": {"path": 3}}, "capture.path", "expected a string"),
    ({"capture": {"max_size": 100}}, "capture.max_size", "unknown key; [capture] takes ['max_size_mb', 'path', "
                                                         "'rotate_seconds']"),
    ({"capture": {"max_size_mb": "1G"}}, "capture.max_size_mb", "expected a number"),
    ({"capture": {"max_size_mb": 0.1}}, "capture.max_size_mb", "outside"),
    ({"capture": {"rotate_seconds": 0}}, "capture.rotate_seconds", "outside"),
    ({"capture": {"rotate_seconds": float("nan")}}, "capture.rotate_seconds", "outside"),
    ({"capture": "/tmp/x.mcap"}, "capture", "expected a table"),
])
def test_errors_name_the_key(doc, key, words):
    with pytest.raises(ConfigError) as err:
        parse_config(doc, source="gw.toml")
    assert err.value.key == key
    assert words in str(err.value) and str(err.value).startswith("gw.toml: ")


def test_capture_rotation_keys():
    cfg = parse_config({"capture": {"path": "/var/log/g.mcap", "max_size_mb": 1000, "rotate_seconds": 600}})
    assert cfg.capture.max_size_mb == 1000.0 and cfg.capture.max_bytes == 1_000_000_000
    assert cfg.capture.rotate_seconds == 600.0
    assert parse_config({"capture": {"path": ""}}).capture.path is None  # as before: no capture


def _gateway_args(*argv):
    import argparse

    from heavylift.gateway.commands import gateway

    parser = argparse.ArgumentParser()
    gateway.register(parser.add_subparsers())
    return gateway, parser.parse_args(["gateway", *argv])


def test_capture_options_override_the_file_and_are_validated(tmp_path):
    path = tmp_path / "gw.toml"
    path.write_text('[capture]\npath = "/var/log/g.mcap"\nmax_size_mb = 1000.0\nrotate_seconds = 600.0\n')
    gateway, args = _gateway_args("--config", str(path), "--capture-rotate-seconds", "60")
    cfg = gateway.build_config(args)
    assert (cfg.capture.path, cfg.capture.max_size_mb, cfg.capture.rotate_seconds) == ("/var/log/g.mcap", 1000.0, 60.0)
    _, args = _gateway_args("--capture", "x.mcap", "--capture-max-size", "50")
    cfg = gateway.build_config(args)
    assert (cfg.capture.path, cfg.capture.max_bytes, cfg.capture.rotate_seconds) == ("x.mcap", 50_000_000, None)
    assert gateway.config_dict(cfg)["capture"] == {"path": "x.mcap", "max_size_mb": 50.0, "rotate_seconds": None}
    for argv, key in ((["--capture", "x.mcap", "--capture-max-size", "0.5"], "--capture-max-size"),
                      (["--capture", "x.mcap", "--capture-rotate-seconds", "-1"], "--capture-rotate-seconds"),
                      (["--capture-max-size", "100"], "--capture")):
        _, args = _gateway_args(*argv)
        with pytest.raises(ConfigError) as err:
            gateway.build_config(args)
        assert err.value.key == key and str(err.value).startswith(f"{key}: ")


def test_bad_toml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[controller\npayload=")
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_config(bad)
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "missing.toml")


def test_bus_arguments():
    assert parse_bus_arguments(["socketcan:vcan0"]) == {b: "socketcan:vcan0" for b in ("base", "end", "tool")}
    assert parse_bus_arguments(["base=socketcan:vcan0", "end=socketcan:vcan1"]) == {
        "base": "socketcan:vcan0", "end": "socketcan:vcan1"}
    with pytest.raises(ConfigError, match="unknown bus"):
        parse_bus_arguments(["arm=socketcan:vcan0", "end=socketcan:vcan1"])
    with pytest.raises(ConfigError, match="NAME=INTERFACE:CHANNEL"):
        parse_bus_arguments(["socketcan:vcan0", "socketcan:vcan1"])


def test_the_shipped_vessel_configuration_is_valid():
    from pathlib import Path

    cfg = load_config(Path(__file__).parents[2] / "gateway" / "deploy" / "heavylift.toml")
    assert cfg.buses == {"base": "socketcan:can0", "end": "socketcan:can1", "tool": "socketcan:can2"}
    # a gateway capturing for days rotates: each file finalised, the writer's index bounded
    assert cfg.capture.path and cfg.capture.rotate_seconds == 600.0 and cfg.capture.max_size_mb == 1000.0


def test_every_configured_setting_reaches_the_control_law():
    """The one path from the file to the controller: limits, gains and payload arrive as configured,
    and an unset one falls back to the machine description's, its single default."""
    import numpy as np

    from heavylift.dbc.machine import load_machine
    from heavylift.gateway.controller_setup import build_controller

    machine = load_machine()
    cfg = parse_config({"controller": {"payload": "light", "bandwidth_hz": 0.6, "damping_ratio": 0.9},
                        "limits": {"joint_speed": [0.05, 0.06, 0.07, 0.2, 0.21, 0.22],
                                   "cartesian_speed_m_s": 0.12, "cartesian_rate_rad_s": 0.2}})
    ctl = build_controller(cfg, machine)
    assert ctl.model.path == machine.payload("light").model
    assert (ctl.design.bandwidth_hz, ctl.design.damping_ratio) == (0.6, 0.9)
    p = ctl.rate.params
    assert p.qd_max.tolist() == [0.05, 0.06, 0.07, 0.2, 0.21, 0.22]
    assert (p.speed_max, p.rate_max) == (0.12, 0.2)
    default = build_controller(parse_config({}), machine)
    heavy = machine.payload("heavy")
    assert (default.design.bandwidth_hz, default.design.damping_ratio) == (heavy.bandwidth_hz, heavy.damping_ratio)
    assert default.rate.params.qd_max.tolist() == [j.max_speed for j in machine.joints]
    assert np.isclose(default.rate.params.speed_max, 0.25) and np.isclose(default.rate.params.rate_max, 0.3)
