"""One control cycle: measurements -> commands (paper Fig. 5).

    joystick / handle+contact --> [resolved rate | admittance -> resolved rate] --> q_des
    q_des, q --> joint PID --> + gravity feed-forward (accelerometer) + friction compensation
             --> torque limits --> J1/J2: base actuator forces, J3: force, J4-J6: motor torques

Modes: HOLD (keep the captured desired position), POSITION (joystick: joint rates
or payload twist, only while the deadman is held) and INSERTION (admittance on
handle + contact wrench; runs without the deadman because the contact reaction
must always be able to back the payload off). Mode changes are bumpless: the
resolved-rate integrator restarts from the current desired joints and the PID
integrators are never reset.

Friction compensation is a plug-in (``FrictionCompensator``): ``NoFriction``
or ``DirectDriveFriction`` (observer / feed-forward scheduler on J4-J6; J1-J3
need none here because their drives close force loops on the load cells).
"""
from __future__ import annotations

import dataclasses
import enum
import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from heavylift.dbc.machine import Machine, Payload

from .actuators import BaseActuators
from .admittance import Admittance, AdmittanceParams, contact_wrench_into, rotate_wrench_into, shift_wrench_into
from .feedforward import AccelerationEstimate
from .friction.observer import ObserverGains
from .friction.scheduler import FrictionScheduler, SchedulerConfig
from .gravity import DEFAULT_ACCEL_CUTOFF_HZ, GravityCompensation, LowPass
from .pid import JointPid
from .resolved_rate import ResolvedRate, ResolvedRateParams
from .rigid_model import ModelPass, RigidModel, read_fixed_site_pose
from .tuning import LoopDesign, design_pid
from .vecmath import clip, dot, matvec, read_vector, to_numpy, zeros

END_JOINTS = slice(3, 6)  # J4-J6, the direct drives


def _body_diag_inertia(mjcf_path, body: str) -> np.ndarray:
    """diaginertia of a body's <inertial> in the MJCF (zeros if absent)."""
    import xml.etree.ElementTree as ET

    for el in ET.parse(mjcf_path).getroot().iter("body"):
        if el.get("name") == body:
            inertial = el.find("inertial")
            if inertial is not None and inertial.get("diaginertia"):
                return np.array([float(v) for v in inertial.get("diaginertia").split()])
    return np.zeros(3)


class Mode(enum.Enum):
    HOLD = "hold"
    POSITION = "position"
    INSERTION = "insertion"


class JoystickMode(enum.Enum):
    JOINT = "joint"  # joystick axes are joint rates (rad/s, m/s for j3)
    CARTESIAN = "cartesian"  # joystick axes are the payload twist [v, w] in the base frame


@dataclass(frozen=True)
class Measurements:
    """Sensor values of one cycle. Conventions:

    q, qd: active joints j1..j6. load_cells: [la_a, la_b, la_j3] N (push > 0).
    motor_torques: j4..j6 measured N*m. ft_wrench: [F, T] in the ft_site frame, the
    wrench the fork exerts on the payload (MuJoCo force/torque sensor reading:
    +m*g up at rest). handle_wrench: [F, T] in the handle_site frame, applied by
    the operator to the handle. accel: specific force in the imu_site frame (+9.81 z
    at rest on a level deck). joystick: 6 axes, meaning set by joystick_mode.
    """

    q: np.ndarray
    qd: np.ndarray
    load_cells: np.ndarray = field(default_factory=lambda: np.zeros(3))
    motor_torques: np.ndarray = field(default_factory=lambda: np.zeros(3))
    ft_wrench: np.ndarray = field(default_factory=lambda: np.zeros(6))
    handle_wrench: np.ndarray = field(default_factory=lambda: np.zeros(6))
    accel: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 9.81]))
    joystick: np.ndarray = field(default_factory=lambda: np.zeros(6))
    joystick_mode: JoystickMode = JoystickMode.CARTESIAN
    deadman: bool = False
    mode: Mode = Mode.HOLD


