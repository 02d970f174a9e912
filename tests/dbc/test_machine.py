"""The machine description: tied to the DBC and to the robot model, and strict about its own file."""

import math

import mujoco
import pytest

from heavylift.dbc import load_protocol
from heavylift.dbc.machine import MachineError, load_machine

MACHINE = load_machine()


def test_every_drive_and_sensor_is_a_dbc_node_on_the_bus_its_frames_use():
    protocol = load_protocol()
    MACHINE.check_protocol(protocol)  # raises on any disagreement
    for d in MACHINE.drives:
        for message in (d.setpoint, d.feedback, d.command, f"HB_{d.name}"):
            assert protocol.by_name(message).buses == (d.bus,), message
    for s in MACHINE.sensors:
        assert protocol.by_name(s.message).buses == (s.bus,), s.message
    assert set(MACHINE.buses) == set(protocol.buses)


def test_a_drive_on_the_wrong_bus_is_named(tmp_path):
    text = MACHINE.source.read_text().replace('name = "DD_J4"\nkind = "direct_drive"\nbus = "end"',
                                              'name = "DD_J4"\nkind = "direct_drive"\nbus = "base"')
    path = tmp_path / "machine.toml"
    path.write_text(text)
    with pytest.raises(MachineError, match=r"SP_DD_J4 is on \['end'\].*puts it on 'base'"):
        load_machine(path).check_protocol(load_protocol())


@pytest.mark.parametrize("change, message", [
    (('max_speed = 0.3\n', 'max_speed = -0.3\n'), "max_speed: expected a positive speed"),
    (('kind = "direct_drive"\nbus = "end"', 'kind = "stepper"\nbus = "end"'), "kind: expected one of"),
    (('moves = ["J4"]', 'moves = ["J9"]'), "moves: expected joints of"),
    (('mass_kg = 1350.0', 'mass_kg = "heavy"'), "mass_kg: expected float"),
])
def test_a_wrong_entry_is_named(tmp_path, change, message):
    path = tmp_path / "machine.toml"
    path.write_text(MACHINE.source.read_text().replace(*change, 1))
    with pytest.raises(MachineError, match=message):
        load_machine(path)


@pytest.mark.parametrize("name", sorted(MACHINE.payloads))
def test_the_robot_model_carries_the_described_payload(name):
    """Mass, principal inertia and slot clearance of the payload in its MJCF are the description's."""
    payload = MACHINE.payload(name)
    model = mujoco.MjModel.from_xml_path(str(payload.model))
    body = model.body(MACHINE.model.payload_body)
    assert model.body_mass[body.id] == pytest.approx(payload.mass_kg, rel=1e-9)
    assert list(model.body_inertia[body.id]) == pytest.approx(payload.inertia_kg_m2, rel=1e-4)
    assert float(model.numeric("payload_mass").data[0]) == pytest.approx(payload.mass_kg)
    assert float(model.numeric("slot_clearance").data[0]) == pytest.approx(payload.slot_clearance_m)


def test_every_model_name_of_the_description_is_in_the_robot_model():
    for payload in MACHINE.payloads.values():
        model = mujoco.MjModel.from_xml_path(str(payload.model))
        for j in MACHINE.joints:
            model.joint(j.model_joint)
        for d in MACHINE.drives:
            model.actuator(d.model_actuator)
            if d.model_tendon:
                model.tendon(d.model_tendon)
                for site in d.model_attachments:
                    model.site(site)
        for s in MACHINE.sensors:
            if s.model_site:
                model.site(s.model_site)
        model.site(MACHINE.model.payload_site)
        model.body(MACHINE.model.tool_body)
        assert any(model.joint(i).name.startswith(MACHINE.model.flex_prefix) for i in range(model.njnt))


def test_the_gain_schedule_is_a_decade_below_the_structural_mode():
    for payload in MACHINE.payloads.values():
        assert math.isclose(payload.bandwidth_hz, payload.structural_mode_hz / 10)
    assert (MACHINE.payload("heavy").bandwidth_hz, MACHINE.payload("light").bandwidth_hz) == (0.5, 0.9)
