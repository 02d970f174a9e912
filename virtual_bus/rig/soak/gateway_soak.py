"""Gateway soak: the daemon in real time for a long wall time, as on the vessel, checked afterwards.

Separate processes, as README's "Across processes on the virtual bus":

- three `heavylift bus serve --clock real` buses (base, end, tool) on channels
  private to this run, so a soak never meets another run's buses;
- `heavylift plant --realtime --task patrol --stats DIR/plant_stats.json`: the
  plant paced as a SYNC master, with an operator who maneuvers for the whole run
  (the task's waypoints there and back, in position mode);
- `heavylift gateway --capture DIR/capture.mcap --capture-rotate-seconds S --stats DIR/stats.json`:
  the capture rotates as deployed (gateway/deploy/heavylift.toml), so its files are
  DIR/capture-0001.mcap, capture-0002.mcap, ... Without rotation the one file's
  MCAP chunk index (about 6.5 bytes per frame, kept in memory until the file is
  finalised) grows for the whole run and would be judged a leak; with it the index
  is bounded by one file's frames. S is `ROTATE_S`, or half the verdict's memory
  warm-up if that is shorter, so the first file (the index's climb to its steady
  state) is finished before the memory fit starts.

The gateway runs SCHED_FIFO on a CPU of its own, as its systemd unit does
(`GATEWAY_CPUS`, `taskset`); the buses and the plant share the others. Unpinned,
on two cores, the plant's physics and the buses took the gateway's core in turn
and its median cycle ran 1.7-1.8x the benchmark's.

The gateway starts first (so it sees every frame the plant ever sends), then the
plant. Every `sample_s` the harness reads each process's VmRSS from
/proc/PID/status and asks each bus server for its statistics (the frames it has
handed to the gateway's port so far, at the bus's clock). At the end: SIGTERM to
the gateway (it holds, disables the drives and must exit 0; the buses are
polled meanwhile for the last count before it leaves), then the plant, then the
buses. `gateway_soak_verdict` reads the capture back and judges.

Before the processes start, the benchmark's own measurement
(`benchmarks/bench_gateway.py`: the gateway's compute per cycle in the lockstep
simulation, same payload, compensated) runs for `bench_seconds` on the same
machine: the reference the soak's compute times are held to.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from heavylift.gateway.capture.segment import rotated_files
from heavylift.virtual_bus.rig.soak.layout import CAPTURE, GATEWAY_STATS, PLANT_STATS

BUSES = ("base", "end", "tool")
GATEWAY_SCHED = "fifo:50"  # gateway/deploy/heavylift-gateway.service: CPUSchedulingPolicy=fifo, priority 50
# the bus servers stand for the CAN controllers and the wire, which never wait for a CPU: as urgent as the gateway
BUS_SCHED = "fifo:50"
# the gateway on a core of its own (gateway/deploy/heavylift-gateway.service, CPUAffinity), everything
# else on the others: "auto" = the last CPU, when there are at least two
GATEWAY_CPUS = "auto"
READY_TIMEOUT_S = 60.0  # a loaded 2-core machine takes a while to import MuJoCo and Pinocchio
STOP_TIMEOUT_S = 30.0
ROTATE_S = 60.0  # the soak's capture rotation: ten files in the 600 s soak (the vessel's is 600 s, or 1000 MB)
MIN_ROTATE_S = 1.0  # the least the gateway accepts (gateway/config.py, capture.rotate_seconds)


def default_rotate_seconds(wall_seconds: float) -> float:
    """ROTATE_S, or half the memory fit's warm-up when that is shorter (a run under 480 s)."""
    from heavylift.virtual_bus.rig.soak.gateway_soak_verdict import warmup_s

    return max(MIN_ROTATE_S, min(ROTATE_S, warmup_s(wall_seconds) / 2))


