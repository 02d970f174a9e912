"""PI force loop of a linear-actuator drive, closed on the actuator's load cell.

The paper compensates J1-J3 friction by sensing, not modelling: an inner PI loop
on the load cell (after the roller screw) makes the force delivered to the arm
follow the controller's force setpoint whatever the screw and gearbox friction
does. Its bandwidth is about ten times the joint position loop's (0.5-0.9 Hz), so
5-9 Hz; configurable.

Structure (two degrees of freedom):

    ref    = M(s) F_sp                M: first-order reference model at the design
                                       bandwidth (wb)
    F_cmd  = ref + kp e + ki int(e)  e = ref - F_loadcell;  ref is the feed-forward
    tau    = F_cmd * L / (2 pi R_g)  nut force -> motor torque (ideal screw+gear)

Why the reference model: with the ideal feed-forward a frictionless, massless
actuator would pass F_sp straight through, so the setpoint bandwidth would be
whatever the structure does; filtering the setpoint fixes it at wb and keeps the
command from exciting the 5-9 Hz structural modes with steps. Why the PI gains:
below the structural modes the plant F_loadcell / F_nut is a gain g <= 1 (the
actuator's reflected mass takes its share of the accelerating force). For the
feedback path alone, C = kp + ki/s around g gives

    T_fb(s) = g (kp s + ki) / ((1 + g kp) s + g ki)

whose -3 dB point is wf (feedback_bandwidth_hz, default = the design bandwidth)
when ki = wf sqrt((1 + g kp)^2 - 2 g^2 kp^2) / g. With the feed-forward the whole
loop is T(s) = M(s) (g + g C) / (1 + g C); for g < 1 the second factor is below 1
near wf, so the reference model's corner is solved (closed form, see
`reference_corner_hz`) to put |T| = 1/sqrt(2) exactly at the design bandwidth. kp is
kept small: integral-dominant force control is the robust choice against a stiff
load (Volpe and Khosla, 1993), and a large kp would amplify a lightly damped
structural resonance directly. Friction before the load cell is a disturbance at
the plant input; the integrator removes it in steady state.

Limits: the setpoint is clipped to +-max_force, the torque to +-max_torque and its
rate to +-max_torque_rate. Anti-windup by conditional integration: while the
output is held by a limit, the integrator does not move deeper into it, and its
force contribution is bounded by integral_limit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class ForceLoopConfig:
    """lead_m: screw lead L [m/rev]; gear_ratio: R_g [motor rev per screw rev];
    max_force [N at the load cell]; max_torque [N m, motor]; max_torque_rate
    [N m/s]; bandwidth_hz: design closed-loop bandwidth; kp [-] (N per N of
    error); plant_gain: the quasi-static F_loadcell/F_nut the gains are designed
    for; integral_limit [N]; viscous_compensation [N s/m]: optional feed-forward
    of known viscous friction from the actuator velocity (0 = pure sensing, as
    the paper); reference_filter: False feeds F_sp straight through."""

    lead_m: float
    gear_ratio: float
    max_force: float
    max_torque: float | None = None
    max_torque_rate: float = 20_000.0
    bandwidth_hz: float = 5.0
    kp: float = 0.2
    plant_gain: float = 1.0
    integral_limit: float | None = None
    viscous_compensation: float = 0.0
    reference_filter: bool = True
    feedforward: bool = True
    feedback_bandwidth_hz: float | None = None

    def __post_init__(self):
        for name in ("lead_m", "gear_ratio", "max_force", "max_torque_rate", "bandwidth_hz", "plant_gain"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"ForceLoopConfig.{name} must be finite and > 0, got {value}")
        if not (0 <= self.kp and self.plant_gain * self.kp < 1.0 / (math.sqrt(2.0) - 1.0)):
            raise ValueError(f"ForceLoopConfig.kp must be in [0, {1 / (math.sqrt(2) - 1) / self.plant_gain:.3g}), got {self.kp}")
        if self.max_torque is None:
            # the motor torque that makes max_force at the nut
            object.__setattr__(self, "max_torque", self.max_force * self.torque_per_newton)
        if not self.max_torque > 0:
            raise ValueError(f"ForceLoopConfig.max_torque must be > 0, got {self.max_torque}")
        if self.feedback_bandwidth_hz is None:
            object.__setattr__(self, "feedback_bandwidth_hz", self.bandwidth_hz)
        if not self.feedback_bandwidth_hz > 0:
            raise ValueError(f"ForceLoopConfig.feedback_bandwidth_hz must be > 0, got {self.feedback_bandwidth_hz}")
        if self.reference_filter and self.feedforward:
            self.reference_corner_hz  # raises if the feedback is too weak for the design
        if self.integral_limit is None:
            object.__setattr__(self, "integral_limit", 0.5 * self.max_force)

    @property
    def torque_per_newton(self) -> float:
        """Motor torque per newton at the nut: L / (2 pi R_g)."""
        return self.lead_m / (2.0 * math.pi * self.gear_ratio)

    @property
    def ki(self) -> float:
        """Integral gain [1/s] placing the feedback loop's -3 dB point at feedback_bandwidth_hz."""
        g, kp = self.plant_gain, self.kp
        wf = 2.0 * math.pi * self.feedback_bandwidth_hz
        return wf * math.sqrt((1.0 + g * kp) ** 2 - 2.0 * (g * kp) ** 2) / g

    def design_response(self, frequency_hz: float) -> complex:
        """T(j w) of the design model (plant = constant gain g): F_loadcell / F_sp."""
        g = self.plant_gain
        s = 2j * math.pi * frequency_hz
        gc = g * (self.kp + self.ki / s)
        ff = g if self.feedforward else 0.0
        if self.reference_filter:
            wr = 2.0 * math.pi * self.reference_corner_hz
            m = wr / (s + wr)
        else:
            m = 1.0
        return m * (ff + gc) / (1.0 + gc)

    @property
    def reference_corner_hz(self) -> float:
        """Corner of the reference model so the whole loop is -3 dB at bandwidth_hz.

        r = |(g + gC)/(1 + gC)| at wb; |M(j wb)| = 1/(sqrt 2 r) needs
        wr = wb sqrt(0.5 / (r^2 - 0.5)). r = 1 (g = 1) gives wr = wb."""
        if not self.feedforward:
            return self.bandwidth_hz
        g = self.plant_gain
        s = 2j * math.pi * self.bandwidth_hz
        gc = g * (self.kp + self.ki / s)
        r2 = abs((g + gc) / (1.0 + gc)) ** 2
        if r2 <= 0.5:
            raise ValueError(
                f"force loop: with plant_gain {g} the feedback (kp {self.kp}, {self.feedback_bandwidth_hz} Hz) "
                f"cannot reach {self.bandwidth_hz} Hz; raise feedback_bandwidth_hz or kp")
        return self.bandwidth_hz * math.sqrt(0.5 / (r2 - 0.5))