@dataclass(frozen=True)
class Commands:
    mode: Mode
    q_des: np.ndarray
    qd_des: np.ndarray
    joint_torque: np.ndarray  # after limits, j1..j6 (N*m, N for j3)
    actuator_forces: np.ndarray  # [la_a, la_b, la_j3] N setpoints for the drives' force loops
    # [la_a, la_b, la_j3] m/s: the stroke rates of v_ref, the direction each actuator is
    # meant to move (its drive's friction feed-forward breaks it away that way)
    actuator_velocity_refs: np.ndarray
    motor_torques: np.ndarray  # j4..j6 N*m setpoints
    pid_torque: np.ndarray
    gravity_torque: np.ndarray
    friction_torque: np.ndarray  # j1..j6 (j1-j3 always 0 here)
    friction_source: tuple
    a_hat: np.ndarray  # observer estimates j4..j6
    saturated: np.ndarray  # -1/0/+1 per joint
    joint_error: np.ndarray  # q_des - q
    tracking_error: float  # |payload position(q_des) - payload position(q)| m
    contact_wrench: np.ndarray  # environment on payload, about payload_site, base frame
    in_contact: bool
    measured_torque_j13: np.ndarray  # (tau_j1, tau_j2, F_j3) from the load cells


class FrictionCompensator(Protocol):
    """Per-joint friction torque term added to PID + gravity."""

    def torque(self, now, insertion_mode, contact_force, qd, tau_applied, inertia, motor_torques,
               v_ref, tau_other, qd_des=None, learning=True) -> np.ndarray: ...

    @property
    def a_hat(self) -> np.ndarray: ...

    @property
    def sources(self) -> tuple: ...


class NoFriction:
    def torque(self, now, insertion_mode, contact_force, qd, tau_applied, inertia, motor_torques, v_ref, tau_other,
               qd_des=None, learning=True):
        return np.zeros(6)

    @property
    def a_hat(self):
        return np.zeros(3)

    @property
    def sources(self):
        return ("none",) * 3

    in_contact = False


class DirectDriveFriction:
    """J4-J6 through a FrictionScheduler; refits inline when due (a few ms, once
    per refit_period) unless refit_inline is False (then call scheduler.refit)."""

    def __init__(self, config: SchedulerConfig, refit_inline: bool = True):
        if len(config.observer_gains) != 3:
            raise ValueError(f"need observer gains for j4, j5, j6 (3), got {len(config.observer_gains)}")
        self.scheduler = FrictionScheduler(config)
        self.refit_inline = refit_inline

    def torque(self, now, insertion_mode, contact_force, qd, tau_applied, inertia, motor_torques, v_ref, tau_other,
               qd_des=None, learning=True):
        """tau_applied: j4..j6 torque actually applied apart from friction (3);
        qd, inertia, v_ref, tau_other (this command's torque before friction compensation), qd_des: j1..j6;
        learning: False freezes every estimate (see FrictionScheduler.step)."""
        out = np.zeros(6)
        out[END_JOINTS] = self.scheduler.step(
            now, insertion_mode, contact_force, qd[END_JOINTS], tau_applied, inertia[END_JOINTS], motor_torques,
            v_ref[END_JOINTS], tau_other[END_JOINTS], None if qd_des is None else qd_des[END_JOINTS],
            learning=learning,
        )
        if self.refit_inline and self.scheduler.refit_due(now):
            self.scheduler.refit(now)
        return out

    @property
    def a_hat(self):
        return self.scheduler.a_hat

    @property
    def sources(self):
        return tuple(self.scheduler.sources)

    @property
    def in_contact(self):
        return self.scheduler.contact.in_contact


def default_observer_gains() -> tuple[ObserverGains, ...]:
    # mu = 1: constant adaptation rate k (time constant 1/k = 20 ms), no singular power
    # near rest. Cut-off 20 mrad/s, the fit's transient speed: below it the Coulomb part is
    # partly sticking (the friction is whatever holds the joint), and an observer adapting
    # there learns a level too low at every stop. settle_time off (docs/friction.md).
    return tuple(ObserverGains(k=50.0, mu=1.0, v_cutoff=0.02, max_rate=500.0, sign_smoothing=0.002,
                               settle_time=0.0) for _ in range(3))


