"""An encoder that freezes or goes noisy, a sensor node that repeats its last frame."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.families.common import NEXT_CYCLE_S, STALE_S
from heavylift.virtual_bus.rig.faults.rules import DRIVE, GATEWAY, GATEWAY_E2E, Fault, Rule, dynamics_scale

FROZEN_TRAVEL_RAD = 0.003  # the encoder check's 2 mrad tolerance plus what its leak forgets


def sensor_faults(short: bool, payload: str = "light") -> list[Fault]:
    from heavylift.virtual_bus.rig.faults.hooks import FrozenFrames, SensorTamper

    def tamper(channel, index, mode, **kw):
        def inject(ctx):
            ctx.state["tamper"] = SensorTamper(ctx.sim, channel, index, mode, seed=ctx.seed, **kw)
            ctx.state["tamper"].install()
            ctx.state.setdefault("strikers", []).append(ctx.state["tamper"])

        def clear(ctx):
            ctx.state["tamper"].remove()
        return inject, clear

    def frozen_node(frame_id):
        def inject(ctx):
            ff = ctx.state["ff"] = FrozenFrames(ctx.sim, [frame_id])
            # prime with the frame of the next cycle, then freeze
            ff.frozen = False
            ctx.actors.append(_FreezeAfterOne(ff))
            ctx.state.setdefault("strikers", []).append(ff)

        def clear(ctx):
            ctx.state["ff"].frozen = False
            ctx.state["ff"].ids.clear()
        return inject, clear

    out = []
    # Rule corrected: it said "detected within 50 ms of the injection". A frozen encoder is
    # not wrong while the joint stands still (seed 0: J5 sticks in stiction for the first
    # 0.2 s of the freeze), so no detector can promise a time from the freeze itself. The
    # drive's encoder check (drives/encoder_check.py) trips after 2 mrad of motion the
    # encoder does not show. Timed from the first misleading reading (the real joint
    # 0.5 mrad off the frozen value, hooks.FREEZE_NOTICE), at the >= 0.02 rad/s a
    # winding-up loop reaches, that is within 0.15 s; and the check below holds the
    # mechanism to its claim: caught before the joint is 3 mrad (2 mrad + what the leak
    # forgets) off. The freeze lasts 0.6 s so that a joint that starts moving late is
    # still seen. Motion before detection is held to 2.5 cm like every fault's.
    inject, clear = tamper("q", 4, "freeze")
    out.append(Fault("encoder-freezes", "sensors", inject, clear=clear, duration_s=0.6,
                     description="J5's encoder value (and velocity) freeze while the joint moves",
                     # 0.15 s for the light payload; the heavy payload's slower loop winds up later
                     rule=Rule(0.15 * dynamics_scale(payload, "loop"), (GATEWAY, DRIVE)),
                     check=_frozen_encoder_travel))
    inject, clear = tamper("q", 4, "noise", sigma=0.002)
    out.append(Fault("encoder-noisy", "sensors", inject, clear=clear, duration_s=0.3,
                     description="J5's encoder gains 2 mrad of white noise",
                     rule=Rule(0.05, (GATEWAY, DRIVE), must_detect=False)))
    inject, clear = frozen_node(0x221)
    out.append(Fault("imu-node-frozen", "sensors", inject, clear=clear, duration_s=0.3,
                     description="the accelerometer node hangs and repeats its last frame (same counter and CRC)",
                     rule=Rule(NEXT_CYCLE_S, (GATEWAY_E2E, GATEWAY))))
    if not short:
        inject, clear = frozen_node(0x224)
        out.append(Fault("ft-node-frozen", "sensors", inject, clear=clear, duration_s=0.3,
                         description="the payload F/T node repeats its last frame",
                         rule=Rule(STALE_S, (GATEWAY_E2E, GATEWAY))))
    return out


def _frozen_encoder_travel(ctx) -> tuple[list[str], list[str]]:
    """How far the real joint was off the frozen reading when the drive caught it."""
    from heavylift.drives.state_machine import Event

    tamper, drive = ctx.state["tamper"], ctx.sim.host.drives["DD_J5"]
    caught = [tr.time for tr in drive.diagnostics.transitions
              if tr.event is Event.SENSOR_FAULT and tr.time >= tamper.installed_at]
    if not caught:
        return [], ["the encoder check did not trip"]
    off = max((o for t, o in tamper.offset if t <= caught[0]), default=0.0)
    failures = [] if off <= FROZEN_TRAVEL_RAD else [f"J5 {off * 1e3:.1f} mrad off its frozen reading before caught > 3"]
    return failures, [f"J5 was {off * 1e3:.2f} mrad off its frozen reading when the drive caught it"]


class _FreezeAfterOne:
    def __init__(self, ff):
        self.ff, self.n = ff, 0

    def __call__(self, sim):
        self.n += 1
        if self.n == 2 and self.ff.ids:
            self.ff.frozen = True
