"""A plant nobody tuned against: true friction from a friction file, and a plausible machine drawn from a seed
(virtual_bus/plant/plant_friction.py, variation.py). What the plant applies is read back from MuJoCo and the
friction it realised, and compared with the equations written out here."""

import dataclasses
import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from heavylift.dbc.machine import load_machine
from heavylift.gateway.capture.reader import CaptureReader
from heavylift.gateway.cli import main
from heavylift.gateway.friction_file import (DirectFriction, FrictionFile, FrictionFileError, LinearFriction,
                                              PlantSection, load_friction_file, write_friction_file)
from heavylift.virtual_bus.plant.friction import FrictionConfig, default_eq1, default_eq2
from heavylift.virtual_bus.plant.friction_drift import DriftConfig
from heavylift.virtual_bus.plant.physics import Plant
from heavylift.virtual_bus.plant.plant_friction import build_plant, friction_config, load_plant_friction
from heavylift.virtual_bus.plant.variation import PlantVariation

MACHINE = load_machine()
PLANTS = Path(__file__).parents[2] / "docs" / "plants"
J6 = DirectFriction(a1=7.0, a2=420.0, a3=0.23, a4=-8e-7)  # not Table I's (10, 350, 0.187, -1e-6)


def _eq2_by_hand(qd, tau, p):
    """Eq. (2) written out: -(1 + a1 |qd|) (a2 + a3 |tau| + a4 tau^2) sgn(qd)."""
    return -(1.0 + p.a1 * abs(qd)) * (p.a2 + p.a3 * abs(tau) + p.a4 * tau * tau) * math.copysign(1.0, qd)


def _drive_j6(plant, tau_extra, seconds=1.0):
    """Hold every joint, push J6 with `tau_extra` more; (velocity, motor torque, friction) per step."""
    tau = plant.hold_torques()
    tau[5] += tau_extra
    log, t = [], 0.0
    for _ in range(int(seconds / plant.timestep)):
        plant.step(t, tau)
        t += plant.timestep
        tr = plant.truth()
        log.append((tr.drive_velocity[5], tr.motor_force[5], tr.friction[5]))
    return np.array(log)


def test_the_plant_applies_a_files_friction_and_keeps_the_default_elsewhere():
    ff = FrictionFile(linear={}, direct={"DD_J6": J6})
    plant = build_plant("light", "paper", friction_file=ff, noise=False)
    v, tau, fr = _drive_j6(plant, tau_extra=1000.0).T
    moving = np.abs(v) > 0.02
    assert moving.sum() > 100
    expected = [_eq2_by_hand(a, b, J6) for a, b in zip(v[moving], tau[moving])]
    np.testing.assert_allclose(fr[moving], expected, rtol=1e-3)
    # ... and not the default's (the two differ by far more than the tolerance here)
    default = [_eq2_by_hand(a, b, default_eq2()["DD_J6"]) for a, b in zip(v[moving], tau[moving])]
    assert np.min(np.abs(np.array(default) - fr[moving]) / np.abs(fr[moving])) > 0.05
    cfg = plant.friction.config
    assert cfg.direct["DD_J4"] == default_eq2()["DD_J4"] and cfg.linear == default_eq1()
    assert cfg.form == "paper"


def test_a_files_eq1_has_its_own_defaults_and_the_plant_section_overrides_the_form(tmp_path):
    ff = FrictionFile(linear={"LA_J3": LinearFriction(a1=0.01, a2=700.0, a3=9e3)}, direct={},
                      plant=PlantSection(form="stribeck", stribeck={"static_ratio": 1.7},
                                         drift={"coulomb_walk": 0.01}))
    cfg = friction_config("paper", ff)
    p = cfg.linear["LA_J3"]
    assert (p.a1, p.a2, p.a3, p.b1, p.b2, p.b3) == (0.01, 700.0, 9e3, 1.0, 0.0, 0.0)  # b2 = 0: no shaping
    assert cfg.linear["LA_A"] == default_eq1()["LA_A"]
    assert cfg.form == "stribeck" and cfg.stribeck.static_ratio == 1.7 and cfg.stribeck.v_stribeck == 0.01
    assert cfg.drift == DriftConfig(coulomb_walk=0.01)
    # without a form in the file the run's form stays
    assert friction_config("lugre", FrictionFile({}, {"DD_J6": J6})).form == "lugre"
    assert friction_config("none", FrictionFile({}, {}, PlantSection())).form == "none"
    # ... and a frictionless run (--friction none: the reference of the friction cases) stays frictionless
    assert friction_config("none", ff).form == "none"


