"""Beyond the paper (its future work): the same pipeline when the plant's true
friction is not eq. (2), or drifts during the run.

Cases: 'stribeck' (eq. 2 with a breakaway 1.5x the sliding level below
~0.01 rad/s), 'lugre' (dynamic bristle friction with the eq. 2 levels,
breakaway 1.3x, sigma0 1e6 N m/rad, sigma1 1e4 N m s/rad: see
virtual_bus.plant.friction.LuGreParams) and
'drift' (eq. 2 whose Coulomb level ramps +1 %/s with a random walk, viscous
+0.5 %/s). For each: the light task compensated (tracking against the
frictionless and the nominal compensated runs) and the J6 identification
motion (fit against the nominal parameters and against the friction the plant
really applied at the fit points, which is what a feed-forward needs).
"""

from __future__ import annotations

from pathlib import Path

from heavylift.virtual_bus.plant.friction_drift import DriftConfig

from .identification import fit_run, sweep_scenario
from .output import md_table, mm
from .scenarios import Scenario

DRIFT = DriftConfig(coulomb_ramp=0.01, viscous_ramp=0.005, coulomb_walk=0.02)
CASES = {"stribeck": dict(plant_form="stribeck"), "lugre": dict(plant_form="lugre"), "drift": dict(drift=DRIFT)}
QUICK_CASES = ("stribeck",)


def _cases(quick: bool):
    return {k: v for k, v in CASES.items() if not quick or k in QUICK_CASES}


def scenarios(quick: bool, seed: int) -> list[Scenario]:
    out = [sweep_scenario(quick, seed, **kw) for kw in _cases(quick).values()]
    if not quick:
        out += [Scenario("task", "light", "compensated", seed, **kw) for kw in CASES.values()]
        out += [Scenario("task", "light", f, seed) for f in ("none", "compensated")]  # the references
    return out


def analyse(runs: dict, out: Path, quick: bool, seed: int) -> dict:
    results = {"cases": {}, "figures": []}
    if not quick:
        results["reference"] = {f: {"max_m": runs[Scenario("task", "light", f, seed)].max_error_m,
                                    "rms_m": runs[Scenario("task", "light", f, seed)].rms_error_m}
                                for f in ("none", "compensated")}
    for name, kw in _cases(quick).items():
        sweep = runs[sweep_scenario(quick, seed, **kw)]
        case = {"fit": {k: v for k, v in fit_run(sweep).items() if k != "points"}}
        if name == "drift":  # the last third only: does a recent window follow the drift better?
            end = float(sweep.trace["t"][-1])
            case["fit_last_third"] = {k: v for k, v in fit_run(sweep, window=(2 * end / 3, end + 1)).items()
                                      if k != "points"}
        if not quick:
            task = runs[Scenario("task", "light", "compensated", seed, **kw)]
            case["tracking"] = {"max_m": task.max_error_m, "rms_m": task.rms_error_m, "insertion": task.insertion}
        results["cases"][name] = case
    return results


def markdown(results: dict) -> str:
    def pct(x):
        return "-" if x is None else f"{x:.2f} %"

    rows = []
    ref = results.get("reference")
    if ref:
        for f, r in ref.items():
            rows.append(("frictionless (reference)" if f == "none" else "paper friction, compensated (reference)", mm(r["max_m"]), mm(r["rms_m"]), "-", "-", "-", "-"))
    for name, c in results["cases"].items():
        for label, fit in (("", c["fit"]), (" (last third)", c.get("fit_last_third"))):
            if fit is None:
                continue
            err = fit["param_errors"] or {}
            params = ", ".join(f"{k} {100 * v:+.1f} %" for k, v in err.items() if k != "a4") or fit["reason"]
            tr = c.get("tracking") if not label else None
            rows.append((f"{name}{label}", mm(tr["max_m"]) if tr else "-", mm(tr["rms_m"]) if tr else "-",
                         params, pct(fit["mean_percent_error"] if fit["params"] else None),
                         pct(fit.get("model_vs_truth_mean_percent")), "accepted" if fit["usable"] else "refused"))
    return ("### Beyond the paper: other friction forms and drift (light payload, joint 6)\n\n"
            + md_table(("plant friction", "max tracking", "RMS tracking", "fitted vs nominal eq. 2",
                        "fit error vs estimates (mean)", "model vs true friction (mean)", "fit"), rows))


__all__ = ["analyse", "markdown", "scenarios"]
