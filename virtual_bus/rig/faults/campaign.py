"""Run the closed loop under one fault and measure what happened.

Every fault gets its own light-payload simulation, built and warmed up from
power-on (start-up, enable, the first maneuver under way), then run a seeded
moment further, injected, kept for the fault's duration, cleared and watched
through the recovery. A `Monitor` samples every cycle; `verdict.judge` holds
the record against the fault's rule.

Why not one warmed-up simulation deep-copied per fault (cheaper): the plant
keeps numpy views into MuJoCo's buffers (qpos, ctrl, frictionloss, ...), and a
deep copy turns them into detached arrays, so the copy's motors, brakes and
encoders silently stop acting on its physics. A fresh build costs ~0.1 s plus
the warm-up and is exactly the system that runs on the vessel.

Frames are captured to MCAP through `CaptureWriter`; the fault's injection and
clearing go to the capture as telemetry, and the file is read back to check
that no frame handed to the capture is missing.
"""

from __future__ import annotations

import time
import zlib
from collections.abc import Callable
from pathlib import Path

import numpy as np

from heavylift.virtual_bus.rig.faults.monitor import Monitor
from heavylift.virtual_bus.rig.faults.rules import DRIVE_E2E, GATEWAY_E2E, RATE_HZ, Context, Fault
from heavylift.virtual_bus.rig.faults.verdict import FaultResult, judge

WARMUP_S = 0.8  # position mode from 0.5 s: the arm is moving when faults strike
FAULT_TOPIC = "/faults"
SETTLED_S = 0.15  # running/position this long counts as recovered
# ... and the run goes on this long after it, judged by the same tracking rule: a heavy
# payload resumed at the operator's speed from rest lags most 0.3-0.5 s after re-enabling
RESUMED_S = 1.0


class ForwardSink:
    """The simulation's frame sink: counts and forwards every frame to the capture writer."""

    def __init__(self):
        self.target = None
        self.frames = 0

    def __call__(self, bus, msg) -> None:
        if self.target is not None:
            self.frames += 1
            self.target.write_frame(bus, msg)


