"""The reduced experiments: files written, and the behaviour the paper reports."""

import json

import numpy as np
import pytest

from heavylift.gateway.cli import build_parser
from heavylift.virtual_bus.plant.physics import Plant
from heavylift.virtual_bus.rig.experiments import paper
from heavylift.virtual_bus.rig.experiments.operators import JointSweeps, RepeatedMoves
from heavylift.virtual_bus.rig.experiments.output import write_json
from heavylift.virtual_bus.rig.experiments.repeatability import spread


def test_results_files_are_valid_and_name_existing_figures(quick_results):
    out, results = quick_results
    data = json.loads((out / "results.json").read_text())
    assert set(data["experiments"]) == {"tracking", "repeatability", "estimator", "fit", "robustness"}
    figures = [f for e in data["experiments"].values() for f in e.get("figures", [])]
    assert len(figures) >= 4
    for name in figures:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (out / "results.md").read_text()
    assert "Table I" in md and "| actual |" in md and ("PASS" in md or "FAIL" in md)


def test_compensation_beats_no_compensation_in_tracking(quick_results):
    light = quick_results[1]["experiments"]["tracking"]["payloads"]["light"]
    cases = light["cases"]
    assert cases["uncompensated"]["rms_m"] > cases["compensated"]["rms_m"]
    assert light["uncompensated_worse_ok"]
    # The experiments run the machine uncommissioned: the observer learns from zero, inside the
    # spec but several times frictionless (the light task 6.9 against 1.4 mm). Commissioned, it
    # tracks within 1.25x of frictionless (tests/closed_loop/test_commissioned.py).
    assert cases["compensated"]["max_m"] < paper.TRACKING_SPEC_M
    assert cases["compensated"]["max_m"] < 0.2 * cases["uncompensated"]["max_m"]


def test_observer_converges_toward_true_friction_while_moving(quick_results):
    est = quick_results[1]["experiments"]["estimator"]
    assert est["moving_points"] > 500
    # a_hat starts at 0 and must close in on the truth, not just sit near it by chance
    assert est["converged_median_rel_error"] < est["early_median_rel_error"]
    assert est["converged_median_rel_error"] < 0.1


def test_fit_identifies_j6_from_zero_as_well_as_the_paper_did(quick_results):
    """J6 commissioned from zero. Unloaded, its |tau| spans a few hundred N m, where a3 trades off
    against an unresolved a4 (docs/commissioning.md): a1 and a2 are held to the paper's 2 %, a3 to
    the paper's own Table I identification (0.182 against 0.187, 2.7 %), and the model to the
    plant's true friction at the fit points. The loaded J4 meets 2 % on a1..a3
    (tests/commissioning)."""
    fit = quick_results[1]["experiments"]["fit"]
    sweep = fit["identification_motion"]
    errors = sweep["param_errors"]
    assert errors is not None, sweep["reason"]
    for name in ("a1", "a2"):
        assert abs(errors[name]) <= paper.FIT_PARAM_TOLERANCE, (name, errors)
    paper_a3 = abs(paper.TABLE_I_IDENTIFIED[2] / paper.TABLE_I_ACTUAL.a3 - 1)
    assert abs(errors["a3"]) <= paper_a3, errors
    assert sweep["model_vs_truth_max_percent"] < 1.0 and sweep["model_vs_truth_mean_percent"] < 0.2


def test_repeatability_reports_endpoints_after_settling(quick_results):
    rep = quick_results[1]["experiments"]["repeatability"]
    for case in rep["cases"].values():
        ends = np.asarray(case["endpoints_m"])
        assert ends.shape == (1, 3)
        assert 0 < case["max_radius"] < 0.05  # back near home, not lost


def test_robustness_fits_a_stribeck_plant(quick_results):
    fit = quick_results[1]["experiments"]["robustness"]["cases"]["stribeck"]["fit"]
    assert fit["params"] is not None, fit["reason"]
    assert fit["model_vs_truth_mean_percent"] < 10


def test_spread_statistics():
    offsets = np.array([[0.01, 0.0, 0.0], [-0.01, 0.0, 0.0], [0.0, 0.02, 0.0]])
    s = spread(offsets)
    assert s["max_radius"] == pytest.approx(0.02)
    assert s["mean_offset_norm"] == pytest.approx(np.linalg.norm([0.0, 0.02 / 3, 0.0]))
    assert s["std"][0] == pytest.approx(np.std([0.01, -0.01, 0.0]))


def test_operators_are_seeded_and_return_home():
    plant = Plant("heavy", friction="none", noise=False)
    a = RepeatedMoves(plant, (0.3, 0.25, 0.1, -0.25, -0.3, 0.1), np.random.default_rng(5), 3)
    b = RepeatedMoves(plant, (0.3, 0.25, 0.1, -0.25, -0.3, 0.1), np.random.default_rng(5), 3)
    assert a.moves == b.moves and len(a.sample_times) == 4
    # integrate the commanded twist: each move comes back to where it started
    dt = 1e-3
    path = sum(a.twist(k * dt)[:3] * dt for k in range(int(a.duration_s / dt)))
    assert np.linalg.norm(path) < 1e-4
    sweeps = JointSweeps(plant, (-0.3, 0.3, 0.2, -0.4, 0.4, -0.5), 5, (0.2, 0.1), excursion=1.0)
    travel = sum(sweeps.rate(k * dt) * dt for k in range(int(sweeps.duration_s / dt)))
    assert travel == pytest.approx(0.0, abs=1e-3)  # +1 rad then -1 rad
    peak = max(abs(sweeps.rate(k * dt)) for k in range(int(sweeps.duration_s / dt)))
    assert peak == pytest.approx(0.2, rel=1e-3)


def test_json_writer_makes_nan_null(tmp_path):
    path = write_json(tmp_path / "r.json", {"x": np.float64("nan"), "y": np.arange(2)})
    assert json.loads(path.read_text()) == {"x": None, "y": [0, 1]}


def test_cli_registers_experiment():
    args = build_parser().parse_args(["experiment", "fit", "--quick"])
    assert args.which == "fit" and args.quick and callable(args.handler)


def test_cli_names_every_experiment_of_the_suite():
    from heavylift.virtual_bus.commands.experiment import CHOICES
    from heavylift.virtual_bus.rig.experiments.suite import EXPERIMENTS

    assert CHOICES["all"] == tuple(EXPERIMENTS)
