"""`heavylift plant --live`: the simulated machine's own view, on the capture's channels.

The plant publishes what it sends and receives on each bus (`/can/<bus>/raw` and decoded, through
`gateway.live`) and the arm as it truly is: MuJoCo's body poses, on the same `/tf` channel and frame
names as the gateway's (`gateway.transforms`, the controller's model), so one layout shows either, and
the two side by side show what the gateway believes against the truth. Frames and transforms are
stamped with the plant's simulated time. The transforms come at `TRANSFORM_RATE_HZ`, as the gateway's.
"""

from __future__ import annotations

import mujoco
import numpy as np

from heavylift.gateway.capture.raw_frame import flags_of
from heavylift.gateway.transforms import FRAME_TRANSFORMS_SCHEMA, TF_TOPIC, TRANSFORM_RATE_HZ, WORLD_FRAME


def _quat_conj_mul(a, b) -> np.ndarray:
    """conj(a) * b for MuJoCo quaternions (w, x, y, z): b's rotation in a's frame."""
    out = np.empty(4)
    conj = np.array([a[0], -a[1], -a[2], -a[3]])
    mujoco.mju_mulQuat(out, conj, b)
    return out


class PlantTransforms:
    """`message(ns)`: every body of the plant's MuJoCo model relative to its parent body (world: `world`)."""

    def __init__(self, plant):
        self._model, self._data = plant.model, plant.data
        m = self._model
        self.links = [(b, int(m.body_parentid[b]), mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) or f"body{b}")
                      for b in range(1, m.nbody)]
        self._names = {0: WORLD_FRAME, **{b: name for b, _, name in self.links}}

    def message(self, timestamp_ns: int) -> dict:
        xpos, xquat, xmat = self._data.xpos, self._data.xquat, self._data.xmat
        stamp = {"sec": int(timestamp_ns // 1_000_000_000), "nsec": int(timestamp_ns % 1_000_000_000)}
        out = []
        for b, parent, name in self.links:
            if parent == 0:
                t, q = xpos[b], xquat[b]
            else:
                t = xmat[parent].reshape(3, 3).T @ (xpos[b] - xpos[parent])
                q = _quat_conj_mul(xquat[parent], xquat[b])
            out.append({"timestamp": stamp, "parent_frame_id": self._names[parent], "child_frame_id": name,
                        "translation": {"x": float(t[0]), "y": float(t[1]), "z": float(t[2])},
                        "rotation": {"x": float(q[1]), "y": float(q[2]), "z": float(q[3]), "w": float(q[0])}})
        return {"transforms": out}


class _Clock:
    """The plant's simulated time of the cycle in progress, for the frames' stamps."""

    def __init__(self):
        self.now = 0.0


class _TappedBus:
    """A bus whose frames, sent and received, also go to the live server; everything else is the bus's."""

    def __init__(self, name: str, bus, sink, clock: _Clock):
        self._name, self._bus, self._sink, self._clock = name, bus, sink, clock

    def send(self, msg, timeout=None) -> None:
        self._bus.send(msg, timeout)
        self._sink.write_raw(self._name, self._clock.now, msg.arbitration_id, bytes(msg.data), flags_of(msg), False)

    def recv(self, timeout=None):
        msg = self._bus.recv(timeout)
        if msg is not None:
            self._sink.write_raw(self._name, self._clock.now, msg.arbitration_id, bytes(msg.data), flags_of(msg), True)
        return msg

    def __getattr__(self, name):
        return getattr(self._bus, name)


class _WatchedHost:
    """The plant host as its process sees it: the cycle's time on `clock` from its start (the SYNC and the
    frames it sends), `after_step(now)` after every physics step. A wrapper: the host is compiled, its
    methods cannot be replaced on the instance."""

    def __init__(self, host, clock: _Clock, after_step):
        self._host, self._clock, self._after_step = host, clock, after_step

    def begin_cycle(self, now: float):
        self._clock.now = now
        return self._host.begin_cycle(now)

    def physics_step(self, now: float) -> None:
        self._host.physics_step(now)
        self._after_step(now)

    def __getattr__(self, name):
        return getattr(self._host, name)


def watch_plant(live, host, buses: dict) -> tuple:
    """(host, buses) for the plant's process: with `live` (a LiveServer) the buses tapped for it and the host's
    true poses on its `/tf` after every physics step at TRANSFORM_RATE_HZ; as they are without it."""
    if live is None:
        return host, buses
    clock = _Clock()
    poses = PlantTransforms(host.plant)
    every = max(1, round(1.0 / (host.period * TRANSFORM_RATE_HZ)))
    count = [0]

    def after_step(now: float) -> None:
        if count[0] % every == 0:
            ns = round(now * 1e9)
            live.add_telemetry(TF_TOPIC, ns, poses.message(ns), FRAME_TRANSFORMS_SCHEMA)
        count[0] += 1

    return _WatchedHost(host, clock, after_step), {name: _TappedBus(name, bus, live, clock) for name, bus in buses.items()}