class Campaign:
    """Runs faults, each against its own warmed-up light-payload simulation."""

    def __init__(self, seed: int = 0, *, payload: str = "light", out: Path | None = None, capture: bool = True,
                 warmup_s: float = WARMUP_S):
        self.seed = seed
        self.payload = payload
        self.out = out
        self.capture = capture and out is not None
        self.warmup_s = warmup_s

    def close(self) -> None:
        """Nothing is shared between faults; kept so callers can treat it as a resource."""

    def offset(self, fault: Fault) -> float:
        """The injection moment after the warm-up: seeded per (seed, fault name), so a fault
        strikes at the same moment whether it runs alone (--only) or in the whole campaign."""
        if fault.at is not None:
            return fault.at
        rng = np.random.default_rng([self.seed, zlib.crc32(fault.name.encode())])
        return float(rng.uniform(0.05, 0.35))

    # -- set-up --------------------------------------------------------------------------------
    def _build(self):
        from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
        from heavylift.virtual_bus.rig.faults.hooks import OperatorOverride
        from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

        sim = Simulation(SimSetup(payload=self.payload, friction="compensated", seed=self.seed), None,
                         frame_sink=ForwardSink())
        task = RepresentativeTask(TASKS[self.payload](), sim.plant)
        sim.attach_operator(OperatorOverride(task))
        sim.start()
        return sim

    def _writer(self, fault: Fault):
        from heavylift.dbc import load_protocol
        from heavylift.gateway.capture import CaptureWriter
        from heavylift.virtual_bus.rig.runner import BUSES

        self.out.mkdir(parents=True, exist_ok=True)
        return CaptureWriter(self.out / f"{fault.name}.mcap", BUSES, protocol=load_protocol(), decode=False,
                             run={"fault": fault.name, "seed": self.seed, "payload": self.payload},
                             sources={b: f"heavylift:{b} (fault campaign)" for b in BUSES})

    # -- one fault ------------------------------------------------------------------------------
    def run(self, fault: Fault) -> FaultResult:
        wall0 = time.perf_counter()
        sim = self._build()
        if not fault.fresh_start:
            for _ in range(round(self.warmup_s * RATE_HZ)):
                sim.step_cycle()
        t_inj = round((sim.k / RATE_HZ + self.offset(fault)) * RATE_HZ) / RATE_HZ
        writer = self._writer(fault) if self.capture else None
        if writer is not None:
            sim.frame_sink.target = writer
        ctx = Context(sim, t_inj, self.seed)
        mon = Monitor(sim)
        notes: list[str] = []

        def mark(what: str) -> None:
            if writer is not None:
                writer.add_telemetry(FAULT_TOPIC, round(sim.k * 1e9 / RATE_HZ),
                                     {"fault": fault.name, "event": what, "t": sim.k / RATE_HZ})

        def run_to(t: float, stop: Callable[[], bool] | None = None) -> None:
            while sim.k / RATE_HZ < t - 1e-9:
                for actor in ctx.actors:
                    actor(sim)
                sim.step_cycle()
                mon.sample()
                if stop is not None and stop():
                    return

        error = t_clear = recovered_at = None
        try:
            run_to(t_inj)
            ctx.t = sim.k / RATE_HZ
            mon.arm(ctx.t)
            fault.inject(ctx)
            mark("inject")
            run_to(t_inj + fault.duration_s)
            t_clear = sim.k / RATE_HZ
            if fault.clear is not None:
                ctx.t = t_clear
                fault.clear(ctx)
                mark("clear")
            if fault.rule.recover:
                recovered_at = self._recover(mon, run_to, t_clear + fault.recovery_s)
                if recovered_at is not None:  # normal operation is judged on what follows the recovery too
                    run_to(sim.k / RATE_HZ + RESUMED_S)
            else:
                run_to(t_clear + 0.1)
        except Exception as e:  # a fault that breaks the simulation is a finding, not a crash
            error = f"{type(e).__name__}: {e}"
        finally:
            for actor in ctx.actors:
                if hasattr(actor, "close"):
                    actor.close()
        mark("end")
        captured = read_back = records = 0
        if writer is not None:
            stats = writer.close()
            captured = sim.frame_sink.frames
            read_back, records = _read_capture(self.out / f"{fault.name}.mcap")
            if stats.dropped_frames:
                notes.append(f"capture refused {stats.dropped_frames} frames")
        lost, rejected = _frame_losses(sim, mon, ctx)
        sim.close()
        extra_failures: list[str] = []
        if fault.check is not None and error is None:
            extra_failures, extra_notes = fault.check(ctx)
            notes += extra_notes
        struck = ctx.struck_at
        result = judge(fault, mon, t_inj=t_inj, t_struck=t_inj if struck is None else max(struck, t_inj),
                       t_clear=t_clear, recovered_at=recovered_at, lost=lost, rejected=rejected, captured=captured,
                       read_back=read_back, records=records, capture=self.capture, error=error, notes=notes,
                       never_struck=bool(ctx.state.get("strikers")) and struck is None)
        result.failures += extra_failures
        result.passed = not result.failures
        result.wall_s = time.perf_counter() - wall0
        return result

    @staticmethod
    def _recover(mon, run_to, until: float) -> float | None:
        """Run until the system has been back in running/position for SETTLED_S; when it came back."""
        settled = {"since": None}

        def back() -> bool:
            if not (mon.phase[-1] == "running" and mon.mode[-1] == "position"):
                settled["since"] = None
                return False
            if settled["since"] is None:
                settled["since"] = mon.t[-1]
            return mon.t[-1] - settled["since"] >= SETTLED_S

        run_to(until, back)
        since = settled["since"]
        return since if since is not None and mon.t[-1] - since >= SETTLED_S - 1e-9 else None


def _frame_losses(sim, mon, ctx) -> tuple[int, int]:
    """Frames the fault destroyed on the wire (dropped, corrupted, failed), and the
    frames receivers rejected after the injection (gateway store, drives)."""
    lost = 0
    for injector in ctx.state.get("injectors", ()):
        lost += sum(v for k, v in injector.counts.items() if k != "delay")
    rejected = 0
    base = mon.base
    store = sim.cycle.store
    if sim.cycle is mon._cycle_obj:
        rejected += max(0, sum(store.dropped.values()) - store.dropped.get("id_collision", 0)
                        - base.get(GATEWAY_E2E, 0))
    rejected += max(0, sum(d.diagnostics.rejected_total for d in sim.host.drives.values()) - base.get(DRIVE_E2E, 0))
    return lost, rejected


def _read_capture(path: Path) -> tuple[int, int]:
    from heavylift.gateway.capture.reader import CaptureReader

    frames = records = 0
    with CaptureReader(path) as reader:
        for _ in reader.iter_raw():
            frames += 1
        for _schema, channel, _msg in reader.iter_messages():
            if channel.topic == FAULT_TOPIC:
                records += 1
    return frames, records
