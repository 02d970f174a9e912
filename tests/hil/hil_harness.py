"""Helpers of the hardware-in-the-loop suite: processes on real SocketCAN, candump logs.

Everything here waits on what the bus and the processes say (log lines, frames
in the candump log), never on a wall-clock guess of how fast the machine is:
inside the software-emulated guest a control cycle takes 20-100 ms of wall
time. Wall-clock limits are only hang guards (`HIL_TIMEOUT_SCALE` stretches them).
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
LAUNCH = Path(__file__).with_name("launch.py")
VCAN = {"base": "vcan0", "end": "vcan1", "tool": "vcan2"}  # logical bus -> interface
BUS_OF = {v: k for k, v in VCAN.items()}
BUS_ARGS = [a for bus, dev in VCAN.items() for a in ("--bus", f"{bus}=socketcan:{dev}")]
TIMEOUT_SCALE = float(os.environ.get("HIL_TIMEOUT_SCALE", "1"))
CANFD_MTU = 72


def vcan_skip_reason() -> str | None:
    """Why the HIL tests cannot run here, or None. Only a missing vcan0 skips;
    a half-set-up host (no vcan1/2, classic MTU, no can-utils) fails loudly."""
    if not Path("/sys/class/net/vcan0").exists():
        return ("no SocketCAN vcan0 here: run inside ../shared/tools/run-in-vcan-vm.sh "
                "(VCANVM_VCAN=\"vcan0 vcan1 vcan2\") or create vcan0..2 (README, Hardware-in-the-loop)")
    return None


def check_setup() -> None:
    problems = []
    for dev in VCAN.values():
        net = Path("/sys/class/net") / dev
        if not net.exists():
            problems.append(f"{dev} is missing")
            continue
        mtu = int((net / "mtu").read_text())
        if mtu != CANFD_MTU:
            problems.append(f"{dev} has MTU {mtu}, CAN FD needs {CANFD_MTU} (ip link set {dev} mtu 72)")
        if "up" not in (net / "operstate").read_text() and not int((net / "flags").read_text(), 16) & 1:
            problems.append(f"{dev} is down (ip link set up {dev})")
    for tool in ("candump", "cansend"):
        if shutil.which(tool) is None:
            problems.append(f"{tool} not found (apt-get install can-utils)")
    if problems:
        raise RuntimeError("HIL setup incomplete: " + "; ".join(problems))


def heavylift_command(*args: str, start_when: Path | None = None) -> list[str]:
    if os.environ.get("HIL_LAUNCH") == "cli":
        exe = Path(sys.executable).with_name("heavylift")
        if start_when is not None:
            raise ValueError("HIL_LAUNCH=cli cannot gate the start; use the default launcher")
        return [str(exe), *args]
    gate = ["--start-when", str(start_when)] if start_when is not None else []
    return [sys.executable, str(LAUNCH), *gate, *args]


class Proc:
    """A child process with its output in a file."""

    def __init__(self, name: str, argv: list[str], workdir: Path):
        self.name = name
        self.argv = argv
        self.log_path = workdir / f"{name}.log"
        self._log = open(self.log_path, "wb")
        self.started = time.monotonic()
        self.popen = subprocess.Popen(argv, stdout=self._log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                      cwd=workdir)

    @property
    def pid(self) -> int:
        return self.popen.pid

    def text(self) -> str:
        return self.log_path.read_text(errors="replace")

    def tail(self, n: int = 30) -> str:
        return "\n".join(self.text().splitlines()[-n:])

    def alive(self) -> bool:
        return self.popen.poll() is None

    def wait_for(self, pattern: str, timeout: float, poll: float = 0.25) -> re.Match:
        """Until `pattern` appears in the output; fails if the process dies first."""
        rx = re.compile(pattern)
        deadline = time.monotonic() + timeout * TIMEOUT_SCALE
        while True:
            m = rx.search(self.text())
            if m:
                return m
            if not self.alive():
                raise AssertionError(f"{self.name} exited ({self.popen.returncode}) before /{pattern}/:\n{self.tail()}")
            if time.monotonic() > deadline:
                raise AssertionError(f"{self.name}: no /{pattern}/ within {timeout * TIMEOUT_SCALE:.0f} s:\n{self.tail()}")
            time.sleep(poll)

    def wait(self, timeout: float) -> int:
        try:
            return self.popen.wait(timeout * TIMEOUT_SCALE)
        except subprocess.TimeoutExpired:
            raise AssertionError(f"{self.name} still running after {timeout * TIMEOUT_SCALE:.0f} s:\n{self.tail()}") from None

    def signal(self, sig: int) -> None:
        if self.alive():
            self.popen.send_signal(sig)

    def stop(self, timeout: float = 30.0) -> int | None:
        """SIGTERM, then SIGKILL: for teardown only (by pid, never by name)."""
        if self.alive():
            self.popen.send_signal(signal.SIGTERM)
            try:
                self.popen.wait(timeout * TIMEOUT_SCALE)
            except subprocess.TimeoutExpired:
                self.popen.kill()
                self.popen.wait()
        self._log.close()
        return self.popen.returncode


def start_candump(workdir: Path, name: str = "candump") -> tuple[Proc, Path]:
    """`candump -L` of all three interfaces, to `<name>.log` (stderr: `<name>.err`).

    -L: log format with absolute timestamps; -d: report frames the kernel dropped
    for candump's socket. Stopped with SIGTERM, it flushes and exits 0."""
    out = workdir / f"{name}.log"
    err = workdir / f"{name}.err"
    argv = ["candump", "-L", "-d", *VCAN.values()]
    proc = Proc(name + "-proc", ["sh", "-c", f'exec "$@" > {out} 2> {err}', "sh", *argv], workdir)
    return proc, out


