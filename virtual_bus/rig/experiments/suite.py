"""Runs a selection of experiments: gathers their scenarios, runs each distinct one
once, analyses, and writes results.json, results.md and the figures to one folder."""

from __future__ import annotations

import dataclasses
import pickle
import time
from pathlib import Path

from . import estimator, identification, repeatability, robustness, tracking
from .output import write_json
from .scenarios import run_all

EXPERIMENTS = {  # name -> module with scenarios(quick, seed), analyse(runs, out, quick, seed), markdown(results)
    "tracking": tracking,
    "repeatability": repeatability,
    "estimator": estimator,
    "fit": identification,
    "robustness": robustness,
}


def run_experiments(names, out: Path, *, quick: bool = False, seed: int = 0, jobs: int = 1, log=None,
                    keep_runs: bool = False, sea_state: str = "calm", on_plan=None,
                    plant_friction_file=None, plant_variation=None) -> dict:
    """keep_runs: also pickle the runs (runs.pkl) so the analyses can be redone without re-simulating.
    sea_state: the deck's motion in every run; the analyses see the runs under their own
    (calm) scenarios, since the sea is a condition of the whole suite.
    plant_friction_file, plant_variation: the plant's machine in every run (a FrictionFile, a PlantVariation).
    on_plan(n): told the number of distinct closed-loop runs before the first starts (a progress display)."""
    out.mkdir(parents=True, exist_ok=True)
    wanted = {n: EXPERIMENTS[n].scenarios(quick, seed) for n in names}
    start = time.perf_counter()
    at_sea = {sc: dataclasses.replace(sc, sea_state=sea_state, plant_friction_file=plant_friction_file,
                                      plant_variation=plant_variation) for scs in wanted.values() for sc in scs}
    if on_plan is not None:
        on_plan(len(set(at_sea.values())))  # run_all runs each distinct scenario once
    ran = run_all(list(at_sea.values()), jobs=jobs, log=log)
    runs = {sc: ran[s] for sc, s in at_sea.items()}
    if keep_runs:
        with open(out / "runs.pkl", "wb") as f:
            pickle.dump(runs, f)
    results = {"quick": quick, "seed": seed, "sea_state": sea_state,
               "plant_friction_file": None if plant_friction_file is None else plant_friction_file.where,
               "plant_variation": None if plant_variation is None else plant_variation.as_dict(), "jobs": jobs, "wall_s": time.perf_counter() - start, "experiments": {},
               "runs": {sc.key + ("" if sc.duration_s is None else f"-{sc.duration_s}s"): {"sim_s": r.sim_s, "wall_s": r.wall_s}
                        for sc, r in runs.items()}}
    sections = [f"# heavylift experiments{' (reduced, --quick)' if quick else ''}\n",
                f"Seed {seed}, sea state {sea_state}; {len(ran)} closed-loop runs, {results['wall_s']:.0f} s wall with {jobs} worker(s).\n"]
    for name in names:
        module = EXPERIMENTS[name]
        res = module.analyse(runs, out, quick, seed)
        res["wall_s"] = sum(runs[sc].wall_s for sc in dict.fromkeys(wanted[name]))
        results["experiments"][name] = res
        sections.append(module.markdown(res) + f"\n(closed-loop run time of this experiment: {res['wall_s']:.0f} s wall)\n")
    write_json(out / "results.json", results)
    (out / "results.md").write_text("\n".join(sections))
    return results
