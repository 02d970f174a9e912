"""Contact with the environment while the friction observer adapts."""

from __future__ import annotations

from heavylift.virtual_bus.rig.faults.rules import CONTACT, Fault, Rule, dynamics_scale


def contact_faults(short: bool, payload: str = "light") -> list[Fault]:
    from heavylift.virtual_bus.rig.faults.hooks import ContactForce

    def inject(ctx):
        c = ContactForce(ctx.sim, (0.0, 0.0, 300.0))
        c.active = True
        ctx.state["contact"] = c
        ctx.state["a_hat0"] = ctx.sim.controller.friction.a_hat.copy()
        ctx.actors.append(c)
        ctx.actors.append(_Recorder(ctx))

    def clear(ctx):
        ctx.state["contact"].active = False

    return [Fault("contact-while-adapting", "contact", inject, clear=clear, duration_s=0.3,
                  description="a 300 N contact force on the payload in position mode (observer adapting)",
                  # 30 ms for the light payload: the force reaches the F/T sensor through the flex mode
                  rule=Rule(0.03 * dynamics_scale(payload, "flex"), (CONTACT,), reaction="observer frozen"),
                  check=_contact_check)]


class _Recorder:
    def __init__(self, ctx):
        self.ctx = ctx
        self.contact_cycles = 0
        self.frozen_cycles = 0
        self.max_a_hat_change = 0.0
        ctx.state["recorder"] = self

    def __call__(self, sim):
        import numpy as np

        if not self.ctx.state["contact"].active:
            return
        friction = sim.controller.friction
        if getattr(friction, "in_contact", False):
            self.contact_cycles += 1
            if all(s != "observer" for s in friction.sources):
                self.frozen_cycles += 1
        self.max_a_hat_change = max(self.max_a_hat_change,
                                    float(np.max(np.abs(friction.a_hat - self.ctx.state["a_hat0"]))))


def _contact_check(ctx) -> tuple[list[str], list[str]]:
    rec = ctx.state.get("recorder")
    if rec is None:
        return ["contact never applied"], []
    notes = [f"in contact {rec.contact_cycles} cycles, observer not adapting in {rec.frozen_cycles}; "
             f"max |a_hat change| {rec.max_a_hat_change:.2f} N m"]
    failures = []
    if rec.contact_cycles and rec.frozen_cycles < rec.contact_cycles:
        failures.append("the observer kept adapting in contact")
    return failures, notes
