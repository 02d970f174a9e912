"""`heavylift plant`: the simulated machine, its drives and sensors, on real or virtual buses."""

from __future__ import annotations

import logging
import signal
import threading

from heavylift.gateway.cli_args import SEED, OutputFile, seconds
from heavylift.gateway.commands.gateway import write_json
from heavylift.gateway.config import ConfigError, parse_bus_arguments
from heavylift.gateway.live import add_live, start_live
from heavylift.virtual_bus.commands import add_plant_options, add_sea_state, plant_options
from heavylift.virtual_bus.rig.cases import TASK_NAMES

log = logging.getLogger("heavylift.plant")
PATROL = "patrol"  # virtual_bus.plant.tasks.Patrol: the payload's task waypoints there and back, for ever


def register(subparsers) -> None:
    p = subparsers.add_parser("plant", help="run the simulated manipulator (SYNC master, drives, sensors) on a bus")
    p.add_argument("--bus", action="append", metavar="[NAME=]INTERFACE:CHANNEL", required=True,
                   help="socketcan:vcan0 for every bus, or base=..., end=..., tool=... (repeat)")
    p.add_argument("--payload", choices=("heavy", "light", "none"), default="heavy")
    p.add_argument("--friction", choices=("paper", "none", "stribeck", "lugre"), default="paper")
    p.add_argument("--task", choices=(*TASK_NAMES, PATROL), default=None,
                   help="an operator performs this task; patrol: the payload's task waypoints there and back, "
                        "in position mode, for as long as the plant runs")
    p.add_argument("--seed", type=SEED, default=0)
    add_sea_state(p)
    add_plant_options(p)
    p.add_argument("--no-screw-friction", action="store_true",
                   help="the actuator drives without their screw friction feed-forward (the force loop alone)")
    p.add_argument("--realtime", action="store_true",
                   help="pace to the wall clock as a SYNC master (a late cycle slips the schedule) and count overruns")
    p.add_argument("--duration", type=seconds(), default=None, metavar="S", help="stop after S simulated seconds")
    p.add_argument("--wait", type=seconds(60.0), default=0.2, metavar="S",
                   help="simulated clock: longest wall time to wait for a cycle's setpoints (default 0.2)")
    p.add_argument("--stats", type=OutputFile("statistics (JSON)", text=True), metavar="FILE.json",
                   help="on exit, write cycles, overruns, slipped seconds, longest cycle (and patrol laps) as JSON")
    add_live(p)
    p.set_defaults(handler=run)


def build_operator(task: str | None, payload: str, plant):
    """The operator of --task (None: nobody at the controls)."""
    from heavylift.virtual_bus.plant.tasks import TASKS, Patrol, RepresentativeTask

    if task is None:
        return None
    if task == PATROL:
        if payload not in TASKS:
            raise SystemExit(f"heavylift plant: --task patrol follows the payload's task; payload {payload} has none")
        return Patrol(TASKS[payload](), plant)
    return RepresentativeTask(TASKS[task](), plant)


def run(args) -> int:
    from heavylift.dbc import load_protocol
    from heavylift.gateway.buses import close_buses, exact_id_filters, open_buses
    from heavylift.virtual_bus.plant.base_motion import ship_motion
    from heavylift.virtual_bus.plant.host import PlantHost
    from heavylift.virtual_bus.plant.plant_friction import build_plant
    from heavylift.virtual_bus.plant.process import PlantProcess

    protocol = load_protocol()
    try:
        specs = parse_bus_arguments(args.bus)
    except ConfigError as e:
        raise SystemExit(f"heavylift plant: {e}")
    friction_file, variation = plant_options(args)
    plant = build_plant(args.payload, args.friction, friction_file=friction_file, variation=variation, seed=args.seed,
                        base_motion=ship_motion(args.sea_state, args.seed))
    host = PlantHost(protocol, plant, screw_friction=not args.no_screw_friction)
    operator = build_operator(args.task, args.payload, plant)
    if operator is not None:
        host.operator = operator
        host.sample = host.read_sensors(plant.time)
    # the plant only consumes what is addressed to its drives: let the kernel drop the rest
    consumed = {fid for d in host.drives.values() for fid in d.frame_ids}
    filters = {bus: exact_id_filters({c.frame_id for c in protocol.on_bus(bus) if c.frame_id in consumed})
               for bus in specs}
    try:
        buses = open_buses(specs, can_filters=filters)
    except ConfigError as e:
        raise SystemExit(f"heavylift plant: {e}")
    try:
        live = start_live(args.live, tuple(specs), protocol=protocol)
    except BaseException:
        close_buses(buses)
        raise
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    from heavylift.virtual_bus.rig.live_view import watch_plant

    process = PlantProcess(*watch_plant(live, host, buses), realtime=args.realtime, wait_s=args.wait)
    log.info("plant running: payload %s, friction %s, %s clock, task %s", args.payload, args.friction,
             "real-time" if args.realtime else "simulated", args.task or "none")
    try:
        stats = process.run(stop, args.duration)
    finally:
        close_buses(buses)
        if live is not None:
            live.close()
    log.info("plant stopped after %d cycles (%d waits timed out, %d overruns, %.1f s slipped, longest cycle %.1f ms)",
             stats.cycles, stats.waits_timed_out, stats.overruns, stats.slip_s, stats.longest_cycle_s * 1e3)
    if args.stats:
        data = stats.as_dict(host.period) | {"task": args.task, "realtime": args.realtime,
                                             "plant_variation": variation.as_dict() if variation else None}
        if hasattr(operator, "laps"):
            data |= {"legs": operator.legs, "laps": operator.laps}
        write_json(args.stats, data)
    return 0
