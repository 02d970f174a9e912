"""What a simulated run leaves behind: summary.json, a tracking-error plot, a short table."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from heavylift.virtual_bus.rig.runner import Trace

TRACKING_SPEC_M = 0.025  # paper: no more than 2.5 cm anywhere while maneuvering


def write_summary(out: Path, summary: dict) -> Path:
    path = out / "summary.json"
    path.write_text(json.dumps(summary, indent=2, sort_keys=True, default=_plain) + "\n")
    return path


def _plain(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"cannot write {type(value).__name__} to JSON")


def plot_tracking(out: Path, trace: Trace, title: str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(trace.t)
    err = np.asarray(trace.tracking_error) * 1000
    mode = np.asarray(trace.mode)
    fig, ax = plt.subplots(figsize=(9, 4))
    for name, color in (("position", "tab:blue"), ("insertion", "tab:orange"), ("hold", "tab:gray")):
        mask = mode == name
        if mask.any():
            ax.plot(t[mask], err[mask], ".", ms=1.5, color=color, label=name)
    ax.axhline(TRACKING_SPEC_M * 1000, color="tab:red", lw=1, ls="--", label="2.5 cm specification")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("payload tracking error (mm)")
    ax.set_title(title)
    ax.legend(loc="upper right", markerscale=6)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path = out / "tracking_error.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def format_table(summary: dict) -> str:
    rows = [
        ("payload / friction / task", f"{summary['payload']} / {summary['friction']} / {summary['task']}"),
        ("simulated / wall time", f"{summary['sim_seconds']:.1f} s / {summary['wall_seconds']:.1f} s "
                                  f"({summary['real_time_factor']:.2f}x real time)"),
        ("CPU time", f"{summary['cpu_seconds']:.1f} s ({summary['cpu_real_time_factor']:.2f}x real time by CPU)"),
        ("max / RMS tracking error (maneuvering)",
         f"{summary['max_tracking_error_m'] * 1000:.1f} mm / {summary['rms_tracking_error_m'] * 1000:.1f} mm "
         f"(spec {TRACKING_SPEC_M * 1000:.0f} mm: {'ok' if summary['tracking_ok'] else 'NOT MET'})"),
        ("insertion", f"{'inserted' if summary['inserted'] else 'NOT inserted'}, lateral error "
                      f"{summary['insertion_error_m'] * 1000:.2f} mm (clearance {summary['insertion']['clearance_m'] * 1000:.0f} mm), "
                      f"depth {summary['insertion']['depth_m']:.3f} m"),
        ("cycles / missed / not computed", f"{summary['cycles']} / {summary['missed_cycles']} / {summary['not_computed']}"),
        ("peak bus load", ", ".join(f"{b} {v:.0%}" for b, v in summary["load_peak"].items())),
        ("frames dropped by the gateway", str(sum(summary["gateway_dropped"].values()))),
    ]
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{width}}  {v}" for k, v in rows) + "\n"
