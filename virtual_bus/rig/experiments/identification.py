"""Figure 11 and Table I: fitting eq. (2) to the observer's estimates on joint 6.

The data are recorded in position mode and go through the controller's own fit
pipeline (`fit_direct_drive_friction`: downsample, drop |qd| < 0.01 rad/s, drop
the learning transient before |qd| first reaches 0.02 rad/s, least squares).

Excitation is designed, not left to chance: the light task's J6 motion is short
and nearly unloaded (J6 carries ~100 N m of gravity at most, so |tau_m| is
mostly the friction itself), which leaves a1 and a3 nearly collinear. The
identification motion is `operators.JointSweeps` on J6: a warm-up leg (J6
breaks out of stiction and the observer converges), then half-sine velocity
sweeps over 0.6 rad, back and forth without stopping, at 0.1 rad/s peak; only
the sweeps after the warm-up are recorded for the fit. The peak is kept low
because at ~0.2 rad/s the current closed loop runs J6 away to the torque limit
(see the report). The light task's data are fitted too, as the paper did.

The motion runs as the machine's commissioning does (`heavylift.virtual_bus.rig.commissioning`):
the first pass from zero, each later one from the last fit, until a pass changes a1..a3 by
less than 0.5 %. Nothing of Table I reaches the controller.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from heavylift.control.friction.fit import PARAM_NAMES, FitOptions, fit_direct_drive_friction, select_fit_points
from heavylift.control.friction.models import DirectDriveFrictionParams, direct_drive_friction_magnitude

from heavylift.virtual_bus.rig.commissioning import CommissionSetup, commission_joint

from . import paper
from .output import md_table, mark, pyplot, save
from .scenarios import RunResult, Scenario

JOINT = 2  # J6 among J4..J6
DOWNSAMPLE = 10  # 1 kHz -> 100 Hz: the observer's 20 ms time constant makes neighbours redundant
FULL_PEAKS, FULL_EXCURSION = (0.1, 0.1, 0.1, 0.1), 0.6  # first leg: warm-up
QUICK_PEAKS, QUICK_EXCURSION = (0.1, 0.1), 0.6
MAX_PASSES = 4  # commissioning passes at most (they stop once converged)


def sweep_scenario(quick: bool, seed: int, **kw) -> Scenario:
    peaks, excursion = (QUICK_PEAKS, QUICK_EXCURSION) if quick else (FULL_PEAKS, FULL_EXCURSION)
    return Scenario("sweeps", "light", "compensated", seed, peaks=peaks, excursion=excursion, **kw)


def scenarios(quick: bool, seed: int) -> list[Scenario]:
    # the identification motion itself is the commissioning's passes (see analyse); the full form
    # also fits the light task's data, the paper's data source, for comparison
    return [] if quick else [Scenario("task", "light", "compensated", seed)]


def fit_run(run: RunResult, truth: DirectDriveFrictionParams | None = paper.TABLE_I_ACTUAL,
            window: tuple[float, float] | None = None) -> dict:
    """Fit joint 6 from a run's position-mode data; compare with `truth` (params)
    and with the friction the plant really applied at the fit points."""
    tr = run.trace
    keep = (tr["mode"] == "position") & (tr["t"] >= run.record_from_s)
    if window is not None:
        keep &= (tr["t"] >= window[0]) & (tr["t"] < window[1])
    t, a_hat, tau, qd = tr["t"][keep], tr["a_hat"][keep, JOINT], tr["motor_torque"][keep, JOINT], tr["qd"][keep, 3 + JOINT]
    true_mag = run.true_friction_magnitude(JOINT)[keep]
    options = FitOptions(downsample=DOWNSAMPLE)
    res = fit_direct_drive_friction(t, a_hat, tau, qd, options)
    out = {"usable": res.usable, "reason": res.reason, "n_points": res.n_points,
           "max_percent_error": res.max_percent_error, "mean_percent_error": res.mean_percent_error,
           "condition_number": res.condition_number, "velocity_span": res.velocity_span,
           "torque_span": res.torque_span, "params": None, "param_errors": None}
    if res.params is None:
        return out
    fitted = res.params.as_array()
    out["params"] = dict(zip(PARAM_NAMES, fitted))
    if truth is not None:
        out["param_errors"] = dict(zip(PARAM_NAMES, (fitted - truth.as_array()) / np.abs(truth.as_array())))
    # the fit points themselves, to compare the model with the truth there
    tf, yf, tauf, qdf = select_fit_points(t, a_hat, tau, qd, options)
    true_f = true_mag[::DOWNSAMPLE][np.isin(t[::DOWNSAMPLE], tf)]
    model = direct_drive_friction_magnitude(res.params, qdf, tauf)
    err_true = 100 * np.abs(model - true_f) / true_f
    out.update(model_vs_truth_max_percent=float(err_true.max()), model_vs_truth_mean_percent=float(err_true.mean()),
               estimate_vs_truth_mean_percent=float(np.mean(100 * np.abs(yf - true_f) / true_f)),
               points={"t": tf, "qd": qdf, "tau": tauf, "a_hat": yf, "true": true_f, "model": model})
    return out


def commission_j6(quick: bool, seed: int) -> dict:
    """J6 commissioned from zero as `heavylift commission friction` does (passes, each from the last
    fit), in fit_run's terms: the final pass's fit, its errors against the plant's truth, its points."""
    peaks, excursion = (QUICK_PEAKS, QUICK_EXCURSION) if quick else (FULL_PEAKS, FULL_EXCURSION)
    done = commission_joint(CommissionSetup(payload="light", seed=seed, joints=(JOINT,), peaks=peaks,
                                            excursion=excursion, max_passes=MAX_PASSES), JOINT)
    final, truth = done.final, done.truth
    out = {"usable": final.usable, "reason": final.reason, "n_points": final.n_points, "params": final.fit,
           "max_percent_error": None if final.max_error is None else 100 * final.max_error,
           "mean_percent_error": None if final.mean_error is None else 100 * final.mean_error,
           "param_errors": None, "passes": [p.report() for p in done.passes], "truth": truth}
    if final.fit is not None and truth is not None:
        out["param_errors"] = {k: (final.fit[k] - truth[k]) / abs(truth[k]) for k in PARAM_NAMES}
        points = final.points
        out.update(model_vs_truth_max_percent=100 * final.truth_max_error,
                   model_vs_truth_mean_percent=100 * final.truth_mean_error,
                   estimate_vs_truth_mean_percent=float(np.mean(100 * np.abs(points["a_hat"] - points["true"])
                                                                / points["true"])),
                   points=points)
    return out


