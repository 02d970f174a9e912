"""Figures 7 and 8: payload tracking error over the representative tasks.

Per payload three runs (frictionless plant, paper friction uncompensated, paper
friction compensated); max and RMS error while maneuvering (position mode, the
runner's `maneuver_errors`) and the insertion result of each.
"""

from __future__ import annotations

from pathlib import Path


from heavylift.virtual_bus.plant.tasks import TASKS

from . import paper
from .output import md_table, mark, mm, pyplot, save
from .scenarios import Scenario

CASES = ("none", "uncompensated", "compensated")
COLORS = {"none": "tab:green", "uncompensated": "tab:red", "compensated": "tab:blue"}
# Reduced form: the light task's first segment (motion from 0.5 s to 6.5 s) and its stop.
# It holds the full task's worst moments of the compensated run (2.8 s, the first move's
# J4 and J5 starts) and of the frictionless one (6.55 s, the stop), so its compensated /
# frictionless ratio is the full task's (1.09x). At 3.5 s it ended before the frictionless
# run's worst moment and read 1.107x.
QUICK_S = 7.0


def payloads(quick: bool) -> tuple[str, ...]:
    return ("light",) if quick else ("heavy", "light")


def scenarios(quick: bool, seed: int) -> list[Scenario]:
    return [Scenario("task", p, f, seed, duration_s=QUICK_S if quick else None)
            for p in payloads(quick) for f in CASES]


def analyse(runs: dict, out: Path, quick: bool, seed: int) -> dict:
    results = {"figures": [], "payloads": {}}
    for payload in payloads(quick):
        by_case = {f: runs[Scenario("task", payload, f, seed, duration_s=QUICK_S if quick else None)] for f in CASES}
        results["figures"].append(_figure(out, payload, by_case).name)
        cases = {}
        for f, r in by_case.items():
            ins = r.insertion if not quick else None
            cases[f] = {"max_m": r.max_error_m, "rms_m": r.rms_error_m, "sim_s": r.sim_s, "wall_s": r.wall_s,
                        "insertion": ins}
        none, unc, comp = (cases[f] for f in CASES)
        tol = paper.INSERTION_TOLERANCE_M[payload]
        ins = comp["insertion"]
        results["payloads"][payload] = {
            "cases": cases,
            "spec_max_ok": bool(comp["max_m"] < paper.TRACKING_SPEC_M),
            "within_frictionless_ok": bool(comp["max_m"] <= (1 + paper.FRICTIONLESS_MARGIN) * none["max_m"]),
            "compensated_over_frictionless": comp["max_m"] / none["max_m"],
            "uncompensated_over_compensated_max": unc["max_m"] / comp["max_m"],
            "uncompensated_over_compensated_rms": unc["rms_m"] / comp["rms_m"],
            "uncompensated_worse_ok": bool(unc["max_m"] > paper.CLEARLY_WORSE * comp["max_m"]
                                           and unc["rms_m"] > paper.CLEARLY_WORSE * comp["rms_m"]),
            "insertion_ok": None if ins is None else bool(ins["inserted"] and ins["lateral_m"] <= tol),
            "insertion_tolerance_m": tol,
        }
    return results


def _figure(out: Path, payload: str, by_case: dict) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 4))
    for f, r in by_case.items():
        t = r.trace["t"]
        ax.plot(t, r.trace["tracking_error"] * 1000, lw=0.8, color=COLORS[f],
                label=f"{f}: max {r.max_error_m * 1000:.1f} mm, RMS {r.rms_error_m * 1000:.1f} mm")
    spec = TASKS[payload]()
    ax.axvline(spec.insertion_start_s, color="tab:gray", lw=1, ls=":", label="insertion starts")
    ax.axhline(paper.TRACKING_SPEC_M * 1000, color="tab:red", lw=1, ls="--", label="2.5 cm specification")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("payload tracking error (mm)")
    ax.set_title(f"{payload} payload, representative task (paper fig. {7 if payload == 'heavy' else 8})")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    return save(fig, out / f"tracking_{payload}.png")


def markdown(results: dict) -> str:
    rows = []
    for payload, p in results["payloads"].items():
        for f, c in p["cases"].items():
            ins = c["insertion"]
            ins_text = "-" if ins is None else (f"{'inserted' if ins['inserted'] else 'NOT inserted'}, "
                                                f"lateral {mm(ins['lateral_m'])}")
            rows.append((payload, f, mm(c["max_m"]), mm(c["rms_m"]), ins_text))
    text = "### Tracking (figures 7, 8)\n\n" + md_table(("payload", "case", "max (maneuvering)", "RMS", "insertion"), rows)
    checks = []
    for payload, p in results["payloads"].items():
        checks += [
            (payload, "compensated max < 2.5 cm", "< 2.5 cm", mm(p["cases"]["compensated"]["max_m"]), mark(p["spec_max_ok"])),
            (payload, "compensated within 10 % of frictionless", "<= 1.10",
             f"{p['compensated_over_frictionless']:.2f}x", mark(p["within_frictionless_ok"])),
            (payload, "uncompensated clearly worse (max / RMS ratio)", f">= {paper.CLEARLY_WORSE:.1f}x",
             f"{p['uncompensated_over_compensated_max']:.2f}x / {p['uncompensated_over_compensated_rms']:.2f}x",
             mark(p["uncompensated_worse_ok"])),
            (payload, "insertion within tolerance (compensated)", mm(p["insertion_tolerance_m"]),
             "-" if p["cases"]["compensated"]["insertion"] is None
             else mm(p["cases"]["compensated"]["insertion"]["lateral_m"]), mark(p["insertion_ok"])),
        ]
    return text + "\n" + md_table(("payload", "spec", "paper / target", "ours", "result"), checks)


__all__ = ["analyse", "markdown", "scenarios"]
