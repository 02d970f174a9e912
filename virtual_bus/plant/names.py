"""The robot model's names the plant codes against, taken from the machine description.

The plant's drive channels are the machine's drives, in its order; each acts through
its model actuator, on a tendon (the base pair) or directly on one joint. The model's
numerics for a drive are prefixed with its model actuator's name (`la_a_lead`,
`dd_j4_max_torque`). MuJoCo's qpos order differs from the controller's joint order
(the flex joint sits between j2 and j3 in the tree): always index by name.
"""
from __future__ import annotations

from dataclasses import dataclass

from heavylift.dbc.machine import Machine


@dataclass(frozen=True)
class PlantNames:
    active_joints: tuple[str, ...]  # model joints, J1..J6
    drives: tuple[str, ...]  # the drive channels: machine drive names, in its order
    actuators: tuple[str, ...]  # their model actuators (and numerics prefixes), same order
    linear: tuple[str, ...]  # channels that are linear actuators
    direct: tuple[str, ...]  # channels that are direct drives
    tendons: tuple[str, ...]  # model tendons of the channels that act through one
    drive_joint: dict[str, str]  # channel -> the model joint it acts on, for the channels without a tendon
    flex_prefix: str
    payload_body: str
    tool_body: str
    payload_site: str

    @classmethod
    def from_machine(cls, machine: Machine) -> "PlantNames":
        joints = {j.name: j.model_joint for j in machine.joints}
        tendon_drives = [d for d in machine.drives if d.model_tendon is not None]
        if [d.name for d in tendon_drives] != [d.name for d in machine.drives[:len(tendon_drives)]]:
            raise ValueError("the plant expects the drives acting through tendons first in the machine's order")
        for d in machine.drives:
            if d.model_tendon is None and len(d.moves) != 1:
                raise ValueError(f"{d.name} has no tendon but moves {d.moves}: a direct actuator moves one joint")
        return cls(
            active_joints=machine.model_joints,
            drives=machine.drive_names,
            actuators=tuple(d.model_actuator for d in machine.drives),
            linear=tuple(d.name for d in machine.drives_of_kind("linear_actuator")),
            direct=tuple(d.name for d in machine.drives_of_kind("direct_drive")),
            tendons=tuple(d.model_tendon for d in tendon_drives),
            drive_joint={d.name: joints[d.moves[0]] for d in machine.drives if d.model_tendon is None},
            flex_prefix=machine.model.flex_prefix,
            payload_body=machine.model.payload_body,
            tool_body=machine.model.tool_body,
            payload_site=machine.model.payload_site,
        )

    def actuator(self, drive: str) -> str:
        return self.actuators[self.drives.index(drive)]
