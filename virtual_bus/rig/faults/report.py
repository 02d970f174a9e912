"""results.json and results.md of a fault campaign."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

COLUMNS = ("fault", "when", "detected by", "detection", "reaction", "final state", "max err", "frames lost",
           "result")


def _ms(x) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x * 1e3:.1f} ms"


def _mm(x) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x * 1e3:.1f} mm"


def row(r) -> list[str]:
    detected = ", ".join(r.detected_by) if r.detected_by else "nobody"
    if r.also_reacted:
        detected += f" (also: {', '.join(r.also_reacted)})"
    verdict = ("PASS (tolerated)" if r.tolerated else "PASS") if r.passed else "FAIL: " + "; ".join(r.failures)
    return [r.name, f"{r.injected_at_s:.3f} s", detected, _ms(r.detection_time_s) + f" (≤ {r.deadline_s * 1e3:.4g})",
            r.reaction, r.final_state, _mm(r.max_tracking_error_m), f"{r.frames_lost} / {r.frames_rejected}", verdict]


def markdown(results, *, campaign: str, seed: int, wall_s: float, payload: str = "light") -> str:
    lines = [f"# Fault campaign `{campaign}`, {payload} payload, seed {seed}", "",
             f"{sum(r.passed for r in results)} of {len(results)} faults pass; {wall_s:.0f} s wall.", "",
             "Detected by: the rule's detectors that reacted, earliest first (also: other detectors that reacted); "
             "detection: the first of them, timed from the moment the fault first acted (≤ stated time). "
             "Frames lost: destroyed on the wire / rejected by receivers. Max err: true payload vs the "
             "controller's desired position, from the injection on. PASS (tolerated): a fault the rule "
             "allows to be ridden out, and it was: running throughout, tracking within 25 mm.", "",
             "| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in results:
        lines.append("| " + " | ".join(c.replace("|", "/") for c in row(r)) + " |")
    notes = [(r.name, n) for r in results for n in r.notes]
    if notes:
        lines += ["", "Notes:", ""] + [f"- {name}: {n}" for name, n in notes]
    lines.append("")
    return "\n".join(lines)


def write(out: Path, results, *, campaign: str, seed: int, wall_s: float, payload: str = "light") -> tuple[Path, Path]:
    out.mkdir(parents=True, exist_ok=True)
    js, md = out / "results.json", out / "results.md"
    data = {"campaign": campaign, "payload": payload, "seed": seed, "wall_s": wall_s, "passed": sum(r.passed for r in results),
            "total": len(results), "results": [dataclasses.asdict(r) for r in results]}
    js.write_text(json.dumps(data, indent=2, default=float) + "\n")
    md.write_text(markdown(results, campaign=campaign, seed=seed, wall_s=wall_s, payload=payload))
    return js, md
