"""The campaign's results: results.md (success rates and error distributions per group) and the plots.

A run succeeds when it tracked within the paper's 2.5 cm and inserted the payload. Groups are every
axis but the seed (payload x friction x sea state); a failed run counts in its group's runs, never as
a success, and is listed by its error.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from heavylift.virtual_bus.rig.campaign.grid import AXES, GROUP_AXES
from heavylift.virtual_bus.rig.campaign.store import finite

SEA_ORDER = {name: i for i, name in enumerate(next(a.choices for a in AXES if a.name == "sea_state"))}


def groups(rows: list[dict]) -> dict[tuple, list[dict]]:
    out: dict[tuple, list[dict]] = {}
    for row in rows:
        out.setdefault(tuple(row[a] for a in GROUP_AXES), []).append(row)
    return out


def stats(values: list[float]) -> tuple[float, float, float]:
    """Median, 90th percentile and maximum (nan for none)."""
    v = np.asarray([x for x in values if finite(x)], dtype=float)
    if not len(v):
        return (float("nan"),) * 3
    return float(np.median(v)), float(np.percentile(v, 90)), float(v.max())


def _cm(x: float) -> str:
    return "-" if not np.isfinite(x) else f"{x * 100:.2f}"


def markdown(rows: list[dict], *, title: str, wall_s: float, workers: str) -> str:
    from heavylift.virtual_bus.rig.report import TRACKING_SPEC_M

    ok = [r for r in rows if r["status"] == "ok"]
    lines = [f"# {title}", "",
             f"{len(rows)} runs ({len(ok)} completed, {len(rows) - len(ok)} failed or missing), "
             f"{wall_s:.0f} s wall on {workers}. Success: max tracking error within "
             f"{TRACKING_SPEC_M * 100:.1f} cm while maneuvering and the payload inserted.", "",
             "| " + " | ".join(GROUP_AXES) + " | runs | completed | tracking ok | inserted | success | "
             "max error cm: median / p90 / max | insertion error cm: median / p90 / max |",
             "|" + "---|" * (len(GROUP_AXES) + 7)]
    for group, members in sorted(groups(rows).items()):
        done = [r for r in members if r["status"] == "ok"]
        n = len(members)
        tracking = sum(bool(r["tracking_ok"]) for r in done)
        inserted = sum(bool(r["inserted"]) for r in done)
        success = sum(bool(r["success"]) for r in done)
        err = stats([r["max_tracking_error_m"] for r in done])
        ins = stats([r["insertion_error_m"] for r in done])
        lines.append("| " + " | ".join(map(str, group)) + f" | {n} | {len(done)} | {tracking}/{n} | {inserted}/{n} | "
                     f"**{success}/{n}** ({100 * success / n:.0f} %) | {' / '.join(map(_cm, err))} | "
                     f"{' / '.join(map(_cm, ins))} |")
    failed = [r for r in rows if r["status"] != "ok"]
    if failed:
        lines += ["", "## Failed runs", "", "| run | error |", "|---|---|"]
        lines += [f"| {r['key']} | {str(r['error']).replace('|', '/') or r['status']} |" for r in failed]
    return "\n".join(lines) + "\n"


def plot(rows: list[dict], path: Path) -> Path:
    """Success rate (bars) and max tracking error (points, one per run) per sea state and payload."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from heavylift.virtual_bus.rig.report import TRACKING_SPEC_M

    seas = sorted({r["sea_state"] for r in rows}, key=lambda s: SEA_ORDER.get(s, 99))
    payloads = sorted({r["payload"] for r in rows})
    width = 0.8 / len(payloads)
    fig, (ax_rate, ax_err) = plt.subplots(1, 2, figsize=(8, 3.2))
    for j, payload in enumerate(payloads):
        offset = (j - (len(payloads) - 1) / 2) * width
        rates = []
        for i, sea in enumerate(seas):
            members = [r for r in rows if r["sea_state"] == sea and r["payload"] == payload]
            wins = sum(bool(r["success"]) for r in members if r["status"] == "ok")
            rates.append(100 * wins / max(1, len(members)))
            ax_rate.text(i + offset, rates[-1] + 1, f"{wins}/{len(members)}", ha="center", va="bottom", fontsize=7)
            e = [r["max_tracking_error_m"] * 100 for r in members if r["status"] == "ok" and finite(r["max_tracking_error_m"])]
            ax_err.scatter(np.full(len(e), i + offset), e, s=12, color=f"C{j}", alpha=0.7,
                           label=payload if i == 0 else None)
            if e:
                ax_err.hlines(np.median(e), i + offset - width / 2, i + offset + width / 2, color=f"C{j}")
        ax_rate.bar(np.arange(len(seas)) + offset, rates, width, label=payload, color=f"C{j}")
    ax_rate.set(xticks=range(len(seas)), xticklabels=seas, ylim=(0, 105), ylabel="success rate (%)",
                title="success per sea state")
    ax_err.axhline(TRACKING_SPEC_M * 100, color="k", ls="--", lw=1, label="2.5 cm")
    ax_err.set(xticks=range(len(seas)), xticklabels=seas, ylabel="max tracking error (cm)",
               title="error per run (bar: median)")
    ax_rate.legend(title="payload", fontsize=8)
    ax_err.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def write(out: Path, rows: list[dict], *, title: str, wall_s: float, workers: str) -> tuple[Path, Path]:
    md = out / "results.md"
    md.write_text(markdown(rows, title=title, wall_s=wall_s, workers=workers))
    return md, plot(rows, out / "campaign.png")
