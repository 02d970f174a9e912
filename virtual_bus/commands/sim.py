"""`heavylift sim`: a full simulated run, plant and gateway over the timed virtual bus."""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from heavylift.gateway.cli_args import SEED, OutputDir, seconds
from heavylift.gateway.live import add_live, fan_out, start_live
from heavylift.gateway.progress import Progress, add_progress
from heavylift.virtual_bus.commands import add_friction_file, add_plant_options, add_sea_state, plant_options
from heavylift.virtual_bus.rig.cases import FRICTION_CASES, TASK_NAMES

log = logging.getLogger("heavylift.sim")


def register(subparsers) -> None:
    p = subparsers.add_parser("sim", help="run the manipulator in simulation: plant + gateway over the virtual bus")
    p.add_argument("--payload", choices=("heavy", "light"), default="heavy")
    p.add_argument("--friction", choices=tuple(FRICTION_CASES), default="compensated",
                   help="none: frictionless plant; uncompensated: paper friction, no compensation; "
                        "compensated: paper friction and the full compensation architecture (default)")
    p.add_argument("--task", choices=TASK_NAMES, default=None,
                   help="representative task (default: the payload's own)")
    p.add_argument("--seed", type=SEED, default=0, help="seeds sensor noise, friction drift and the sea (default 0)")
    add_sea_state(p)
    add_plant_options(p)
    add_friction_file(p)
    p.add_argument("--duration", type=seconds(1e6), default=None, metavar="S", help="stop after S simulated seconds")
    p.add_argument("--out", type=OutputDir("run's results"), default=None,
                   help="output folder (default: a new folder under runs/)")
    p.add_argument("--no-plot", action="store_true", help="skip the tracking-error plot")
    p.add_argument("--no-capture", action="store_true", help="do not write DIR/capture.mcap")
    add_live(p)
    add_progress(p)
    p.set_defaults(handler=run)


def _out_dir(args) -> Path:
    if args.out is not None:
        return args.out
    stamp = time.strftime("%Y%m%d-%H%M%S")
    sea = "" if args.sea_state == "calm" else f"-{args.sea_state}"
    base = Path("runs") / f"{stamp}-{args.payload}-{args.friction}-seed{args.seed}{sea}"
    path, n = base, 1
    while path.exists():
        n += 1
        path = base.with_name(f"{base.name}-{n}")
    return path


@dataclass(frozen=True)
class SimConfig:
    """What one `heavylift sim` run is: the campaign's grid builds these too (one field per axis)."""

    payload: str = "heavy"
    friction: str = "compensated"
    task: str | None = None  # default: the payload's own
    seed: int = 0
    sea_state: str = "calm"
    duration_s: float | None = None  # default: the task's own
    plant_friction_file: object = None  # a FrictionFile (read once, so a campaign's workers need no file)
    plant_variation: int | None = None  # the plausible machine's seed; None: the nominal machine
    friction_file: str | None = None  # the commissioned friction the gateway loads; None: learning from zero


def run(args) -> int:
    friction_file, _ = plant_options(args)
    config = SimConfig(payload=args.payload, friction=args.friction, task=args.task, seed=args.seed,
                       sea_state=args.sea_state, duration_s=args.duration, plant_friction_file=friction_file,
                       plant_variation=args.plant_variation,
                       friction_file=None if args.friction_file is None else str(args.friction_file))
    out = _out_dir(args)
    from heavylift.virtual_bus.rig.runner import BUSES

    live = start_live(args.live, BUSES)  # before any output: a port in use is bad input, nothing written
    try:
        with Progress(simulated_duration(config), mode=args.progress, desc="heavylift sim") as progress:
            summary = simulate(config, out, plot=not args.no_plot, capture=not args.no_capture,
                               on_time=progress.update, live=live)
    finally:
        if live is not None:
            live.close()
    from heavylift.virtual_bus.rig.report import format_table

    print(format_table(summary), end="")
    print(f"results in {out}/")
    return 0


def plant_record(config: SimConfig, variation) -> dict:
    """The plant's machine for summary.json and the capture: the friction file read, the variation drawn."""
    ff = config.plant_friction_file
    return {"plant_friction_file": None if ff is None else ff.where,
            "plant_variation": None if variation is None else variation.as_dict()}


def simulated_duration(config: SimConfig) -> float:
    """The run's simulated seconds: --duration, or the task's own length."""
    if config.duration_s is not None:
        return config.duration_s
    from heavylift.virtual_bus.plant.tasks import TASKS

    return TASKS[config.task or config.payload]().duration_s


