"""The MJCF variants load in MuJoCo and pinocchio and describe the same machine."""
import mujoco
import numpy as np
import pinocchio as pin
import pytest

from heavylift.dbc.machine import load_machine
from heavylift.virtual_bus.plant.names import PlantNames
from heavylift.virtual_bus.plant.transmission import direct_drives, linear_transmissions

MACHINE = load_machine()
NAMES = PlantNames.from_machine(MACHINE)
ACTIVE_JOINTS = NAMES.active_joints
SITES = [s.model_site for s in MACHINE.sensors if s.model_site] + [MACHINE.model.payload_site] + [
    site for d in MACHINE.drives if d.model_attachments for site in d.model_attachments]


def model_path(payload: str):
    return MACHINE.payload(payload).model


@pytest.mark.parametrize("payload", sorted(MACHINE.payloads))
def test_loads_in_both_with_same_joints(payload):
    path = str(model_path(payload))
    m = mujoco.MjModel.from_xml_path(path)
    pm = pin.buildModelFromMJCF(path)
    mj_names = [m.joint(i).name for i in range(m.njnt)]
    assert list(pm.names)[1:] == mj_names
    assert set(ACTIVE_JOINTS) <= set(mj_names)
    assert [n for n in mj_names if n not in ACTIVE_JOINTS] == ["flex_boom"]
    assert pm.nq == m.nq == 7
    for s in SITES:
        m.site(s)
    for a in NAMES.actuators:
        m.actuator(a)
    for t in NAMES.tendons:
        assert m.tendon_armature[m.tendon(t).id] > 1000.0  # reflected mass is there


@pytest.mark.parametrize("payload", ["heavy", "light"])
def test_pinocchio_gravity_matches_mujoco_rigid(payload):
    """The controller's rigid model (flex locked at 0) gives MuJoCo's gravity torques."""
    path = str(model_path(payload))
    m = mujoco.MjModel.from_xml_path(path)
    d = mujoco.MjData(m)
    pm = pin.buildModelFromMJCF(path)
    flex_id = pm.getJointId("flex_boom")
    rigid = pin.buildReducedModel(pm, [flex_id], pin.neutral(pm))
    rd = rigid.createData()
    assert list(rigid.names)[1:] == list(ACTIVE_JOINTS)
    rng = np.random.default_rng(3)
    act = [m.joint(n).dofadr[0] for n in ACTIVE_JOINTS]
    for _ in range(5):
        q6 = rng.uniform([-0.5, -0.3, 0, -1.2, -1.5, -1], [0.5, 0.9, 1, 1.2, 1.5, 1])
        d.qpos[:] = 0.0
        d.qpos[act] = q6  # nq == nv, hinge/slide only
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        g = pin.computeGeneralizedGravity(rigid, rd, q6)
        np.testing.assert_allclose(g, d.qfrc_bias[act], rtol=1e-9, atol=1e-6)


def test_transmission_numbers_from_custom():
    m = mujoco.MjModel.from_xml_path(str(model_path("heavy")))
    lin = linear_transmissions(m, NAMES)
    dd = direct_drives(m, NAMES)
    la = lin["LA_A"]
    assert la.force_from_torque(1.0) == pytest.approx(2 * np.pi * la.gear_ratio / la.lead)
    # model armature is the reflected mass derived from the same numbers
    assert m.tendon_armature[m.tendon("la_a").id] == pytest.approx(la.reflected_mass, rel=1e-5)
    assert m.dof_armature[m.joint("j3_extend").dofadr[0]] == pytest.approx(
        lin["LA_J3"].reflected_mass, rel=1e-5)
    assert m.dof_armature[m.joint("j6_roll").dofadr[0]] == dd["DD_J6"].rotor_inertia
    assert float(m.numeric("la_a_reflected_mass").data[0]) == pytest.approx(la.reflected_mass, rel=1e-5)


def test_structure_masses_plausible():
    m = mujoco.MjModel.from_xml_path(str(model_path("none")))
    moving = sum(m.body_mass[m.body(b).id] for b in
                 ("turret", "boom_root", "boom", "inner_boom", "wrist_pitch", "wrist_yaw", "tool"))
    end = sum(m.body_mass[m.body(b).id] for b in ("wrist_pitch", "wrist_yaw", "tool"))
    assert 3000 < moving < 6000 and 300 < end < 800
    mh = mujoco.MjModel.from_xml_path(str(model_path("heavy")))
    assert mh.body_mass[mh.body("payload").id] == 1350.0
