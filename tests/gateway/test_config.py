import pytest

from gateway.config import ConfigError, load_config, parse_bus_arguments, parse_config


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
    assert cfg.capture == "/var/log/heavylift/run.mcap"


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
])
def test_errors_name_the_key(doc, key, words):
    with pytest.raises(ConfigError) as err:
        parse_config(doc, source="gw.toml")
    assert err.value.key == key
    assert words in str(err.value) and str(err.value).startswith("gw.toml: ")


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
