"""The seams the fault campaigns inject through (virtual_bus/plant/seams.py): a filter on
the sensor path, a tap on each drive's bus connection, a filter on the plant side's
transmit; and the campaigns' hooks using them instead of patching objects."""

from __future__ import annotations

import ast
import inspect

import numpy as np
import pytest

from heavylift.virtual_bus.rig.faults import hooks
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation


@pytest.fixture
def build():
    """Make a simulation 20 cycles after power-up, with the frames on its buses from then on."""
    made = []

    def make(noise: bool = True):
        seen: list = []
        sim = Simulation(SimSetup(payload="light", seed=0, noise=noise), None,
                         frame_sink=lambda bus, msg: seen.append((bus, msg.arbitration_id, bytes(msg.data))))
        made.append(sim)
        sim.start()
        for _ in range(20):
            sim.step_cycle()
        seen.clear()
        return sim, seen

    yield make
    for sim in made:
        sim.close()


def frame_id(sim, name: str) -> int:
    return sim.protocol.by_name(name).frame_id


def patched(obj) -> dict:
    """What was put on the object itself (a compiled class has no instance dict: nothing can be)."""
    return getattr(obj, "__dict__", {})


def test_sensor_filters_alter_what_the_host_reads_and_come_out_again(build):
    sim, _ = build(noise=False)
    calls = []

    def offset(now, sample):
        calls.append(now)
        sample.q[4] += 0.5
        return sample

    t = sim.plant.time
    plain = sim.host.read_sensors(t).q[4]
    sim.host.sensor_filters.append(offset)
    assert sim.host.read_sensors(t).q[4] == pytest.approx(plain + 0.5)
    calls.clear()
    sim.step_cycle()
    assert calls and calls[0] == pytest.approx(sim.host.sample.t)  # the cycle's readings pass the filter
    sim.host.sensor_filters.remove(offset)
    calls.clear()
    sim.step_cycle()
    assert not calls
    assert sim.host.read_sensors(sim.plant.time).q[4] == pytest.approx(sim.plant.read_sensors(sim.plant.time).q[4])


def test_sensor_tamper_is_a_filter_and_patches_nothing(build):
    sim, _ = build()
    tamper = hooks.SensorTamper(sim, "q", 4, "freeze", seed=0)
    tamper.install()
    assert sim.host.sensor_filters == [tamper] and "read_sensors" not in patched(sim.plant)
    frozen = sim.host.read_sensors(sim.plant.time).q[4]
    for _ in range(5):
        sim.step_cycle()
        assert sim.host.sample.q[4] == frozen and sim.host.sample.qd[4] == 0.0
    tamper.remove()
    assert sim.host.sensor_filters == []
    tamper.remove()  # twice is harmless


def test_a_muted_drive_hears_and_sends_nothing_and_answers_again_when_unmuted(build):
    sim, seen = build()
    drive = sim.host.drives["DD_J5"]
    fb, hb = frame_id(sim, "FB_DD_J5"), frame_id(sim, "HB_DD_J5")
    hooks.mute_drive(sim, "DD_J5")
    assert "on_frame" not in patched(drive) and "poll" not in patched(drive)
    cycle = drive.sync_cycle
    for _ in range(250):  # longer than a heartbeat period
        sim.step_cycle()
    ids = {i for _, i, _ in seen}
    assert fb not in ids and hb not in ids
    assert frame_id(sim, "FB_DD_J4") in ids  # the other drives carry on
    assert drive.sync_cycle == cycle  # it heard no SYNC
    hooks.unmute_drive(sim, "DD_J5")
    assert sim.host.drive_taps["DD_J5"] == []
    seen.clear()
    sim.step_cycle()
    sim.step_cycle()
    assert fb in {i for _, i, _ in seen} and drive.sync_cycle > cycle


def test_drive_taps_filter_what_one_drive_sends(build):
    sim, seen = build()
    fb = frame_id(sim, "FB_LA_A")

    class DropFeedback:
        def hears(self, now, frame_id, data):
            return True

        def sends(self, now, frames):
            return [f for f in frames if f.frame_id != fb]

    sim.host.drive_taps["LA_A"].append(DropFeedback())
    cycle = sim.host.drives["LA_A"].sync_cycle
    for _ in range(5):
        sim.step_cycle()
    assert fb not in {i for _, i, _ in seen}
    assert sim.host.drives["LA_A"].sync_cycle == cycle + 5  # it still hears SYNC


def test_transmit_filters_see_the_plant_sides_frames_with_the_bus_time(build):
    sim, seen = build()
    imu = frame_id(sim, "IMU_ACCEL")
    times = []

    def drop_imu(now, frames):
        times.append(now)
        return [(bus, f) for bus, f in frames if f.frame_id != imu]

    sim.transmit_filters.append(drop_imu)
    sim.step_cycle()
    assert imu not in {i for _, i, _ in seen} and times[0] == pytest.approx(sim.network.now, abs=1e-3)
    sim.transmit_filters.remove(drop_imu)
    seen.clear()
    sim.step_cycle()
    assert imu in {i for _, i, _ in seen}


def test_frozen_frames_repeat_the_last_frame_byte_for_byte(build):
    sim, seen = build()
    imu = frame_id(sim, "IMU_ACCEL")
    frozen = hooks.FrozenFrames(sim, [imu])
    assert sim.transmit_filters == [frozen]
    sim.step_cycle()
    frozen.frozen = True
    seen.clear()
    for _ in range(3):
        sim.step_cycle()
    payloads = [data for _, i, data in seen if i == imu]
    assert len(payloads) == 3 and len(set(payloads)) == 1 and frozen.first_strike is not None
    frozen.remove()
    assert sim.transmit_filters == []
    seen.clear()
    sim.step_cycle()
    sim.step_cycle()
    assert len({data for _, i, data in seen if i == imu}) == 2


def _patches(tree: ast.AST) -> list[str]:
    """Assignments to another object's private attribute, or of a function to another
    object's attribute, and reflection that does the same (setattr, __dict__)."""
    functions = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)}
    found = []
    for node in ast.walk(tree):
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AugAssign | ast.AnnAssign) else []
        for target in targets:
            if isinstance(target, ast.Attribute) and not (isinstance(target.value, ast.Name) and target.value.id == "self"):
                value = getattr(node, "value", None)
                if target.attr.startswith("_"):
                    found.append(f"line {node.lineno}: assigns {ast.unparse(target)}")
                elif isinstance(value, ast.Lambda) or (isinstance(value, ast.Name) and value.id in functions):
                    found.append(f"line {node.lineno}: replaces {ast.unparse(target)} with a function")
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("setattr", "delattr"):
            found.append(f"line {node.lineno}: {node.func.id}")
        if isinstance(node, ast.Attribute) and node.attr == "__dict__":
            found.append(f"line {node.lineno}: __dict__")
    return found


def test_the_hooks_patch_no_object():
    assert _patches(ast.parse(inspect.getsource(hooks))) == []
    # the check itself sees what the old hooks did
    old = "def mute(sim):\n    sim.host.drives['x'].poll = lambda now: []\n    sim._send = send\n    del sim.plant.__dict__['read_sensors']\n"
    assert len(_patches(ast.parse(old))) == 3


def test_contact_force_acts_on_the_payload_body(build):
    sim, _ = build()
    contact = hooks.ContactForce(sim, (0.0, 0.0, 300.0))
    assert contact.body == sim.plant.payload_body
    contact.active = True
    contact(sim)
    np.testing.assert_array_equal(sim.plant.data.xfrc_applied[sim.plant.payload_body], [0, 0, 300, 0, 0, 0])
