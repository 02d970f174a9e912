"""Test-side stand-in for the gateway and SYNC master: builds the frames a drive
receives, with correct (or deliberately broken) counters and CRCs."""
from __future__ import annotations

from heavylift.dbc import load_protocol
from heavylift.dbc.enums import Command, StateRequest
from heavylift.dbc.machine import load_machine
from heavylift.drives.direct_drive_drive import DirectDriveConfig, DirectDriveDrive
from heavylift.drives.io import DirectDriveSensors, LinearActuatorSensors
from heavylift.drives.linear_actuator import LinearActuatorConfig, LinearActuatorDrive

PROTOCOL = load_protocol()
MACHINE = load_machine()
SYNC_PERIOD = 0.001


def la_config(**node) -> LinearActuatorConfig:
    from heavylift.drives.node import NodeConfig
    return LinearActuatorConfig.from_numbers(0.02, 5.0, 150_000.0, reflected_mass=10_857.0, node=NodeConfig(**node))


def make_la(name="LA_A", **node) -> LinearActuatorDrive:
    return LinearActuatorDrive(MACHINE.drive(name), PROTOCOL, la_config(**node))


def make_dd(name="DD_J4", **node) -> DirectDriveDrive:
    from heavylift.drives.node import NodeConfig
    return DirectDriveDrive(MACHINE.drive(name), PROTOCOL, DirectDriveConfig.from_numbers(20_000.0, rotor_inertia=5.0,
                                                                           node=NodeConfig(**node)))


LA_SENSORS = LinearActuatorSensors(position=0.1, velocity=0.0, load_cell_force=50_000.0)
DD_SENSORS = DirectDriveSensors(position=0.2, velocity=0.0)


class Sender:
    """Counters per message, like the real senders keep them."""

    def __init__(self, node: str = "LA_A"):
        self.node = node
        self.counters: dict[str, int] = {}
        self.cycle = 0

    def _e2e(self, name: str, values: dict) -> tuple[int, bytes]:
        codec = PROTOCOL.by_name(name)
        counter = self.counters.get(name, 0)
        self.counters[name] = (counter + 1) & 0xFF
        return codec.frame_id, codec.encode_e2e(values, counter)

    def sp(self, value: float, request: StateRequest = StateRequest.OPERATE, reference: float = 0.0) -> tuple[int, bytes]:
        """reference: the actuators' stroke velocity reference (m/s); the direct drives have none."""
        if self.node.startswith("LA"):
            values = {"ForceSetpoint": value, "StrokeVelocityRef": reference}
        else:
            values = {"TorqueSetpoint": value}
        return self._e2e(f"SP_{self.node}", {**values, "StateRequest": int(request)})

    def cmd(self, command: Command) -> tuple[int, bytes]:
        return self._e2e(f"DRIVE_CMD_{self.node}", {"Command": int(command)})

    def estop(self, active: bool) -> tuple[int, bytes]:
        return self._e2e("ESTOP", {"EStopActive": int(active), "EStopSource": 1})

    def sync(self) -> tuple[int, bytes]:
        codec = PROTOCOL.by_name("SYNC")
        self.cycle += 1
        return codec.frame_id, codec.encode({"SyncCycle": self.cycle})


def feed(drive, now, frame, sensors=None):
    frame_id, data = frame
    return drive.on_frame(now, frame_id, data, sensors)


def enabled_drive(kind="LA", setpoint=60_000.0, **node):
    """A drive that has been enabled and has applied one setpoint; returns (drive, sender, now)."""
    drive = make_la(**node) if kind == "LA" else make_dd(**node)
    sensors = LA_SENSORS if kind == "LA" else DD_SENSORS
    tx = Sender("LA_A" if kind == "LA" else "DD_J4")
    now = 0.0
    drive.start(now)
    drive.control_step(now, sensors)
    feed(drive, now, tx.cmd(Command.ENABLE))
    feed(drive, now + 0.0003, tx.sp(setpoint))
    now += SYNC_PERIOD
    feed(drive, now, tx.sync())
    drive.control_step(now, sensors)
    return drive, tx, now
