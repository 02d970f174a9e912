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

from heavylift.dbc.machine import Machine, load_machine
from heavylift.virtual_bus.plant.base_motion import BaseMotion
from heavylift.virtual_bus.plant.friction import FrictionConfig
from heavylift.virtual_bus.plant.friction_actuation import FrictionActuation
from heavylift.virtual_bus.plant.names import PlantNames
from heavylift.virtual_bus.plant.sensors import N_RAW, SensorConfig, SensorModel, SensorSample
from heavylift.virtual_bus.plant.transmission import direct_drives, linear_transmissions, nominal_q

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

    The per-step state lives in small float64 buffers owned here (typed when
    compiled, physics.pxd); the arrays read from outside are numpy views of them.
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
        self._force_per_torque = np.array([t.force_per_torque for t in lin] + [1.0] * 3)
        max_force = np.array([t.max_force for t in lin] + [x.max_torque for x in dd])
        self._max_force = max_force
        self._reflected_mass = reflected_mass = np.array([t.reflected_mass for t in lin])
        self._brake_level = BRAKE_FACTOR * max_force

        self._active_qpos = np.array([m.joint(n).qposadr[0] for n in names.active_joints], dtype=np.intp)
        self._active_dof = np.array([m.joint(n).dofadr[0] for n in names.active_joints], dtype=np.intp)
        flex = [j for j in range(m.njnt) if m.joint(j).name.startswith(names.flex_prefix)]
        self._flex_qpos = np.array([m.joint(j).qposadr[0] for j in flex], dtype=np.intp)
        self._flex_dof = np.array([m.joint(j).dofadr[0] for j in flex], dtype=np.intp)
        direct_dofs = [m.joint(names.drive_joint[n]).dofadr[0] for n in names.drives if n in names.drive_joint]
        self._j3_dof = direct_dofs[0]  # the one linear actuator acting on its joint directly
        self._channel_dofs = np.array(direct_dofs, dtype=np.intp)  # the channels after the tendons: J3, J4..J6
        self._dd_dofs = np.array(direct_dofs[1:], dtype=np.intp)  # the direct drives' dofs
        act_ids = [m.actuator(n).id for n in names.actuators]
        assert act_ids == list(range(6)), "the model's actuators expected in the machine's drive order"
        self._ten_ids = np.array([m.tendon(n).id for n in names.tendons], dtype=np.intp)
        self._n_ten = len(self._ten_ids)
        self._site_payload = m.site(names.payload_site).id
        self._site_handle = m.site(self.machine.sensor("HANDLE").model_site).id
        self._body_handle = m.body(names.tool_body).id
        self._body_payload = m.body(names.payload_body).id
        self._payload_geoms = set(np.flatnonzero(m.geom_bodyid == self._body_payload).tolist())
        self._sens_f = int(m.sensor_adr[m.sensor("ft_force").id])
        self._sens_t = int(m.sensor_adr[m.sensor("ft_torque").id])
        self._sens_a = int(m.sensor_adr[m.sensor("imu_acc").id])
        assert self._sens_t == self._sens_f + 3, "ft_torque expected right after ft_force"

        self.friction = FrictionActuation(m, d, cfg, names, np.random.default_rng(ss_friction))
        scfg = sensor_config if sensor_config is not None else SensorConfig(noise=noise)
        self.sensors = SensorModel(scfg, np.random.default_rng(ss_sensor), self.timestep)

        # preallocated per-step buffers (no allocation in step())
        self._ctrl = np.zeros(6)
        self._tau_dd = np.zeros(3)
        self._brake = np.zeros(6)
        self._no_brake = np.zeros(6)
        self._v = np.zeros(6)
        self._v_old = np.zeros(m.nv)
        self._dv = np.zeros(m.nv)
        self._fric = np.zeros(6)
        self._lc = np.zeros(3)
        self._handle = np.zeros(6)
        self._raw = np.zeros(N_RAW)
        # the tendon Jacobian as MuJoCo keeps it, sparse: its values now and one step ago; the pattern
        # (rows' start and length, columns) is the model's, the same every step
        self._J = np.zeros(len(d.ten_J))
        self._J_prev = np.zeros(len(d.ten_J))
        self._J_rowadr = np.asarray(m.ten_J_rowadr, dtype=np.intp)
        self._J_rownnz = np.asarray(m.ten_J_rownnz, dtype=np.intp)
        self._J_colind = np.asarray(m.ten_J_colind, dtype=np.intp)
        self._mr_over_dt = reflected_mass / self.timestep
        self._handle_on = False
        # views into MuJoCo's arrays (stable for the life of model and data)
        self._qvel, self._qpos, self._d_ctrl = d.qvel, d.qpos, d.ctrl
        self._ten_J = d.ten_J
        self._grav = m.opt.gravity
        self._sensordata = d.sensordata
        self._xfrc_applied, self._site_xpos, self._xipos = d.xfrc_applied, d.site_xpos, d.xipos
        self.time = 0.0
        self.set_state(nominal_q(m))

    # ------------------------------------------------------------- read-only views
    @property
    def force_per_torque(self) -> np.ndarray:
        """Per drive channel, the force at the nut per motor torque (1 for the direct drives)."""
        return np.asarray(self._force_per_torque)

    @property
    def max_force(self) -> np.ndarray:
        """Per drive channel, the saturation of the applied force / torque."""
        return np.asarray(self._max_force)

    @property
    def reflected_mass(self) -> np.ndarray:
        """Motor + screw inertia seen at the nut, per linear actuator (kg)."""
        return np.asarray(self._reflected_mass)

    @property
    def brake_level(self) -> np.ndarray:
        """Per drive channel, the holding brake's stiction level (BRAKE_FACTOR x max force)."""
        return np.asarray(self._brake_level)

    @property
    def active_qpos(self) -> np.ndarray:
        return np.asarray(self._active_qpos)

    @property
    def active_dof(self) -> np.ndarray:
        return np.asarray(self._active_dof)

    @property
    def flex_qpos(self) -> np.ndarray:
        return np.asarray(self._flex_qpos)

    @property
    def flex_dof(self) -> np.ndarray:
        return np.asarray(self._flex_dof)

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
        if settle_flex and len(self._flex_dof):
            self._settle_flex()
        self.friction.reset()
        self._ctrl[:] = 0.0
        mujoco.mj_forward(m, d)
        self._copy_ten_J()
        self._J_prev[:] = self._J
        self.friction.check_rows()
        self.time = t
        # static load for eq. (1) and the first load-cell reading: hold forces
        hold = self.hold_forces()
        for i in range(6):
            self._ctrl[i] = hold[i]
        self._lc[:] = self._ctrl[:3]
        self._tau_dd[:] = self._ctrl[3:]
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
        J = self._dense_ten_J()
        A[0:2, :] = J[:, self.active_dof]
        A[2, 2] = A[3, 3] = A[4, 4] = A[5, 5] = 1.0
        return np.linalg.solve(A.T, g)

    def hold_torques(self) -> np.ndarray:
        """Motor torques (DRIVES order, N m at the motor shaft) that hold the pose."""
        return self.hold_forces() / self.force_per_torque

    def _dense_ten_J(self) -> np.ndarray:
        """The channels' tendon Jacobian rows, dense (n_tendons x nv)."""
        m, d = self.model, self.data
        full = np.zeros((m.ntendon, m.nv))
        mujoco.mju_sparse2dense(full, d.ten_J, m.ten_J_rownnz, m.ten_J_rowadr, m.ten_J_colind)
        return full[self._ten_id_list()]

    def _ten_id_list(self) -> list:
        return [int(t) for t in self._ten_ids]

    def _copy_ten_J(self) -> None:
        """Take MuJoCo's tendon Jacobian (after mj_step1 / mj_forward: at the current positions)."""
        for k in range(len(self._J)):
            self._J[k] = self._ten_J[k]

    def _row_dot(self, J, row: int, x) -> float:
        """Row `row` of the sparse tendon Jacobian `J` (the model's pattern) times x, summed
        left to right over its columns: the fixed order both paths share, and what np.dot
        of the dense row gave (two nonzeros per row here)."""
        t = self._ten_ids[row]
        start = self._J_rowadr[t]
        total = 0.0
        for k in range(start, start + self._J_rownnz[t]):
            total = total + J[k] * x[self._J_colind[k]]
        return total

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
        self.step_commands(now, np.ascontiguousarray(motor_torque, dtype=float),
                           self._no_brake if brake is None else np.ascontiguousarray(brake, dtype=float),
                           handle_wrench)

    def step_commands(self, now: float, motor_torque, brake, handle_wrench=None) -> None:
        """step() on float64 buffers of 6 (brake: 1.0 engaged, 0.0 released), as a host that
        owns its command buffers calls it: no conversion."""
        m, d = self.model, self.data
        ctrl = self._ctrl
        for i in range(6):
            # np.clip(torque * force_per_torque, -max_force, max_force): a maximum, then a minimum
            force = min(max(motor_torque[i] * self._force_per_torque[i], -self._max_force[i]), self._max_force[i])
            ctrl[i] = force
            self._d_ctrl[i] = force
            self._brake[i] = brake[i] * self._brake_level[i]
        for k in range(3):
            self._tau_dd[k] = ctrl[3 + k]
        self.base_motion.gravity_into(now, self._grav)

        # channel velocities at the current state (J from the last step1: same q)
        qv, v, n_ten = self._qvel, self._v, self._n_ten
        for r in range(n_ten):
            v[r] = self._row_dot(self._J, r, qv)
        for i in range(6 - n_ten):
            v[n_ten + i] = qv[self._channel_dofs[i]]
        self.friction.apply(now, v, self._lc, self._tau_dd, self._brake, self.timestep)

        if handle_wrench is not None or self._handle_on:
            self._apply_handle(handle_wrench)

        for k in range(len(qv)):
            self._v_old[k] = qv[k]
        mujoco.mj_step1(m, d)
        self._J_prev, self._J = self._J, self._J_prev
        self._copy_ten_J()
        mujoco.mj_step2(m, d)

        self.friction.realised(v, self._fric)
        self._load_cells()
        self.time = now + self.timestep

    def _apply_handle(self, w):
        if w is None:
            for i in range(6):
                self._handle[i] = 0.0
                self._xfrc_applied[self._body_handle, i] = 0.0
            self._handle_on = False
            return
        self._handle_on = True
        h = self._handle
        for i in range(6):
            h[i] = w[i]
        # xfrc_applied acts at the body's centre of mass: shift the torque by r x F
        site, body = self._site_handle, self._body_handle
        rx = self._site_xpos[site, 0] - self._xipos[body, 0]
        ry = self._site_xpos[site, 1] - self._xipos[body, 1]
        rz = self._site_xpos[site, 2] - self._xipos[body, 2]
        xf = self._xfrc_applied
        xf[body, 0] = h[0]
        xf[body, 1] = h[1]
        xf[body, 2] = h[2]
        xf[body, 3] = h[3] + (ry * h[2] - rz * h[1])
        xf[body, 4] = h[4] + (rz * h[0] - rx * h[2])
        xf[body, 5] = h[5] + (rx * h[1] - ry * h[0])

    def _load_cells(self):
        """F_lc = F_motor + F_friction - m_refl * a_actuator (rod force after the
        transmission; friction and the motor/screw inertia are before it).
        a = J dv/dt + (dJ/dt) v, with dv over the step just taken."""
        qv, dv = self._qvel, self._dv
        for k in range(len(qv)):
            dv[k] = qv[k] - self._v_old[k]
        for r in range(self._n_ten):
            # (J dv) + (J - J_prev) v_old, each a left-to-right row sum
            t = self._ten_ids[r]
            start = self._J_rowadr[t]
            drift = 0.0
            for k in range(start, start + self._J_rownnz[t]):
                drift = drift + (self._J[k] - self._J_prev[k]) * self._v_old[self._J_colind[k]]
            a = self._row_dot(self._J, r, dv) + drift
            self._lc[r] = (self._ctrl[r] + self._fric[r]) - a * self._mr_over_dt[r]
        a = dv[self._j3_dof]
        self._lc[2] = (self._ctrl[2] + self._fric[2]) - a * self._mr_over_dt[2]

    @property
    def payload_body(self) -> int:
        """The payload's MuJoCo body id (for an external force on it: data.xfrc_applied)."""
        return self._body_payload

    # ----------------------------------------------------------------- sensing
    def read_sensors(self, now: float, out: SensorSample | None = None) -> SensorSample:
        """Sensor readings at `now` (normally the time reached by the last step).
        Pass `out` to fill a preallocated sample (no allocation)."""
        raw = self._raw
        for j in range(6):
            raw[j] = self._qpos[self._active_qpos[j]]
        for i in range(3):
            raw[6 + i] = self._lc[i]
            raw[9 + i] = self._tau_dd[i]
            raw[24 + i] = self._sensordata[self._sens_a + i]
        for i in range(6):
            raw[12 + i] = self._sensordata[self._sens_f + i]
            raw[18 + i] = self._handle[i]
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
        ten_ids = self._ten_id_list()
        return Truth(
            t=self.time,
            q=d.qpos[self.active_qpos].copy(),
            qd=d.qvel[self.active_dof].copy(),
            q_flex=d.qpos[self.flex_qpos].copy(),
            drive_velocity=np.array(self._v),
            drive_length=d.ten_length[ten_ids].copy(),
            motor_force=np.array(self._ctrl),
            friction=np.array(self._fric),
            friction_coulomb=self.friction.coulomb.copy(),
            friction_viscous=self.friction.viscous.copy(),
            load_cell=np.array(self._lc),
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
