"""Fit of the direct-drive friction model (eq. 2) to observer estimates (paper V.C).

Pipeline: record (t, a_hat, tau_motor, qd) in position mode -> downsample ->
drop |qd| < 0.01 rad/s (the observer does not adapt, or lags, near rest) ->
drop the learning transient (every point before |qd| first reached 0.02 rad/s)
-> nonlinear least squares of

    a_hat ~ (1 + a1 |qd|)(a2 + a3 |tau_m| + a4 tau_m^2)

(the observer estimates the friction *magnitude*, so no sgn here).

A fit is refused (``FitResult.usable = False`` with ``reason``) unless the data
excite the model: enough points, a velocity span and a torque span, a
well-conditioned (column-normalised) Jacobian and small parameter uncertainty.
Parameter uncertainty is judged by its effect on the model output,
``stderr_i * max|d f / d a_i| / mean(f)``, which is unit-free and fair to a4
(whose value is tiny because it multiplies tau^2).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from .models import DirectDriveFrictionParams, direct_drive_friction_magnitude

PARAM_NAMES = ("a1", "a2", "a3", "a4")


class FitRecorder:
    """Bounded ring buffer of (t, a_hat, tau_motor, qd), keeping every
    ``decimation``-th sample (the downsampling step happens at record time so
    the buffer spans ``capacity * decimation`` cycles). Also remembers when the
    learning transient ended (first |qd| >= transient_speed)."""

    def __init__(self, capacity: int = 20000, decimation: int = 10, transient_speed: float = 0.02):
        if capacity < 10:
            raise ValueError(f"recorder capacity must be >= 10 samples, got {capacity}")
        if decimation < 1:
            raise ValueError(f"decimation must be >= 1, got {decimation}")
        self._data = np.zeros((capacity, 4))
        self._capacity = capacity
        self._decimation = decimation
        self._transient_speed = transient_speed
        self._count = 0  # samples stored in total (monotonic)
        self._calls = 0
        self.transient_end_time: float | None = None

    def __len__(self) -> int:
        return min(self._count, self._capacity)

    def clear(self, keep_transient: bool = True) -> None:
        self._count = 0
        self._calls = 0
        if not keep_transient:
            self.transient_end_time = None

    def record(self, now: float, a_hat: float, tau_motor: float, qd: float) -> None:
        if self.transient_end_time is None and abs(qd) >= self._transient_speed:
            self.transient_end_time = now
        self._calls += 1
        if (self._calls - 1) % self._decimation:
            return
        self._data[self._count % self._capacity] = (now, a_hat, tau_motor, qd)
        self._count += 1

    def arrays(self):
        """(t, a_hat, tau_motor, qd) in chronological order (copies)."""
        n = len(self)
        if self._count <= self._capacity:
            d = self._data[:n]
        else:
            start = self._count % self._capacity
            d = np.concatenate([self._data[start:], self._data[:start]])
        return tuple(d[:, i].copy() for i in range(4))


@dataclass(frozen=True)
class FitOptions:
    downsample: int = 1  # extra decimation at fit time
    min_speed: float = 0.01  # rad/s, drop slower points
    transient_speed: float = 0.02  # rad/s, drop points before first reached (if no time given)
    min_points: int = 50
    min_velocity_span: float = 0.05  # rad/s span of |qd| at the fit points
    min_torque_span: float = 100.0  # N*m span of |tau_m| at the fit points
    max_condition: float = 1e6  # of the column-normalised Jacobian
    max_output_uncertainty: float = 0.05  # stderr effect / mean model output
    max_mean_percent_error: float = 5.0


@dataclass(frozen=True)
class FitResult:
    usable: bool
    reason: str
    params: DirectDriveFrictionParams | None = None
    std_errors: np.ndarray | None = None
    output_uncertainty: np.ndarray | None = None
    n_points: int = 0
    residual_rms: float = float("nan")
    max_percent_error: float = float("nan")
    mean_percent_error: float = float("nan")
    condition_number: float = float("nan")
    velocity_span: float = float("nan")
    torque_span: float = float("nan")
    extra: dict = field(default_factory=dict)


def select_fit_points(t, a_hat, tau_motor, qd, options: FitOptions, transient_end_time=None):
    """Apply downsample, low-speed and learning-transient filters; returns arrays."""
    t, a_hat, tau_motor, qd = (np.asarray(x, dtype=float)[:: options.downsample] for x in (t, a_hat, tau_motor, qd))
    if transient_end_time is None:
        excited = np.flatnonzero(np.abs(qd) >= options.transient_speed)
        transient_end_time = t[excited[0]] if excited.size else np.inf
    keep = (np.abs(qd) >= options.min_speed) & (t >= transient_end_time) & np.isfinite(a_hat)
    return t[keep], a_hat[keep], tau_motor[keep], qd[keep]


def _model(x, v, tau):
    a1, a2, a3, a4 = x
    return (1.0 + a1 * v) * (a2 + a3 * np.abs(tau) + a4 * tau * tau)


def _jacobian(x, v, tau):
    a1, a2, a3, a4 = x
    at = np.abs(tau)
    load = a2 + a3 * at + a4 * tau * tau
    speed = 1.0 + a1 * v
    return np.column_stack([v * load, speed, speed * at, speed * tau * tau])


def _initial_guess(v, tau, y):
    """Exact linear LS on the expanded basis; a1 from the (v * 1) coefficient."""
    at = np.abs(tau)
    basis = np.column_stack([np.ones_like(v), at, tau * tau, v, v * at, v * tau * tau])
    scale = np.linalg.norm(basis, axis=0)
    scale[scale == 0] = 1.0
    c, *_ = np.linalg.lstsq(basis / scale, y, rcond=None)
    c /= scale
    a2, a3, a4 = c[0], c[1], c[2]
    a1 = c[3] / a2 if a2 != 0 else 0.0
    return np.array([a1, a2, a3, a4])


def fit_direct_drive_friction(
    t, a_hat, tau_motor, qd, options: FitOptions | None = None, transient_end_time=None
) -> FitResult:
    """Run the whole pipeline on raw recorded arrays; never raises on bad data."""
    options = options or FitOptions()
    t, y, tau, qd = select_fit_points(t, a_hat, tau_motor, qd, options, transient_end_time)
    n = y.size
    v = np.abs(qd)
    if n < options.min_points:
        return FitResult(False, f"too few fit points: {n} < {options.min_points} (after dropping |qd| < "
                                f"{options.min_speed} rad/s and the learning transient)", n_points=n)
    v_span = float(v.max() - v.min())
    t_span = float(np.abs(tau).max() - np.abs(tau).min())
    if v_span < options.min_velocity_span:
        return FitResult(False, f"velocity span {v_span:.4g} rad/s < {options.min_velocity_span} rad/s: "
                                "a1 not excited", n_points=n, velocity_span=v_span, torque_span=t_span)
    if t_span < options.min_torque_span:
        return FitResult(False, f"motor torque span {t_span:.4g} N*m < {options.min_torque_span} N*m: "
                                "a3, a4 not excited", n_points=n, velocity_span=v_span, torque_span=t_span)

    x0 = _initial_guess(v, tau, y)
    try:
        sol = least_squares(
            lambda x: _model(x, v, tau) - y, x0, jac=lambda x: _jacobian(x, v, tau), x_scale="jac", method="lm"
        )
    except (ValueError, np.linalg.LinAlgError) as exc:
        return FitResult(False, f"least squares failed: {exc}", n_points=n, velocity_span=v_span, torque_span=t_span)
    x = sol.x
    jac = _jacobian(x, v, tau)
    col = np.linalg.norm(jac, axis=0)
    common = dict(n_points=n, velocity_span=v_span, torque_span=t_span)
    if not sol.success or np.any(col == 0) or not np.all(np.isfinite(x)):
        return FitResult(False, f"least squares did not converge: {sol.message}", **common)
    singular = np.linalg.svd(jac / col, compute_uv=False)
    cond = float(singular[0] / singular[-1]) if singular[-1] > 0 else np.inf
    residual = sol.fun
    dof = max(n - 4, 1)
    s2 = float(residual @ residual) / dof
    model = _model(x, v, tau)
    with np.errstate(divide="ignore", invalid="ignore"):
        pct = 100.0 * np.abs(residual) / np.abs(y)
    quality = dict(
        residual_rms=float(np.sqrt(np.mean(residual**2))),
        max_percent_error=float(np.max(pct)),
        mean_percent_error=float(np.mean(pct)),
        condition_number=cond,
        **common,
    )
    if cond > options.max_condition:
        return FitResult(False, f"ill-conditioned Jacobian: condition {cond:.3g} > {options.max_condition:.3g}",
                         **quality)
    cov = s2 * np.linalg.inv(jac.T @ jac)
    stderr = np.sqrt(np.diag(cov))
    effect = stderr * np.abs(jac).max(axis=0) / np.mean(np.abs(model))
    params = DirectDriveFrictionParams.from_array(x)
    quality.update(std_errors=stderr, output_uncertainty=effect, params=params)
    worst = int(np.argmax(effect))
    if effect[worst] > options.max_output_uncertainty:
        return FitResult(False, f"parameter {PARAM_NAMES[worst]} uncertain: stderr {stderr[worst]:.3g} changes the "
                                f"model by {100 * effect[worst]:.3g}% > {100 * options.max_output_uncertainty:.3g}%",
                         **quality)
    if quality["mean_percent_error"] > options.max_mean_percent_error:
        return FitResult(False, f"model does not fit the estimates: mean error {quality['mean_percent_error']:.3g}%"
                                f" > {options.max_mean_percent_error}%", **quality)
    return FitResult(True, "ok", **quality)


def fit_from_recorder(recorder: FitRecorder, options: FitOptions | None = None) -> FitResult:
    t, a_hat, tau, qd = recorder.arrays()
    if recorder.transient_end_time is None:
        return FitResult(False, "learning transient not over: |qd| never reached the transient speed")
    return fit_direct_drive_friction(t, a_hat, tau, qd, options, recorder.transient_end_time)


__all__ = [
    "FitOptions",
    "FitRecorder",
    "FitResult",
    "PARAM_NAMES",
    "direct_drive_friction_magnitude",
    "fit_direct_drive_friction",
    "fit_from_recorder",
    "select_fit_points",
]
