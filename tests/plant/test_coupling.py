"""J1/J2 driven together by la_a, la_b: MuJoCo's tendon Jacobian vs site geometry."""
import mujoco
import numpy as np
import pytest

from heavylift.virtual_bus.plant.physics import Plant


@pytest.mark.parametrize("q12", [(0.0, 0.0), (0.3, 0.5), (-0.4, -0.2)])
def test_moment_arms_match_hand_computation(q12):
    p = Plant("heavy", friction="none", noise=False)
    q = np.array([q12[0], q12[1], 0.3, 0.0, 0.0, 0.0])
    p.set_state(q, settle_flex=False)
    m, d = p.model, p.data
    J = np.zeros((m.ntendon, m.nv))
    mujoco.mju_sparse2dense(J, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
    for k, name in enumerate(("la_a", "la_b")):
        a = d.site(f"{name}_base").xpos
        pt = d.site(f"{name}_boom").xpos
        u = (pt - a) / np.linalg.norm(pt - a)
        for jn in ("j1_yaw", "j2_pitch"):
            jid = m.joint(jn).id
            axis, anchor = d.xaxis[jid], d.xanchor[jid]
            dp_dq = np.cross(axis, pt - anchor)       # hinge: v = w x r
            hand = u @ dp_dq                          # dL/dq = u^T dp/dq
            assert J[m.tendon(name).id, m.joint(jn).dofadr[0]] == pytest.approx(hand, rel=1e-9, abs=1e-12)
        # and nothing else moves the actuator (flex / distal joints excluded)
        others = [m.joint(n).dofadr[0] for n in ("flex_boom", "j3_extend", "j4_pitch", "j5_yaw", "j6_roll")]
        assert np.all(J[m.tendon(name).id, others] == 0.0)
    # coupling: equal extension pitches, differential extension yaws
    ja, jb = J[m.tendon("la_a").id], J[m.tendon("la_b").id]
    d1, d2 = m.joint("j1_yaw").dofadr[0], m.joint("j2_pitch").dofadr[0]
    assert abs(ja[d1]) > 0.05 and abs(ja[d2]) > 0.5
    if q12[0] == 0.0:
        assert ja[d2] == pytest.approx(jb[d2]) and ja[d1] == pytest.approx(-jb[d1])
    assert abs(np.linalg.det([[ja[d1], ja[d2]], [jb[d1], jb[d2]]])) > 0.05


def test_differential_push_yaws_common_push_pitches():
    for dforce, expect in (((+5e3, +5e3), "pitch"), ((+5e3, -5e3), "yaw")):
        p = Plant("none", friction="none", noise=False)
        tau = p.hold_torques()
        tau[0] += dforce[0] / p.force_per_torque[0]
        tau[1] += dforce[1] / p.force_per_torque[1]
        t = 0.0
        for _ in range(200):
            p.step(t, tau)
            t += p.timestep
        q = p.truth().q
        if expect == "pitch":
            assert q[1] > 1e-3 and abs(q[0]) < 1e-6
        else:
            assert abs(q[0]) > 1e-3 and abs(q[1]) < 0.1 * abs(q[0])
