"""Representative tasks, as an operator performs them: maneuver, then insert.

A task is the operator side of a run. It places the machine at its start pose,
then drives the joystick through Cartesian segments (the payload twist whose
integral carries the payload from pose to pose, with a minimum-jerk speed
profile), settles, switches to insertion mode and pushes the payload into the
slot through the force-sensing handle the way a person would: watching the
payload and steering it toward the slot axis (a PD at human bandwidth), pushing
along the insertion direction.

The slot's geometry is read from the model (`slot_left/right/floor/ceiling/back`
geoms), so a task cannot disagree with the fixture it inserts into.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from heavylift.dbc.enums import ModeRequest
from heavylift.virtual_bus.plant.host import OperatorInput
from heavylift.virtual_bus.plant.operator import HumanOperator, HumanParams
from heavylift.virtual_bus.plant.physics import Plant



@dataclass(frozen=True)
class Segment:
    """Move the payload to `position` (base frame, m) and rotation vector `rotation` (rad) in `duration` s."""

    position: tuple[float, float, float]
    rotation: tuple[float, float, float]
    duration: float


@dataclass(frozen=True)
class TaskSpec:
    name: str
    start_q: tuple[float, ...]
    segments: tuple[Segment, ...]
    start_delay_s: float = 0.5
    settle_s: float = 1.0
    insertion_depth_m: float = 0.45  # how far the payload's front face enters the slot
    insertion_s: float = 12.0
    push_force_n: float = 120.0
    human: HumanParams = field(default_factory=lambda: HumanParams(stiffness=6000.0, damping=3000.0, max_force=250.0))

    @property
    def maneuver_end_s(self) -> float:
        return self.start_delay_s + sum(s.duration for s in self.segments)

    @property
    def insertion_start_s(self) -> float:
        return self.maneuver_end_s + self.settle_s

    @property
    def duration_s(self) -> float:
        return self.insertion_start_s + self.insertion_s


@dataclass(frozen=True)
class Slot:
    """The slot fixture: its axis (insertion along +x), mouth and back wall, clearance."""

    center_y: float
    center_z: float
    mouth_x: float
    back_x: float
    clearance: float


def slot_of(plant: Plant) -> Slot:
    m = plant.model

    def box(name):
        g = m.geom(name)
        return np.array(g.pos), np.array(g.size)

    (lp, ls), (rp, rs) = box("slot_left"), box("slot_right")
    (fp, fs), (cp, cs) = box("slot_floor"), box("slot_ceiling")
    bp, bs = box("slot_back")
    return Slot(center_y=(lp[1] + rp[1]) / 2, center_z=((fp[2] + fs[2]) + (cp[2] - cs[2])) / 2,
                mouth_x=lp[0] - ls[0], back_x=bp[0] - bs[0], clearance=float(m.numeric("slot_clearance").data[0]))


def _min_jerk_rate(s: float) -> float:
    """d/ds of the minimum-jerk profile 10s^3 - 15s^4 + 6s^5 (integrates to 1 over [0, 1])."""
    return 30 * s * s - 60 * s ** 3 + 30 * s ** 4


def _rotation_vector(r: np.ndarray) -> np.ndarray:
    angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
    if angle < 1e-12:
        return np.zeros(3)
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (2 * math.sin(angle))
    return axis * angle


def _rotation_matrix(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return np.eye(3)
    k = v / angle
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


class RepresentativeTask:
    """The operator of one task run: `task(now, plant) -> OperatorInput`."""

    def __init__(self, spec: TaskSpec, plant: Plant, rng: np.random.Generator | None = None):
        self.spec = spec
        self.slot = slot_of(plant)
        plant.set_state(np.array(spec.start_q))
        position, rotation = plant.payload_pose()
        p, r = position.copy(), rotation.copy()
        self._legs = []  # (t0, t1, linear displacement, rotation vector in base frame)
        t = spec.start_delay_s
        for seg in spec.segments:
            target_p, target_r = np.array(seg.position), _rotation_matrix(seg.rotation)
            self._legs.append((t, t + seg.duration, target_p - p, _rotation_vector(target_r @ r.T)))
            p, r, t = target_p, target_r, t + seg.duration
        self.final_pose = (p, r)
        payload_half_length = self._payload_half_length(plant)
        self.target = np.array([self.slot.mouth_x + spec.insertion_depth_m - payload_half_length,
                                self.slot.center_y, self.slot.center_z])
        self.human = HumanOperator(self.target, plant.timestep, spec.human, rng)

    @staticmethod
    def _payload_half_length(plant: Plant) -> float:
        return float(plant.model.geom("payload_box").size[0])

    def phase(self, now: float) -> str:
        s = self.spec
        if now < s.start_delay_s:
            return "startup"
        if now < s.maneuver_end_s:
            return "maneuver"
        if now < s.insertion_start_s:
            return "settle"
        return "insertion"

    def twist(self, now: float) -> np.ndarray:
        for t0, t1, dp, dr in self._legs:
            if t0 <= now < t1:
                rate = _min_jerk_rate((now - t0) / (t1 - t0)) / (t1 - t0)
                return np.concatenate([dp * rate, dr * rate])
        return np.zeros(6)

    def __call__(self, now: float, plant: Plant) -> OperatorInput:
        phase = self.phase(now)
        if phase == "startup":
            return OperatorInput(axes=np.zeros(6), mode_request=ModeRequest.HOLD)
        if phase in ("maneuver", "settle"):
            return OperatorInput(axes=self.twist(now), mode_request=ModeRequest.POSITION, deadman=True)
        position, _ = plant.payload_pose()
        velocity = plant.data.qvel  # the operator watches the payload: finite-difference it instead
        del velocity
        force = self.human.handle_force(now, position, self._payload_velocity(plant, now, position))
        wrench = force.copy()
        wrench[0] = min(max(wrench[0], 0.0), self.spec.push_force_n)  # push in, never pull out
        return OperatorInput(axes=np.zeros(6), mode_request=ModeRequest.INSERTION, deadman=True, handle_wrench=wrench)

    def _payload_velocity(self, plant: Plant, now: float, position: np.ndarray) -> np.ndarray:
        previous = getattr(self, "_last", None)
        self._last = (now, position.copy())
        if previous is None or now <= previous[0]:
            return np.zeros(3)
        return (position - previous[1]) / (now - previous[0])

    def insertion_error(self, plant: Plant) -> dict:
        """Where the payload ended relative to the slot: lateral offset and depth reached."""
        position, rotation = plant.payload_pose()
        half = self._payload_half_length(plant)
        depth = position[0] + half - self.slot.mouth_x
        lateral = math.hypot(position[1] - self.slot.center_y, position[2] - self.slot.center_z)
        return {"lateral_m": lateral, "depth_m": float(depth), "target_depth_m": self.spec.insertion_depth_m,
                "inserted": bool(depth >= 0.9 * self.spec.insertion_depth_m), "clearance_m": self.slot.clearance,
                "tilt_rad": float(np.linalg.norm(_rotation_vector(rotation)))}


class Patrol:
    """The operator of an endless run (`heavylift plant --task patrol`): a task's waypoints there and back, for ever.

    No representative task lasts long (heavy 41.5 s, light 33.5 s; both end with
    the payload in the slot, after which the arm stands still), and restarting one
    would teleport the plant to its start pose. The patrol goes from the task's
    start pose through its waypoints and back again (start -> 1 -> 2 -> 3 -> 2 ->
    1 -> start, each leg with the task's duration and minimum-jerk profile, a
    short pause at each waypoint), in position mode with the deadman held, for as
    long as the plant runs. Insertion is left out: the operator only ever pushes
    into the slot, never pulls the payload out again. Each leg starts from where
    the payload really is (the operator watches it), so one leg's tracking error
    is corrected by the next instead of accumulating over the laps.
    """

    def __init__(self, spec: TaskSpec, plant: Plant, *, start_delay_s: float = 2.0, pause_s: float = 0.5):
        self.spec = spec
        plant.set_state(np.array(spec.start_q))
        p0, r0 = plant.payload_pose()
        self.poses = [(p0.copy(), r0.copy())] + [(np.array(s.position), _rotation_matrix(s.rotation))
                                                 for s in spec.segments]
        n = len(spec.segments)
        durations = [s.duration for s in spec.segments]
        self.tour = [(i + 1, durations[i]) for i in range(n)] + [(i, durations[i]) for i in reversed(range(n))]
        self.start_delay_s = start_delay_s
        self.pause_s = pause_s
        self.legs = 0  # legs begun
        self._t0 = self._t1 = start_delay_s - pause_s
        self._dp = self._dr = np.zeros(3)

    @property
    def laps(self) -> float:
        return self.legs / len(self.tour)

    def _next_leg(self, now: float, plant: Plant) -> None:
        target, duration = self.tour[self.legs % len(self.tour)]
        p_goal, r_goal = self.poses[target]
        p, r = plant.payload_pose()
        self._dp, self._dr = p_goal - p, _rotation_vector(r_goal @ r.T)
        self._t0, self._t1 = now, now + duration
        self.legs += 1

    def __call__(self, now: float, plant: Plant) -> OperatorInput:
        if now < self.start_delay_s:
            return OperatorInput(axes=np.zeros(6), mode_request=ModeRequest.HOLD)
        if now >= self._t1 + self.pause_s:
            self._next_leg(now, plant)
        if now < self._t1:
            rate = _min_jerk_rate((now - self._t0) / (self._t1 - self._t0)) / (self._t1 - self._t0)
            axes = np.concatenate([self._dp * rate, self._dr * rate])
        else:
            axes = np.zeros(6)
        return OperatorInput(axes=axes, mode_request=ModeRequest.POSITION, deadman=True)


# Speeds: a minimum-jerk segment of length d and duration T peaks at 1.875 d / T.
# A heavy-lift deck manipulator moves a 1350 kg payload at 0.05-0.15 m/s (screw
# actuators, people nearby, a moving deck); the heavy segments peak at 0.14-0.15
# m/s. The light payload moves faster (peaks 0.20-0.23 m/s) with more rotation.
# Every waypoint keeps the payload's front face clear of the slot fixture, and
# the maneuver ends 5 cm before the slot mouth, on its axis: the insertion
# starts from where an operator would stop to change mode.


def heavy_task() -> TaskSpec:
    """The paper's heavy representative task: swing the 1350 kg payload across the workspace, then insert.

    Slot (heavy model): mouth at x = 5.65 m, 0.8 m deep, 10 mm clearance; payload 1.2 m long."""
    return TaskSpec(
        name="heavy",
        start_q=(0.30, 0.25, 0.10, -0.25, -0.30, 0.10),
        segments=(
            Segment((4.70, 0.60, 2.10), (0.0, 0.10, 0.15), 8.0),
            Segment((4.80, -0.40, 1.80), (0.05, -0.05, -0.15), 13.0),
            Segment((5.00, 0.0, 1.50), (0.0, 0.0, 0.0), 7.0),
        ),
        push_force_n=200.0,  # v = (200 - 5) N / 4000 N s/m ~ 5 cm/s: 0.5 m in ~11 s
    )


def light_task() -> TaskSpec:
    """The light representative task: faster, with more reorientation, into the 2 mm slot.

    Slot (light model): mouth at x = 4.95 m, only 0.4 m deep (so the insertion depth
    is 0.30 m, not the heavy slot's 0.45), 2 mm clearance; payload 0.5 m long."""
    return TaskSpec(
        name="light",
        start_q=(-0.30, 0.30, 0.20, -0.40, 0.40, -0.20),
        segments=(
            Segment((4.35, -0.50, 2.20), (0.10, 0.20, -0.25), 6.0),
            Segment((4.45, 0.45, 1.70), (-0.10, -0.15, 0.25), 9.0),
            Segment((4.65, 0.0, 1.50), (0.0, 0.0, 0.0), 5.0),
        ),
        insertion_depth_m=0.30,
        push_force_n=60.0,
        human=HumanParams(stiffness=3000.0, damping=1500.0, max_force=120.0),
    )


TASKS = {"heavy": heavy_task, "light": light_task}
