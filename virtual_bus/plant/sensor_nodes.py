"""The plant's sensor nodes and SYNC master: their frames, built from sensor samples.

Each node owns its alive counter and heartbeat, as the real devices would, and
builds frames purely; the plant host sends them. Values are clamped to the DBC
range (a saturated sensor reads full scale) and the node reports DEGRADED while
it is saturated, so an encode error can never stop the plant.
"""

from __future__ import annotations

import numpy as np

from heavylift.dbc import Protocol
from heavylift.dbc.e2e import AliveCounter
from heavylift.dbc.enums import NodeState, SensorStatus
from heavylift.drives.io import Frame


class _Node:
    """A sensor node sending `message` with the signals `names` (in that order; SensorStatus,
    Counter and CRC are the node's own) and its heartbeat."""

    names = ()  # per subclass: its signals, in the order its frame() gives them

    def __init__(self, protocol: Protocol, message: str, heartbeat: str, heartbeat_period_s: float = 0.1):
        self.codec = protocol.by_name(message)
        self.bus = self.codec.buses[0]
        self._frame_id = self.codec.frame_id
        self._counter = AliveCounter()
        self._hb = protocol.by_name(heartbeat)
        self._hb_counter = 0
        self._hb_period = heartbeat_period_s
        self._hb_next = 0.0
        self._booted = False  # the BOOTUP heartbeat went out
        ranges = {s.name: (s.minimum, s.maximum) for s in self.codec.signals}
        self._lo = np.array([ranges[n][0] for n in self.names], dtype=float)
        self._hi = np.array([ranges[n][1] for n in self.names], dtype=float)
        self._has_status = "SensorStatus" in ranges
        self._encode = self.codec.encoder(self.names + (("SensorStatus",) if self._has_status else ()))
        self.status = SensorStatus.OK
        self.saturated = 0

    def _frame(self, values: list) -> Frame:
        """The frame of `values` (one per name), clamped to the DBC range in place."""
        saturated = False
        for i in range(len(values)):
            v = values[i]
            lo, hi = self._lo[i], self._hi[i]
            if not lo <= v <= hi:
                values[i] = lo if v < lo else hi if v > hi else 0.0  # NaN reads as 0
                saturated = True
        if saturated:
            self.saturated += 1
        if self._has_status:
            values.append(max(self.status, SensorStatus.DEGRADED if saturated else SensorStatus.OK))
        return Frame(self._frame_id, bytes(self._encode(self._counter.next(), *values)))

    def heartbeats(self, now: float) -> list[tuple[str, Frame]]:
        if self._booted and now + 1e-9 < self._hb_next:
            return []
        state = NodeState.OPERATIONAL if self._booted else NodeState.BOOTUP  # BOOTUP first
        self._hb_next = self._hb_next + self._hb_period if self._booted else now + self._hb_period
        self._booted = True
        data = self._hb.encode({"NodeState": state, "HeartbeatCounter": self._hb_counter})
        self._hb_counter = (self._hb_counter + 1) & 0xFF
        return [(bus, Frame(self._hb.frame_id, data)) for bus in self._hb.buses]


class WrenchNode(_Node):
    """FT_WRENCH (payload F/T sensor) or HANDLE_WRENCH (operator handle)."""

    names = ("ForceX", "ForceY", "ForceZ", "TorqueX", "TorqueY", "TorqueZ")

    def frame(self, wrench) -> tuple[str, Frame]:
        return self.bus, self._frame([float(wrench[i]) for i in range(6)])


class AccelerometerNode(_Node):
    names = ("AccelX", "AccelY", "AccelZ")

    def frame(self, accel) -> tuple[str, Frame]:
        return self.bus, self._frame([float(accel[i]) for i in range(3)])


class JoystickNode(_Node):
    """Six axes (payload twist, or joint rates in joint space) and the buttons."""

    names = ("LinVelX", "LinVelY", "LinVelZ", "AngVelX", "AngVelY", "AngVelZ", "ModeRequest", "ControlSpace",
             "DeadMan", "EStopButton")

    def frame(self, axes, *, mode_request: int, joint_space: bool, deadman: bool, estop: bool) -> tuple[str, Frame]:
        values = [float(axes[i]) for i in range(6)] + [mode_request, int(joint_space), int(deadman), int(estop)]
        return self.bus, self._frame(values)


class SyncMaster:
    """SYNC on every bus, one per control cycle, with the cycle number."""

    def __init__(self, protocol: Protocol):
        self.codec = protocol.by_name("SYNC")
        self._encode = self.codec.encoder(("SyncCycle",))
        self._heartbeat = _HeartbeatOnly(protocol, "HB_SYNC_MASTER")

    def frames(self, cycle: int) -> list[tuple[str, Frame]]:
        frame = Frame(self.codec.frame_id, bytes(self._encode(cycle & 0xFFFFFFFF)))
        return [(bus, frame) for bus in self.codec.buses]

    def heartbeats(self, now: float) -> list[tuple[str, Frame]]:
        return self._heartbeat.heartbeats(now)


class _HeartbeatOnly(_Node):
    def __init__(self, protocol: Protocol, heartbeat: str):
        self._hb = protocol.by_name(heartbeat)
        self._hb_counter = 0
        self._hb_period = 0.1
        self._hb_next = 0.0
        self._booted = False


def rotate_to_frame(rotation, wrench_world) -> np.ndarray:
    """A base-frame wrench expressed in a site frame with rotation `rotation` (site to base, 3x3)."""
    out = np.empty(6)
    rotate_into(np.ascontiguousarray(rotation, dtype=float).reshape(9), np.ascontiguousarray(wrench_world, dtype=float),
                out)
    return out


def rotate_into(rotation, wrench_world, out) -> None:
    """rotate_to_frame into `out` (6); rotation: the 3x3 matrix row by row (MuJoCo's xmat).
    R^T f and R^T tau, each component summed left to right (what rotation.T @ f gave)."""
    w = wrench_world
    for i in range(3):
        out[i] = 0.0 + rotation[i] * w[0] + rotation[3 + i] * w[1] + rotation[6 + i] * w[2]
        out[3 + i] = 0.0 + rotation[i] * w[3] + rotation[3 + i] * w[4] + rotation[6 + i] * w[5]
