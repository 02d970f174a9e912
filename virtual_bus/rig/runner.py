"""`heavylift sim`: the plant host and the gateway daemon in lockstep over the timed virtual bus.

Both sides talk only through python-can buses of the in-process `Network`, exactly
the frames, IDs and timing they would exchange on the ship; the simulation only
decides when time moves. Per control cycle:

    t_k: the plant emits SYNC and every node's answer; the physics steps to t_k+1
    the network carries frames in time order; after each delivery every node polls
    its buses and reacts (the gateway's reaction delay models its compute time)

The run is a pure function of its arguments and seed: the same seed gives the
same frames, bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import can
import numpy as np

from heavylift.dbc import Protocol, load_protocol
from heavylift.dbc.machine import Machine, load_machine
from heavylift.gateway.config import Controller as ControllerSection
from heavylift.gateway.config import GatewayConfig
from heavylift.gateway.controller_setup import build_controller
from heavylift.gateway.cycle import CycleResult, GatewayCycle
from heavylift.gateway.daemon import GatewayDaemon
from heavylift.gateway.frames import make_message
from heavylift.gateway.supervision import ControlMode
from heavylift.virtual_bus.network import Network
from heavylift.virtual_bus.plant.host import PlantHost
from heavylift.virtual_bus.plant.physics import Plant
from heavylift.virtual_bus.plant.seams import TransmitFilter
from heavylift.virtual_bus.rig.cases import FRICTION_CASES

BUSES = ("base", "end", "tool")
PLANT_REACTION_S = 20e-6  # drive and sensor firmware answer SYNC within 20 us
GATEWAY_COMPUTE_S = 150e-6  # the gateway's per-cycle compute budget, modelled as its reaction delay


@dataclass
class Trace:
    """Per-cycle record of the run, for the summary, the plot and the experiments."""

    t: list[float] = field(default_factory=list)
    mode: list[str] = field(default_factory=list)
    tracking_error: list[float] = field(default_factory=list)  # true payload vs desired, m
    payload: list[np.ndarray] = field(default_factory=list)
    q: list[np.ndarray] = field(default_factory=list)
    q_des: list[np.ndarray] = field(default_factory=list)
    a_hat: list[np.ndarray] = field(default_factory=list)
    friction_true: list[np.ndarray] = field(default_factory=list)
    qd: list[np.ndarray] = field(default_factory=list)
    motor_torque: list[np.ndarray] = field(default_factory=list)

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class SimSetup:
    payload: str = "heavy"
    friction: str = "compensated"
    seed: int = 0
    noise: bool = True
    rate_hz: float = 1000.0
    plant_friction: str | None = None  # override the plant's friction form (e.g. 'lugre')


class Simulation:
    """One closed-loop run: a plant host and a gateway on a three-bus network."""

    def __init__(self, setup: SimSetup, operator, *, protocol: Protocol | None = None,
                 machine: Machine | None = None,
                 frame_sink: Callable[[str, can.Message], None] | None = None, base_motion=None,
                 on_cycle: Callable[[CycleResult], None] | None = None,
                 controller_overrides: dict | None = None):
        """controller_overrides: ControllerConfig fields set beyond what the gateway's
        configuration gives (experiments that vary the control law)."""
        if setup.friction not in FRICTION_CASES:
            raise ValueError(f"friction must be one of {list(FRICTION_CASES)}, got {setup.friction!r}")
        self.setup = setup
        self.protocol = protocol or load_protocol()
        self.machine = machine or load_machine()
        plant_friction, compensation = FRICTION_CASES[setup.friction]
        self.plant = Plant(setup.payload, friction=setup.plant_friction or plant_friction,
                           base_motion=base_motion, seed=setup.seed, noise=setup.noise, machine=self.machine)
        # the actuator drives' friction feed-forward belongs to the compensation: off in the
        # uncompensated case, as the controller's J4-J6 compensation is
        self.host = PlantHost(self.protocol, self.plant, operator, rate_hz=setup.rate_hz,
                              screw_friction=compensation == "compensated")
        self.network = Network(BUSES)
        self.plant_buses = {b: self.network.bus(b, node="plant", reaction_delay=PLANT_REACTION_S) for b in BUSES}
        gateway_buses = {b: self.network.bus(b, node="gateway", reaction_delay=GATEWAY_COMPUTE_S) for b in BUSES}
        self.config = GatewayConfig(controller=ControllerSection(payload=setup.payload, rate_hz=setup.rate_hz,
                                                                 friction=compensation))
        self.controller = build_controller(self.config, self.machine, **(controller_overrides or {}))
        self.cycle = GatewayCycle(self.protocol, self.machine, self.config, self.controller)
        # a listen-only node per bus, like candump on the ship: it sees every frame on the wire
        self.frame_sink = frame_sink
        self.tap_buses = ({b: self.network.bus(b, node="tap") for b in BUSES} if frame_sink is not None else {})
        self.trace = Trace()
        self._on_cycle = on_cycle
        self._last_result: CycleResult | None = None
        self.gateway = GatewayDaemon(self.cycle, gateway_buses, on_cycle=self.record_result)
        self.period = 1.0 / setup.rate_hz
        self.load_peak = {b: 0.0 for b in BUSES}
        self.plant_send_errors = 0
        self.transmit_filters: list[TransmitFilter] = []  # the plant side's frames out (seams.py)
        self.k = 0

    def attach_operator(self, operator) -> None:
        """Set the operator after construction (a task needs the plant to place it)."""
        self.host.operator = operator
        self.host.sample = self.host.read_sensors(self.plant.time)

    def close(self) -> None:
        for bus in (*self.plant_buses.values(), *self.gateway.buses.values(), *self.tap_buses.values()):
            bus.shutdown()

    def record_result(self, result: CycleResult) -> None:
        """The gateway daemon's per-cycle callback (a restarted gateway gets it too)."""
        self._last_result = result
        if self._on_cycle is not None:
            self._on_cycle(result)

    def start(self) -> None:
        """Power-up at t = 0: the plant side's first frames (boot-up, heartbeats)."""
        self._send(self.host.start(0.0))

    def _send(self, frames) -> None:
        if self.transmit_filters:
            now = self.network.now
            for transmit_filter in self.transmit_filters:
                frames = transmit_filter(now, frames)
        buses = self.plant_buses
        for bus, frame in frames:
            try:
                # = frame.to_message(): a standard-ID CAN FD frame with BRS, built slot by slot
                buses[bus].send(make_message(frame.frame_id, frame.data, False, True, True))
            except can.CanError:  # bus-off or a full queue: the frame is lost, as on the wire
                self.plant_send_errors += 1

    def _poll(self) -> None:
        now = self.network.now
        for bus_name, bus in self.tap_buses.items():
            while (msg := bus.recv(0)) is not None:
                self.frame_sink(bus_name, msg)
        for bus_name, bus in self.plant_buses.items():
            while (msg := bus.recv(0)) is not None:
                if msg.is_error_frame:
                    continue
                self._send(self.host.on_frame(now, bus_name, msg.arbitration_id, bytes(msg.data), msg.is_fd))
        self.gateway.poll()

    def run(self, duration_s: float) -> Trace:
        n = int(round(duration_s / self.period))
        if self.k == 0:
            self.start()
        for _ in range(n):
            self.step_cycle()
        return self.trace

    def step_cycle(self) -> None:
        t = self.k * self.period
        t_end = t + self.period
        self.network.run_until(t)
        self._poll()
        self._send(self.host.begin_cycle(t))
        self.host.physics_step(t)
        while (te := self.network.next_event_time()) is not None and te < t_end - 1e-12:
            self.network.run_until(te)
            self._poll()
        self.k += 1
        self._record(t)
        if self.k % 100 == 0:
            for b in BUSES:
                self.load_peak[b] = max(self.load_peak[b], self.network.medium(b).load(window=0.1))

    def _record(self, t: float) -> None:
        result, self._last_result = self._last_result, None
        if result is None or result.commands is None:
            return
        tr = self.trace
        truth_pos = self.plant.payload_pose()[0]
        c = result.commands
        x_des = self.controller.model.frame_position(c.q_des)
        tr.t.append(t)
        tr.mode.append(result.supervisor.mode.value if result.supervisor.phase.value == "running"
                       else result.supervisor.phase.value)
        tr.tracking_error.append(float(np.linalg.norm(x_des - truth_pos)))
        tr.payload.append(truth_pos.copy())
        tr.q.append(result.measurements.q.copy())
        tr.q_des.append(np.asarray(c.q_des).copy())
        tr.qd.append(result.measurements.qd.copy())
        tr.a_hat.append(np.asarray(c.a_hat).copy())
        tr.motor_torque.append(result.measurements.motor_torques.copy())
        tr.friction_true.append(self.plant.friction.coulomb[3:].copy() if hasattr(self.plant.friction, "coulomb")
                                else np.zeros(3))


def maneuver_errors(trace: Trace) -> tuple[float, float]:
    """Max and RMS payload tracking error while maneuvering (position mode)."""
    err = np.array([e for e, m in zip(trace.tracking_error, trace.mode) if m == ControlMode.POSITION.value])
    if not len(err):
        return math.nan, math.nan
    return float(err.max()), float(np.sqrt(np.mean(err ** 2)))
