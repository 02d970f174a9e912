"""Figure 10: the Friedland-Park observer on joint 6 during the light task.

The observer estimates the friction magnitude a in tau_f = -a sgn(qd). The
plant's eq. (2) friction is (1 + a1|qd|) x level(tau_m): its Coulomb level
(what `friction_true` records) plus the viscous part. Both are drawn; the
observer should follow the total while the joint moves, and hold (not adapt)
below its low-velocity cut-off.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from heavylift.control.controller import default_observer_gains

from .output import md_table, pyplot, save
from .identification import sweep_scenario
from .scenarios import Scenario

JOINT = 2  # J6 among the direct drives J4..J6
MOVING = 0.02  # rad/s: "while moving" for the error statistics (the fit's transient speed)


def scenarios(quick: bool, seed: int) -> list[Scenario]:
    # reduced form: the first seconds of the light task leave J6 in stiction (it never
    # reaches 0.02 rad/s), so it observes the (shared) reduced J6 identification sweeps
    if quick:
        return [sweep_scenario(True, seed)]
    return [Scenario("task", "light", "compensated", seed)]


def analyse(runs: dict, out: Path, quick: bool, seed: int) -> dict:
    run = runs[scenarios(quick, seed)[0]]
    tr = run.trace
    t, a_hat, qd = tr["t"], tr["a_hat"][:, JOINT], tr["qd"][:, 3 + JOINT]
    coulomb, total = tr["friction_true"][:, JOINT], run.true_friction_magnitude(JOINT)
    cutoff = default_observer_gains()[JOINT].v_cutoff
    moving = (np.abs(qd) >= MOVING) & (tr["mode"] == "position")
    rel = np.abs(a_hat - total) / np.maximum(total, 1e-9)
    idx = np.flatnonzero(moving)
    first_moving_s = float(t[idx[0]]) if idx.size else None
    # convergence: the error over the first 0.1 s of motion against the rest of the motion
    early = moving & (t < (first_moving_s or 0) + 0.1)
    late = moving & (t >= (first_moving_s or 0) + 0.5)
    results = {
        "figures": [_figure(out, t, a_hat, coulomb, total, qd, cutoff, "light task" if not quick
                            else "J6 identification sweeps (reduced form)").name],
        "cutoff_rad_s": cutoff,
        "moving_points": int(moving.sum()),
        "first_moving_s": first_moving_s,
        "early_median_rel_error": _median(rel[early]),
        "converged_median_rel_error": _median(rel[late]),
        "converged_p95_rel_error": float(np.percentile(rel[late], 95)) if late.any() else None,
        "converged_median_rel_error_vs_coulomb": _median((np.abs(a_hat - coulomb) / np.maximum(coulomb, 1e-9))[late]),
        "true_friction_range_nm": [float(total[moving].min()), float(total[moving].max())] if moving.any() else None,
    }
    return results


def _median(x) -> float | None:
    return float(np.median(x)) if len(x) else None


def _figure(out: Path, t, a_hat, coulomb, total, qd, cutoff, source: str) -> Path:
    plt = pyplot()
    fig, (ax, av) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ax.plot(t, total, color="k", lw=1, label="true friction magnitude (eq. 2, incl. viscous)")
    ax.plot(t, coulomb, color="tab:gray", lw=1, ls="--", label="true Coulomb level (truth)")
    ax.plot(t, a_hat, color="tab:blue", lw=1, label="observer estimate a_hat")
    ax.set_ylabel("joint 6 friction (N m)")
    ax.set_title(f"joint 6, light payload, {source}: friction observer (paper fig. 10)")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    av.plot(t, qd, color="tab:green", lw=1, label="joint 6 velocity")
    for s in (1, -1):
        av.axhline(s * cutoff, color="tab:red", lw=1, ls="--", label="low-velocity cut-off" if s > 0 else None)
    frozen = np.abs(qd) < cutoff
    av.fill_between(t, 0, 1, where=frozen, transform=av.get_xaxis_transform(), color="tab:red", alpha=0.08,
                    label="adaptation frozen")
    av.set_xlabel("time (s)")
    av.set_ylabel("velocity (rad/s)")
    av.legend(loc="upper right", fontsize=8)
    av.grid(alpha=0.3)
    return save(fig, out / "estimator_j6.png")


def markdown(results: dict) -> str:
    def pct(x):
        return "-" if x is None else f"{100 * x:.1f} %"

    rows = [
        ("low-velocity cut-off", f"{results['cutoff_rad_s']} rad/s"),
        ("median error of a_hat, first 0.1 s of motion", pct(results["early_median_rel_error"])),
        ("median error of a_hat while moving (|qd| >= 0.02 rad/s, after 0.5 s)", pct(results["converged_median_rel_error"])),
        ("95th percentile of that error", pct(results["converged_p95_rel_error"])),
        ("median difference to the Coulomb level alone", pct(results["converged_median_rel_error_vs_coulomb"])),
    ]
    return ("### Estimator, joint 6 (figure 10)\n\nThe paper shows this as a figure only (no numbers).\n\n"
            + md_table(("quantity", "ours"), rows))


__all__ = ["analyse", "markdown", "scenarios"]