def simulate(config: SimConfig, out: Path | None, *, plot: bool = True, capture: bool = True,
             on_time: Callable[[float], None] | None = None, live=None) -> dict:
    """Run one configured simulation and return its summary. With `out`, write summary.json there (and
    the capture and the plot, as asked); with out=None write nothing (a campaign's worker: the client
    stores the summary). `on_time(t)` gets the simulated time after each control cycle. `live`: a
    gateway.live.LiveServer that gets what the capture gets."""
    # heavy imports (MuJoCo, Pinocchio, scipy) only when a run starts: `heavylift --help` stays quick
    from heavylift.dbc import load_protocol
    from heavylift.gateway.capture import CaptureWriter
    from heavylift.gateway.transforms import CycleTelemetry
    from heavylift.virtual_bus.plant.base_motion import ship_motion
    from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
    from heavylift.virtual_bus.rig.report import TRACKING_SPEC_M, plot_tracking, write_summary
    from heavylift.virtual_bus.rig.runner import BUSES, SimSetup, Simulation, maneuver_errors

    task_name = config.task or config.payload
    spec = TASKS[task_name]()
    duration = spec.duration_s if config.duration_s is None else config.duration_s
    if not duration > 0:
        raise SystemExit(f"heavylift sim: --duration must be positive, got {duration}")
    capture = capture and out is not None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    from heavylift.virtual_bus.plant.variation import PlantVariation

    variation = PlantVariation.draw(config.plant_variation) if config.plant_variation is not None else None
    setup = SimSetup(payload=config.payload, friction=config.friction, seed=config.seed,
                     plant_friction_file=config.plant_friction_file, plant_variation=variation,
                     friction_file=config.friction_file)
    writer = None
    if capture:
        writer = CaptureWriter(out / "capture.mcap", BUSES, protocol=load_protocol(),
                               config=dataclasses.asdict(setup),
                               run={"payload": config.payload, "friction": config.friction, "task": task_name,
                                    "seed": config.seed, "sea_state": config.sea_state, "duration_s": duration,
                                    **plant_record(config, variation)},
                               sources={b: f"heavylift:{b} (in-process simulation)" for b in BUSES})
    period = 1.0 / setup.rate_hz

    def on_cycle(result) -> None:
        # the callback only reads the cycle count: what the run computes does not depend on who watches
        if telemetry is not None:
            telemetry.add(result, sim.cycle.cycle, round(sim.cycle.cycle * 1e9 / setup.rate_hz))
        if on_time is not None:
            on_time(sim.cycle.cycle * period)

    sink = fan_out(writer, live)
    sim = Simulation(setup, operator=None, base_motion=ship_motion(config.sea_state, config.seed),
                     raw_sink=sink.write_raw if sink else None,
                     on_cycle=on_cycle if sink is not None or on_time is not None else None)
    telemetry = CycleTelemetry(sink, sim.controller.model, setup.rate_hz) if sink is not None else None
    task = RepresentativeTask(spec, sim.plant)
    sim.attach_operator(task)
    log.info("running %s task, payload %s, friction %s, seed %d, %s sea, %.1f s simulated -> %s",
             task_name, config.payload, config.friction, config.seed, config.sea_state, duration, out)
    start, cpu_start = time.perf_counter(), time.process_time()
    sim.run(duration)
    wall = time.perf_counter() - start
    sim.close()
    capture_stats = writer.close() if writer is not None else None
    # the process's CPU (every thread: the capture's writer too) from the run's start to the capture's close
    cpu = time.process_time() - cpu_start
    max_err, rms_err = maneuver_errors(sim.trace)
    insertion = task.insertion_error(sim.plant)
    summary = {
        "payload": config.payload, "friction": config.friction, "task": task_name, "seed": config.seed,
        "sea_state": config.sea_state, **plant_record(config, variation), "friction_file": config.friction_file,
        "sim_seconds": duration, "wall_seconds": wall,
        "real_time_factor": duration / wall, "cpu_seconds": cpu, "cpu_real_time_factor": duration / cpu,
        "max_tracking_error_m": max_err, "rms_tracking_error_m": rms_err,
        "tracking_ok": bool(max_err <= TRACKING_SPEC_M),
        "insertion_error_m": insertion["lateral_m"], "inserted": insertion["inserted"], "insertion": insertion,
        "cycles": sim.cycle.stats.cycles, "missed_cycles": sim.cycle.stats.missed_cycles,
        "not_computed": sim.cycle.stats.not_computed,
        "load_peak": sim.load_peak, "gateway_dropped": dict(sim.cycle.store.dropped),
        "gateway_compute": sim.gateway.compute.summary(),
        "events": [f"{t:.3f} s {e}" for t, e in sim.cycle.stats.events],
    }
    if capture_stats is not None:
        summary["capture"] = {"path": str(out / "capture.mcap"), "frames": capture_stats.frames,
                              "dropped_frames": capture_stats.dropped_frames,
                              "dropped_telemetry": capture_stats.dropped_telemetry,
                              # malformed frames: not written (by reason), and written as received (by reason)
                              "unwritable_frames": dict(capture_stats.unwritable_by_reason),
                              "irregular_frames": dict(capture_stats.irregular_by_reason),
                              "unwritable_telemetry": capture_stats.unwritable_telemetry}
    if out is not None:
        write_summary(out, summary)
        if plot:
            plot_tracking(out, sim.trace, f"{task_name} task, {config.payload} payload, friction {config.friction}")
    return summary
