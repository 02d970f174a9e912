"""`heavylift sim` end to end: summary, plot and a capture that lost nothing."""

import hashlib
import json
import struct

from heavylift.gateway.capture import CaptureReader
from heavylift.gateway.cli import main


def test_sim_writes_summary_plot_and_a_complete_capture(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["sim", "--payload", "light", "--duration", "1.0", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    for key in ("payload", "friction", "task", "sim_seconds", "wall_seconds", "max_tracking_error_m",
                "rms_tracking_error_m", "insertion_error_m", "cycles", "missed_cycles", "load_peak",
                "cpu_seconds", "cpu_real_time_factor", "sea_state"):
        assert key in summary, key
    assert summary["sea_state"] == "calm"
    assert summary["cpu_seconds"] > 0 and summary["cpu_real_time_factor"] == summary["sim_seconds"] / summary["cpu_seconds"]
    assert summary["payload"] == "light" and summary["friction"] == "compensated" and summary["cycles"] == 1000
    assert summary["missed_cycles"] == 0 and set(summary["load_peak"]) == {"base", "end", "tool"}
    assert all(0.15 < v <= 0.60 for v in summary["load_peak"].values())
    assert (out / "tracking_error.png").stat().st_size > 10_000
    assert "max / RMS tracking error" in capsys.readouterr().out

    capture = summary["capture"]
    assert capture["dropped_frames"] == 0 and capture["dropped_telemetry"] == 0
    with CaptureReader(out / "capture.mcap") as reader:
        frames = list(reader.iter_frames())
        counts = reader.message_counts()
        attachments = reader.attachments()
    assert len(frames) == capture["frames"] > 1000 * 17
    assert {bus for bus, _ in frames} == {"base", "end", "tool"}
    assert counts.get("/controller/state") == 1000
    assert any(name.endswith(".dbc") for name in attachments)


def test_capture_is_bit_identical_for_the_same_seed(tmp_path):
    digests = []
    for run in ("a", "b"):
        out = tmp_path / run
        assert main(["sim", "--payload", "light", "--duration", "0.3", "--seed", "5", "--out", str(out),
                     "--no-plot"]) == 0
        digest = hashlib.sha256()
        with CaptureReader(out / "capture.mcap") as reader:
            for bus, msg in reader.iter_frames():
                digest.update(bus.encode() + struct.pack("<dI", msg.timestamp, msg.arbitration_id) + bytes(msg.data))
        digests.append(digest.hexdigest())
    assert digests[0] == digests[1]


def test_cli_case_names_match_the_tasks():
    from heavylift.virtual_bus.plant.tasks import TASKS
    from heavylift.virtual_bus.rig.cases import TASK_NAMES

    assert set(TASK_NAMES) == set(TASKS)


def test_a_sea_state_moves_the_deck_and_the_arm_holds_the_payload(tmp_path):
    """In a rough sea the base accelerometer reads the ship's heave and the gateway's gravity
    compensation follows it: the payload still tracks inside the specification."""
    out = tmp_path / "rough"
    assert main(["sim", "--payload", "light", "--duration", "3.0", "--sea-state", "rough", "--no-capture",
                 "--no-plot", "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sea_state"] == "rough" and summary["cycles"] == 3000
    assert summary["max_tracking_error_m"] < 0.025
