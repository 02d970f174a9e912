"""The plant: MuJoCo model + true friction + base motion + sensors.

Pure physics, no bus. One `step` advances one model timestep (1 ms). Time is
always passed in by the caller; the plant keeps no clock of its own beyond
checking nothing.

Drive channel order everywhere: the machine description's drives (LA_A, LA_B,
LA_J3, DD_J4, DD_J5, DD_J6); active joint order: its joints J1..J6 (names.PlantNames).

Timing of one step(now, ...): the inputs act over [now, now + dt]; afterwards the
state (encoders) is that of now + dt. Force-type readings (load cells, F/T,
accelerometer) are those computed during the step, i.e. at the state of `now`:
one step (1 ms) older than the encoders, like a sensor sampled before the update.
"""
from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from .base_motion import BaseMotion
from .friction import FrictionConfig
from .friction_actuation import FrictionActuation
from heavylift.dbc.machine import Machine, load_machine

from .names import PlantNames
from .sensors import N_RAW, SensorConfig, SensorModel, SensorSample
from .transmission import direct_drives, linear_transmissions, nominal_q

# Holding brake level as a multiple of the drive's max force/torque.
BRAKE_FACTOR = 3.0


@dataclass
class Truth:
    """Ground truth after the last step (copies; safe to keep)."""

    t: float
    q: np.ndarray                # active joints j1..j6
    qd: np.ndarray
    q_flex: np.ndarray           # flex joints (model order)
    drive_velocity: np.ndarray   # la_a, la_b (tendon), la_j3, j4..j6
    drive_length: np.ndarray     # la_a, la_b actuator lengths, m
    motor_force: np.ndarray      # applied actuator force/torque (after saturation)
    friction: np.ndarray         # realised signed friction per drive (incl. brake)
    friction_coulomb: np.ndarray  # Coulomb level used this step (>= 0)
    friction_viscous: np.ndarray  # viscous coefficient used this step
    load_cell: np.ndarray        # true load-cell forces la_a, la_b, la_j3
    payload_pos: np.ndarray      # payload_site position (base frame)
    payload_rot: np.ndarray      # payload_site rotation matrix (3x3)
    ft_wrench: np.ndarray        # true F/T (site frame)
    contact: bool                # payload touching anything
    gravity: np.ndarray          # effective gravity used (base frame)