@pytest.mark.parametrize("text, message", [
    ('[plant.lugre]\nsigma2 = 1.0\n', r"plant.lugre.sigma2: unknown key; expected \['sigma0', 'sigma1'"),
    ('[plant.stribeck]\nv_stribeck = 0.0\n', r"plant.stribeck.v_stribeck: expected a number > 0, got 0.0"),
    ('[plant.lugre]\nsigma1 = -1.0\n', r"plant.lugre.sigma1: expected a number >= 0"),
    ('[plant.drift]\nmin_scale = 1.2\n', r"plant.drift: expected min_scale <= 1 <= max_scale"),
])
def test_a_bad_plant_table_is_one_line_naming_file_and_key(tmp_path, text, message):
    path = tmp_path / "plant.toml"
    path.write_text(text)
    load_friction_file(path, MACHINE)  # the format is right: the plant's rules find these
    with pytest.raises(FrictionFileError, match=message) as info:
        load_plant_friction(path, MACHINE)
    assert str(info.value).startswith(str(path)) and "\n" not in str(info.value)


@pytest.mark.parametrize("name", ["eq2_shifted", "stribeck", "lugre", "drift"])
def test_the_example_plants_load(name):
    ff = load_plant_friction(PLANTS / f"{name}.toml", MACHINE)
    cfg = friction_config("paper", ff)
    assert cfg.form == {"stribeck": "stribeck", "lugre": "lugre"}.get(name, "paper")
    if name == "eq2_shifted":  # J4-J6 levels and slopes 15-25 % off the defaults
        for drive in ("DD_J4", "DD_J5", "DD_J6"):
            for key in ("a1", "a2", "a3", "a4"):
                ratio = getattr(cfg.direct[drive], key) / getattr(default_eq2()[drive], key)
                assert 0.15 <= abs(ratio - 1.0) <= 0.25, (drive, key, ratio)
    if name == "drift":
        assert cfg.drift is not None and cfg.drift.coulomb_ramp < 0


# -- the plausible machine ------------------------------------------------------------------------

def test_variation_factors_are_in_their_bounds_and_a_function_of_their_seed_alone():
    draws = [PlantVariation.draw(s, MACHINE) for s in range(40)]
    assert PlantVariation.draw(3, MACHINE) == draws[3] and hash(PlantVariation.draw(3)) == hash(draws[3])
    assert len({d.payload_mass for d in draws}) == 40  # each seed its own machine
    for d in draws:
        assert 0.95 <= d.payload_mass <= 1.05 and 0.9 <= d.stiffness <= 1.1
        factors = dict(d.friction)
        assert set(factors) == set(MACHINE.drive_names)
        for drive in MACHINE.drives:
            assert len(factors[drive.name]) == (3 if drive.kind == "linear_actuator" else 4)
            assert all(0.7 <= f <= 1.3 for f in factors[drive.name])
    every = np.array([f for d in draws for _, fs in d.friction for f in fs])
    assert every.min() < 0.75 and every.max() > 1.25  # the whole +-30 % is used
    # recorded by name
    record = draws[3].as_dict()
    assert record["seed"] == 3 and record["friction"]["DD_J6"]["a4"] == dict(draws[3].friction)["DD_J6"][3]
    assert set(record["friction"]["LA_A"]) == {"a1", "a2", "a3"}
    json.dumps(record)


def test_variation_scales_every_level_and_keeps_signs():
    var = PlantVariation.draw(5, MACHINE)
    cfg = var.apply_friction(FrictionConfig())
    for name, fs in var.friction:
        params, nominal = (cfg.linear, default_eq1()) if len(fs) == 3 else (cfg.direct, default_eq2())
        for key, f in zip(("a1", "a2", "a3", "a4"), fs):
            assert getattr(params[name], key) == getattr(nominal[name], key) * f
        assert params[name].a2 > 0
    assert cfg.direct["DD_J6"].a4 < 0  # Table I's negative a4 stays negative
    assert cfg.linear["LA_A"].b2 == default_eq1()["LA_A"].b2  # the shaping is not a level: kept


def _flex_joints(model):
    return [j for j in range(model.njnt) if model.joint(j).name.startswith(MACHINE.model.flex_prefix)]


@pytest.mark.parametrize("payload", ["heavy", "light"])
def test_the_varied_plant_has_the_drawn_payload_mass_stiffness_and_friction(payload):
    var = PlantVariation.draw(11, MACHINE)
    nominal = Plant(payload, friction="paper", noise=False)
    varied = build_plant(payload, "paper", variation=var, noise=False)
    body = nominal.model.body(MACHINE.model.payload_body).id
    assert varied.model.body_mass[body] == pytest.approx(nominal.model.body_mass[body] * var.payload_mass, rel=1e-12)
    np.testing.assert_allclose(varied.model.body_inertia[body], nominal.model.body_inertia[body] * var.payload_mass,
                               rtol=1e-12)
    flex = _flex_joints(varied.model)
    assert flex, "the model has flex joints"
    np.testing.assert_allclose(varied.model.jnt_stiffness[flex], nominal.model.jnt_stiffness[flex] * var.stiffness,
                               rtol=1e-12)
    others = [j for j in range(varied.model.njnt) if j not in flex]
    np.testing.assert_array_equal(varied.model.jnt_stiffness[others], nominal.model.jnt_stiffness[others])
    # the varied machine sits in its own equilibrium: spring balances gravity at the flex dofs
    d = varied.data
    mujoco.mj_forward(varied.model, d)
    f = varied.flex_dof
    np.testing.assert_allclose(d.qfrc_passive[f] - d.qfrc_bias[f], 0.0, atol=1e-3 * np.abs(d.qfrc_bias[f]).max())
    assert not np.allclose(varied.data.qpos[varied.flex_qpos], nominal.data.qpos[nominal.flex_qpos], rtol=1e-6)
    # the friction it applies is the varied one
    fs = dict(var.friction)["DD_J6"]
    j6 = default_eq2()["DD_J6"]
    expected_params = DirectFriction(*(getattr(j6, k) * f for k, f in zip(("a1", "a2", "a3", "a4"), fs)))
    assert varied.friction.config.direct["DD_J6"] == dataclasses.replace(j6, **dataclasses.asdict(expected_params))
    if payload == "light":
        v, tau, fr = _drive_j6(varied, tau_extra=1200.0).T
        moving = np.abs(v) > 0.02
        assert moving.sum() > 100
        np.testing.assert_allclose(fr[moving], [_eq2_by_hand(a, b, expected_params) for a, b in
                                                zip(v[moving], tau[moving])], rtol=1e-3)


