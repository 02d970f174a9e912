"""Progress on stderr: a bar on a terminal (a pty), plain lines in a pipe; and the daemon's imports stay light."""

import io
import json
import os
import pty
import select
import subprocess
import sys
from pathlib import Path

from heavylift.gateway.progress import Progress

BIN = Path(sys.executable).parent
SIM = ["sim", "--payload", "light", "--duration", "1", "--no-plot", "--no-capture"]


def _run_in_pty(argv: list[str], timeout: float = 180) -> tuple[int, str]:
    """Run with stderr (and stdout) a terminal; return the exit code and all it printed."""
    leader, follower = pty.openpty()
    proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=follower, stderr=follower, close_fds=True)
    os.close(follower)
    chunks = []
    while True:
        ready, _, _ = select.select([leader], [], [], timeout)
        if not ready:
            proc.kill()
            raise AssertionError("no output for %.0f s" % timeout)
        try:
            data = os.read(leader, 4096)
        except OSError:  # EIO: the child closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    os.close(leader)
    return proc.wait(timeout=30), b"".join(chunks).decode(errors="replace")


def test_sim_in_a_terminal_shows_a_bar(tmp_path):
    code, text = _run_in_pty([str(BIN / "heavylift"), *SIM, "--out", str(tmp_path / "r")])
    assert code == 0, text
    assert "\r" in text  # the bar redraws in place
    bars = [part for part in text.split("\r") if "s simulated" in part and "%|" in part]
    assert bars, text
    assert "1.0/1.0 s simulated" in text and "x real time" in text


def test_sim_in_a_pipe_prints_lines_and_no_carriage_returns(tmp_path):
    done = subprocess.run([str(BIN / "heavylift"), *SIM, "--out", str(tmp_path / "r")], capture_output=True,
                          timeout=180)
    assert done.returncode == 0, done.stderr
    err = done.stderr.decode()
    assert "\r" not in err and "\x1b" not in err
    lines = [line for line in err.splitlines() if line.startswith("heavylift sim: ")]
    assert lines and lines[-1].startswith("heavylift sim: 1.0/1.0 s simulated (100 %), "), err
    assert "x real time" in lines[-1] and "0:00 left" in lines[-1]


def test_progress_none_prints_nothing(tmp_path):
    done = subprocess.run([str(BIN / "heavylift"), *SIM, "--duration", "0.2", "--out", str(tmp_path / "r"),
                           "--progress", "none"], capture_output=True, text=True, timeout=180)
    assert done.returncode == 0 and "heavylift sim: " not in done.stderr and "x real time" not in done.stderr


class _Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_lines_come_every_interval_with_rate_and_time_left():
    clock, stream = _Clock(), io.StringIO()
    with Progress(100.0, mode="auto", desc="x", stream=stream, line_interval_s=5.0, clock=clock) as progress:
        assert progress.mode == "lines"  # a StringIO is not a terminal
        clock.t = 100.0  # a run's set-up: not counted
        progress.update(0.0)
        for step in range(1, 21):  # 1 s wall per 2 s simulated: 2x real time
            clock.t = 100.0 + step
            progress.update(2.0 * step)
    lines = stream.getvalue().splitlines()
    assert len(lines) == 4 + 1  # at 5, 10, 15, 20 s wall, and the last state when it closes
    assert lines[0] == "x: 10.0/100.0 s simulated (10 %), 2.00x real time, 0:05 elapsed, 0:45 left"


def test_the_gateway_imports_neither_dask_nor_tqdm_nor_matplotlib_nor_foxglove(tmp_path):
    """`heavylift gateway` (its parser registers every command, the campaign's too, and --live) runs without
    them: foxglove and the live server only when --live is given."""
    config = Path(__file__).parents[2] / "gateway" / "deploy" / "heavylift.toml"
    code = ("import sys, json\nfrom heavylift.gateway.cli import main\n"
            f"rc = main(['gateway', '--check-config', {str(config)!r}])\n"
            "heavy = sorted({m.split('.')[0] for m in sys.modules} & {'dask', 'distributed', 'tqdm', 'matplotlib', 'foxglove'})\n"
            "import heavylift.gateway.daemon  # the daemon's own imports: the cycle, the capture's producer side\n"
            "heavy += [m for m in ('heavylift.gateway.live.server',) if m in sys.modules]\n"
            "print(json.dumps({'rc': rc, 'heavy': heavy}))\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result == {"rc": 0, "heavy": []}, done.stderr


def test_a_count_of_runs_shows_runs_per_minute():
    clock, stream = _Clock(), io.StringIO()
    with Progress(0, mode="lines", desc="e", unit="runs", stream=stream, clock=clock) as progress:
        progress.total = 4.0  # planned once the suite knows its runs
        progress.update(0.0)
        for step in range(1, 5):
            clock.t = 10.0 * step
            progress.advance(1)
    lines = stream.getvalue().splitlines()
    assert lines[0] == "e: 1/4 runs (25 %), 6.0 runs/min, 0:10 elapsed, 0:30 left"
    assert lines[-1].startswith("e: 4/4 runs (100 %)")


def _big_log(path: Path, lines: int = 20_000) -> Path:
    """A candump log of `lines` CAN FD frames on two devices."""
    with open(path, "w") as f:
        for i in range(lines):
            f.write(f"({1700000000 + i / 1000:.6f}) vcan{i % 2} {0x100 + i % 7:03X}##1{(i % 256):02X}{'00' * 7}\n")
    return path


def test_import_and_export_in_a_pipe_print_progress_lines(tmp_path):
    """`heavylift import` counts the log's bytes (read twice: checked, then written), `export` the frames."""
    log = _big_log(tmp_path / "in.log")
    size_mb = 2 * log.stat().st_size / 1e6
    done = subprocess.run([str(BIN / "heavylift"), "import", str(log), "-o", str(tmp_path / "c.mcap")],
                          capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    assert "\r" not in done.stderr and "\x1b" not in done.stderr
    lines = [line for line in done.stderr.splitlines() if line.startswith("heavylift import: ")]
    assert lines and lines[-1].startswith(f"heavylift import: {size_mb:.1f}/{size_mb:.1f} MB (100 %), "), done.stderr
    assert "MB/min" in lines[-1]

    done = subprocess.run([str(BIN / "heavylift"), "export", str(tmp_path / "c.mcap"), "--candump",
                           str(tmp_path / "out.log")], capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    assert "\r" not in done.stderr
    lines = [line for line in done.stderr.splitlines() if line.startswith("heavylift export: ")]
    assert lines and lines[-1].startswith("heavylift export: 20000/20000 frames (100 %), "), done.stderr
    assert (tmp_path / "out.log").read_text().count("\n") == 20_000


def test_import_in_a_terminal_shows_a_bar(tmp_path):
    log = _big_log(tmp_path / "in.log", 5_000)
    code, text = _run_in_pty([str(BIN / "heavylift"), "import", str(log), "-o", str(tmp_path / "c.mcap"),
                              "--progress", "bar"])
    assert code == 0, text
    assert "\r" in text and "heavylift import:" in text and " MB [" in text, text