def cansend(device: str, frame: str) -> None:
    subprocess.run(["cansend", device, frame], check=True, timeout=30 * TIMEOUT_SCALE)


def fd_frame_text(frame_id: int, data: bytes, brs: bool = True) -> str:
    """cansend/candump text of a CAN FD frame: ID##<flags><data>."""
    return f"{frame_id:03X}##{1 if brs else 0}{data.hex().upper()}"


# ------------------------------------------------------------------ candump -L logs
_LINE = re.compile(r"^\((\d+)\.(\d+)\) (\S+) ([0-9A-Fa-f]{3}|[0-9A-Fa-f]{8})#(.*)$")


@dataclass(frozen=True)
class Frame:
    """One candump line. `flags` is the CAN FD flags digit (None: classic)."""

    timestamp: float
    device: str
    id: int
    extended: bool
    fd: bool
    brs: bool
    remote: bool
    data: bytes

    @property
    def bus(self) -> str:
        return BUS_OF[self.device]

    @property
    def key(self) -> tuple:
        """What a frame is, without when it was seen: compared against the capture."""
        return (self.bus, self.id, self.extended, self.fd, self.brs, self.remote, self.data)


def parse_candump_line(line: str) -> Frame:
    """A `candump -L` line, parsed independently of gateway.capture (this is the oracle)."""
    m = _LINE.match(line.strip())
    if m is None:
        raise ValueError(f"not a candump -L line: {line!r}")
    sec, frac, device, ident, rest = m.groups()
    extended = len(ident) == 8
    fid = int(ident, 16) & 0x1FFFFFFF
    ts = int(sec) + int(frac) / 10 ** len(frac)
    if rest.startswith("#"):  # CAN FD: flags digit (BRS 1, ESI 2, FDF 4), then data
        flags = int(rest[1], 16)
        return Frame(ts, device, fid, extended, True, bool(flags & 1), False, bytes.fromhex(rest[2:]))
    if rest[:1] in ("R", "r"):
        return Frame(ts, device, fid, extended, False, False, True, b"")
    return Frame(ts, device, fid, extended, False, False, False, bytes.fromhex(rest.split("_")[0]))


