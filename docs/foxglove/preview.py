"""A preview of the shipped layout's plots, drawn with matplotlib from a real capture (not a Foxglove screenshot).

    python docs/foxglove/preview.py runs/<run>/capture.mcap [-o docs/foxglove/layout_preview.png]

The panels follow docs/foxglove/heavylift_layout.json: the arm's links from /tf (seen from the side, as
the 3D panel draws them), the tracking error against the 2.5 cm line, joint positions, torques, friction
estimates, the bus load the layout's script estimates from the raw frames, and the supervisor's phase.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from heavylift.gateway.capture import CaptureReader  # noqa: E402
from heavylift.gateway.telemetry import state_record  # noqa: E402

WINDOW_NS = 100_000_000  # the layout's bus-load script: 100 ms windows


def _frame_seconds(n: int, fd: bool, brs: bool, extended: bool) -> float:
    """The layout's script's estimate: unstuffed bits, 1 Mbit/s arbitration, 5 Mbit/s data."""
    if not fd:
        return ((67 if extended else 47) + 8 * n) / 1e6
    crc = 17 if n <= 16 else 21
    data = 5 + 8 * n + 4 + crc + -(-(crc + 4) // 4)
    return ((36 if extended else 17) + 13) / 1e6 + data / (5e6 if brs else 1e6)


def _chain(transforms: list[dict]) -> np.ndarray:
    """World positions of the links, composing each transform with its parent's."""
    pose: dict[str, tuple[np.ndarray, np.ndarray]] = {"world": (np.zeros(3), np.eye(3))}
    points = []
    for t in transforms:
        p, r = pose[t["parent_frame_id"]]
        q = t["rotation"]
        x, y, z, w = q["x"], q["y"], q["z"], q["w"]
        rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
        tr = t["translation"]
        pos = p + r @ np.array([tr["x"], tr["y"], tr["z"]])
        pose[t["child_frame_id"]] = (pos, r @ rot)
        points.append(pos)
    return np.array(points)


def read(path: Path) -> dict:
    states, tfs = [], []
    busy: dict[str, dict[int, float]] = defaultdict(lambda: defaultdict(float))
    with CaptureReader(path) as reader:
        for schema, channel, message in reader.iter_messages(["/controller/state", "/tf"]):
            values = reader.values(schema, channel, message)
            if channel.topic == "/tf":
                tfs.append((message.log_time, values["transforms"]))
            else:
                states.append((message.log_time, state_record(values)))
        for rec in reader.iter_raw():
            f = rec.fields()
            n = len(rec.message().data)
            busy[rec.bus][rec.log_time // WINDOW_NS] += _frame_seconds(n, f["fd"], f["brs"], f["extended"])
    return {"states": states, "tfs": tfs, "busy": busy}


def draw(data: dict, out: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    states = [(t / 1e9, s) for t, s in data["states"] if "q" in s]
    t = np.array([x for x, _ in states])
    col = lambda key: np.array([s[key] for _, s in states])  # noqa: E731
    fig, axes = plt.subplots(3, 3, figsize=(13, 8.2), dpi=72)
    fig.suptitle(f"Preview of the Foxglove layout's panels (matplotlib, from a capture; not a screenshot)\n{title}",
                 fontsize=11)
    ax = axes[0, 0]
    for k, (_, transforms) in enumerate(data["tfs"][:: max(1, len(data["tfs"]) // 6)]):
        pts = _chain(transforms)
        ax.plot(pts[:, 0], pts[:, 2], "-o", ms=3, alpha=0.3 + 0.7 * k / 6, color="tab:blue")
    ax.set(title="3D: /tf links (side view, x-z)", xlabel="x (m)", ylabel="z (m)", aspect="equal")
    ax = axes[0, 1]
    ax.plot(t, 100 * col("tracking_error_m"), label="tracking error")
    ax.axhline(2.5, color="tab:red", ls="--", label="limit 2.5 cm")
    ax.set(title="tracking error (cm)", xlabel="s")
    ax.legend(fontsize=8)
    ax = axes[0, 2]
    q, qd = col("q"), col("q_des")
    for i in range(6):
        ax.plot(t, q[:, i], label=f"j{i + 1}")
        ax.plot(t, qd[:, i], ls=":", color=ax.lines[-1].get_color())
    ax.set(title="joints q (solid), q_des (dotted)", xlabel="s")
    ax.legend(fontsize=7, ncol=3)
    ax = axes[1, 0]
    tau = col("joint_torque")
    for i in range(6):
        ax.plot(t, tau[:, i], label=f"j{i + 1}")
    ax.set(title="commanded joint torques (N*m; j3 N)", xlabel="s", yscale="symlog")
    ax.legend(fontsize=7, ncol=3)
    ax = axes[1, 1]
    a_hat, ff = col("a_hat"), col("friction_torque")
    for i in range(3):
        ax.plot(t, a_hat[:, i], label=f"a_hat j{i + 4}")
    for i in range(3, 6):
        ax.plot(t, ff[:, i], ls="--", label=f"comp. j{i + 1}")
    ax.set(title="friction: observer estimates, compensation", xlabel="s")
    ax.legend(fontsize=7, ncol=2)
    ax = axes[1, 2]
    for bus, windows in sorted(data["busy"].items()):
        keys = sorted(windows)
        ax.plot([k * WINDOW_NS / 1e9 for k in keys], [100 * windows[k] / (WINDOW_NS / 1e9) for k in keys], label=bus)
    ax.set(title="bus load (%, from frame lengths, unstuffed)", xlabel="s", ylim=(0, 100))
    ax.legend(fontsize=8)
    ax = axes[2, 0]
    all_states = [(x / 1e9, s) for x, s in data["states"]]
    phases = sorted({s["phase"] for _, s in all_states})
    ax.step([x for x, _ in all_states], [phases.index(s["phase"]) for _, s in all_states], where="post")
    ax.set(title="state transitions: supervisor phase", xlabel="s", yticks=range(len(phases)), yticklabels=phases)
    ax = axes[2, 1]
    modes = sorted({s["mode"] for _, s in all_states})
    ax.step([x for x, _ in all_states], [modes.index(s["mode"]) for _, s in all_states], where="post")
    ax.set(title="state transitions: control mode", xlabel="s", yticks=range(len(modes)), yticklabels=modes)
    ax = axes[2, 2]
    faults = sorted({f for _, s in all_states for f in s["faults"]})
    ax.axis("off")
    ax.set_title("faults (raw messages)")
    ax.text(0.02, 0.9, "\n".join(faults) or "none during the run", va="top", family="monospace", fontsize=8,
            transform=ax.transAxes)
    fig.tight_layout()
    fig.savefig(out, dpi=72)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("capture", type=Path)
    parser.add_argument("-o", "--out", type=Path, default=Path(__file__).with_name("layout_preview.png"))
    parser.add_argument("--title", default="heavylift sim, heavy task, compensated, seed 0, first 20 s")
    args = parser.parse_args()
    draw(read(args.capture), args.out, args.title)
    print(f"{args.out}: {args.out.stat().st_size / 1e3:.0f} kB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
