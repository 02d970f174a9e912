"""The plant's sensor nodes and SYNC master: their frames, built from sensor samples.

Each node owns its alive counter and heartbeat, as the real devices would, and
builds frames purely; the plant host sends them. Values are clamped to the DBC
range (a saturated sensor reads full scale) and the node reports DEGRADED while
it is saturated, so an encode error can never stop the plant.
"""

from __future__ import annotations

import numpy as np

from heavylift.dbc import AliveCounter, Protocol
from heavylift.dbc.enums import NodeState, SensorStatus
from heavylift.drives.io import Frame


class _Node:
    def __init__(self, protocol: Protocol, message: str, heartbeat: str, heartbeat_period_s: float = 0.1):
        self.codec = protocol.by_name(message)
        self.bus = self.codec.buses[0]
        self._counter = AliveCounter()
        self._hb = protocol.by_name(heartbeat)
        self._hb_counter = 0
        self._hb_period = heartbeat_period_s
        self._hb_next: float | None = None
        self._ranges = {s.name: (s.minimum, s.maximum) for s in self.codec.signals}
        self.status = SensorStatus.OK
        self.saturated = 0

    def _frame(self, values: dict) -> Frame:
        saturated = False
        for name, (lo, hi) in self._ranges.items():
            v = values.get(name)
            if v is not None and not lo <= v <= hi:
                values[name] = lo if v < lo else hi if v > hi else 0.0  # NaN reads as 0
                saturated = True
        if saturated:
            self.saturated += 1
        if "SensorStatus" in self._ranges:
            values["SensorStatus"] = max(self.status, SensorStatus.DEGRADED if saturated else SensorStatus.OK)
        return Frame(self.codec.frame_id, self.codec.encode_e2e(values, self._counter.next()))

    def heartbeats(self, now: float) -> list[tuple[str, Frame]]:
        if self._hb_next is not None and now + 1e-9 < self._hb_next:
            return []
        state = NodeState.BOOTUP if self._hb_next is None else NodeState.OPERATIONAL  # BOOTUP first
        self._hb_next = now + self._hb_period if self._hb_next is None else self._hb_next + self._hb_period
        data = self._hb.encode({"NodeState": state, "HeartbeatCounter": self._hb_counter})
        self._hb_counter = (self._hb_counter + 1) & 0xFF
        return [(bus, Frame(self._hb.frame_id, data)) for bus in self._hb.buses]


class WrenchNode(_Node):
    """FT_WRENCH (payload F/T sensor) or HANDLE_WRENCH (operator handle)."""

    def frame(self, wrench) -> tuple[str, Frame]:
        w = [float(x) for x in wrench]
        values = {"ForceX": w[0], "ForceY": w[1], "ForceZ": w[2], "TorqueX": w[3], "TorqueY": w[4], "TorqueZ": w[5]}
        return self.bus, self._frame(values)


class AccelerometerNode(_Node):
    def frame(self, accel) -> tuple[str, Frame]:
        a = [float(x) for x in accel]
        return self.bus, self._frame({"AccelX": a[0], "AccelY": a[1], "AccelZ": a[2]})


class JoystickNode(_Node):
    """Six axes (payload twist, or joint rates in joint space) and the buttons."""

    def frame(self, axes, *, mode_request: int, joint_space: bool, deadman: bool, estop: bool) -> tuple[str, Frame]:
        a = [float(x) for x in axes]
        values = {"LinVelX": a[0], "LinVelY": a[1], "LinVelZ": a[2], "AngVelX": a[3], "AngVelY": a[4],
                  "AngVelZ": a[5], "ModeRequest": mode_request, "ControlSpace": int(joint_space),
                  "DeadMan": int(deadman), "EStopButton": int(estop)}
        return self.bus, self._frame(values)


class SyncMaster:
    """SYNC on every bus, one per control cycle, with the cycle number."""

    def __init__(self, protocol: Protocol):
        self.codec = protocol.by_name("SYNC")
        self._heartbeat = _HeartbeatOnly(protocol, "HB_SYNC_MASTER")

    def frames(self, cycle: int) -> list[tuple[str, Frame]]:
        data = self.codec.encode({"SyncCycle": cycle & 0xFFFFFFFF})
        return [(bus, Frame(self.codec.frame_id, data)) for bus in self.codec.buses]

    def heartbeats(self, now: float) -> list[tuple[str, Frame]]:
        return self._heartbeat.heartbeats(now)


class _HeartbeatOnly(_Node):
    def __init__(self, protocol: Protocol, heartbeat: str):
        self._hb = protocol.by_name(heartbeat)
        self._hb_counter = 0
        self._hb_period = 0.1
        self._hb_next = None


def rotate_to_frame(rotation: np.ndarray, wrench_world: np.ndarray) -> np.ndarray:
    """A base-frame wrench expressed in a site frame with rotation `rotation` (site to base)."""
    out = np.empty(6)
    out[:3] = rotation.T @ wrench_world[:3]
    out[3:] = rotation.T @ wrench_world[3:]
    return out
