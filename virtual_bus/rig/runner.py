"""`heavylift sim`: the plant host and the gateway daemon in lockstep over the timed virtual bus.

Both sides talk only through the in-process `Network`, exactly the frames, IDs and
timing they would exchange on the ship; the simulation only decides when time
moves. The gateway daemon sees python-can buses; the plant side and the taps read
and write their ports' raw frames (lockstep.py). Per control cycle:

    t_k: the plant emits SYNC and every node's answer; the physics steps to t_k+1
    the network carries frames in time order; after each delivery every node
    handles what it received (the gateway's reaction delay models its compute time)

The run is a pure function of its arguments and seed: the same seed gives the
same frames, bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import can
import numpy as np

from heavylift.dbc import Protocol, load_protocol
from heavylift.dbc.machine import Machine, load_machine
from heavylift.gateway.config import Controller as ControllerSection
from heavylift.gateway.config import Friction as FrictionSection
from heavylift.gateway.config import GatewayConfig
from heavylift.gateway.controller_setup import build_controller
from heavylift.gateway.cycle import CycleResult, GatewayCycle
from heavylift.gateway.daemon import GatewayDaemon
from heavylift.gateway.supervision import ControlMode
from heavylift.virtual_bus.network import Network
from heavylift.virtual_bus.plant.host import PlantHost
from heavylift.virtual_bus.plant.plant_friction import build_plant
from heavylift.virtual_bus.plant.seams import TransmitFilter
from heavylift.virtual_bus.rig.cases import FRICTION_CASES
from heavylift.virtual_bus.rig.lockstep import Lockstep, RawSink

BUSES = ("base", "end", "tool")
PLANT_REACTION_S = 20e-6  # drive and sensor firmware answer SYNC within 20 us
GATEWAY_COMPUTE_S = 150e-6  # the gateway's per-cycle compute budget, modelled as its reaction delay


class _Rows:
    """A Trace field: its rows written so far (a view of the field's array)."""

    def __set_name__(self, owner, name: str) -> None:
        self.array = "_" + name

    def __get__(self, trace, owner=None):
        if trace is None:
            return self
        return getattr(trace, self.array)[: trace.rows]


class Trace:
    """Per-cycle record of the run (each cycle that computed commands), for the summary, the
    plot and the experiments.

    Each field is an array sized for the run's cycles (`reserve`, or doubled when a run
    steps past it), written by index; it reads as the rows so far.
    """

    VECTORS = ("payload", "q", "q_des", "a_hat", "friction_true", "qd", "motor_torque")
    FIELDS = ("t", "mode", "tracking_error", *VECTORS)

    t = _Rows()
    mode = _Rows()  # the mode while running, else the phase (str)
    tracking_error = _Rows()  # true payload position against the commanded one, m
    payload = _Rows()
    q = _Rows()
    q_des = _Rows()
    a_hat = _Rows()
    friction_true = _Rows()
    qd = _Rows()
    motor_torque = _Rows()

    def __init__(self, capacity: int = 0):
        self.rows = 0
        self._capacity = capacity
        self._t = np.empty(capacity)
        self._mode = np.empty(capacity, dtype=object)
        self._tracking_error = np.empty(capacity)
        for name in self.VECTORS:  # widths set by the first row
            setattr(self, "_" + name, np.empty((capacity, 0)))

    def __len__(self) -> int:
        return self.rows

    def reserve(self, rows: int) -> None:
        """Room for `rows` more rows."""
        if self.rows + rows > self._capacity:
            self._resize(self.rows + rows)

    def append(self, t: float, mode: str, tracking_error: float, **vectors) -> None:
        """One row; `vectors` by the names in VECTORS (copied in)."""
        i = self.rows
        if i == self._capacity:
            self._resize(max(64, 2 * self._capacity))
        if i == 0:
            for name in self.VECTORS:
                setattr(self, "_" + name, np.empty((self._capacity, len(vectors[name]))))
        self._t[i] = t
        self._mode[i] = mode
        self._tracking_error[i] = tracking_error
        self._payload[i] = vectors["payload"]
        self._q[i] = vectors["q"]
        self._q_des[i] = vectors["q_des"]
        self._a_hat[i] = vectors["a_hat"]
        self._friction_true[i] = vectors["friction_true"]
        self._qd[i] = vectors["qd"]
        self._motor_torque[i] = vectors["motor_torque"]
        self.rows = i + 1

    def _resize(self, capacity: int) -> None:
        for name in self.FIELDS:
            old = getattr(self, "_" + name)
            new = np.empty((capacity, *old.shape[1:]), dtype=old.dtype)
            new[: self.rows] = old[: self.rows]
            setattr(self, "_" + name, new)
        self._capacity = capacity

    def arrays(self) -> dict[str, np.ndarray]:
        """Every field, copied; mode as a str array."""
        out = {name: np.array(getattr(self, name)) for name in self.FIELDS}
        out["mode"] = np.array(self.mode.tolist(), dtype=str)
        return out


@dataclass(frozen=True)
class SimSetup:
    payload: str = "heavy"
    friction: str = "compensated"
    seed: int = 0
    noise: bool = True
    rate_hz: float = 1000.0
    plant_friction: str | None = None  # override the plant's friction form (e.g. 'lugre') or a FrictionConfig
    plant_friction_file: object = None  # a FrictionFile (gateway/friction_file.py): the plant's true friction
    plant_variation: object = None  # a PlantVariation (plant/variation.py): applied to the plant only
    friction_file: str | None = None  # the gateway's commissioned friction ([friction] file); None: from zero


class Simulation:
    """One closed-loop run: a plant host and a gateway on a three-bus network."""

    def __init__(self, setup: SimSetup, operator, *, protocol: Protocol | None = None,
                 machine: Machine | None = None,
                 frame_sink: Callable[[str, can.Message], None] | None = None, raw_sink: RawSink | None = None,
                 base_motion=None, on_cycle: Callable[[CycleResult], None] | None = None,
                 controller_overrides: dict | None = None):
        """Every frame on the wires goes to raw_sink(bus, timestamp, frame_id, data, flags, rx)
        (a capture's write_raw) or, as a python-can Message, to frame_sink(bus, msg): one of them.
        controller_overrides: ControllerConfig fields set beyond what the gateway's
        configuration gives (experiments that vary the control law)."""
        if setup.friction not in FRICTION_CASES:
            raise ValueError(f"friction must be one of {list(FRICTION_CASES)}, got {setup.friction!r}")
        self.setup = setup
        self.protocol = protocol or load_protocol()
        self.machine = machine or load_machine()
        plant_friction, compensation = FRICTION_CASES[setup.friction]
        self.plant = build_plant(setup.payload, setup.plant_friction or plant_friction,
                                 friction_file=setup.plant_friction_file, variation=setup.plant_variation,
                                 base_motion=base_motion, seed=setup.seed, noise=setup.noise, machine=self.machine)
        # the actuator drives' friction feed-forward belongs to the compensation: off in the
        # uncompensated case, as the controller's J4-J6 compensation is
        self.host = PlantHost(self.protocol, self.plant, operator, rate_hz=setup.rate_hz,
                              screw_friction=compensation == "compensated")
        self.network = Network(BUSES)
        self.plant_buses = {b: self.network.bus(b, node="plant", reaction_delay=PLANT_REACTION_S) for b in BUSES}
        gateway_buses = {b: self.network.bus(b, node="gateway", reaction_delay=GATEWAY_COMPUTE_S) for b in BUSES}
        self.config = GatewayConfig(controller=ControllerSection(payload=setup.payload, rate_hz=setup.rate_hz,
                                                                 friction=compensation),
                                    friction=FrictionSection(setup.friction_file))
        self.controller = build_controller(self.config, self.machine, **(controller_overrides or {}))
        self.cycle = GatewayCycle(self.protocol, self.machine, self.config, self.controller)
        # a listen-only node per bus, like candump on the ship: it sees every frame on the wire
        self.frame_sink = frame_sink
        tapped = frame_sink is not None or raw_sink is not None
        self.tap_buses = {b: self.network.bus(b, node="tap") for b in BUSES} if tapped else {}
        self.wire = Lockstep(self.network, self.host, self.plant_buses, tap_buses=self.tap_buses,
                             raw_sink=raw_sink, frame_sink=frame_sink)
        self.trace = Trace()
        self._on_cycle = on_cycle
        self._last_result: CycleResult | None = None
        self.gateway = GatewayDaemon(self.cycle, gateway_buses, on_cycle=self.record_result)
        self.period = 1.0 / setup.rate_hz
        self.load_peak = {b: 0.0 for b in BUSES}
        self.k = 0

    @property
    def gateway(self):
        """The gateway node on the network (a fault campaign may kill or restart it)."""
        return self.wire.gateway

    @gateway.setter
    def gateway(self, gateway) -> None:
        self.wire.attach_gateway(gateway)

    @property
    def transmit_filters(self) -> list[TransmitFilter]:
        """The plant side's frames on their way out (seams.py): append and remove filters here."""
        return self.wire.transmit_filters

    @property
    def plant_send_errors(self) -> int:
        """Plant-side frames the bus refused (bus-off, a full queue): lost, as on the wire."""
        return self.wire.send_errors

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
        self.wire.send(frames)

    def _poll(self) -> None:
        self.wire.poll()

    def _play(self, before: float) -> None:
        self.wire.play(before)

    def run(self, duration_s: float) -> Trace:
        n = int(round(duration_s / self.period))
        if self.k == 0:
            self.start()
        self.trace.reserve(n)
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
        self._play(t_end - 1e-12)  # every delivery before the next cycle, the nodes reacting to each
        self.k += 1
        self._record(t)
        if self.k % 100 == 0:
            for b in BUSES:
                self.load_peak[b] = max(self.load_peak[b], self.network.medium(b).load(window=0.1))

    def _record(self, t: float) -> None:
        result, self._last_result = self._last_result, None
        if result is None or result.commands is None:
            return
        truth_pos = self.plant.payload_pose()[0]
        c, sup, meas = result.commands, result.supervisor, result.measurements
        miss = self.controller.model.frame_position(c.q_des) - truth_pos
        friction = self.plant.friction
        self.trace.append(
            t, sup.mode.value if sup.phase.value == "running" else sup.phase.value,
            math.sqrt(miss.dot(miss)),  # = np.linalg.norm(miss), bit for bit: norm is that on a vector
            payload=truth_pos, q=meas.q, q_des=c.q_des, qd=meas.qd, a_hat=c.a_hat, motor_torque=meas.motor_torques,
            friction_true=friction.coulomb[3:] if hasattr(friction, "coulomb") else _NO_FRICTION)


_NO_FRICTION = np.zeros(3)  # the trace's friction_true of a plant without Coulomb friction


def maneuver_errors(trace: Trace) -> tuple[float, float]:
    """Max and RMS payload tracking error while maneuvering (position mode)."""
    err = trace.tracking_error[trace.mode == ControlMode.POSITION.value]
    if not len(err):
        return math.nan, math.nan
    return float(err.max()), float(np.sqrt(np.mean(err ** 2)))
