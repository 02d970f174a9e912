"""A closed-loop run, described as data, and the code that performs it.

Why data: experiments declare the runs they need; `run_all` removes duplicates
(the light compensated task feeds both figure 8 and figure 10) and can spread
them over worker processes, since each run is a pure function of its scenario.
"""

from __future__ import annotations

import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from heavylift.virtual_bus.plant.base_motion import ship_motion
from heavylift.virtual_bus.plant.friction import FrictionConfig
from heavylift.virtual_bus.plant.friction_drift import DriftConfig
from heavylift.virtual_bus.plant.tasks import TASKS, RepresentativeTask
from heavylift.virtual_bus.rig.runner import SimSetup, Simulation, maneuver_errors

from .operators import JointSweeps, RepeatedMoves

# Joint-6 identification pose: the light task's start with J6 at -0.5 rad so that
# sweeps of +-1 rad stay inside its +-1 rad range.
SWEEP_START_Q = (-0.30, 0.30, 0.20, -0.40, 0.40, -0.5)
REPEAT_START_Q = (0.30, 0.25, 0.10, -0.25, -0.30, 0.10)  # the heavy task's start pose


@dataclass(frozen=True)
class Scenario:
    """operator: 'task' (representative task of `payload`), 'sweeps' (J6
    identification, `peaks` rad/s), 'repeat' (figure 9, `repetitions` moves)."""

    operator: str
    payload: str
    friction: str
    seed: int = 0
    plant_form: str | None = None  # None: the form FRICTION_CASES gives `friction`
    drift: DriftConfig | None = None
    duration_s: float | None = None  # task: stop early (reduced runs)
    peaks: tuple[float, ...] = ()
    excursion: float = 1.0
    repetitions: int = 0
    repeat_speed: float = 0.1
    repeat_max_m: float = 0.3
    sea_state: str = "calm"
    plant_variation: object = None  # a PlantVariation: the plant (not the controller) a plausible machine
    # a FrictionFile, the plant's true friction; out of the hash (its tables are dicts): a suite's runs share it
    plant_friction_file: object = field(default=None, hash=False)

    @property
    def key(self) -> str:
        parts = [self.operator, self.payload, self.friction, f"seed{self.seed}"]
        if self.plant_form:
            parts.append(self.plant_form)
        if self.drift is not None:
            parts.append("drift")
        if self.sea_state != "calm":
            parts.append(self.sea_state)
        return "-".join(parts)


@dataclass
class RunResult:
    """Everything an analysis needs from one run (plain arrays: picklable, no sim objects)."""

    scenario: Scenario
    trace: dict  # Trace.arrays()
    viscous_true: np.ndarray  # plant's viscous coefficient J4-J6 per trace row
    sim_s: float
    wall_s: float
    max_error_m: float
    rms_error_m: float
    insertion: dict | None = None
    samples: list = field(default_factory=list)  # repeat: true payload position, home then each endpoint
    record_from_s: float = 0.0  # sweeps: identification data start here (after the warm-up leg)

    def true_friction_magnitude(self, joint: int) -> np.ndarray:
        """|friction| the plant applied to direct drive `joint` (0..2 = J4..J6):
        Coulomb level + viscous x |qd| (LuGre: its steady-state level)."""
        qd = np.abs(self.trace["qd"][:, 3 + joint])
        return self.trace["friction_true"][:, joint] + self.viscous_true[:, joint] * qd


def _plant_friction(sc: Scenario):
    if sc.drift is None:
        return sc.plant_form
    form = sc.plant_form or ("none" if sc.friction == "none" else "paper")
    return FrictionConfig(form=form, drift=sc.drift)


def run_scenario(sc: Scenario) -> RunResult:
    sim = Simulation(SimSetup(payload=sc.payload, friction=sc.friction, seed=sc.seed,
                              plant_friction=_plant_friction(sc), plant_friction_file=sc.plant_friction_file,
                              plant_variation=sc.plant_variation), operator=None,
                     base_motion=ship_motion(sc.sea_state, sc.seed))
    if sc.operator == "task":
        spec = TASKS[sc.payload]()
        operator = RepresentativeTask(spec, sim.plant)
        duration = spec.duration_s if sc.duration_s is None else sc.duration_s
    elif sc.operator == "sweeps":
        operator = JointSweeps(sim.plant, SWEEP_START_Q, 5, sc.peaks, excursion=sc.excursion)
        duration = operator.duration_s
    elif sc.operator == "repeat":
        operator = RepeatedMoves(sim.plant, REPEAT_START_Q, np.random.default_rng(sc.seed), sc.repetitions,
                                 speed=sc.repeat_speed, max_m=sc.repeat_max_m)
        duration = operator.duration_s
    else:
        raise ValueError(f"unknown operator {sc.operator!r}")
    sim.attach_operator(operator)
    viscous, samples = [], []
    pending = list(getattr(operator, "sample_times", ()))
    start = time.perf_counter()
    sim.run(0.0)  # sends the plant's start-up frames; cycles are stepped below to probe the truth
    for _ in range(int(round(duration / sim.period))):
        sim.step_cycle()
        if len(viscous) < len(sim.trace.t):
            viscous.append(sim.plant.friction.viscous[3:].copy())
        if pending and sim.k * sim.period >= pending[0] - 1e-9:
            pending.pop(0)
            samples.append(sim.plant.payload_pose()[0].copy())
    wall = time.perf_counter() - start
    insertion = operator.insertion_error(sim.plant) if sc.operator == "task" else None
    sim.close()
    max_err, rms_err = maneuver_errors(sim.trace)
    return RunResult(sc, sim.trace.arrays(), np.asarray(viscous).reshape(-1, 3), duration, wall, max_err, rms_err,
                     insertion, samples,
                     getattr(operator, "record_from_s", 0.0))


def run_all(scenarios, jobs: int = 1, log=None) -> dict[Scenario, RunResult]:
    """Run each distinct scenario once; `jobs` > 1 spreads them over processes."""
    unique = list(dict.fromkeys(scenarios))
    results = {}
    if jobs <= 1 or len(unique) == 1:
        for sc in unique:
            results[sc] = run_scenario(sc)
            if log:
                log(results[sc])
        return results
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for sc, res in zip(unique, pool.map(run_scenario, unique)):
            results[sc] = res
            if log:
                log(res)
    return results


__all__ = ["RunResult", "Scenario", "run_all", "run_scenario"]
