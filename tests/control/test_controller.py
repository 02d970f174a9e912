"""Controller cycle closed around the MuJoCo plant model (no friction in the plant)."""

import mujoco
import numpy as np
import pytest

from heavylift.control.controller import Commands, Controller, ControllerConfig, JoystickMode, Measurements, Mode
from heavylift.dbc.machine import load_machine

MACHINE = load_machine()
ACTIVE_JOINTS = MACHINE.model_joints
ACTUATORS = tuple(d.model_actuator for d in MACHINE.drives)


class Plant:
    def __init__(self, path, q0):
        self.m = mujoco.MjModel.from_xml_path(path)
        self.d = mujoco.MjData(self.m)
        self.qa = [self.m.joint(n).qposadr[0] for n in ACTIVE_JOINTS]
        self.va = [self.m.joint(n).dofadr[0] for n in ACTIVE_JOINTS]
        self.act = [self.m.actuator(n).id for n in ACTUATORS]
        self.d.qpos[self.qa] = q0
        mujoco.mj_forward(self.m, self.d)

    def measure(self, **kw):
        d = self.d
        return Measurements(
            q=d.qpos[self.qa].copy(), qd=d.qvel[self.va].copy(),
            ft_wrench=np.concatenate([d.sensor("ft_force").data, d.sensor("ft_torque").data]),
            accel=d.sensor("imu_acc").data.copy(), motor_torques=d.ctrl[self.act[3:]].copy(), **kw)

    def apply(self, cmd: Commands):
        self.d.ctrl[self.act] = np.concatenate([cmd.actuator_forces, cmd.motor_torques])
        mujoco.mj_step(self.m, self.d)


@pytest.mark.parametrize("friction", ["compensated", "none"])
def test_hold_move_hold_tracks_within_spec(heavy_path, friction):
    # this bare plant has no friction: a friction prior (a model of the real drives)
    # would describe another machine, so the observer starts from 0 as in the paper
    ctl = Controller(ControllerConfig(MACHINE, "heavy", friction_compensation=friction,
                                      friction_prior=None))
    plant = Plant(heavy_path, ctl.model.nominal_q)
    now, dt = 0.0, 1e-3
    errors, q_des_prev, jumps = [], None, []
    schedule = [(Mode.HOLD, np.zeros(6), 1000), (Mode.POSITION, np.array([0.0, 0.02, 0.03, 0, 0, 0.0]), 2000),
                (Mode.HOLD, np.zeros(6), 1000)]
    steps = 0
    for mode, twist, n in schedule:
        for _ in range(n):
            cmd = ctl.step(now, plant.measure(mode=mode, joystick=twist, deadman=True,
                                              joystick_mode=JoystickMode.CARTESIAN))
            if q_des_prev is not None:
                jumps.append(np.max(np.abs(cmd.q_des - q_des_prev)))
            q_des_prev = cmd.q_des
            plant.apply(cmd)
            errors.append(cmd.tracking_error)
            now += dt
            steps += 1
            if steps > 1:  # step 0: the plant starts with zero actuator force (free fall)
                assert np.linalg.norm(cmd.contact_wrench[:3]) < 0.05 * 1350 * 9.81  # free space: no contact
    assert max(errors) < 0.025  # 2.5 cm tracking spec while maneuvering
    # settling 1 s after the move: slow here because this bare plant has no drive force
    # loops, so the J1-J3 reflected screw mass (excluded from the tuning inertia) is felt
    assert errors[-1] < 0.8 * max(errors)
    assert max(jumps) < 1e-3  # bumpless across mode changes
    x_end = ctl.model.frame_pose(plant.d.qpos[plant.qa])[0]
    x_start = ctl.model.frame_pose(ctl.model.nominal_q)[0]
    assert x_end - x_start == pytest.approx([0.0, 0.04, 0.06], abs=0.02)  # still settling, see above


