"""PID gains from a closed-loop bandwidth and damping ratio.

The paper sets the joint loops a decade below the structural resonance: 0.5 Hz
(heavy payload, 5 Hz resonance) and 0.9 Hz (light, 9 Hz), damping 0.7; the
payloads' schedule is in the machine description (heavylift.dbc.machine).

Design model per joint: a rigid inertia ``J s^2`` (J = effective joint inertia
M_ii of the rigid model at a nominal pose; gravity is cancelled by feed-forward,
friction by the compensators). With derivative on measurement the loop is

    T(s) = (Kp s + Ki) / (J s^3 + Kd s^2 + Kp s + Ki)

Poles are placed at a 2nd-order pair (wn, zeta) plus a slow real integral pole
at -p, p = integral_ratio * wn:

    J (s^2 + 2 zeta wn s + wn^2)(s + p)  ->  Kd = J (2 zeta wn + p)
                                              Kp = J (wn^2 + 2 zeta wn p)
                                              Ki = J wn^2 p

For p -> 0 this is Kp = J wn^2, Kd = 2 zeta wn J and T is the standard
second-order low-pass whose -3 dB bandwidth is

    wb = wn * sqrt(1 - 2 zeta^2 + sqrt(4 zeta^4 - 4 zeta^2 + 2))   (= 1.010 wn at 0.7)

(not wn, and not the 2.05 wn of the error-feedback form with a zero at
-Kp/Kd, which derivative-on-measurement avoids). The pole at -p and the zero at
-Ki/Kp nearly cancel; the small remaining shift of the bandwidth is removed by
solving for wn numerically so that |T(j wb)| = 1/sqrt(2) exactly.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .pid import PidGains

def second_order_bandwidth_ratio(zeta: float) -> float:
    """-3 dB bandwidth / wn of wn^2/(s^2 + 2 zeta wn s + wn^2)."""
    z2 = zeta * zeta
    return float(np.sqrt(1.0 - 2.0 * z2 + np.sqrt(4.0 * z2 * z2 - 4.0 * z2 + 2.0)))


def closed_loop_polynomials(inertia: float, kp: float, ki: float, kd: float):
    """(numerator, denominator) of T(s) for J s^2 with PID, D on measurement."""
    return np.array([kp, ki]), np.array([inertia, kd, kp, ki])


def closed_loop_magnitude(inertia, kp, ki, kd, omega):
    num, den = closed_loop_polynomials(inertia, kp, ki, kd)
    s = 1j * np.asarray(omega, dtype=float)
    return np.abs(np.polyval(num, s) / np.polyval(den, s))


def closed_loop_bandwidth(inertia, kp, ki, kd) -> float:
    """-3 dB bandwidth [rad/s] of T(s), found by bracketing |T| = 1/sqrt(2)."""
    target = 1.0 / np.sqrt(2.0)
    wn_guess = np.sqrt(kp / inertia)
    f = lambda w: closed_loop_magnitude(inertia, kp, ki, kd, w) - target
    lo, hi = 1e-6 * wn_guess, wn_guess
    while f(hi) > 0:
        hi *= 2.0
    return float(brentq(f, lo, hi, xtol=1e-12 * wn_guess))


@dataclass(frozen=True)
class LoopDesign:
    """What the gains were designed for (kept for logging/tests)."""

    bandwidth_hz: float
    damping_ratio: float
    wn: np.ndarray  # rad/s per joint
    inertia: np.ndarray  # nominal J per joint
    integral_ratio: float


def _gains_for(inertia: float, wn: float, zeta: float, integral_ratio: float):
    p = integral_ratio * wn
    kd = inertia * (2.0 * zeta * wn + p)
    kp = inertia * (wn * wn + 2.0 * zeta * wn * p)
    ki = inertia * wn * wn * p
    return kp, ki, kd


def design_pid(
    inertia,
    bandwidth_hz: float,
    damping_ratio: float,
    integral_ratio: float = 0.1,
    i_limit=np.inf,
    d_cutoff_hz: float | None = None,
) -> tuple[PidGains, LoopDesign]:
    """Gains for joints of nominal inertia ``inertia`` (array, kg*m^2 or kg).

    d_cutoff_hz defaults to 20x the bandwidth: high enough that its phase lag at
    the crossover is a few degrees, low enough to cut encoder-velocity noise.
    """
    inertia = np.atleast_1d(np.asarray(inertia, dtype=float))
    if np.any(inertia <= 0) or not np.all(np.isfinite(inertia)):
        raise ValueError(f"nominal joint inertias must be finite and > 0, got {inertia}")
    if not bandwidth_hz > 0:
        raise ValueError(f"bandwidth_hz must be > 0, got {bandwidth_hz}")
    if not 0 < damping_ratio < 2:
        raise ValueError(f"damping_ratio must be in (0, 2), got {damping_ratio}")
    if not 0 <= integral_ratio < 0.5:
        raise ValueError(f"integral_ratio (integral pole / wn) must be in [0, 0.5), got {integral_ratio}")
    wb = 2.0 * np.pi * bandwidth_hz
    # Bandwidth scales linearly with wn at fixed zeta and ratio: solve once for J = 1.
    wn0 = wb / second_order_bandwidth_ratio(damping_ratio)
    bw_unit = closed_loop_bandwidth(1.0, *_gains_for(1.0, wn0, damping_ratio, integral_ratio))
    wn = wn0 * wb / bw_unit
    kp, ki, kd = (np.array(v) for v in zip(*[_gains_for(j, wn, damping_ratio, integral_ratio) for j in inertia]))
    gains = PidGains(
        kp=kp,
        ki=ki,
        kd=kd,
        i_limit=np.broadcast_to(np.asarray(i_limit, dtype=float), inertia.shape).copy(),
        d_cutoff_hz=20.0 * bandwidth_hz if d_cutoff_hz is None else d_cutoff_hz,
    )
    return gains, LoopDesign(bandwidth_hz, damping_ratio, np.full(inertia.shape, wn), inertia, integral_ratio)
