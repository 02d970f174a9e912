"""Short form of every fault campaign: each fault is injected into the closed loop and judged by its rule.

Every fault runs on its own light-payload simulation, warmed up from power-on
(0.8 s: enabled, maneuvering), so each costs about its warm-up plus its own
0.5-2 s of simulated time. The rules (virtual_bus/rig/faults/rules.py): detected in
time by an expected detector, no motion beyond 2.5 cm before detection or while
held, back to normal operation after clearing, and every frame handed to the
MCAP capture is in the file together with a record of the fault.
"""

import pytest

from heavylift.virtual_bus.rig.faults.campaign import Campaign
from heavylift.virtual_bus.rig.faults.catalog import FAMILIES, campaign

SEED = 0
SHORT = [f for name in FAMILIES for f in campaign(name, short=True)]


@pytest.fixture(scope="module")
def runner(tmp_path_factory):
    c = Campaign(SEED, out=tmp_path_factory.mktemp("faults"), capture=True)
    yield c
    c.close()


def test_the_short_form_covers_every_family_of_the_issue():
    families = {f.family for f in SHORT}
    assert families == set(FAMILIES)
    names = {f.name for f in SHORT}
    for needed in ("drop-setpoint-p1", "drive-stops-answering", "drive-faults", "load-cell-fails", "encoder-freezes",
                   "encoder-noisy", "bus-off-gateway", "bus-off-drive", "id-collision", "corrupt-setpoint",
                   "replay-setpoint", "estop-1", "gateway-restart", "contact-while-adapting"):
        assert needed in names


@pytest.mark.parametrize("fault", SHORT, ids=[f.name for f in SHORT])
def test_fault_meets_its_rule(runner, fault):
    r = runner.run(fault)
    assert r.capture_frames > 0 and r.capture_read_back == r.capture_frames
    assert r.capture_fault_records >= 2
    assert r.passed, f"{fault.name}: {'; '.join(r.failures)} (detected by {r.detected_by}, reaction {r.reaction})"


def test_campaign_is_seeded():
    """The same seed gives the same injection moment and the same outcome, whatever runs before."""
    fault = next(f for f in campaign("drives", short=True) if f.name == "drive-faults")
    other = next(f for f in campaign("drives", short=True) if f.name == "load-cell-fails")
    a, b = Campaign(3, capture=False), Campaign(3, capture=False)
    a.run(other)  # a fault before it in one campaign only: the moment must not depend on it
    ra, rb = a.run(fault), b.run(fault)
    assert ra.injected_at_s == rb.injected_at_s
    assert ra.detection_time_s == rb.detection_time_s and ra.max_tracking_error_m == rb.max_tracking_error_m
    assert Campaign(4, capture=False).offset(fault) != a.offset(fault)


def test_command_registers_without_the_simulation_stack():
    """`heavylift faults` and `heavylift soak` add their parsers without importing MuJoCo (--help stays quick)."""
    import subprocess
    import sys

    code = ("import argparse, sys; from heavylift.virtual_bus.commands import faults, soak; p = argparse.ArgumentParser(); "
            "s = p.add_subparsers(); faults.register(s); soak.register(s); "
            "print('mujoco' in sys.modules, 'heavylift.virtual_bus.rig.runner' in sys.modules, 'heavylift.virtual_bus.medium' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.split() == ["False", "False", "False"], out.stderr


def test_stated_times_bound_by_the_arms_dynamics_stretch_for_the_heavy_payload():
    """The frozen-encoder and contact times follow the position loop and the flex mode; the
    others (cycles, frames, watchdogs) are the same for both payloads."""
    light = {f.name: f.rule.deadline_s for f in campaign("all", payload="light")}
    heavy = {f.name: f.rule.deadline_s for f in campaign("all", payload="heavy")}
    assert light.keys() == heavy.keys()
    assert heavy["encoder-freezes"] == pytest.approx(0.15 * 0.9 / 0.5)  # position-loop bandwidth 0.9 / 0.5 Hz
    assert heavy["contact-while-adapting"] == pytest.approx(0.03 * 9.0 / 5.0)  # structural mode 9 / 5 Hz
    assert {n for n in light if light[n] != heavy[n]} == {"encoder-freezes", "contact-while-adapting"}
    with pytest.raises(ValueError, match="unknown payload 'medium'; expected one of heavy, light, none"):
        campaign("contact", payload="medium")
