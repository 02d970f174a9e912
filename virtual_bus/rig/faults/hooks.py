"""The blocks the fault campaigns put into a running `Simulation`.

Each acts through a seam the simulation offers (virtual_bus/plant/seams.py) or a
public attribute, so a fault is injected by installing it and cleared by removing
it; no hook patches a method or a private attribute of another object:

- `SensorTamper`: what the plant's sensors read (frozen, noisy or failed
  encoder / load cell): a filter in `sim.host.sensor_filters`.
- `mute_drive` / `unmute_drive`: a drive whose node stops answering (its bus
  connector is off: it neither hears nor sends): a `Disconnected` tap in
  `sim.host.drive_taps[name]`.
- `trip_drive`: an internal drive fault, through the drive's own state machine.
- `FrozenFrames`: a sensor node whose firmware hangs and repeats its last frame
  byte for byte: a filter in `sim.transmit_filters` (the plant side's transmit).
- `kill_gateway` / `restart_gateway`: the gateway process dies (its buses stay
  attached but nobody reads or sends) and a fresh one starts, with a new
  controller, input store and supervisor, as after a process restart.
- `RogueNode`: a second node on a bus, sending with the gateway's IDs (an ID
  collision) or replaying a setpoint it recorded earlier.
- `ContactForce`: an external force on the payload (contact with the
  environment), through MuJoCo's `xfrc_applied` of the payload body.
- `OperatorOverride`: the operator presses the emergency stop.
"""

from __future__ import annotations

import collections
from dataclasses import dataclass

import can
import numpy as np

from heavylift.virtual_bus.plant.host import OperatorInput


# -- sensors -----------------------------------------------------------------------------
# a frozen reading starts to mislead the loop once the real joint is half a milliradian
# off it (0.75 mm at the payload through J5's ~1.5 m lever); smaller offsets are what a
# joint creeping into stiction does anyway
FREEZE_NOTICE = 5e-4


class SensorTamper:
    """A sensor filter that alters one channel of what the plant's sensors read.

    mode: 'freeze' (hold the value at install time), 'noise' (add N(0, sigma)),
    'nan' (a failed sensor: open circuit reads NaN), 'stuck' (a constant `value`).
    channel: 'q', 'qd' or 'load_cell'; index into it.
    """

    def __init__(self, sim, channel: str, index: int, mode: str, *, sigma: float = 0.0, value: float = 0.0,
                 seed: int = 0, with_velocity: bool = True):
        self.sim, self.channel, self.index, self.mode = sim, channel, index, mode
        self.sigma, self.value = sigma, value
        self.with_velocity = with_velocity and channel == "q"
        self._rng = np.random.default_rng(seed)
        self._frozen: float | None = None
        self._last_q: float | None = None  # noise: the last tampered encoder reading, and when
        self._last_t: float | None = None
        # freeze: when the real reading first left the frozen value (before that the frozen
        # reading is right), and how far the real reading is off it, per sample
        self.first_strike: float | None = None if mode == "freeze" else 0.0
        self.offset: list[tuple[float, float]] = []
        self.installed_at: float | None = None

    def install(self) -> None:
        host = self.sim.host
        self.installed_at = self.sim.plant.time
        self._frozen = float(getattr(host.read_sensors(self.sim.plant.time), self.channel)[self.index])
        host.sensor_filters.append(self)

    def remove(self) -> None:
        filters = self.sim.host.sensor_filters
        if self in filters:
            filters.remove(self)

    def __call__(self, now: float, s):
        arr = getattr(s, self.channel)
        if self.mode == "freeze":
            off = abs(float(arr[self.index]) - self._frozen)
            self.offset.append((now, off))
            if self.first_strike is None and off > FREEZE_NOTICE:
                self.first_strike = now
            arr[self.index] = self._frozen
            if self.with_velocity:
                s.qd[self.index] = 0.0
        elif self.mode == "noise":
            arr[self.index] += self._rng.normal(0.0, self.sigma)
            if self.with_velocity:
                # a drive differentiates the encoder it reads: the noise reaches the velocity too
                if self._last_q is not None and now > self._last_t:
                    s.qd[self.index] = (arr[self.index] - self._last_q) / (now - self._last_t)
                if self._last_t is None or now > self._last_t:
                    self._last_q, self._last_t = float(arr[self.index]), now
        elif self.mode == "nan":
            arr[self.index] = np.nan
        elif self.mode == "stuck":
            arr[self.index] = self.value
        return s


# -- drives --------------------------------------------------------------------------------
class Disconnected:
    """A drive tap for a bus connector that is off: the drive hears nothing, sends nothing."""

    def hears(self, now: float, frame_id: int, data: bytes) -> bool:
        return False

    def sends(self, now: float, frames: list) -> list:
        return []


def mute_drive(sim, name: str) -> None:
    """The drive's node is off the bus: it hears nothing (not even SYNC) and sends nothing.
    Its own loop keeps running, so its watchdog backstop sees the setpoints stop."""
    sim.host.drive_taps[name].append(Disconnected())


def unmute_drive(sim, name: str) -> None:
    taps = sim.host.drive_taps[name]
    taps[:] = [tap for tap in taps if not isinstance(tap, Disconnected)]