@dataclass
class Proc:
    name: str
    argv: list[str]
    log: Path
    popen: subprocess.Popen | None = None
    started_s: float | None = None  # harness clock (time.monotonic() - t0)
    sigterm_s: float | None = None
    exited_s: float | None = None
    returncode: int | None = None
    killed: bool = False  # did not stop on SIGTERM within STOP_TIMEOUT_S: SIGKILLed

    @property
    def pid(self) -> int:
        return self.popen.pid

    def summary(self) -> dict:
        return {"argv": self.argv, "pid": self.popen.pid if self.popen else None, "log": str(self.log),
                "started_s": self.started_s, "sigterm_s": self.sigterm_s, "exited_s": self.exited_s,
                "returncode": self.returncode, "killed": self.killed}


@dataclass
class SoakRun:
    """What the harness measured; the verdict module adds the capture and the judgement."""

    out: str
    payload: str
    wall_seconds: float  # asked for: plant running to SIGTERM of the gateway
    sample_s: float
    channels: dict[str, str]
    capture_rotate_seconds: float = ROTATE_S
    gateway_sched: str = GATEWAY_SCHED
    bus_sched: str = BUS_SCHED
    gateway_cpus: str = "none"  # the CPUs the gateway ran on ("none": wherever the kernel put it)
    other_cpus: str = "none"  # the CPUs the buses and the plant ran on
    processes: dict[str, dict] = field(default_factory=dict)
    rss: list[dict] = field(default_factory=list)  # {"t_s": harness time, name: MiB, ...}
    bus_snapshots: list[dict] = field(default_factory=list)  # during the run
    tail_snapshots: dict[str, dict] = field(default_factory=dict)  # last one per bus with the gateway on it
    final_bus: dict[str, dict] = field(default_factory=dict)  # per bus once the plant stopped
    plant_started_s: float | None = None
    measured_wall_s: float | None = None  # plant ready to SIGTERM of the gateway
    benchmark: dict | None = None
    errors: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        return asdict(self)


