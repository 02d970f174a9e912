"""The arm as frame transforms, one per link, for Foxglove's 3D panel: the capture's and the live view's `/tf`.

The links are the bodies of the controller's rigid model (`control.rigid_model`, built from the one robot
model the machine description names), placed at the measured joint positions: what the gateway believes,
which is what an operator watching the gateway should see. Each link's transform is relative to its parent
link (the root, `base`, relative to `world`), so Foxglove draws the kinematic tree.

Encoding: JSON with the schema name `foxglove.FrameTransforms`, which Foxglove's 3D panel reads as it is
(`FRAME_TRANSFORMS_SCHEMA`); the capture writes JSON telemetry already, and a reader needs no ROS 1 nested
types for it.

Rate: `TRANSFORM_RATE_HZ`, a sample every 20th cycle at 1 kHz. A display draws at 60 Hz at most, so 50 Hz
looks continuous, and one forward-kinematics pass and a dict of nine links (about 0.1 ms) on 1 cycle in 20,
after the setpoints are sent, costs the cycle's thread about 5 us per cycle on average.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from heavylift.gateway.telemetry import SCHEMA, TOPIC, telemetry_values

TF_TOPIC = "/tf"
TRANSFORM_RATE_HZ = 50.0
WORLD_FRAME = "world"

_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_XYZ = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_XYZW = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
FRAME_TRANSFORMS_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "foxglove.FrameTransforms",  # the schema name Foxglove's 3D panel knows
    "description": "the arm's links, each relative to its parent link, at the measured joint positions",
    "type": "object",
    "properties": {"transforms": {"type": "array", "items": {
        "type": "object",
        "properties": {"timestamp": _TIME, "parent_frame_id": {"type": "string"}, "child_frame_id": {"type": "string"},
                       "translation": _XYZ, "rotation": _XYZW},
        "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"]}}},
    "required": ["transforms"],
}


def _body_parent(model, frame_id: int) -> int:
    """The nearest BODY frame above `frame_id` (0, the universe, at the root). A joint locked by the reduced
    model is a fixed frame that names itself as its parent: its body is then the last one before it on the
    same joint (frames are listed from the root down)."""
    f = model.frames[frame_id].parentFrame
    while f != 0 and model.frames[f].type != pin.FrameType.BODY:
        up = model.frames[f].parentFrame
        if up == f:
            joint = model.frames[f].parentJoint
            return max((b for b in range(f) if model.frames[b].type == pin.FrameType.BODY
                        and model.frames[b].parentJoint == joint), default=0)
        f = up
    return f


class ArmTransforms:
    """`message(q, ns)`: the FrameTransforms of every link of `rigid_model` (a RigidModel) at joints `q`
    (its joint order). Keeps a pinocchio Data of its own: the controller's is left alone."""

    def __init__(self, rigid_model):
        self._model = model = rigid_model.model
        self._data = model.createData()
        self._q = pin.neutral(model)
        self._index = np.array([model.joints[model.getJointId(n)].idx_q for n in rigid_model.joint_names])
        self.links: list[tuple[int, int, str, str]] = []  # (frame, parent frame, name, parent name)
        for fid, frame in enumerate(model.frames):
            if frame.type == pin.FrameType.BODY:
                parent = _body_parent(model, fid)
                self.links.append((fid, parent, frame.name, WORLD_FRAME if parent == 0 else model.frames[parent].name))

    @property
    def frame_names(self) -> list[str]:
        return [name for _, _, name, _ in self.links]

    def message(self, q, timestamp_ns: int) -> dict:
        self._q[self._index] = q
        pin.forwardKinematics(self._model, self._data, self._q)
        pin.updateFramePlacements(self._model, self._data)
        placements = self._data.oMf
        stamp = {"sec": int(timestamp_ns // 1_000_000_000), "nsec": int(timestamp_ns % 1_000_000_000)}
        out = []
        for fid, parent, name, parent_name in self.links:
            pose = placements[fid] if parent == 0 else placements[parent].actInv(placements[fid])
            t = pose.translation
            x, y, z, w = pin.Quaternion(pose.rotation).coeffs()  # pinocchio's order: x, y, z, w
            out.append({"timestamp": stamp, "parent_frame_id": parent_name, "child_frame_id": name,
                        "translation": {"x": float(t[0]), "y": float(t[1]), "z": float(t[2])},
                        "rotation": {"x": float(x), "y": float(y), "z": float(z), "w": float(w)}})
        return {"transforms": out}


class CycleTelemetry:
    """What a sink (the capture, the live view, or both: `gateway.live.fan_out`) gets after each cycle:
    the controller's state (`/controller/state`) every cycle and the arm's links (`/tf`) every
    `cycle_hz / TRANSFORM_RATE_HZ` cycles, both stamped with the cycle's time."""

    def __init__(self, sink, rigid_model, cycle_hz: float):
        """rigid_model None: no /tf."""
        self._sink = sink
        self._arm = ArmTransforms(rigid_model) if rigid_model is not None else None
        self._every = max(1, round(cycle_hz / TRANSFORM_RATE_HZ))

    def add(self, result, cycle: int, timestamp_ns: int) -> None:
        sink = self._sink
        sink.add_telemetry(TOPIC, timestamp_ns, telemetry_values(result, cycle), SCHEMA)
        if self._arm is not None and cycle % self._every == 0 and result.measurements is not None:
            sink.add_telemetry(TF_TOPIC, timestamp_ns, self._arm.message(result.measurements.q, timestamp_ns),
                               FRAME_TRANSFORMS_SCHEMA)