def read_candump(path: Path) -> list[Frame]:
    """Every complete line of a (possibly still growing) candump log."""
    if not path.exists():
        return []
    text = path.read_text(errors="replace")
    lines = text.split("\n")
    if not text.endswith("\n"):
        lines = lines[:-1]  # a line being written
    return [parse_candump_line(line) for line in lines if line.strip()]


def sync_numbers(frames: list[Frame], protocol, bus: str = "base") -> list[int]:
    sync = protocol.by_name("SYNC")
    return [sync.decode(f.data)["SyncCycle"] for f in frames if f.bus == bus and f.id == sync.frame_id]


def wait_until(condition, timeout: float, what: str, procs: list[Proc] = (), poll: float = 1.0):
    """Poll `condition()` until truthy; fail early if one of `procs` died."""
    deadline = time.monotonic() + timeout * TIMEOUT_SCALE
    while True:
        value = condition()
        if value:
            return value
        for p in procs:
            if not p.alive():
                raise AssertionError(f"{p.name} exited ({p.popen.returncode}) while waiting for {what}:\n{p.tail()}")
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout * TIMEOUT_SCALE:.0f} s waiting for {what}")
        time.sleep(poll)


def candump_drop_reports(path: Path) -> list[str]:
    """candump -d's 'DROPCOUNT: ...' lines (frames the kernel dropped for candump)."""
    return [l for l in path.read_text(errors="replace").splitlines() if l.startswith("DROPCOUNT")] if path.exists() else []


# ------------------------------------------------------------------ capture vs candump
def capture_key(bus: str, fields: dict) -> tuple:
    """`Frame.key` of a raw capture record's fields (gateway/capture/raw_frame.py)."""
    import base64

    return (bus, fields["id"], fields["extended"], fields["fd"], fields["brs"], fields["remote"],
            base64.b64decode(fields["data"]))


def compare_capture(records: list[tuple[str, dict]], frames: list[Frame], gateway_ids: set[int]) -> list[str]:
    """Differences between a gateway capture and the candump log of the same run.

    `records`: (bus, raw fields) in the capture's recording order; `frames`: the
    candump log. Per bus, the frames the gateway sent (its own IDs) and the frames
    it received must each be the same frames in the same order. Across the two
    directions (and across buses) the order is not compared: the gateway records
    a received frame when its cycle thread takes it from the receive queue, which
    can be after frames it sent meanwhile, while candump sees wire order.
    """
    problems = []
    for bus in VCAN:
        dump = [f for f in frames if f.bus == bus]
        cap = [fields for b, fields in records if b == bus]
        for direction in ("tx", "rx"):
            mine = direction == "tx"
            want = [f.key for f in dump if (f.id in gateway_ids and not f.extended) == mine]
            picked = [fl for fl in cap if (fl["id"] in gateway_ids and not fl["extended"]) == mine]
            wrong = sum(1 for fl in picked if fl.get("direction", direction) != direction)
            if wrong:
                problems.append(f"{bus}: {wrong} of the {len(picked)} frames {'sent' if mine else 'received'} by the "
                                f"gateway are not marked direction={direction!r} in the capture")
            got = [capture_key(bus, fl) for fl in picked]
            if got == want:
                continue
            n = next((i for i, (a, b) in enumerate(zip(got, want)) if a != b), min(len(got), len(want)))
            problems.append(f"{bus} {direction}: capture has {len(got)} frames, candump {len(want)}; first difference "
                            f"at #{n}: capture {got[n] if n < len(got) else None}, candump {want[n] if n < len(want) else None}")
    return problems


def keep_artifacts(workdir: Path, name: str) -> None:
    """Copy a run's logs to HIL_ARTIFACTS/<name> if that is set (e.g. a directory under
    the repository, which the guest shares read-write). The run itself works in the
    guest's tmpfs: writing the capture and candump log through 9p would slow it down."""
    base = os.environ.get("HIL_ARTIFACTS")
    if not base:
        return
    dest = Path(base).resolve() / name
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(workdir, dest)