# The narrow zone of s(v_ref) behind a moving reference (SchedulerConfig.
# moving_reference_smoothing; 2 mrad/s elsewhere), J4-J6: J4 only, the joint whose
# wide-zone dead band w / (Kp/Kd) lags its reference most (docs/friction.md).
MOVING_REFERENCE_SMOOTHING = (0.0005, 0.002, 0.002)  # rad/s
BREAKAWAY_LIMIT = SchedulerConfig.breakaway_limit  # b <= this x the level (SchedulerConfig)


# The admittance's own pole D/M must sit well inside the position loop's bandwidth:
# the F/T-based contact estimate reads the payload's inertial reaction (-m a) as
# contact, and a fast admittance on a slow arm turns that delayed feedback into a
# growing oscillation. At a third of the loop bandwidth the arm follows the admittance
# with little lag and the inertial term only adds mass.
ADMITTANCE_POLE_FRACTION = 0.3
# The rotational virtual masses are this many times the translational pole's (the
# rotational pole 4x slower), same damping: a wall contact at the payload's front end is
# an impulsive moment, and the admittance turns an impulse into a velocity (impulse / M),
# so four times the mass gives a quarter of the rebound; the steady response to a moment
# (T / D) is unchanged. The translations keep the fast pole the operator's alignment and
# push need (docs/friction.md).
ADMITTANCE_ROTATION_MASS_RATIO = 4.0


def default_admittance(payload: Payload) -> AdmittanceParams:
    """Insertion admittance for a payload of the machine description. Its damping sets the
    speed an operator's push gives (v = F / D); the virtual mass puts the pole D/M at a
    fraction of the position loop's bandwidth (ADMITTANCE_POLE_FRACTION), for the rotations
    a quarter of that (ADMITTANCE_ROTATION_MASS_RATIO); the contact estimate's own deadband
    is the payload's."""
    linear, angular = payload.admittance_damping
    pole = ADMITTANCE_POLE_FRACTION * 2.0 * np.pi * payload.bandwidth_hz
    ratio = ADMITTANCE_ROTATION_MASS_RATIO
    return AdmittanceParams(mass=[linear / pole] * 3 + [ratio * angular / pole] * 3,
                            damping=[linear] * 3 + [angular] * 3,
                            contact_force_deadband=payload.contact_deadband[0],
                            contact_torque_deadband=payload.contact_deadband[1])


@dataclass(frozen=True)
class ControllerConfig:
    machine: Machine  # joints, drives, sensors and payloads (heavylift.dbc.machine)
    payload: str  # a payload of the machine: its robot model and its gain schedule
    friction_compensation: str = "compensated"  # or "none"
    model_path: str | None = None  # the robot model (MJCF); None: the payload's
    qd_max: tuple | None = None  # rad/s (m/s for j3), J1..J6; None: the machine's joint speeds
    # the payload's speed and turn rate in Cartesian motion (m/s, rad/s); None: unbounded
    cartesian_speed_max: float | None = None
    cartesian_rate_max: float | None = None
    bandwidth_hz: float | None = None  # joint loops; None: the payload's (a decade below its structural mode)
    damping_ratio: float | None = None  # joint loops; None: the payload's
    accel_cutoff_hz: float = DEFAULT_ACCEL_CUTOFF_HZ
    admittance: AdmittanceParams | None = None  # default: the payload's, see default_admittance
    observer_gains: tuple = field(default_factory=default_observer_gains)
    scheduler: SchedulerConfig | None = None  # overrides observer_gains and friction_prior if given
    # eq. (2) model per end joint from the machine's commissioning (a friction file, see
    # gateway/friction_file.py), or None: the paper's observer from a_hat = 0, learning as it goes
    friction_prior: tuple | None = None
    integral_torque_fraction: float = 0.3  # i_limit as a fraction of each joint's torque limit
    clik_gain: float = 5.0
    force_limits: tuple | None = None  # [la_a, la_b, la_j3] N; default from the MJCF custom numerics
    torque_limits: tuple | None = None  # [j4, j5, j6] N*m; default from the MJCF custom numerics
    # Weight of qd_des in the PID's D term. 0 (pure derivative on measurement) lags a
    # ramp by 2 zeta / wn (0.45 s at 0.5 Hz: 5-8 cm at maneuver speeds); 1 removes
    # that lag without changing the feedback loop the bandwidth was designed for.
    velocity_feedforward: float = 1.0
    inertial_feedforward: bool = True  # M(q) qdd_des from the rigid model (see feedforward.py)
    accel_feedforward_cutoff_hz: float = 4.0
    handle_lever_moment: bool = False  # see Controller._handle_at_payload
    # Contact-estimate tare, learned while maneuvering (free space by definition of
    # position mode) and held in insertion; see Controller.step. 0 disables it.
    contact_tare_cutoff_hz: float = 0.5
    # Subtract the payload's own inertial wrench (m a, I alpha from the rigid model and
    # the filtered derivative of the measured joint rates) from the contact estimate.
    # Without it the F/T sensor reads -m a as contact: the admittance (virtual mass
    # 200 kg) then sees the 1350 kg payload's inertia with the position loop's lag
    # in the feedback path, and in insertion the heavy payload's motion excites itself
    # (Fz ~ 3.5 kN, Ty ~ 10 kN m with no contact at all). 0 disables it.
    payload_accel_cutoff_hz: float = 0.0  # off: see the report (loop goes unstable in insertion on the heavy payload)
    payload_accel_source: str = "measured"  # or "desired" (last cycle's filtered qdd_des)


