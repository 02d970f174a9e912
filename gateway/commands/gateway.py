"""`heavylift gateway`: the controller daemon on the vehicle computer."""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import signal
import threading

from typing import TYPE_CHECKING

from heavylift.gateway.cli_args import CommandError, InputFile, OutputFile
from heavylift.gateway.live import add_live, fan_out, start_live
from heavylift.gateway.config import (GatewayConfig, check_separate_channels, load_config, override_capture,
                                      parse_bus_arguments)

if TYPE_CHECKING:  # imported inside run(): `heavylift --help` must not load the control stack
    from heavylift.gateway.cycle import GatewayCycle
    from heavylift.gateway.daemon import GatewayDaemon

log = logging.getLogger("heavylift.gateway")


def register(subparsers) -> None:
    p = subparsers.add_parser("gateway", help="run the controller daemon on the buses")
    p.add_argument("--bus", action="append", metavar="[NAME=]INTERFACE:CHANNEL",
                   help="overrides [buses] of the config: socketcan:can0 for every bus, or base=..., end=..., tool=...")
    config_file = InputFile("gateway configuration (TOML)")
    p.add_argument("--config", type=config_file, metavar="FILE",
                   help="TOML configuration (example: gateway/deploy/heavylift.toml)")
    p.add_argument("--check-config", type=config_file, metavar="FILE", help="validate a configuration file and exit")
    p.add_argument("--capture", type=OutputFile("capture file (.mcap)"), metavar="FILE.mcap",
                   help="record this gateway's buses and telemetry to MCAP (an existing FILE is kept: moved aside to "
                        "FILE.1.mcap, ...; rotated files are numbered on after those already there)")
    # as `heavylift capture --max-size / --rotate-seconds`; here both may be given: whichever comes first.
    # Plain floats: build_config checks them as the file's [capture] keys, and the error names the option
    p.add_argument("--capture-max-size", type=float, metavar="MB",
                   help="capture files FILE-0001.mcap, ..., a new one at this size (overrides [capture] max_size_mb)")
    p.add_argument("--capture-rotate-seconds", type=float, metavar="S",
                   help="a new capture file every S seconds (overrides [capture] rotate_seconds)")
    p.add_argument("--stats", type=OutputFile("statistics (JSON)", text=True), metavar="FILE.json",
                   help="on exit, write cycles, received/dropped frame counters and compute times as JSON")
    add_live(p)
    p.set_defaults(handler=run)


def build_config(args) -> GatewayConfig:
    config = load_config(args.config) if args.config else GatewayConfig()
    buses = parse_bus_arguments(args.bus)
    if buses:
        config = dataclasses.replace(config, buses={**config.buses, **buses})
        check_separate_channels(config.buses)
    return override_capture(config, path=str(args.capture) if args.capture else None,
                            max_size_mb=args.capture_max_size, rotate_seconds=args.capture_rotate_seconds)


def config_dict(config: GatewayConfig) -> dict:
    return dataclasses.asdict(config)


def load_controller(config: GatewayConfig, machine):
    """The controller the configuration asks for; a configured robot model that does not load is bad input."""
    from heavylift.gateway.controller_setup import build_controller

    try:
        return build_controller(config, machine)
    except Exception as error:  # noqa: BLE001 - MuJoCo's and Pinocchio's parse errors: the file is the problem
        if config.controller.model is None:
            raise  # the packaged model failing is a bug, not bad input
        raise CommandError(f"controller.model {config.controller.model}: cannot load it "
                           f"({type(error).__name__}: {error}); expected an MJCF model of the arm") from None


def run(args) -> int:
    if args.check_config:
        config = load_config(args.check_config)  # a ConfigError is the command's one error line (cli_args)
        c = config.capture
        rotation = " or ".join(x for x in (c.rotate_seconds and f"every {c.rotate_seconds:g} s",
                                           c.max_size_mb and f"at {c.max_size_mb:g} MB") if x)
        capture = f"; capture {c.path}" + (f", a new file {rotation}" if rotation else "") if c.path else ""
        print(f"{args.check_config}: ok (payload {config.controller.payload}, buses "
              + ", ".join(f"{k}={v}" for k, v in config.buses.items()) + f"{capture})")
        return 0
    from heavylift.dbc import load_protocol
    from heavylift.dbc.machine import load_machine
    from heavylift.gateway.buses import close_buses, open_buses
    from heavylift.gateway.cycle import GatewayCycle
    from heavylift.gateway.daemon import GatewayDaemon

    machine = load_machine()
    config = build_config(args)
    controller = load_controller(config, machine)
    buses = open_buses(config.buses)
    protocol = load_protocol()
    live = None
    try:  # the live server first: a port in use is bad input, and no capture file is created for it
        live = start_live(args.live, tuple(config.buses), protocol=protocol)
        capture = open_capture(config, protocol)
    except BaseException:  # no bus may be left open ("HeavyliftBus was not properly shut down")
        close_buses(buses)
        if live is not None:
            live.close()
        raise
    cycle = GatewayCycle(protocol, machine, config, controller)
    daemon = GatewayDaemon(cycle, buses, capture=fan_out(capture, live))
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    try:
        daemon.run(stop)
    finally:
        close_buses(buses)
        if live is not None:
            live.close()
        if capture is not None:
            stats = capture.close()
            log.info("capture %s: %s", config.capture.path, stats.report())
    log.info("gateway exited: %d cycles, dropped %s", cycle.stats.cycles, dict(cycle.store.dropped))
    if args.stats:
        write_stats(args.stats, cycle, daemon)
    return 0


def open_capture(config: GatewayConfig, protocol):
    """The capture of [capture] / --capture, rotating as configured; None without a path. It never replaces
    a file (so a restarted gateway keeps the run before it): see `gateway.capture.writer`."""
    from heavylift.gateway.capture import CaptureWriter

    c = config.capture
    if not c.path:
        return None
    return CaptureWriter(c.path, tuple(config.buses), protocol=protocol, config=config_dict(config),
                         sources=dict(config.buses), max_bytes=c.max_bytes, rotate_seconds=c.rotate_seconds)


def write_stats(path: str, cycle: GatewayCycle, daemon: GatewayDaemon) -> None:
    """The exit statistics as JSON."""
    stats = {
        "cycles": cycle.stats.cycles,
        "last_sync_cycle": cycle.cycle,
        "missed_cycles": cycle.stats.missed_cycles,
        "not_computed": cycle.stats.not_computed,
        "send_errors": daemon.send_errors,
        "phase": cycle.supervisor.phase.name.lower(),
        "events": [[t, e] for t, e in cycle.stats.events],
        "compute": daemon.compute.summary(),
        "rx_by_bus": daemon.rx_counters(),  # per bus: frames received, handed to the capture
        **cycle.store.counters(),
    }
    write_json(path, stats)


def write_json(path: str, data: dict) -> None:
    """JSON written atomically (a reader never sees half a file): the --stats of the gateway and the plant."""
    tmp = f"{path}.tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)
