"""Closed-loop runs through the whole `Simulation` (plant, drives, bus, gateway, controller)."""
from __future__ import annotations

import time
from dataclasses import dataclass

import pytest

from heavylift.virtual_bus.plant.tasks import RepresentativeTask, TaskSpec
from heavylift.virtual_bus.rig.runner import Simulation, SimSetup, maneuver_errors


@dataclass(frozen=True)
class RunResult:
    max_error: float
    rms_error: float
    insertion: dict
    wall_s: float


def run_task(spec: TaskSpec, payload: str, friction: str, duration_s: float | None = None,
             seed: int = 0) -> RunResult:
    sim = Simulation(SimSetup(payload=payload, friction=friction, seed=seed), None)
    task = RepresentativeTask(spec, sim.plant)
    sim.attach_operator(task)  # the task moved the plant to its start pose
    t0 = time.perf_counter()
    sim.run(duration_s if duration_s is not None else spec.duration_s)
    worst, rms = maneuver_errors(sim.trace)
    return RunResult(worst, rms, task.insertion_error(sim.plant), time.perf_counter() - t0)


@pytest.fixture(scope="session")
def closed_loop():
    return run_task
