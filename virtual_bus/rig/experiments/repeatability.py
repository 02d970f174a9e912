"""Figure 9: repeatability of position control with the heavy payload.

From a settled home point the payload goes a random distance in a random
direction (seeded) at a set peak speed and comes back; the true payload
position is taken after 2 s of settling. The point cloud of endpoints, relative
to home, is compared with and without friction compensation.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .output import md_table, mm, pyplot, save
from .scenarios import Scenario

CASES = ("uncompensated", "compensated")
COLORS = {"uncompensated": "tab:red", "compensated": "tab:blue"}
FULL_REPETITIONS, QUICK_REPETITIONS = 6, 1
SPEED = 0.1  # m/s, peak payload speed of each leg
QUICK_MAX_M = 0.1


def scenarios(quick: bool, seed: int) -> list[Scenario]:
    n = QUICK_REPETITIONS if quick else FULL_REPETITIONS
    return [Scenario("repeat", "heavy", f, seed, repetitions=n, repeat_speed=SPEED,
                     repeat_max_m=QUICK_MAX_M if quick else 0.3) for f in CASES]


def spread(offsets: np.ndarray) -> dict:
    """Mean offset (vector and norm), per-axis std and max radius of endpoints about home, m."""
    mean = offsets.mean(axis=0)
    radius = np.linalg.norm(offsets, axis=1)
    return {"mean_offset": mean, "mean_offset_norm": float(np.linalg.norm(mean)),
            "std": offsets.std(axis=0), "max_radius": float(radius.max()), "rms_radius": float(np.sqrt(np.mean(radius ** 2)))}


def analyse(runs: dict, out: Path, quick: bool, seed: int) -> dict:
    results = {"speed_m_s": SPEED, "cases": {}}
    clouds = {}
    for sc in scenarios(quick, seed):
        run = runs[sc]
        home, ends = run.samples[0], np.asarray(run.samples[1:])
        clouds[sc.friction] = ends - home
        results["cases"][sc.friction] = {"repetitions": len(ends), "endpoints_m": ends - home, **spread(ends - home),
                                         "sim_s": run.sim_s, "wall_s": run.wall_s}
    results["figures"] = [_figure(out, clouds).name]
    unc, comp = results["cases"]["uncompensated"], results["cases"]["compensated"]
    results["compensated_better_ok"] = bool(comp["rms_radius"] < unc["rms_radius"])
    return results


def _figure(out: Path, clouds: dict) -> Path:
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    for ax, (i, j, name) in zip(axes, ((0, 1, "x-y"), (0, 2, "x-z"), (1, 2, "y-z"))):
        for f, c in clouds.items():
            ax.plot(c[:, i] * 1000, c[:, j] * 1000, "o", ms=4, color=COLORS[f], alpha=0.8, label=f)
        ax.plot(0, 0, "k+", ms=10)
        ax.set_xlabel(f"{name[0]} (mm)")
        ax.set_ylabel(f"{name[-1]} (mm)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("heavy payload: endpoints after 2 s settling, relative to home (paper fig. 9)")
    return save(fig, out / "repeatability.png")


def markdown(results: dict) -> str:
    rows = []
    for f, c in results["cases"].items():
        std = ", ".join(f"{s * 1000:.2f}" for s in c["std"])
        rows.append((f, c["repetitions"], mm(c["mean_offset_norm"]), f"({std}) mm", mm(c["rms_radius"]), mm(c["max_radius"])))
    return ("### Repeatability, heavy payload (figure 9)\n\nThe paper shows the point clouds only (no numbers). "
            f"Peak speed {results['speed_m_s']} m/s.\n\n"
            + md_table(("case", "moves", "mean offset", "std x, y, z", "RMS radius", "max radius"), rows)
            + f"\nCompensated spread (RMS radius) smaller than uncompensated: "
              f"{'yes' if results['compensated_better_ok'] else 'NO'}.\n")


__all__ = ["analyse", "markdown", "scenarios", "spread"]