def test_insertion_mode_moves_with_handle_force_and_contact_freezes_observer(heavy_path):
    ctl = Controller(ControllerConfig(MACHINE, "heavy", friction_prior=None))  # frictionless plant
    plant = Plant(heavy_path, ctl.model.nominal_q)
    now = 0.0
    # 2 s: two admittance time constants M/D (~1 s: its pole sits at 0.3 x the 0.5 Hz loop)
    for _ in range(2000):
        cmd = ctl.step(now, plant.measure(mode=Mode.INSERTION, handle_wrench=np.array([0, 200.0, 0, 0, 0, 0])))
        plant.apply(cmd)
        now += 1e-3
    assert cmd.mode == Mode.INSERTION
    # moves along the handle force at up to (force - deadband) / damping; less because the heavy
    # payload's own inertial force while the arm accelerates shows up in the F/T "contact" estimate
    v = ctl.admittance.twist[:3]
    assert 0.5 * (200.0 - 5.0) / 4000.0 < v[1] <= 1.01 * (200.0 - 5.0) / 4000.0
    assert abs(v[0]) < 0.1 * v[1] and abs(v[2]) < 0.1 * v[1]
    assert cmd.friction_source == ("frozen_observer",) * 3  # insertion: observer frozen, no fit yet
    a_hat = cmd.a_hat.copy()
    cmd = ctl.step(now, plant.measure(mode=Mode.INSERTION))
    assert np.array_equal(cmd.a_hat, a_hat)


def test_bad_measurements_are_named(heavy_path):
    ctl = Controller(ControllerConfig(MACHINE, "heavy"))
    with pytest.raises(ValueError, match="shape"):
        ctl.step(0.0, Measurements(q=np.zeros(5), qd=np.zeros(6)))
    with pytest.raises(ValueError, match="friction_compensation"):
        Controller(ControllerConfig(MACHINE, "heavy", friction_compensation="magic"))


def _levels(ctl):
    """Every learned quantity: each observer's level in both directions, the breakaway corrections."""
    sched = ctl.friction.scheduler
    return np.array([o.level_toward(d) for o in sched.observers for d in (1.0, -1.0)] + list(sched.static))


@pytest.mark.parametrize("mode", [Mode.HOLD, Mode.POSITION])
def test_friction_is_learned_in_position_mode_only(heavy_path, mode):
    """Braked in a safe hold, a sliding wrist stops within a few cycles while the drive's own hold
    torque acts: read as friction, that deceleration took J5's level from 0.5 to 4.3 kN m in the
    real-time soak (then 370 mm on the next move). The same frames in position mode are learned
    from (the control case: they carry what the observer would read)."""
    ctl = Controller(ControllerConfig(MACHINE, "heavy"))
    contact = ctl.friction.scheduler.contact
    contact.on = contact.off = np.inf  # no F/T reading here (it would read the payload's weight as contact)
    q = ctl.model.nominal_q.copy()
    qd = np.zeros(6)
    qd[4] = 0.076
    now, motor = 0.0, np.zeros(3)
    for _ in range(300):  # sliding in position mode, the motors applying what was commanded
        q = q + qd * 1e-3
        cmd = ctl.step(now, Measurements(q=q, qd=qd, motor_torques=motor, mode=Mode.POSITION, deadman=False))
        motor = cmd.motor_torques
        now += 1e-3
    before = _levels(ctl)
    for v5, tau5 in ((0.0, -3000.0), (-0.03, -2500.0), (0.0, -1200.0), (-0.11, -2600.0), (0.0, -1100.0),
                     (-0.07, -470.0), (0.0, -85.0)):  # the soak's J5 at the hold, cycle by cycle
        qd = np.zeros(6)
        qd[4] = v5
        cmd = ctl.step(now, Measurements(q=q, qd=qd, motor_torques=np.array([motor[0], tau5, motor[2]]), mode=mode))
        now += 1e-3
    moved = np.abs(_levels(ctl) - before).max()
    if mode is Mode.HOLD:
        assert moved == 0.0
    else:
        assert moved > 100.0  # N m: what the hold would have taught the observer
