"""Sensor checks in the drives that the fault campaign found missing: the direct drive's encoder
against its back-EMF speed (drives/encoder_check.py: a frozen J5 encoder let the loop wind up and
the joint run away unnoticed) and the linear actuator's stuck load cell (drives/stuck_signal.py:
LA_A's load cell stuck at 0 N let the force loop drive the payload 96 mm off)."""

import dataclasses

import pytest

from heavylift.dbc import load_protocol
from heavylift.dbc.machine import load_machine
from heavylift.dbc.enums import Command, DriveState, StateRequest
from heavylift.drives.direct_drive_drive import DirectDriveConfig, DirectDriveDrive
from heavylift.drives.encoder_check import EncoderCheck, EncoderCheckConfig
from heavylift.drives.io import DirectDriveSensors, LinearActuatorSensors
from heavylift.drives.linear_actuator import LinearActuatorConfig, LinearActuatorDrive
from heavylift.drives.stuck_signal import StuckSignal

DT = 0.001
PROTOCOL = load_protocol()


def run(check, steps, encoder, motor_velocity):
    """Step the check with encoder(k) and a constant motor speed; the first step that trips, or None."""
    for k in range(steps):
        if check.step(DT, encoder(k), motor_velocity):
            return k
    return None


def test_consistent_encoder_never_trips():
    check = EncoderCheck()
    assert run(check, 5000, lambda k: 0.3 + 0.05 * k * DT, 0.05) is None
    assert abs(check.gap) < 1e-9


def test_frozen_encoder_trips_after_the_tolerance_of_unseen_motion():
    check = EncoderCheck(EncoderCheckConfig(tolerance_rad=0.002, leak_s=0.25))
    tripped = run(check, 1000, lambda k: 0.3, 0.05)  # the rotor turns at 0.05 rad/s, the encoder stands
    assert tripped is not None
    travelled = 0.05 * (tripped + 1) * DT
    assert 0.002 <= travelled <= 0.003  # 2 mrad plus what the leak forgets, not more


def test_a_speed_estimate_bias_within_tolerance_over_leak_never_trips():
    config = EncoderCheckConfig(tolerance_rad=0.002, leak_s=0.25)
    check = EncoderCheck(config)
    bias = 0.9 * config.tolerance_rad / config.leak_s  # a poor back-EMF estimate at standstill
    assert run(check, 20_000, lambda k: 0.3, bias) is None
    assert check.gap == pytest.approx(bias * config.leak_s, rel=0.01)  # settles, does not grow


class _Gateway:
    def __init__(self, node):
        self.node, self.counters, self.cycle = node, {}, 0

    def _e2e(self, name, values):
        codec = PROTOCOL.by_name(name)
        counter = self.counters.get(name, 0)
        self.counters[name] = (counter + 1) & 0xFF
        return codec.frame_id, codec.encode_e2e(values, counter)

    def enable(self):
        return self._e2e(f"DRIVE_CMD_{self.node}", {"Command": int(Command.ENABLE)})

    def setpoint(self, value):
        values = {"ForceSetpoint": value, "StrokeVelocityRef": 0.0} if self.node.startswith("LA") else \
            {"TorqueSetpoint": value}
        return self._e2e(f"SP_{self.node}", {**values, "StateRequest": int(StateRequest.OPERATE)})

    def sync(self):
        self.cycle += 1
        codec = PROTOCOL.by_name("SYNC")
        return codec.frame_id, codec.encode({"SyncCycle": self.cycle})


def _following_drive():
    drive = DirectDriveDrive(load_machine().drive("DD_J5"), PROTOCOL, DirectDriveConfig.from_numbers(20_000.0, rotor_inertia=5.0))
    gw = _Gateway("DD_J5")
    drive.start(0.0)
    drive.control_step(0.0, DirectDriveSensors(0.3, 0.0, 0.0))
    drive.on_frame(0.0, *gw.enable())
    return drive, gw