def vm_rss_mib(pid: int) -> float | None:
    """Resident set of a process from /proc/PID/status (VmRSS, kB), None once it is gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError):
        return None
    return None


def sched_prefix(sched: str) -> list[str]:
    """`chrt` in front of a command: "fifo:50" (SCHED_FIFO, priority 50), "rr:N", or "none"."""
    if sched == "none":
        return []
    policy, _, priority = sched.partition(":")
    flag = {"fifo": "-f", "rr": "-r"}.get(policy)
    if flag is None or not priority.isdigit():
        raise ValueError(f"scheduling {sched!r}: expected fifo:PRIORITY, rr:PRIORITY or none")
    chrt = shutil.which("chrt")
    if chrt is None:
        raise ValueError(f"scheduling {sched!r} needs chrt (util-linux), not found; expected none without it")
    return [chrt, flag, priority]


def cpu_split(gateway_cpus: str) -> tuple[str, str]:
    """(gateway's CPUs, the others' CPUs) as taskset lists, or ("none", "none").

    "auto": the last CPU the process may use for the gateway, the rest for the others, when
    there are at least two; "none": no pinning; else an explicit list for the gateway ("3" or
    "2-3"), the others on the remaining CPUs."""
    allowed = sorted(os.sched_getaffinity(0))
    if gateway_cpus == "none" or (gateway_cpus == "auto" and len(allowed) < 2):
        return "none", "none"
    if gateway_cpus == "auto":
        mine = [allowed[-1]]
    else:
        mine = []
        try:
            for part in gateway_cpus.split(","):
                lo, _, hi = part.partition("-")
                mine += range(int(lo), int(hi or lo) + 1)
        except ValueError:
            raise ValueError(f"gateway CPUs {gateway_cpus!r}: use auto, none or a list like 3 or 2-3") from None
    rest = [c for c in allowed if c not in mine]
    if not set(mine) <= set(allowed) or not rest:
        raise ValueError(f"gateway CPUs {gateway_cpus!r}: expected CPUs among {allowed} and at least one left for "
                         f"the buses and the plant")
    return ",".join(map(str, mine)), ",".join(map(str, rest))


def affinity_prefix(cpus: str) -> list[str]:
    """`taskset -c CPUS` in front of a command ("none": nothing)."""
    if cpus == "none":
        return []
    taskset = shutil.which("taskset")
    if taskset is None:
        raise ValueError(f"pinning to CPUs {cpus} needs taskset (util-linux)")
    return [taskset, "-c", cpus]


def benchmark_reference(payload: str, seconds: float) -> dict:
    """benchmarks/bench_gateway.py's measurement for one case: the gateway's own compute time per
    cycle (decode, supervise, control, encode) in the lockstep simulation, after 0.6 s of start-up."""
    import logging

    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

    quiet = logging.getLogger("heavylift")  # the in-process gateway's phase changes are not the soak's
    level = quiet.level
    quiet.setLevel(logging.WARNING)
    try:
        return _benchmark(payload, seconds, Simulation, SimSetup, TASKS, RepresentativeTask)
    finally:
        quiet.setLevel(level)


def _benchmark(payload, seconds, Simulation, SimSetup, TASKS, RepresentativeTask) -> dict:
    sim = Simulation(SimSetup(payload=payload, friction="compensated"), None)
    sim.attach_operator(RepresentativeTask(TASKS[payload](), sim.plant))
    sim.run(0.6)
    start = time.perf_counter()
    sim.run(seconds)
    wall = time.perf_counter() - start
    summary = sim.gateway.compute.summary()
    sim.close()
    return {"case": f"{payload} / compensated", "sim_seconds": seconds, "wall_s": wall, **summary}


class Harness:
    def __init__(self, out: Path, *, payload: str = "heavy", wall_seconds: float = 600.0, sample_s: float = 5.0,
                 bench_seconds: float = 5.0, gateway_sched: str = GATEWAY_SCHED, bus_sched: str = BUS_SCHED,
                 rotate_seconds: float = ROTATE_S, gateway_cpus: str = GATEWAY_CPUS, progress=print, on_wall=None):
        self.gateway_sched = gateway_sched
        self.bus_sched = bus_sched
        self.gateway_cpus, self.other_cpus = cpu_split(gateway_cpus)
        self.out = Path(out)
        self.logs = self.out / "logs"
        self.payload = payload
        self.wall_seconds = wall_seconds
        self.sample_s = sample_s
        self.bench_seconds = bench_seconds
        self.progress = progress or (lambda *_: None)
        self.on_wall = on_wall  # on_wall(s): the soak's wall seconds so far, at every sample (a progress bar)
        self.t0 = time.monotonic()
        tag = f"hlsoak{os.getpid()}"
        self.channels = {b: f"{tag}-{b}" for b in BUSES}
        self.procs: dict[str, Proc] = {}
        self.links: dict[str, object] = {}
        self.run = SoakRun(out=str(self.out), payload=payload, wall_seconds=wall_seconds, sample_s=sample_s,
                           channels=dict(self.channels), capture_rotate_seconds=rotate_seconds,
                           gateway_sched=gateway_sched, bus_sched=bus_sched, gateway_cpus=self.gateway_cpus,
                           other_cpus=self.other_cpus)

    # -- helpers ---------------------------------------------------------------------------
    def now(self) -> float:
        return time.monotonic() - self.t0

    def _cli(self, *args: str) -> list[str]:
        return [sys.executable, "-m", "heavylift.gateway.cli", *args]

    def _bus_args(self) -> list[str]:
        return [a for b, ch in self.channels.items() for a in ("--bus", f"{b}=heavylift:{ch}")]

    def _launch(self, name: str, argv: list[str]) -> Proc:
        proc = Proc(name, argv, self.logs / f"{name}.log")
        log = open(proc.log, "wb")
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        proc.popen = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT, env=env,
                                      cwd=Path(__file__).resolve().parents[2])
        log.close()
        proc.started_s = self.now()
        self.procs[name] = proc
        return proc

    def _wait_for(self, proc: Proc, text: str, timeout: float = READY_TIMEOUT_S) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if text in proc.log.read_text(errors="replace"):
                return
            if proc.popen.poll() is not None:
                raise RuntimeError(f"{proc.name} exited ({proc.popen.returncode}) before it was ready; see {proc.log}")
            time.sleep(0.1)
        raise RuntimeError(f"{proc.name} not ready after {timeout:.0f} s (no {text!r} in {proc.log})")

    def _stop(self, proc: Proc, timeout: float = STOP_TIMEOUT_S, while_waiting=None) -> None:
        if proc.popen is None or proc.returncode is not None:
            return
        if proc.popen.poll() is None:
            proc.sigterm_s = self.now()
            proc.popen.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + timeout
        while proc.popen.poll() is None and time.monotonic() < deadline:
            if while_waiting is not None:
                while_waiting()
            time.sleep(0.02)
        if proc.popen.poll() is None:
            proc.killed = True
            self.run.errors.append(f"{proc.name} did not exit {timeout:.0f} s after SIGTERM: killed")
            proc.popen.kill()
            proc.popen.wait()
        proc.exited_s = self.now()
        proc.returncode = proc.popen.returncode

    def _bus_stats(self, bus: str) -> dict | None:
        from heavylift.virtual_bus.client import RemoteLink

        try:
            link = self.links.get(bus)
            if link is None:
                link = self.links[bus] = RemoteLink(self.channels[bus], node="soak-stats", receive=False)
            s = link.statistics()
        except Exception as e:  # a bus server gone or busy: note it, the soak goes on
            self.links.pop(bus, None)
            self.run.errors.append(f"statistics of bus {bus} at {self.now():.1f} s: {e}")
            return None
        gw = self.procs.get("gateway")
        port = next((p for p in s.ports if gw is not None and p.node == f"pid{gw.pid}"), None)
        snap = {"t_s": self.now(), "bus": bus, "now": s.now, "frames": s.frames, "error_frames": s.error_frames,
                "load": s.load, "window_load": s.window_load}
        if port is not None:
            snap.update(gateway_rx=port.rx_frames, gateway_tx=port.tx_frames, gateway_rx_pending=port.rx_pending,
                        gateway_rx_dropped=port.rx_dropped, gateway_tx_pending=port.tx_pending)
        return snap

    def _sample(self) -> None:
        row = {"t_s": self.now()}
        for name, proc in self.procs.items():
            if proc.popen.poll() is None:
                row[name] = vm_rss_mib(proc.pid)
        self.run.rss.append(row)
        for bus in BUSES:
            snap = self._bus_stats(bus)
            if snap is not None:
                self.run.bus_snapshots.append(snap)

    def _tail(self) -> None:
        """While the gateway stops: the last count each bus gave its port before it left."""
        for bus in BUSES:
            snap = self._bus_stats(bus)
            if snap is not None and "gateway_rx" in snap:
                self.run.tail_snapshots[bus] = snap

    # -- the run ---------------------------------------------------------------------------
    def start(self) -> None:
        self.logs.mkdir(parents=True, exist_ok=True)
        for bus in BUSES:
            serve = self._cli("bus", "serve", "--channel", self.channels[bus], "--clock", "real")
            self._launch(f"bus-{bus}", affinity_prefix(self.other_cpus) + sched_prefix(self.bus_sched) + serve)
        for bus in BUSES:
            self._wait_for(self.procs[f"bus-{bus}"], "serving on")
        gw = affinity_prefix(self.gateway_cpus) + sched_prefix(self.gateway_sched) + self._cli(
            "gateway", *self._bus_args(), "--capture", str(self.out / CAPTURE),
            "--capture-rotate-seconds", f"{self.run.capture_rotate_seconds:g}", "--stats", str(self.out / GATEWAY_STATS))
        if self.payload != "heavy":
            config = self.out / "gateway.toml"
            config.write_text(f'[controller]\npayload = "{self.payload}"\nfriction = "compensated"\n')
            gw += ["--config", str(config)]
        self._wait_for(self._launch("gateway", gw), "gateway running on")
        plant = affinity_prefix(self.other_cpus) + self._cli("plant", *self._bus_args(), "--realtime", "--task", "patrol", "--payload", self.payload,
                          "--stats", str(self.out / PLANT_STATS))
        self._wait_for(self._launch("plant", plant), "plant running:")
        self.run.plant_started_s = self.now()

    def soak(self) -> None:
        start = time.monotonic()
        end = start + self.wall_seconds
        next_sample = start
        next_print = start + max(self.wall_seconds / 10, self.sample_s)
        while (t := time.monotonic()) < end:
            if any(p.popen.poll() is not None for p in self.procs.values()):
                gone = [n for n, p in self.procs.items() if p.popen.poll() is not None]
                self.run.errors.append(f"{', '.join(gone)} exited during the soak at {self.now():.1f} s")
                break
            if t >= next_sample:
                self._sample()
                next_sample += self.sample_s
                if self.on_wall is not None:
                    self.on_wall(t - start)
            if t >= next_print:
                row = self.run.rss[-1]
                self.progress(f"  {t - start:6.0f} s of {self.wall_seconds:.0f}: RSS "
                              + ", ".join(f"{k} {v:.1f}" for k, v in row.items() if k != "t_s" and v) + " MiB")
                next_print += max(self.wall_seconds / 10, self.sample_s)
            time.sleep(max(0.0, min(next_sample, end) - time.monotonic()))
        self._sample()
        self.run.measured_wall_s = time.monotonic() - start

    def stop(self) -> None:
        """Gateway first (safe hold, drives disabled, exit 0), then the plant, then the buses."""
        if "gateway" in self.procs:
            self._stop(self.procs["gateway"], while_waiting=self._tail)
        if "plant" in self.procs:
            self._stop(self.procs["plant"])
        for bus in BUSES:
            if f"bus-{bus}" in self.procs and self.procs[f"bus-{bus}"].popen.poll() is None:
                snap = self._bus_stats(bus)
                if snap is not None:
                    self.run.final_bus[bus] = snap
        for link in self.links.values():
            link.close()
        self.links.clear()
        for bus in BUSES:
            if f"bus-{bus}" in self.procs:
                self._stop(self.procs[f"bus-{bus}"])
        self.run.processes = {n: p.summary() for n, p in self.procs.items()}

    def execute(self) -> SoakRun:
        self.out.mkdir(parents=True, exist_ok=True)
        # this harness's own outputs of an earlier soak here: the verdict reads the capture files of this run
        for stale in (CAPTURE, GATEWAY_STATS, PLANT_STATS, *(p.name for p in rotated_files(self.out / CAPTURE))):
            (self.out / stale).unlink(missing_ok=True)
        if self.bench_seconds > 0:
            self.progress(f"benchmark reference: {self.bench_seconds:g} s of the lockstep simulation ...")
            self.run.benchmark = benchmark_reference(self.payload, self.bench_seconds)
        try:
            self.start()
            self.progress(f"processes up ({self.now():.1f} s); soaking {self.wall_seconds:g} wall seconds")
            self.soak()
        except RuntimeError as e:
            self.run.errors.append(str(e))
        finally:
            self.stop()
        return self.run


def soak_gateway(out: Path, *, payload: str = "heavy", wall_seconds: float = 600.0, sample_s: float | None = None,
                 bench_seconds: float = 5.0, gateway_sched: str = GATEWAY_SCHED, bus_sched: str = BUS_SCHED,
                 rotate_seconds: float | None = None, gateway_cpus: str = GATEWAY_CPUS, progress=print,
                 on_wall=None) -> dict:
    """Run the soak and judge it; writes DIR/results.json and DIR/results.md; returns the results.
    `rotate_seconds`: the gateway's capture rotation (default `default_rotate_seconds(wall_seconds)`)."""
    from heavylift.virtual_bus.rig.soak.gateway_soak_verdict import judge, write_results

    if sample_s is None:
        sample_s = min(5.0, max(0.5, wall_seconds / 20))
    if rotate_seconds is None:
        rotate_seconds = default_rotate_seconds(wall_seconds)
    run = Harness(out, payload=payload, wall_seconds=wall_seconds, sample_s=sample_s, bench_seconds=bench_seconds,
                  gateway_sched=gateway_sched, bus_sched=bus_sched, rotate_seconds=rotate_seconds,
                  gateway_cpus=gateway_cpus, progress=progress, on_wall=on_wall).execute()
    (Path(out) / "harness.json").write_text(json.dumps(run.as_dict(), indent=1) + "\n")
    results = judge(run)
    write_results(Path(out), results)
    return results
