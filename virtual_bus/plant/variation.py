"""A plausible machine: the plant's true friction, payload mass and structural stiffness varied.

`PlantVariation.draw(seed)` draws the factors from a random stream of its own (the seed together with
VARIATION_STREAM), so the same variation seed gives the same machine under any run seed, and changing
the variation never changes the run's sensor noise, drift or sea. It applies to the plant only: the
controller's model stays the nominal machine, which is the point (a controller tuned on the nominal
machine, run on one it was not tuned on).

    friction  each parameter's level x U[0.7, 1.3], independently per drive and parameter
              (eq. 1: a1, a2, a3; eq. 2: a1..a4; positive factors keep the signs)
    payload   the payload body's mass x U[0.95, 1.05], its inertia with it (the same box, denser)
    structure every flex joint's stiffness x U[0.9, 1.1] (one factor: the boom's section stiffness is
              one uncertain property, so the bending modes keep their shapes and move together)
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import mujoco
import numpy as np

from .friction import FrictionConfig

# Spreads of issue 20's plausible machine: friction levels +-30 %, payload mass +-5 %, stiffness +-10 %.
FRICTION_SPREAD = 0.30
MASS_SPREAD = 0.05
STIFFNESS_SPREAD = 0.10
# The variation's own stream: SeedSequence([VARIATION_STREAM, seed]) shares no state with the run's
# SeedSequence(seed) (other entropy), so no variation seed reproduces a run seed's noise.
VARIATION_STREAM = 0x504C414E54  # "PLANT"
# Factors per drive kind, in parameter order: eq. (1) a1..a3 (the b shaping is a shape, not a level),
# eq. (2) a1..a4. Four are drawn for every drive so a drive's factors do not depend on the others' kinds.
EQ1_KEYS = ("a1", "a2", "a3")
EQ2_KEYS = ("a1", "a2", "a3", "a4")
KEYS_OF_KIND = {"linear_actuator": EQ1_KEYS, "direct_drive": EQ2_KEYS}
_DRAWN_PER_DRIVE = 4


@dataclass(frozen=True)
class PlantVariation:
    """The drawn factors (hashable: a scenario may carry it)."""

    seed: int
    friction: tuple[tuple[str, tuple[float, ...]], ...]  # (drive, (factor per parameter level ...))
    payload_mass: float
    stiffness: float

    @classmethod
    def draw(cls, seed: int, machine=None) -> "PlantVariation":
        """The machine of variation `seed`; `machine`: the machine description whose drives are varied
        (default: the packaged one)."""
        if machine is None:
            from heavylift.dbc.machine import load_machine

            machine = load_machine()
        rng = np.random.default_rng(np.random.SeedSequence([VARIATION_STREAM, int(seed)]))
        # the structure's factors first, then the friction's: adding a drive changes no mass or stiffness
        payload_mass = float(rng.uniform(1.0 - MASS_SPREAD, 1.0 + MASS_SPREAD))
        stiffness = float(rng.uniform(1.0 - STIFFNESS_SPREAD, 1.0 + STIFFNESS_SPREAD))
        levels = rng.uniform(1.0 - FRICTION_SPREAD, 1.0 + FRICTION_SPREAD, size=(len(machine.drives), _DRAWN_PER_DRIVE))
        friction = tuple((d.name, tuple(float(f) for f in row[:len(KEYS_OF_KIND[d.kind])]))
                         for d, row in zip(machine.drives, levels))
        return cls(int(seed), friction, payload_mass, stiffness)

    def apply_friction(self, config: FrictionConfig) -> FrictionConfig:
        """`config` with every eq. (1) / eq. (2) level scaled by its factor (drives without factors kept)."""
        factors = dict(self.friction)

        def scaled(params, keys):
            return {n: dataclasses.replace(p, **{k: getattr(p, k) * f for k, f in zip(keys, factors[n])})
                    if n in factors else p for n, p in params.items()}

        return dataclasses.replace(config, linear=scaled(config.linear, EQ1_KEYS),
                                   direct=scaled(config.direct, EQ2_KEYS))

    def apply_model(self, model: mujoco.MjModel, payload_body: str, flex_prefix: str) -> None:
        """Scale the payload body's mass and inertia and every flex joint's stiffness in `model`."""
        body = model.body(payload_body).id
        model.body_mass[body] *= self.payload_mass
        model.body_inertia[body] *= self.payload_mass
        for j in range(model.njnt):
            if model.joint(j).name.startswith(flex_prefix):
                model.jnt_stiffness[j] *= self.stiffness

    def apply_plant(self, plant) -> None:
        """Vary a built `Plant`'s model, then recompute what MuJoCo derives from masses (mj_setConst)
        and place it again at its nominal pose: the flex joints' static deflection and the hold forces
        are those of the varied machine."""
        from .transmission import nominal_q

        self.apply_model(plant.model, plant.names.payload_body, plant.names.flex_prefix)
        mujoco.mj_setConst(plant.model, plant.data)
        plant.set_state(nominal_q(plant.model))

    def as_dict(self) -> dict:
        """For summary.json and the capture's metadata: the seed and every factor by name."""
        return {"seed": self.seed, "payload_mass": self.payload_mass, "stiffness": self.stiffness,
                "friction": {n: dict(zip(EQ1_KEYS if len(f) == len(EQ1_KEYS) else EQ2_KEYS, f))
                             for n, f in self.friction},
                "spreads": {"friction": FRICTION_SPREAD, "payload_mass": MASS_SPREAD, "stiffness": STIFFNESS_SPREAD}}
