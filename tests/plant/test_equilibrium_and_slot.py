"""Static equilibrium with the heavy payload; insertion into the slot fixture."""
import numpy as np
import pytest

from heavylift.virtual_bus.plant.physics import Plant


def test_heavy_payload_held_by_constant_gravity_torques():
    p = Plant("heavy", friction="none", noise=False)  # nothing but the torques holds it
    tau = p.hold_torques()
    x0 = p.truth().payload_pos.copy()
    t = 0.0
    for _ in range(2000):
        p.step(t, tau)
        t += p.timestep
    tr = p.truth()
    assert np.linalg.norm(tr.payload_pos - x0) < 1e-4
    assert np.abs(tr.qd).max() < 1e-5
    assert np.abs(tr.q_flex).max() < 1e-6  # cambered: flex rests at 0 in the nominal pose
    assert not tr.contact


def _insert(payload, yaw_offset, push=4000.0, seconds=1.5):
    """Lock every drive but j3 with its brake and push j3 forward."""
    p = Plant(payload, friction="paper", noise=False)
    q = np.array(p.truth().q)
    q[0] = yaw_offset
    p.set_state(q)
    tau = p.hold_torques()
    tau[2] += push / p.force_per_torque[2]
    brake = np.array([1, 1, 0, 1, 1, 1], dtype=bool)
    x0 = p.truth().payload_pos[0]
    entry = p.model.geom("slot_left").pos[0] - p.model.geom("slot_left").size[0]
    half_len = p.model.geom("payload_box").size[0]
    peak_contact = 0.0
    t = 0.0
    for _ in range(int(seconds / p.timestep)):
        p.step(t, tau, brake=brake)
        t += p.timestep
        tr = p.truth()
        if tr.contact:
            peak_contact = max(peak_contact, np.linalg.norm(tr.ft_wrench[:3]))
    tr = p.truth()
    inserted = tr.payload_pos[0] + half_len - entry  # front face beyond the entry
    return p, inserted, x0, peak_contact


@pytest.mark.parametrize("payload", ["heavy", "light"])
def test_aligned_payload_slides_in(payload):
    p, inserted, x0, _ = _insert(payload, yaw_offset=0.0)
    assert inserted > 0.1
    # no jam: the rod force is not wasted against the walls
    assert np.isfinite(p.truth().payload_pos).all()


@pytest.mark.parametrize("payload,offset_m", [("heavy", 0.02), ("light", 0.005)])
def test_misaligned_payload_jams(payload, offset_m):
    p0 = Plant(payload, friction="paper", noise=False)
    yaw = offset_m / p0.truth().payload_pos[0]  # lateral offset > clearance / 2
    p, inserted, x0, peak = _insert(payload, yaw_offset=yaw)
    assert inserted < 0.01  # stopped at the entry face
    mass = p.model.body_mass[p.model.body("payload").id]
    # contact force beyond the payload's weight: pushing against the fixture
    assert peak > mass * 9.81 + 1000.0
    assert p.truth().contact
