"""The shipped Foxglove layout (docs/foxglove/heavylift_layout.json) refers only to what a capture has.

A 1 s `heavylift sim` capture; every topic and message path of the layout (plots, state transitions,
raw messages, the 3D panel's topics and frames, the scripts' inputs) must name one of its channels and
a field of that channel's schema, and a script's output must be what the panels read.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader

from heavylift.gateway.capture import ros1

BIN = Path(sys.executable).parent
LAYOUT = Path(__file__).parents[2] / "docs" / "foxglove" / "heavylift_layout.json"
_PATH = re.compile(r"(?P<topic>/[A-Za-z0-9_/]+)\.(?P<field>[A-Za-z_][A-Za-z0-9_]*)(?P<rest>.*)")
_SCRIPT_INPUTS = re.compile(r"export const inputs = \[([^\]]*)\]")
_SCRIPT_OUTPUT = re.compile(r'export const output = "([^"]+)"')
_SCRIPT_FIELDS = re.compile(r"type Output = \{([^}]*)\}")


@pytest.fixture(scope="module")
def capture(tmp_path_factory) -> dict[str, tuple[str, set[str]]]:
    """The capture's channels: topic -> (schema name, field names)."""
    out = tmp_path_factory.mktemp("layout") / "run"
    done = subprocess.run([str(BIN / "heavylift"), "sim", "--payload", "light", "--duration", "1", "--no-plot",
                           "--out", str(out), "--progress", "none"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    with open(out / "capture.mcap", "rb") as f:
        summary = make_reader(f).get_summary()
    channels = {}
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        if schema.encoding == ros1.SCHEMA_ENCODING:
            fields = {name for _, name, _ in ros1.Layout(schema.data.decode()).fields}
        else:
            fields = set(json.loads(schema.data)["properties"])
        channels[channel.topic] = (schema.name, fields)
    return channels


def _layout() -> dict:
    return json.loads(LAYOUT.read_text())


def _paths(layout: dict) -> list[str]:
    """Every message path of the panels."""
    found = []
    for panel in layout["configById"].values():
        found += [p["value"] for p in panel.get("paths", ())]
        if "topicPath" in panel:
            found.append(panel["topicPath"])
    return found


def _scripts(layout: dict) -> dict[str, tuple[list[str], set[str]]]:
    """The user scripts' outputs: topic -> (input topics, output fields)."""
    scripts = {}
    for node in layout["userNodes"].values():
        code = node["sourceCode"]
        inputs = re.findall(r'"([^"]+)"', _SCRIPT_INPUTS.search(code).group(1))
        fields = {part.split(":")[0].strip() for part in _SCRIPT_FIELDS.search(code).group(1).split(";") if part.strip()}
        scripts[_SCRIPT_OUTPUT.search(code).group(1)] = (inputs, fields)
    return scripts


def test_every_path_of_the_layout_is_a_channel_and_field_of_a_capture(capture):
    layout = _layout()
    scripts = _scripts(layout)
    paths = _paths(layout)
    assert len(paths) > 30
    for path in paths:
        m = _PATH.fullmatch(path)
        assert m, f"{path}: not a topic.field path"
        topic, field = m["topic"], m["field"]
        fields = scripts[topic][1] if topic in scripts else capture.get(topic, (None, set()))[1]
        assert topic in scripts or topic in capture, f"{path}: the capture has no channel {topic}"
        assert field in fields, f"{path}: {topic} has no field {field} (it has {sorted(fields)})"
    for output, (inputs, _) in scripts.items():
        assert output.startswith("/studio_script/")
        for topic in inputs:
            assert topic in capture, f"script {output} reads {topic}, which the capture has not"


def test_the_3d_panel_shows_the_capture_transforms(capture):
    panel = _layout()["configById"]["3D!arm"]
    assert set(panel["topics"]) == {"/tf"} and capture["/tf"][0] == "foxglove.FrameTransforms"
    from heavylift.dbc.machine import load_machine
    from heavylift.control.rigid_model import RigidModel
    from heavylift.gateway.transforms import WORLD_FRAME, ArmTransforms

    machine = load_machine()
    arm = ArmTransforms(RigidModel(machine.payload("light").model, machine.model_joints, machine.model.payload_site))
    frames = {key.removeprefix("frame:") for key in panel["transforms"]}
    assert frames == {WORLD_FRAME, *arm.frame_names} and panel["followTf"] in frames


def test_the_tracking_limit_is_the_task_limit():
    from heavylift.virtual_bus.rig.report import TRACKING_SPEC_M

    code = _layout()["userNodes"]["tracking"]["sourceCode"]
    assert f"limit_cm: {TRACKING_SPEC_M * 100:g}" in code