def analyse(runs: dict, out: Path, quick: bool, seed: int) -> dict:
    sweep = commission_j6(quick, seed)
    results = {"actual": sweep["truth"] or dict(zip(PARAM_NAMES, paper.TABLE_I_ACTUAL.as_array())),
               "paper_identified": dict(zip(PARAM_NAMES, paper.TABLE_I_IDENTIFIED)),
               "identification_motion": _strip(sweep), "figures": []}
    if sweep.get("points") is not None:
        results["figures"].append(_figure(out, sweep["points"]).name)
    light = runs.get(Scenario("task", "light", "compensated", seed))
    if light is not None:
        results["light_task"] = _strip(fit_run(light))
    errors = sweep["param_errors"] or {}
    results["specs"] = {
        "a1_a3_within_2pct_ok": bool(errors) and all(abs(errors[k]) <= paper.FIT_PARAM_TOLERANCE for k in ("a1", "a2", "a3")),
        "max_error_ok": sweep["max_percent_error"] is not None and sweep["max_percent_error"] <= paper.FIT_MAX_PERCENT,
        "mean_error_ok": sweep["mean_percent_error"] is not None and sweep["mean_percent_error"] <= paper.FIT_MEAN_PERCENT,
    }
    return results


def _strip(fit: dict) -> dict:
    return {k: v for k, v in fit.items() if k != "points"}


