"""`heavylift gateway`: the controller daemon on the vehicle computer."""

from __future__ import annotations

import dataclasses
import json
import logging
import os
import signal
import threading

from typing import TYPE_CHECKING

from gateway.config import ConfigError, GatewayConfig, load_config, parse_bus_arguments

if TYPE_CHECKING:  # imported inside run(): `heavylift --help` must not load the control stack
    from gateway.cycle import GatewayCycle
    from gateway.daemon import GatewayDaemon

log = logging.getLogger("heavylift.gateway")


def register(subparsers) -> None:
    p = subparsers.add_parser("gateway", help="run the controller daemon on the buses")
    p.add_argument("--bus", action="append", metavar="[NAME=]INTERFACE:CHANNEL",
                   help="overrides [buses] of the config: socketcan:can0 for every bus, or base=..., end=..., tool=...")
    p.add_argument("--config", metavar="FILE", help="TOML configuration (example: gateway/deploy/heavylift.toml)")
    p.add_argument("--check-config", metavar="FILE", help="validate a configuration file and exit")
    p.add_argument("--capture", metavar="FILE.mcap", help="record this gateway's buses and telemetry to MCAP")
    p.add_argument("--stats", metavar="FILE.json",
                   help="on exit, write cycles, received/dropped frame counters and compute times as JSON")
    p.set_defaults(handler=run)


def build_config(args) -> GatewayConfig:
    config = load_config(args.config) if args.config else GatewayConfig()
    buses = parse_bus_arguments(args.bus)
    if buses:
        config = dataclasses.replace(config, buses={**config.buses, **buses})
    if args.capture:
        config = dataclasses.replace(config, capture=args.capture)
    return config


def config_dict(config: GatewayConfig) -> dict:
    return dataclasses.asdict(config)


def build_controller(config: GatewayConfig):
    from control.controller import Controller, ControllerConfig
    from virtual_bus.plant.names import model_path

    c = config.controller
    path = c.model or str(model_path(c.payload))
    return Controller(ControllerConfig(mjcf_path=path, payload=c.payload, friction_compensation=c.friction,
                                       qd_max=config.limits.joint_speed))


def run(args) -> int:
    if args.check_config:
        try:
            config = load_config(args.check_config)
        except ConfigError as e:
            print(f"invalid: {e}")
            return 2
        print(f"{args.check_config}: ok (payload {config.controller.payload}, buses "
              + ", ".join(f"{k}={v}" for k, v in config.buses.items()) + ")")
        return 0
    from dbc import load_protocol
    from gateway.buses import close_buses, open_buses
    from gateway.capture import CaptureWriter
    from gateway.cycle import GatewayCycle
    from gateway.daemon import GatewayDaemon

    try:
        config = build_config(args)
        controller = build_controller(config)
        buses = open_buses(config.buses)
    except ConfigError as e:
        raise SystemExit(f"heavylift gateway: {e}")
    protocol = load_protocol()
    cycle = GatewayCycle(protocol, config, controller)
    capture = None
    if config.capture:
        capture = CaptureWriter(config.capture, tuple(config.buses), protocol=protocol,
                                config=config_dict(config), sources={k: v for k, v in config.buses.items()})
    daemon = GatewayDaemon(cycle, buses, capture=capture)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    try:
        daemon.run(stop)
    finally:
        close_buses(buses)
        if capture is not None:
            stats = capture.close()
            log.info("capture %s: %s", config.capture, stats.report())
    log.info("gateway exited: %d cycles, dropped %s", cycle.stats.cycles, dict(cycle.store.dropped))
    if args.stats:
        write_stats(args.stats, cycle, daemon)
    return 0


def write_stats(path: str, cycle: GatewayCycle, daemon: GatewayDaemon) -> None:
    """The exit statistics as JSON, written atomically (a reader never sees half a file)."""
    stats = {
        "cycles": cycle.stats.cycles,
        "last_sync_cycle": cycle.cycle,
        "missed_cycles": cycle.stats.missed_cycles,
        "not_computed": cycle.stats.not_computed,
        "send_errors": daemon.send_errors,
        "phase": cycle.supervisor.phase.name.lower(),
        "events": [[t, e] for t, e in cycle.stats.events],
        "compute": daemon.compute.summary(),
        **cycle.store.counters(),
    }
    tmp = f"{path}.tmp"
    with open(tmp, "w") as f:
        json.dump(stats, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)
