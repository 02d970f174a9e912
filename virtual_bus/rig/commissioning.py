"""Friction commissioning of the direct drives (J4-J6) on the simulated machine.

Per joint, the identification motion (`experiments.operators.JointSweeps`: a warm-up leg, then
half-sine velocity legs back and forth without a stop) with the other joints held; the observer's
estimates in position mode go through the controller's own fit (`fit_direct_drive_friction`, whose
usability checks are the excitation check: enough points, velocity and torque spans, conditioning).

Passes: the first starts from zero, as an uncommissioned machine does. Each later pass starts the
observer from the previous pass's fit: the observer then knows the velocity factor a1 and the load
curve and estimates only the level's correction, so its 1/k lag behind speed changes no longer
biases the fit (with a1 = 0 the first pass's a1 and a3 come out 10-30 % off). The passes stop when
one moves none of a1..a3 by more than CONVERGED, or after the passes asked for.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from heavylift.control.friction.fit import PARAM_NAMES, FitOptions, fit_direct_drive_friction, select_fit_points
from heavylift.control.friction.models import DirectDriveFrictionParams, direct_drive_friction_magnitude

CONVERGED = 0.005  # a pass that moves a1..a3 by less than this fraction adds nothing the fit can resolve
DOWNSAMPLE = 10  # 1 kHz -> 100 Hz: the observer's 20 ms time constant makes neighbours redundant
SWEEP_PEAKS = (0.1, 0.1, 0.1, 0.1)  # rad/s; the first leg is the warm-up (JointSweeps)
SWEEP_EXCURSION = 0.6  # rad per leg


@dataclass(frozen=True)
class CommissionSetup:
    payload: str = "heavy"
    seed: int = 0
    joints: tuple[int, ...] = (0, 1, 2)  # direct drives to commission, 0..2 = J4..J6
    max_passes: int = 4
    peaks: tuple[float, ...] = SWEEP_PEAKS
    excursion: float = SWEEP_EXCURSION
    sim_options: dict = field(default_factory=dict)  # SimSetup fields beyond payload and seed (the plant)
    base_motion: object = None  # the ship's motion under the base (base_motion.ship_motion), None: still


@dataclass
class JointPass:
    fit: dict | None  # a1..a4 (usable or not), None if nothing could be fitted
    usable: bool  # the fit passed the pipeline's checks (points, spans, conditioning, uncertainty, error)
    reason: str
    n_points: int
    max_error: float | None  # the model against the observer's estimates at the fit points, fractions
    mean_error: float | None
    truth_max_error: float | None = None  # the model against the plant's true friction there (simulated)
    truth_mean_error: float | None = None
    points: dict | None = field(default=None, repr=False)  # the fit points (t, qd, tau, a_hat, model, true)

    def report(self) -> dict:
        """The pass without its points (a JSON record)."""
        return {k: v for k, v in self.__dict__.items() if k != "points"}


@dataclass
class JointCommissioning:
    joint_index: int  # 0..2 = J4..J6
    passes: list[JointPass]
    truth: dict | None  # the plant's eq. (2) parameters (simulated machine), a1..a4

    @property
    def final(self) -> JointPass:
        return self.passes[-1]


def _moved(a: dict, b: dict) -> float:
    return max(abs(a[k] - b[k]) / max(abs(b[k]), 1e-12) for k in ("a1", "a2", "a3"))


def pass_duration(setup: CommissionSetup) -> float:
    """Simulated seconds of one pass (JointSweeps' start-up, dwell and legs)."""
    from heavylift.virtual_bus.rig.experiments.operators import JointSweeps

    return JointSweeps.length(setup.peaks, setup.excursion)


def one_pass(setup: CommissionSetup, joint_index: int, prior: DirectDriveFrictionParams | None,
             on_time=None) -> tuple[JointPass, dict | None]:
    """One identification run of direct drive `joint_index` (0..2 = J4..J6) from `prior`;
    on_time(t) gets the pass's simulated time after each cycle."""
    from heavylift.virtual_bus.rig.experiments.operators import JointSweeps
    from heavylift.virtual_bus.rig.experiments.scenarios import SWEEP_START_Q
    from heavylift.virtual_bus.rig.runner import SimSetup, Simulation

    priors = [None, None, None]
    priors[joint_index] = prior
    sim = None

    def on_cycle(_result) -> None:
        on_time(sim.cycle.cycle * sim.period)

    sim = Simulation(SimSetup(payload=setup.payload, friction="compensated", seed=setup.seed, **setup.sim_options),
                     operator=None, base_motion=setup.base_motion, on_cycle=on_cycle if on_time else None,
                     controller_overrides={"friction_prior": tuple(priors) if prior is not None else None})
    try:
        operator = JointSweeps(sim.plant, SWEEP_START_Q, 3 + joint_index, setup.peaks, excursion=setup.excursion)
        sim.attach_operator(operator)
        sim.run(operator.duration_s)
        truth = _plant_truth(sim.plant, sim.machine.drives_of_kind("direct_drive")[joint_index].name)
    finally:
        sim.close()
    tr = sim.trace.arrays()
    keep = (tr["mode"] == "position") & (tr["t"] >= operator.record_from_s)
    t, a_hat = tr["t"][keep], tr["a_hat"][keep, joint_index]
    tau, qd = tr["motor_torque"][keep, joint_index], tr["qd"][keep, 3 + joint_index]
    options = FitOptions(downsample=DOWNSAMPLE)
    res = fit_direct_drive_friction(t, a_hat, tau, qd, options)
    if res.params is None:
        return JointPass(None, False, res.reason, res.n_points, None, None), truth
    fit = dict(zip(PARAM_NAMES, (float(x) for x in res.params.as_array())))
    out = JointPass(fit, res.usable, res.reason, res.n_points, res.max_percent_error / 100.0,
                    res.mean_percent_error / 100.0)
    t_f, y_f, tau_f, qd_f = select_fit_points(t, a_hat, tau, qd, options)
    model = direct_drive_friction_magnitude(res.params, qd_f, tau_f)
    out.points = {"t": t_f, "qd": qd_f, "tau": tau_f, "a_hat": y_f, "model": model, "true": None}
    if truth is not None:
        true = direct_drive_friction_magnitude(DirectDriveFrictionParams(**truth), qd_f, tau_f)
        rel = np.abs(model - true) / true
        out.truth_max_error, out.truth_mean_error = float(rel.max()), float(rel.mean())
        out.points["true"] = true
    return out, truth


def _plant_truth(plant, drive: str) -> dict | None:
    """The plant's eq. (2) parameters of `drive` (its levels, whatever form the plant has)."""
    config = getattr(getattr(plant, "friction", None), "config", None)
    params = None if config is None else config.direct.get(drive)
    if params is None or config.form == "none":
        return None
    return {k: float(getattr(params, k)) for k in PARAM_NAMES}


def commission_joint(setup: CommissionSetup, joint_index: int, on_pass=None, on_time=None) -> JointCommissioning:
    """Passes on one joint until converged. on_pass(joint_index, n, JointPass) after each pass;
    on_time(n, t): pass n's simulated time t."""
    passes, prior, truth = [], None, None
    for n in range(setup.max_passes):
        result, truth = one_pass(setup, joint_index, prior,
                                 None if on_time is None else (lambda t, n=n: on_time(n, t)))
        passes.append(result)
        if on_pass is not None:
            on_pass(joint_index, n, result)
        # A fit refused by a usability check still starts the next pass (it only gives the observer
        # its model; the file takes a usable final fit), unless it is not a friction at all.
        fitted = None if result.fit is None else DirectDriveFrictionParams(**result.fit)
        if fitted is None or not fitted.is_friction:
            break  # the next pass would start from the same knowledge
        converged = (result.usable and len(passes) > 1 and passes[-2].usable
                     and _moved(result.fit, passes[-2].fit) < CONVERGED)
        prior = fitted
        if converged:
            break
    return JointCommissioning(joint_index, passes, truth)