class Controller:
    def __init__(self, config: ControllerConfig):
        self.config = config
        machine = config.machine
        payload = machine.payload(config.payload)
        self.model = RigidModel(config.model_path or payload.model, machine.model_joints, machine.model.payload_site,
                                machine.model.flex_prefix)
        m = self.model
        custom = m.custom
        linear = machine.drives_of_kind("linear_actuator")
        direct = machine.drives_of_kind("direct_drive")
        self.force_limits = np.array(config.force_limits or [custom[f"{d.model_actuator}_max_force"][0] for d in linear])
        self.torque_limits = np.array(config.torque_limits or [custom[f"{d.model_actuator}_max_torque"][0]
                                                               for d in direct])
        self.payload_mass = float(custom.get("payload_mass", [0.0])[0])
        pair = [d for d in linear if d.model_attachments is not None]
        joints = {j.name: j.model_joint for j in machine.joints}
        self.actuators = BaseActuators(m, [d.model_attachments for d in pair], [joints[j] for j in pair[0].moves])
        # joint-space torque bounds for i_limit: j1/j2 from the actuator moment arms at nominal
        a_nom = np.abs(self.actuators.moment_arms(m.nominal_q))
        joint_limits = np.concatenate([a_nom.T @ self.force_limits[:2], [self.force_limits[2]], self.torque_limits])
        gains, self.design = design_pid(
            m.effective_inertia(m.nominal_q), config.bandwidth_hz or payload.bandwidth_hz,
            config.damping_ratio or payload.damping_ratio, i_limit=config.integral_torque_fraction * joint_limits)
        self.pid = JointPid(dataclasses.replace(gains, velocity_weight=config.velocity_feedforward))
        self.accel = AccelerationEstimate(m.n, config.accel_feedforward_cutoff_hz)
        self.gravity = GravityCompensation(m, config.accel_cutoff_hz,
                                           read_fixed_site_pose(m.path, machine.sensor("IMU").model_site)[1])
        qd_max = config.qd_max if config.qd_max is not None else tuple(j.max_speed for j in machine.joints)
        self.rate = ResolvedRate(
            ResolvedRateParams(m.q_lower, m.q_upper, np.array(qd_max, dtype=float), clik_gain=config.clik_gain,
                               speed_max=config.cartesian_speed_max, rate_max=config.cartesian_rate_max),
            m.payload_kinematics,
        )
        self.admittance = Admittance(config.admittance or default_admittance(payload))
        if config.friction_compensation == "none":
            self.friction: FrictionCompensator = NoFriction()
        elif config.friction_compensation == "compensated":
            # With no level known yet, a stuck joint's breakaway correction may grow to the
            # integrator's own bound: at most what the PID could push with (see _breakaway).
            unknown = config.integral_torque_fraction * self.torque_limits / BREAKAWAY_LIMIT
            self.friction = DirectDriveFriction(config.scheduler or SchedulerConfig(
                tuple(config.observer_gains), prior=config.friction_prior,
                moving_reference_smoothing=MOVING_REFERENCE_SMOOTHING, breakaway_limit=BREAKAWAY_LIMIT,
                unknown_level_scale=tuple(float(x) for x in unknown)))
        else:
            raise ValueError(f"friction_compensation must be 'none' or 'compensated', got {config.friction_compensation!r}")
        self.payload_inertia = _body_diag_inertia(m.path, machine.model.payload_body)
        self.joint_accel = (AccelerationEstimate(m.n, config.payload_accel_cutoff_hz)
                            if config.payload_accel_cutoff_hz > 0 else None)
        self.contact_tare = LowPass(config.contact_tare_cutoff_hz) if config.contact_tare_cutoff_hz > 0 else None
        self.mode = Mode.HOLD
        self._started = False  # a step has run: _last_now is its time
        self._last_now = 0.0
        # the configuration's switches, read every cycle
        self._inertial_feedforward = config.inertial_feedforward
        self._handle_lever_moment = config.handle_lever_moment
        self._desired_accel_source = config.payload_accel_source != "measured"

        # One pass of the rigid model at the measured joints (gravity, mass matrix, the F/T
        # sensor's, the handle's and the payload's frames, the boom sites with their
        # Jacobians for the moment arms), one at the desired joints (the payload: the
        # resolved rate's kinematics and the tracking error; it holds while q_des does).
        ft, handle, tracked = machine.sensor("FTS").model_site, machine.sensor("HANDLE").model_site, m.payload_frame
        booms = self.actuators.boom_frames
        self._at_q = ModelPass(m, (ft, handle, tracked) + booms, booms)
        self._at_q_des = ModelPass(m, (tracked,), (tracked,))
        at_q = self._at_q
        self._ft, self._handle_site, self._payload = 3 * at_q.slot(ft), 3 * at_q.slot(handle), 3 * at_q.slot(tracked)
        self._boom_a, self._boom_b = 3 * at_q.slot(booms[0]), 3 * at_q.slot(booms[1])
        self._jac_a, self._jac_b = at_q.jacobian_at(booms[0]), at_q.jacobian_at(booms[1])

        self._force_limits, self._torque_limits = zeros(3), zeros(3)
        read_vector(self.force_limits, self._force_limits, 3)
        read_vector(self.torque_limits, self._torque_limits, 3)
        # the PID's corner kp / kd, the rate toward the desired position in v_ref
        g = self.pid.gains
        self._ref_gain = zeros(6)
        read_vector(np.divide(g.kp, g.kd, out=np.zeros_like(g.kp), where=g.kd > 0), self._ref_gain, 6)
        # the measurements, and what the cycle computes from them (see step)
        self._q, self._qd, self._motor, self._load_cells = zeros(6), zeros(6), zeros(3), zeros(3)
        self._ft_wrench, self._handle_wrench, self._joystick = zeros(6), zeros(6), zeros(6)
        self._contact, self._handle, self._arms = zeros(6), zeros(6), zeros(4)
        self._tau_pid, self._qdd_des, self._tau_ff, self._v_ref = zeros(6), zeros(6), zeros(6), zeros(6)
        self._tau_other, self._tau_fc, self._tau_request, self._tau = zeros(6), zeros(6), zeros(6), zeros(6)
        self._tau_applied, self._forces, self._strokes, self._measured = zeros(3), zeros(3), zeros(3), zeros(3)
        self._inertia, self._joint_error, self._tracking = zeros(6), zeros(6), zeros(3)
        self._saturated = zeros(6)  # the last command's saturation signs (the PID's anti-windup)
        # j4..j6 torque the last command spent on gravity and inertial coupling (see step)
        self._non_friction, self._non_friction_prev = zeros(3), zeros(3)
        self._have_non_friction_prev = False

    def restart(self, q) -> None:
        """Hold where the arm is, with nothing wound up: for every cycle the drives are
        braked or being re-enabled. The PID integrators would otherwise integrate the
        error between a frozen desired pose and the braked arm, and release it as a jerk
        when the brakes open. Learned friction is kept: it is still the machine's."""
        self.rate.seed(q)
        self.pid.reset()
        self.accel.reset()
        self.admittance.reset()

    def set_friction_compensator(self, compensator: FrictionCompensator) -> None:
        self.friction = compensator

    def _read(self, value, buf, n: int, name: str) -> None:
        if not read_vector(value, buf, n):
            raise ValueError(f"measurements {name} must have shape ({n},), got {np.shape(value)}")

    def _contact_at_payload(self, g_base) -> None:
        """Environment wrench on the payload about payload_site, base frame, into self._contact."""
        at_q, c = self._at_q, self._contact
        rotate_wrench_into(at_q.rotations, 3 * self._ft, self._ft_wrench, c)
        contact_wrench_into(c, self.payload_mass, at_q.positions, self._payload, at_q.positions, self._ft, g_base, c)
        shift_wrench_into(c, at_q.positions, self._ft, at_q.positions, self._payload, c)

    def _payload_inertial_wrench(self, q, qdd, rotation):
        """(m a, I alpha) of the payload about its centre (payload_site), base frame,
        from J(q) qdd (the J-dot qd term is negligible at maneuver speeds)."""
        acc = self.model.frame_jacobian(q) @ qdd
        inertia_world = (rotation * self.payload_inertia) @ rotation.T
        return np.concatenate([self.payload_mass * acc[:3], inertia_world @ acc[3:]])

    def _handle_at_payload(self, handle_wrench) -> None:
        """The operator's handle wrench as a payload command, base frame, into self._handle.

        The handle is an input device: its force means "translate this way", its
        torque "turn this way". Moving the force's moment to the payload centre
        (handle_lever_moment) turns every push into a rotation too, because the
        handle sits off the payload's axis (0.4 m aside, 0.35 m up, 0.7 m behind
        on the heavy fork): 120 N of push then yaws/pitches the payload by ~0.3
        rad over an insertion and it jams at the slot mouth."""
        at_q, h = self._at_q, self._handle
        self._read(handle_wrench, self._handle_wrench, 6, "handle_wrench")
        rotate_wrench_into(at_q.rotations, 3 * self._handle_site, self._handle_wrench, h)
        if self._handle_lever_moment:
            shift_wrench_into(h, at_q.positions, self._handle_site, at_q.positions, self._payload, h)

    def step(self, now: float, meas: Measurements) -> Commands:
        q, qd = self._q, self._qd
        if not (read_vector(meas.q, q, 6) and read_vector(meas.qd, qd, 6)):
            raise ValueError(f"measurements q, qd must have shape (6,), got {np.shape(meas.q)}, {np.shape(meas.qd)}")
        first = not self._started
        if first:
            dt = 1e-3  # only used to seed filters; nothing integrates on the first cycle
            self.rate.update_seed(q)
        else:
            dt = now - self._last_now
            if not dt > 0:
                raise ValueError(f"controller time must increase: now={now}, previous={self._last_now}")
        self._started, self._last_now = True, now

        # the rigid model at q under the measured effective gravity: tau_g, M, the frames
        self.gravity.update(dt, meas.accel)
        g_base = self.gravity.gravity.g
        at_q = self._at_q
        at_q.update(q, g_base)
        tau_g, mass = at_q.gravity_torque, at_q.mass
        self._read(meas.ft_wrench, self._ft_wrench, 6, "ft_wrench")
        self._contact_at_payload(g_base)
        contact = self._contact
        self.actuators.moment_arms_into(at_q.positions, self._boom_a, self._boom_b, at_q.jacobians, self._jac_a,
                                        self._jac_b, 6, self._arms)
        if self.joint_accel is not None:
            qdd = self.accel.qdd if self._desired_accel_source else self.joint_accel.step(dt, to_numpy(qd, 0, 6))
            if not first:
                rotation = to_numpy(at_q.rotations, 3 * self._payload, 9).reshape(3, 3)
                inertial = self._payload_inertial_wrench(to_numpy(q, 0, 6), qdd, rotation)
                for i in range(6):
                    contact[i] = contact[i] + inertial[i]
        # The quasi-static contact estimate is off by the payload's weight times the
        # model's orientation error at the F/T sensor (boom flex, deck tilt filter):
        # 3 mrad on the heavy payload is ~40 N and ~25 N m, far above the admittance
        # deadbands, and in insertion mode it steers the payload (0.1 rad of tilt
        # over an insertion, jammed at the mouth). What the estimate reads in free
        # space is that error: learn it while maneuvering, subtract it in insertion.
        tare = self.contact_tare
        if tare is not None:
            if meas.mode is Mode.INSERTION:
                if tare.primed:
                    for i in range(6):
                        contact[i] = contact[i] - tare.y[i]
            elif not first:
                tare.update(dt, contact)

        if meas.mode is not self.mode:  # bumpless: restart integration from the current desired
            self.rate.update_seed(self.rate.q_des_buffer)
            self.admittance.reset()
            self.accel.reset()
            self.mode = meas.mode

        rate, mode = self.rate, self.mode
        if first or mode is Mode.HOLD or (mode is Mode.POSITION and not meas.deadman):
            rate.update_hold()
        elif mode is Mode.POSITION and meas.joystick_mode is JoystickMode.JOINT:
            self._read(meas.joystick, self._joystick, 6, "joystick")
            rate.update_joint(dt, self._joystick)
        else:  # a payload twist: the joystick's, or in INSERTION the admittance's
            if mode is Mode.POSITION:
                self._read(meas.joystick, self._joystick, 6, "joystick")
                twist = self._joystick
            else:
                self._handle_at_payload(meas.handle_wrench)
                self.admittance.update(dt, self._handle, contact)
                twist = self.admittance.twist_buffer
            at_q_des = self._at_q_des
            at_q_des.update_kinematics(rate.q_des_buffer)
            rate.update_twist(dt, twist, at_q_des.positions, at_q_des.rotations, at_q_des.jacobians)
        q_des, qd_des = rate.q_des_buffer, rate.qd_des_buffer

        tau_pid, tau_ff, qdd_des = self._tau_pid, self._tau_ff, self._qdd_des
        self.pid.update(dt, q_des, q, qd, qd_des, self._saturated, tau_pid)
        if self._inertial_feedforward and not first:
            self.accel.update(dt, qd_des)
            for i in range(6):
                qdd_des[i] = self.accel.qdd_buffer[i]
            matvec(mass, qdd_des, tau_ff, 6, 6)
        else:
            for i in range(6):
                qdd_des[i], tau_ff[i] = 0.0, 0.0
        # Observer input: the torque the motors actually applied (measured, i.e. after
        # the current-loop lag and any clipping) minus what the previous command
        # spent on gravity and on cancelling the other joints' inertial coupling
        # (the off-diagonal M_ij qdd_j); what remains drives J_ii qdd against
        # friction. The command itself is not what was applied (1-2 ms lag, and
        # in saturation an observer fed the command reads the clipped torque as
        # friction and runs away).
        self._read(meas.motor_torques, self._motor, 3, "motor_torques")
        inertia = self._inertia
        for i in range(6):
            inertia[i] = mass[7 * i]  # M_ii: the diagonal of the 6 x 6, at 7 i
        nf, prev = self._non_friction, self._non_friction_prev
        for i in range(3):
            j = 3 + i
            nf[i] = tau_g[j] + tau_ff[j] - inertia[j] * qdd_des[j]
        if not self._have_non_friction_prev:
            for i in range(3):
                prev[i] = nf[i]
        for i in range(3):
            self._tau_applied[i] = self._motor[i] - prev[i]
            prev[i] = nf[i]
        self._have_non_friction_prev = True
        # direction the joint is meant to move: the compensation breaks it away
        # from rest (sgn(qd) = 0 there) toward where the PID wants it
        v_ref, tau_other = self._v_ref, self._tau_other
        for i in range(6):
            v_ref[i] = qd_des[i] + self._ref_gain[i] * (q_des[i] - q[i])
            tau_other[i] = tau_pid[i] + tau_ff[i] + tau_g[i]  # the command before friction compensation
        # Learning in position mode only (the paper records and adapts there): HOLD is also
        # every cycle the gateway is not running, when the drives brake or re-enable and
        # the torque they report is not what moved the joint.
        qd_des_array = to_numpy(qd_des, 0, 6)
        # Contact in position mode (it freezes the learning) is what the estimate reads beyond its
        # tare, what free space reads (as insertion measures it): else a heavy payload 3 % heavier
        # than its model reads its extra 360 N of weight as contact (200 N) and never learns.
        contact_force = 0.0
        beyond_tare = tare is not None and tare.primed and mode is not Mode.INSERTION
        for i in range(3):
            c = contact[i] - tare.y[i] if beyond_tare else contact[i]
            contact_force += c * c
        tau_fc = self.friction.torque(
            now, mode is Mode.INSERTION, math.sqrt(contact_force), np.asarray(meas.qd, dtype=float),
            to_numpy(self._tau_applied, 0, 3), to_numpy(inertia, 0, 6),
            np.asarray(meas.motor_torques, dtype=float), to_numpy(v_ref, 0, 6), to_numpy(tau_other, 0, 6),
            qd_des_array, learning=mode is Mode.POSITION,
        )
        if not read_vector(tau_fc, self._tau_fc, 6):
            raise ValueError(f"friction compensation must give 6 torques, got shape {np.shape(tau_fc)}")
        for i in range(6):
            self._tau_request[i] = tau_other[i] + self._tau_fc[i]  # = tau_pid + tau_ff + tau_g + tau_fc, in that order
        self._limit()

        at_q_des = self._at_q_des
        at_q_des.update_kinematics(q_des)
        x_des, x, e = at_q_des.positions, at_q.positions, self._tracking
        for i in range(3):
            e[i] = x_des[i] - x[self._payload + i]
        for i in range(6):
            self._joint_error[i] = q_des[i] - q[i]
        self._read(meas.load_cells, self._load_cells, 3, "load_cells")
        self.actuators.joint_torques_into(self._load_cells, self._arms, self._measured)
        self.actuators.stroke_rates_into(v_ref, self._arms, self._strokes)
        return Commands(
            mode=mode,
            q_des=to_numpy(q_des, 0, 6),
            qd_des=qd_des_array,
            joint_torque=to_numpy(self._tau, 0, 6),
            actuator_forces=to_numpy(self._forces, 0, 3),
            actuator_velocity_refs=to_numpy(self._strokes, 0, 3),
            motor_torques=to_numpy(self._tau, 3, 3),
            pid_torque=to_numpy(tau_pid, 0, 6),
            gravity_torque=to_numpy(tau_g, 0, 6),
            friction_torque=tau_fc,
            friction_source=self.friction.sources,
            a_hat=self.friction.a_hat,
            saturated=to_numpy(self._saturated, 0, 6),
            joint_error=to_numpy(self._joint_error, 0, 6),
            tracking_error=math.sqrt(dot(e, 0, e, 0, 3)),
            contact_wrench=to_numpy(contact, 0, 6),
            in_contact=bool(getattr(self.friction, "in_contact", False)),
            measured_torque_j13=to_numpy(self._measured, 0, 3),
        )

    def _limit(self) -> None:
        """Clip actuator forces / motor torques of self._tau_request: the forces into self._forces,
        the achieved joint torques into self._tau, the saturation signs into self._saturated."""
        request, forces, tau = self._tau_request, self._forces, self._tau
        self.actuators.setpoints_into(request, self._arms, forces)
        for i in range(3):
            forces[i] = clip(forces[i], -self._force_limits[i], self._force_limits[i])
        self.actuators.joint_torques_into(forces, self._arms, tau)  # tau[0:3]
        for i in range(3):
            tau[3 + i] = clip(request[3 + i], -self._torque_limits[i], self._torque_limits[i])
        for i in range(6):
            d, r = request[i] - tau[i], request[i]
            self._saturated[i] = (1.0 if d > 0.0 else -1.0) if abs(d) > 1e-9 * (1.0 + abs(r)) else 0.0

    @property
    def gains(self):
        return self.pid.gains

    @property
    def loop_design(self) -> LoopDesign:
        return self.design