class ForceLoopOutput:
    """One step's result: torque, the motor torque command [N m]; reference, the filtered
    force setpoint [N]; error, reference - load cell [N]; force_limited, the setpoint was
    clipped to max_force; torque_limited, the command clipped to max_torque;
    rate_limited, the command slew-limited."""

    def __init__(self, torque: float, reference: float, error: float, force_limited: bool, torque_limited: bool,
                 rate_limited: bool):
        self.torque = torque
        self.reference = reference
        self.error = error
        self.force_limited = force_limited
        self.torque_limited = torque_limited
        self.rate_limited = rate_limited


class ForceLoop:
    """``step(dt, force_setpoint, load_cell_force, velocity) -> ForceLoopOutput``."""

    def __init__(self, config: ForceLoopConfig):
        self.config = config
        self._ki = config.ki
        self._w_ref = 2.0 * math.pi * config.reference_corner_hz
        # the configuration's numbers, read once (the loop runs every physics step)
        self._max_force = config.max_force
        self._max_torque = config.max_torque
        self._max_torque_rate = config.max_torque_rate
        self._torque_per_newton = config.torque_per_newton
        self._integral_limit = config.integral_limit
        self._kp = config.kp
        self._viscous = config.viscous_compensation
        self._filtered = config.reference_filter
        self._feedforward = config.feedforward
        self._integral = 0.0  # force contribution ki * int(e) [N]
        self._reference = 0.0
        self._restart = False  # the next step takes its setpoint as the reference (after reset)
        self._torque = 0.0  # last output, state of the rate limiter

    @property
    def torque(self) -> float:
        return self._torque

    @property
    def integral_force(self) -> float:
        return self._integral

    def reset(self, load_cell_force: float = 0.0) -> None:
        """Bumpless start from what the load cell carries now.

        When a brake has been holding the load, the load cell carries it: pre-loading
        the rate limiter with the torque that holds it means releasing the brake does
        not drop the load while the command slews up from zero. The reference starts
        at the first setpoint, not at the load cell's force: braked in motion, the
        boom's flex mode settles onto the brakes, and the load cell's reading at the
        release holds that transient (heavy payload: LA_A 98 kN against a 91 kN
        setpoint). Started there, the reference model carried it to the setpoint in
        ~30 ms, rang the 5 Hz flex mode +-3 kN and J2 sagged 0.88 mrad (5 mm at the
        payload; 24.7 mm in the real-time soak); from the setpoint, 0.21 mrad."""
        force = max(-self._max_force, min(self._max_force, load_cell_force))
        self._integral = 0.0
        self._restart = True
        self._torque = max(-self._max_torque, min(self._max_torque, force * self._torque_per_newton))

    def step(self, dt: float, force_setpoint: float, load_cell_force: float, velocity: float = 0.0,
             nut_feedforward: float = 0.0) -> ForceLoopOutput:
        """nut_feedforward [N]: added to the command outside the loop, e.g. the screw's
        friction (drives/screw_friction.py); the integrator then carries only what it misses."""
        if not dt > 0:
            raise ValueError(f"ForceLoop dt must be > 0 s, got {dt}")
        max_force, max_torque = self._max_force, self._max_torque
        force_limited = abs(force_setpoint) > max_force
        setpoint = max(-max_force, min(max_force, force_setpoint))

        if self._restart:  # the first step after reset(): start at the setpoint
            self._reference = setpoint
            self._restart = False
        elif self._filtered:
            # exact discretisation of wb/(s+wb), valid for any dt
            alpha = 1.0 - math.exp(-self._w_ref * dt)
            self._reference += alpha * (setpoint - self._reference)
        else:
            self._reference = setpoint
        error = self._reference - load_cell_force

        candidate = self._integral + self._ki * error * dt
        candidate = max(-self._integral_limit, min(self._integral_limit, candidate))
        reference_ff = self._reference if self._feedforward else 0.0
        force_cmd = reference_ff + self._kp * error + candidate + self._viscous * velocity + nut_feedforward
        wanted = force_cmd * self._torque_per_newton

        torque = max(-max_torque, min(max_torque, wanted))
        torque_limited = torque != wanted
        step_max = self._max_torque_rate * dt
        slewed = max(self._torque - step_max, min(self._torque + step_max, torque))
        rate_limited = slewed != torque

        # conditional integration: keep the integrator only if it does not push
        # further into the limit that is holding the output
        held = slewed - wanted  # > 0: output held above what the loop wants
        if held == 0.0 or (held > 0) == (candidate >= self._integral):
            self._integral = candidate
        self._torque = slewed
        return ForceLoopOutput(slewed, self._reference, error, force_limited, torque_limited, rate_limited)