def test_a_varied_heavy_plant_held_by_its_drives_stays_at_rest_and_reads_its_own_weight():
    # Frictionless, so nothing but the hold forces keeps it still: a plant placed or balanced for the
    # nominal payload would sag here. As built (its nominal pose) and placed at the task's start, as a run is.
    from heavylift.virtual_bus.plant.tasks import TASKS

    var = dataclasses.replace(PlantVariation.draw(4, MACHINE), stiffness=1.0)
    weights = []
    for variation, start_q in ((None, None), (var, None), (None, TASKS["heavy"]().start_q), (var, TASKS["heavy"]().start_q)):
        plant = build_plant("heavy", "none", variation=variation, noise=False)
        if start_q is not None:
            plant.set_state(np.array(start_q))
        tau = plant.hold_torques()
        p0 = plant.truth().payload_pos.copy()
        t, ft = 0.0, []
        for _ in range(500):  # 0.5 s of HOLD
            plant.step(t, tau)
            t += plant.timestep
            tr = plant.truth()
            ft.append(np.linalg.norm(tr.ft_wrench[:3]))
        assert np.abs(tr.qd).max() < 1e-5
        assert np.linalg.norm(tr.payload_pos - p0) < 1e-6
        assert np.ptp(ft) < 1.0  # no growing F/T reading (N)
        weights.append(ft[-1])
    assert weights[1] / weights[0] == pytest.approx(var.payload_mass, rel=1e-4)
    assert weights[3] / weights[2] == pytest.approx(var.payload_mass, rel=1e-4)


def test_the_variation_composes_with_a_file_and_leaves_the_runs_random_streams_alone(tmp_path):
    ff = FrictionFile({}, {"DD_J6": J6}, PlantSection(drift={"coulomb_walk": 0.05, "viscous_walk": 0.05}))
    var = PlantVariation.draw(2, MACHINE)
    cfg = friction_config("paper", ff, var)
    assert cfg.direct["DD_J6"].a2 == J6.a2 * dict(var.friction)["DD_J6"][1]  # on top of the file
    # the drift's random walk comes from the run's seed: the same with and without the variation
    walks = []
    for variation in (None, var):
        plant = build_plant("light", "paper", friction_file=ff, variation=variation, seed=9, noise=True)
        tau = plant.hold_torques()
        t = 0.0
        for _ in range(600):
            plant.step(t, tau)
            t += plant.timestep
        walks.append(plant.friction.drift.coulomb.copy())
    assert not np.all(walks[0] == 1.0)
    np.testing.assert_array_equal(walks[0], walks[1])


def test_sim_with_a_plant_file_and_a_variation_runs_and_records_them(tmp_path, capsys):
    out = tmp_path / "run"
    argv = ["sim", "--payload", "light", "--plant-friction", str(PLANTS / "eq2_shifted.toml"),
            "--plant-variation", "3", "--duration", "1", "--out", str(out), "--no-plot", "--progress", "none"]
    assert main(argv) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["plant_friction_file"] == str(PLANTS / "eq2_shifted.toml")
    assert summary["plant_variation"] == json.loads(json.dumps(PlantVariation.draw(3).as_dict()))
    assert summary["cycles"] == 1000 and summary["tracking_ok"]
    with CaptureReader(out / "capture.mcap") as reader:
        run = json.loads(reader.metadata()["run"]["json"])
    assert run["plant_variation"]["seed"] == 3 and run["plant_friction_file"].endswith("eq2_shifted.toml")


def test_a_written_plant_file_drives_the_plant_bit_for_bit(tmp_path):
    """The file the commissioning writes and the plant reads are one format: writing the plant's own
    defaults and reading them back gives the same plant friction as no file at all."""
    ff = FrictionFile({n: LinearFriction(**dataclasses.asdict(p)) for n, p in default_eq1().items()},
                      {n: DirectFriction(**dataclasses.asdict(p)) for n, p in default_eq2().items()})
    path = write_friction_file(tmp_path / "defaults.toml", ff)
    assert friction_config("paper", load_plant_friction(path, MACHINE)) == FrictionConfig()