class Plant:
    """Six-joint deck manipulator physics.

    Args:
        payload: a payload of the machine description: 'heavy' (1350 kg), 'light' (135 kg), 'none'.
        friction: 'paper' | 'none' | 'stribeck' | 'lugre' or a FrictionConfig.
        base_motion: BaseMotion (tilt / ship motion); None = level, still deck.
        seed: seeds every random source (sensor noise, friction drift).
        noise: False = noise-free sensors (quantisation kept).
        sensor_config: full sensor specification (overrides `noise`).
        machine: the machine description (default: the packaged one).
    """

    def __init__(self, payload: str = "heavy", friction: str | FrictionConfig = "paper",
                 base_motion: BaseMotion | None = None, seed: int = 0, noise: bool = True,
                 sensor_config: SensorConfig | None = None, machine: Machine | None = None):
        self.machine = machine if machine is not None else load_machine()
        self.names = names = PlantNames.from_machine(self.machine)
        self.payload = payload
        self.model = mujoco.MjModel.from_xml_path(str(self.machine.payload(payload).model))
        self.data = mujoco.MjData(self.model)
        m, d = self.model, self.data
        self.timestep = float(m.opt.timestep)
        cfg = friction if isinstance(friction, FrictionConfig) else FrictionConfig(form=friction)
        ss_friction, ss_sensor = np.random.SeedSequence(seed).spawn(2)
        self.base_motion = base_motion if base_motion is not None else BaseMotion()

        self.linear = linear_transmissions(m, names)
        self.direct = direct_drives(m, names)
        lin = [self.linear[n] for n in names.linear]
        dd = [self.direct[n] for n in names.direct]
        # motor torque -> force at the nut for linear, 1 for direct drives
        self.force_per_torque = np.array([t.force_per_torque for t in lin] + [1.0] * 3)
        self.max_force = np.array([t.max_force for t in lin] + [x.max_torque for x in dd])
        self.reflected_mass = np.array([t.reflected_mass for t in lin])
        self.brake_level = BRAKE_FACTOR * self.max_force
        self._neg_max_force = -self.max_force  # for the per-step clip

        self.active_qpos = np.array([m.joint(n).qposadr[0] for n in names.active_joints])
        self.active_dof = np.array([m.joint(n).dofadr[0] for n in names.active_joints])
        self.flex_qpos = np.array([m.joint(j).qposadr[0] for j in range(m.njnt)
                                   if m.joint(j).name.startswith(names.flex_prefix)])
        self.flex_dof = np.array([m.joint(j).dofadr[0] for j in range(m.njnt)
                                  if m.joint(j).name.startswith(names.flex_prefix)])
        direct_dofs = [m.joint(names.drive_joint[n]).dofadr[0] for n in names.drives if n in names.drive_joint]
        self._j3_dof = direct_dofs[0]  # the one linear actuator acting on its joint directly
        self._dd_dofs = np.array(direct_dofs[1:])
        self._act_ids = np.array([m.actuator(n).id for n in names.actuators])
        assert list(self._act_ids) == list(range(6)), "the model's actuators expected in the machine's drive order"
        self._ten_ids = [m.tendon(n).id for n in names.tendons]
        self._site_payload = m.site(names.payload_site).id
        self._site_handle = m.site(self.machine.sensor("HANDLE").model_site).id
        self._body_handle = m.body(names.tool_body).id
        self._body_payload = m.body(names.payload_body).id
        self._payload_geoms = set(np.flatnonzero(m.geom_bodyid == self._body_payload).tolist())
        self._sens_f = m.sensor_adr[m.sensor("ft_force").id]
        self._sens_t = m.sensor_adr[m.sensor("ft_torque").id]
        self._sens_a = m.sensor_adr[m.sensor("imu_acc").id]
        assert self._sens_t == self._sens_f + 3, "ft_torque expected right after ft_force"
        self._sens_ft = slice(int(self._sens_f), int(self._sens_f) + 6)
        self._sens_acc = slice(int(self._sens_a), int(self._sens_a) + 3)

        self.friction = FrictionActuation(m, d, cfg, names, np.random.default_rng(ss_friction))
        scfg = sensor_config if sensor_config is not None else SensorConfig(noise=noise)
        self.sensors = SensorModel(scfg, np.random.default_rng(ss_sensor), self.timestep)

        # preallocated per-step buffers (no allocation in step())
        self._ctrl = np.zeros(6)
        self._tau_dd = np.zeros(3)
        self._brake = np.zeros(6)
        self._v = np.zeros(6)
        self._v_old = np.zeros(m.nv)
        self._fric = np.zeros(6)
        self._lc = np.zeros(3)
        self._acc = np.zeros(3)
        self._J = np.zeros((len(names.tendons), m.nv))
        self._J_prev = np.zeros((len(names.tendons), m.nv))
        self._tmp_nv = np.zeros(m.nv)
        self._handle = np.zeros(6)
        self._raw = np.zeros(N_RAW)
        self._r = np.zeros(3)
        self._dJ = np.zeros((len(names.tendons), m.nv))
        self._a2 = np.zeros(len(names.tendons))
        self._mr_over_dt = self.reflected_mass / self.timestep
        self._handle_on = False
        self._ten_all = list(self._ten_ids) == list(range(m.ntendon))
        self._drive_dofs = np.array([self._j3_dof, *self._dd_dofs])
        self._drive_dofs = (slice(int(self._drive_dofs[0]), int(self._drive_dofs[-1]) + 1)
                            if np.all(np.diff(self._drive_dofs) == 1) else self._drive_dofs)
        # cached views into MuJoCo arrays (stable for the life of model/data)
        self._qvel, self._qpos, self._d_ctrl = d.qvel, d.qpos, d.ctrl
        self._grav = m.opt.gravity
        self._sensordata = d.sensordata
        self.time = 0.0
        self.set_state(nominal_q(m))

    # ------------------------------------------------------------------ state
    def set_state(self, q_active, qd_active=None, t: float = 0.0, settle_flex: bool = True):
        """Place the machine at active joint positions (j1..j6), optionally with
        velocities; flex joints at their static deflection for this pose (or 0)."""
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.qpos[self.active_qpos] = q_active
        if qd_active is not None:
            d.qvel[self.active_dof] = qd_active
        m.opt.gravity[:] = self.base_motion.gravity(t)
        if settle_flex and self.flex_dof.size:
            self._settle_flex()
        self.friction.reset()
        self._ctrl[:] = 0.0
        mujoco.mj_forward(m, d)
        self._dense_ten_J(self._J)
        np.copyto(self._J_prev, self._J)
        self.friction.check_rows()
        self.time = t
        # static load for eq. (1) and the first load-cell reading: hold forces
        self._ctrl[:] = self.hold_forces()
        np.copyto(self._lc, self._ctrl[:3])
        np.copyto(self._tau_dd, self._ctrl[3:])
        self._handle[:] = 0.0
        self.sensors.reset(d.qpos[self.active_qpos], t)

    def _settle_flex(self):
        """Newton on the flex dofs: spring + gravity = 0 with the active joints fixed."""
        m, d = self.model, self.data
        f = self.flex_dof
        fq = self.flex_qpos
        for _ in range(4):
            d.qvel[:] = 0.0
            mujoco.mj_forward(m, d)
            r = d.qfrc_passive[f] - d.qfrc_bias[f]
            k = m.jnt_stiffness[m.dof_jntid[f]]
            d.qpos[fq] += r / k

    def hold_forces(self) -> np.ndarray:
        """Actuator forces (N / N m, DRIVES order) that balance gravity (and the
        effective ship-motion gravity) at the current pose at rest."""
        m, d = self.model, self.data
        # bias at zero velocity is the gravity torque (qvel kept as is if nonzero)
        g = d.qfrc_bias[self.active_dof]
        A = np.zeros((6, 6))  # A[i, j] = d(channel i)/d(active dof j)
        J = self._dense_ten_J(np.zeros((len(self.names.tendons), m.nv)))
        A[0:2, :] = J[:, self.active_dof]
        A[2, 2] = A[3, 3] = A[4, 4] = A[5, 5] = 1.0
        return np.linalg.solve(A.T, g)

    def hold_torques(self) -> np.ndarray:
        """Motor torques (DRIVES order, N m at the motor shaft) that hold the pose."""
        return self.hold_forces() / self.force_per_torque

    def _dense_ten_J(self, out):
        m, d = self.model, self.data
        full = np.zeros((m.ntendon, m.nv)) if m.ntendon != out.shape[0] else out
        mujoco.mju_sparse2dense(full, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
        if full is not out:
            out[:] = full[self._ten_ids]
        return out

    # ------------------------------------------------------------------- step
    def step(self, now: float, motor_torque, brake=None, handle_wrench=None) -> None:
        """Advance one timestep from `now`.

        motor_torque: 6 values, DRIVES order: la_a, la_b, la_j3 torque at the
            gear-motor shaft (N m, converted to nut force F = tau*2*pi*R_g/L),
            then j4, j5, j6 direct-drive torque (N m). Saturated at the max force.
        brake: optional 6 booleans; True engages that drive's holding brake (a
            stiction level of BRAKE_FACTOR x max force in the drive).
        handle_wrench: optional 6 values (N, N m, base frame) the operator applies
            at handle_site.
        """
        m, d = self.model, self.data
        ctrl = self._ctrl
        np.multiply(motor_torque, self.force_per_torque, out=ctrl)
        # = np.clip(ctrl, -max_force, max_force, out=ctrl), without clip's Python wrapper
        np.maximum(ctrl, self._neg_max_force, out=ctrl)
        np.minimum(ctrl, self.max_force, out=ctrl)
        self._d_ctrl[:] = ctrl
        self._tau_dd[:] = ctrl[3:]
        if brake is None:
            self._brake.fill(0.0)
        else:
            np.multiply(brake, self.brake_level, out=self._brake)
        self._grav[:] = self.base_motion.gravity(now)

        # channel velocities at the current state (J from the last step1: same q)
        qv = self._qvel
        v = self._v
        np.dot(self._J, qv, out=v[:2])
        v[2:] = qv[self._drive_dofs]
        self.friction.apply(now, v, self._lc, self._tau_dd, self._brake, self.timestep)

        if handle_wrench is not None or self._handle_on:
            self._apply_handle(handle_wrench)

        np.copyto(self._v_old, qv)
        mujoco.mj_step1(m, d)
        self._J_prev, self._J = self._J, self._J_prev
        mujoco.mju_sparse2dense(self._J, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr,
                                m.ten_J_colind) if self._ten_all else self._dense_ten_J(self._J)
        mujoco.mj_step2(m, d)

        self.friction.realised(v, self._fric)
        self._load_cells()
        self.time = now + self.timestep

    def _apply_handle(self, w):
        m, d = self.model, self.data
        xf = d.xfrc_applied[self._body_handle]
        if w is None:
            self._handle[:] = 0.0
            xf[:] = 0.0
            self._handle_on = False
            return
        self._handle_on = True
        np.copyto(self._handle, w)
        # xfrc_applied acts at the body's centre of mass: shift the torque
        np.subtract(d.site_xpos[self._site_handle], d.xipos[self._body_handle], out=self._r)
        xf[:3] = self._handle[:3]
        xf[3:] = self._handle[3:] + np.cross(self._r, self._handle[:3])

    def _load_cells(self):
        """F_lc = F_motor + F_friction - m_refl * a_actuator (rod force after the
        transmission; friction and the motor/screw inertia are before it).
        a = J dv/dt + (dJ/dt) v, with dv over the step just taken."""
        dt = self.timestep
        qv = self._qvel
        dv = self._tmp_nv
        np.subtract(qv, self._v_old, out=dv)
        a = self._acc
        np.dot(self._J, dv, out=a[:2])
        np.subtract(self._J, self._J_prev, out=self._dJ)
        np.dot(self._dJ, self._v_old, out=self._a2)
        a[:2] += self._a2
        a[2] = dv[self._j3_dof]
        a *= self._mr_over_dt
        np.add(self._ctrl[:3], self._fric[:3], out=self._lc)
        self._lc -= a

    @property
    def payload_body(self) -> int:
        """The payload's MuJoCo body id (for an external force on it: data.xfrc_applied)."""
        return self._body_payload

    # ----------------------------------------------------------------- sensing
    def read_sensors(self, now: float, out: SensorSample | None = None) -> SensorSample:
        """Sensor readings at `now` (normally the time reached by the last step).
        Pass `out` to fill a preallocated sample (no allocation)."""
        raw = self._raw
        np.take(self._qpos, self.active_qpos, out=raw[0:6])
        raw[6:9] = self._lc
        raw[9:12] = self._tau_dd
        raw[12:18] = self._sensordata[self._sens_ft]
        raw[18:24] = self._handle
        raw[24:27] = self._sensordata[self._sens_acc]
        return self.sensors.measure(now, raw, out if out is not None else SensorSample())

    def payload_contact(self) -> bool:
        d = self.data
        pg = self._payload_geoms
        for i in range(d.ncon):
            c = d.contact[i]
            if c.geom1 in pg or c.geom2 in pg:
                return True
        return False

    def truth(self) -> Truth:
        m, d = self.model, self.data
        mujoco.mj_kinematics(m, d)  # poses at the current (post-step) state
        return Truth(
            t=self.time,
            q=d.qpos[self.active_qpos].copy(),
            qd=d.qvel[self.active_dof].copy(),
            q_flex=d.qpos[self.flex_qpos].copy(),
            drive_velocity=self._v.copy(),
            drive_length=d.ten_length[self._ten_ids].copy(),
            motor_force=self._ctrl.copy(),
            friction=self._fric.copy(),
            friction_coulomb=self.friction.coulomb.copy(),
            friction_viscous=self.friction.viscous.copy(),
            load_cell=self._lc.copy(),
            payload_pos=d.site_xpos[self._site_payload].copy(),
            payload_rot=d.site_xmat[self._site_payload].reshape(3, 3).copy(),
            ft_wrench=np.concatenate([d.sensordata[self._sens_f:self._sens_f + 3],
                                      d.sensordata[self._sens_t:self._sens_t + 3]]),
            contact=self.payload_contact(),
            gravity=m.opt.gravity.copy(),
        )

    def payload_pose(self):
        """(position (3,), rotation (3,3)) of payload_site at the current state,
        views into MuJoCo data."""
        d = self.data
        mujoco.mj_kinematics(self.model, d)
        return d.site_xpos[self._site_payload], d.site_xmat[self._site_payload].reshape(3, 3)