def _figure(out: Path, p: dict) -> Path:
    plt = pyplot()
    fig, (ax, av) = plt.subplots(1, 2, figsize=(11, 4))
    ax.plot(p["t"], p["true"], ".", ms=2, color="k", label="true friction (plant)")
    ax.plot(p["t"], p["a_hat"], ".", ms=2, color="tab:blue", label="observer estimates (fit points)")
    ax.plot(p["t"], p["model"], ".", ms=2, color="tab:orange", label="fitted eq. (2)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("joint 6 friction magnitude (N m)")
    ax.set_title("fitted model vs estimates vs truth (paper fig. 11)")
    ax.legend(fontsize=8, markerscale=5)
    ax.grid(alpha=0.3)
    av.plot(np.abs(p["qd"]), p["a_hat"], ".", ms=2, color="tab:blue", label="estimates")
    av.plot(np.abs(p["qd"]), p["model"], ".", ms=2, color="tab:orange", label="fitted model")
    av.set_xlabel("|joint 6 velocity| (rad/s)")
    av.set_ylabel("friction magnitude (N m)")
    av.legend(fontsize=8, markerscale=5)
    av.grid(alpha=0.3)
    return save(fig, out / "fit_j6.png")


def _fmt(x) -> str:
    return "-" if x is None else (f"{x:.3g}" if abs(x) < 1e-3 else f"{x:.4g}")


def markdown(results: dict) -> str:
    sweep, spec = results["identification_motion"], results["specs"]
    rows = [("actual", *(_fmt(results["actual"][k]) for k in PARAM_NAMES), "-", "-"),
            ("paper identified", *(_fmt(v) for v in results["paper_identified"].values()),
             f"{paper.FIT_MAX_PERCENT} %", f"{paper.FIT_MEAN_PERCENT} %")]
    for label, fit in (("ours, identification motion", sweep), ("ours, light task data", results.get("light_task"))):
        if fit is None:
            continue
        params = fit["params"] or {}
        err = fit["param_errors"] or {}
        rows.append((label, *(f"{_fmt(params.get(k))} ({100 * err[k]:+.1f} %)" if k in err else "-"
                              for k in PARAM_NAMES),
                     f"{fit['max_percent_error']:.2f} %" if fit["params"] else "-",
                     f"{fit['mean_percent_error']:.2f} %" if fit["params"] else "-"))
    text = ("### Fit, joint 6 (figure 11, Table I)\n\n"
            + md_table(("", *PARAM_NAMES, "max error", "mean error"), rows))
    lt = results.get("light_task")
    if lt is not None:
        text += f"\nLight-task data: fit {'usable' if lt['usable'] else 'refused'} ({lt['reason']}).\n"
    if sweep.get("model_vs_truth_mean_percent") is not None:
        text += (f"\nIdentification motion: {sweep['n_points']} fit points, fit {'accepted' if sweep['usable'] else 'refused'}"
                 f" ({sweep['reason']}); model vs the plant's true friction at the fit points: max "
                 f"{sweep['model_vs_truth_max_percent']:.2f} %, mean {sweep['model_vs_truth_mean_percent']:.2f} %; "
                 f"the observer's estimates themselves differ from the true friction by "
                 f"{sweep['estimate_vs_truth_mean_percent']:.2f} % on average.\n")
    checks = [("a1..a3 within 2 % of actual", "within 2 %", mark(spec["a1_a3_within_2pct_ok"])),
              ("max model error at fit points", f"<= {paper.FIT_MAX_PERCENT} %", mark(spec["max_error_ok"])),
              ("mean model error at fit points", f"<= {paper.FIT_MEAN_PERCENT} %", mark(spec["mean_error_ok"]))]
    return text + "\n" + md_table(("spec", "target", "result"), checks)


__all__ = ["analyse", "fit_run", "markdown", "scenarios", "sweep_scenario"]