def trip_drive(sim, name: str, now: float) -> None:
    """An internal fault in the drive (reported like a sensor fault: FAULT, safe action)."""
    from heavylift.drives.state_machine import Event

    sim.host.drives[name]._event(now, Event.SENSOR_FAULT)


# -- sensor nodes --------------------------------------------------------------------------
class FrozenFrames:
    """The plant side keeps re-sending the last frame of the given IDs, byte for byte
    (a hung sensor node whose transmit buffer is re-queued: counter and CRC frozen).
    A transmit filter, installed on construction; `remove` takes it out."""

    def __init__(self, sim, frame_ids):
        self.sim, self.ids = sim, set(frame_ids)
        self.last: dict[int, object] = {}
        self.frozen = False
        self.first_strike: float | None = None  # when the first repeated frame went out
        sim.transmit_filters.append(self)

    def __call__(self, now: float, frames):
        out = []
        for bus, frame in frames:
            if frame.frame_id in self.ids:
                if self.frozen and frame.frame_id in self.last:
                    frame = self.last[frame.frame_id]
                    if self.first_strike is None:
                        self.first_strike = now
                else:
                    self.last[frame.frame_id] = frame
            out.append((bus, frame))
        return out

    def remove(self) -> None:
        if self in self.sim.transmit_filters:
            self.sim.transmit_filters.remove(self)


# -- the gateway process -----------------------------------------------------------------------
class DeadGateway:
    """Stands in for a killed gateway: its sockets are gone, frames to it are lost."""

    def __init__(self, buses):
        self.buses = buses
        self.cycle = None

    def poll(self) -> int:
        n = 0
        for bus in self.buses.values():
            while bus.recv(0) is not None:
                n += 1
        return n


def kill_gateway(sim) -> None:
    sim.gateway = DeadGateway(sim.gateway.buses)


def restart_gateway(sim) -> None:
    """A fresh gateway process on the same buses: new controller, store, supervisor."""
    from heavylift.gateway.controller_setup import build_controller
    from heavylift.gateway.cycle import GatewayCycle
    from heavylift.gateway.daemon import GatewayDaemon

    sim.controller = build_controller(sim.config, sim.machine)
    sim.cycle = GatewayCycle(sim.protocol, sim.machine, sim.config, sim.controller)
    sim.gateway = GatewayDaemon(sim.cycle, sim.gateway.buses, on_cycle=sim.record_result)


# -- a second node on a bus ----------------------------------------------------------------------
class RogueNode:
    """A node on `bus` that either sends `message` with its own counter (an ID
    collision with the gateway) or replays a frame of `message` it heard
    `replay_age` cycles earlier (a replay). Called once per cycle while active."""

    def __init__(self, sim, bus: str, message: str, *, values: dict | None = None, replay_age: int | None = None):
        self.sim, self.bus_name, self.replay_age = sim, bus, replay_age
        self.codec = sim.protocol.by_name(message)
        self.values = values or {}
        self.bus = sim.network.bus(bus, node="rogue")
        self.heard: collections.deque = collections.deque(maxlen=(replay_age or 0) + 1)
        self.active = False
        self.sent = 0
        self.first_strike: float | None = None  # when its first frame went out
        self._counter = 0

    def __call__(self, sim) -> None:
        while (msg := self.bus.recv(0)) is not None:
            if msg.arbitration_id == self.codec.frame_id and not msg.is_error_frame:
                self.heard.append(bytes(msg.data))
        if not self.active:
            return
        if self.replay_age is not None:
            if len(self.heard) <= self.replay_age:
                return
            data = self.heard[0]
        else:
            values = {s.name: 0 for s in self.codec.signals if s.name not in ("Counter", "CRC")}
            values.update(self.values)
            data = self.codec.encode_e2e(values, self._counter)
            self._counter = (self._counter + 1) & 0xFF
        self.bus.send(can.Message(arbitration_id=self.codec.frame_id, data=data, is_extended_id=False, is_fd=True,
                                  bitrate_switch=True, check=False))
        if self.first_strike is None:
            self.first_strike = sim.network.now
        self.sent += 1

    def close(self) -> None:
        self.bus.shutdown()


# -- the environment ---------------------------------------------------------------------------
class ContactForce:
    """A constant external force (base frame, N) on the payload body while active."""

    def __init__(self, sim, force):
        self.sim = sim
        self.force = np.asarray(force, dtype=float)
        self.body = sim.plant.payload_body
        self.active = False

    def __call__(self, sim) -> None:
        xf = sim.plant.data.xfrc_applied[self.body]
        xf[:3] = self.force if self.active else 0.0
        xf[3:] = 0.0


# -- the operator ----------------------------------------------------------------------------------
@dataclass
class OperatorOverride:
    """Wraps the operator: while `estop` is set, the e-stop button is held and the arm is not driven."""

    inner: object
    estop: bool = False

    def __call__(self, now, plant):
        op = self.inner(now, plant)
        if self.estop:
            return OperatorInput(axes=np.zeros(6), mode_request=op.mode_request, estop=True)
        return op