def _cycle(drive, gw, k, sensors):
    now = k * DT
    drive.on_frame(now, *gw.sync())
    drive.on_frame(now + 0.0002, *gw.setpoint(500.0))
    drive.control_step(now + 0.0005, sensors)


def test_drive_latches_a_sensor_fault_when_its_encoder_freezes_while_following():
    drive, gw = _following_drive()
    for k in range(1, 200):  # the joint really turns at 0.05 rad/s; the encoder reads 0.3 throughout
        _cycle(drive, gw, k, DirectDriveSensors(0.3, 0.0, 0.05))
        if drive.state is not DriveState.ENABLED:
            break
    assert drive.state is DriveState.FAULT
    assert drive.diagnostics.encoder_faults == 1
    assert drive.feedback_values()["FaultSensor"] == 1
    assert drive.command.brake_engaged  # the safe action (brake) took over


def test_drive_without_a_speed_estimate_or_with_a_consistent_one_keeps_following():
    for motor_velocity in (None, 0.05):
        drive, gw = _following_drive()
        for k in range(1, 200):
            position = 0.3 + 0.05 * k * DT
            _cycle(drive, gw, k, DirectDriveSensors(position, 0.05, motor_velocity))
        assert drive.state is DriveState.ENABLED and drive.diagnostics.encoder_faults == 0


def test_stuck_signal_trips_on_identical_readings_only():
    check = StuckSignal(samples=10)
    assert not any(check.step(50_000.0 + (k % 3)) for k in range(1000))  # a live, noisy reading
    check.reset()
    trips = [check.step(0.0) for _ in range(10)]
    assert trips == [False] * 9 + [True]
    check.reset()
    assert not any(check.step(float("nan")) for _ in range(20))  # NaN is the finiteness check's case


def _following_actuator():
    config = LinearActuatorConfig.from_numbers(0.02, 5.0, 150_000.0, reflected_mass=10_857.0)
    drive = LinearActuatorDrive(load_machine().drive("LA_A"), PROTOCOL, dataclasses.replace(config, stuck_load_cell_samples=10))
    gw = _Gateway("LA_A")
    drive.start(0.0)
    drive.control_step(0.0, LinearActuatorSensors(0.1, 0.0, 50_000.0))
    drive.on_frame(0.0, *gw.enable())
    return drive, gw


@pytest.mark.parametrize("stuck", [True, False])
def test_actuator_latches_a_sensor_fault_on_a_stuck_load_cell(stuck):
    import numpy as np

    rng = np.random.default_rng(0)
    drive, gw = _following_actuator()
    for k in range(1, 100):
        now = k * DT
        drive.on_frame(now, *gw.sync())
        drive.on_frame(now + 0.0002, *gw.setpoint(50_000.0))
        force = 0.0 if stuck and k > 50 else float(np.round(50_000.0 + rng.normal(0.0, 20.0)))
        drive.control_step(now + 0.0005, LinearActuatorSensors(0.1, 0.0, force))
    if stuck:
        assert drive.state is DriveState.FAULT and drive.diagnostics.stuck_load_cell == 1
        assert drive.command.brake_engaged
    else:
        assert drive.state is DriveState.ENABLED and drive.diagnostics.stuck_load_cell == 0


def test_the_simulated_plant_enables_the_stuck_check_only_for_noisy_load_cells():
    from heavylift.virtual_bus.plant.host import PlantHost
    from heavylift.virtual_bus.plant.physics import Plant

    noisy = PlantHost(PROTOCOL, Plant("light", noise=True))
    quiet = PlantHost(PROTOCOL, Plant("light", noise=False))
    assert all(noisy.drives[n].load_cell_check is not None for n in ("LA_A", "LA_B", "LA_J3"))
    assert all(quiet.drives[n].load_cell_check is None for n in ("LA_A", "LA_B", "LA_J3"))
