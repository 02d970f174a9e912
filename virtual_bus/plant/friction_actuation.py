"""Puts the true friction into the MuJoCo simulation, and reads back what it did.

Why not an explicit force in qfrc_applied: with the reflected masses and 1 ms
steps, an explicit tanh-smoothed Coulomb force is either unstable (steep slope)
or so smooth that stick-slip disappears. Instead each step the *level* of the
Coulomb part (velocity-shaped, load-dependent, drifting) is written into MuJoCo's
frictionloss of the tendon/dof, which the constraint solver enforces implicitly:
true stiction up to the level at rest (s(0) = b1, above the sliding level), exact
sliding force when moving. The viscous part goes into the (implicitly integrated)
damping. Only the LuGre variant is an explicit force (its bristle ODE is solved
exactly per step; its gains are chosen for explicit stability).

Drive channels, in the machine's drive order: LA_A, LA_B (tendons), LA_J3 (the j3
dof), DD_J4, DD_J5, DD_J6 (dofs). Signed forces are along the channel's positive direction.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from .friction import FrictionConfig, LuGreState
from .friction_drift import FrictionDrift
from .names import PlantNames

# A frictionloss of exactly 0 removes the constraint row; keep a negligible floor so
# the efc rows of the six channels stay at fixed indices (no per-step search).
_FLOOR = 1e-6


class FrictionActuation:
    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, config: FrictionConfig, names: PlantNames,
                 rng: np.random.Generator):
        self.model, self.data, self.config = model, data, config
        self.ten_ids = np.array([model.tendon(n).id for n in names.tendons])
        self.dof_ids = np.array([model.joint(names.drive_joint[n]).dofadr[0]
                                 for n in names.drives if n in names.drive_joint])
        self._tens = _as_slice(self.ten_ids)
        self._dofs = _as_slice(self.dof_ids)
        self._dd_dofs = _as_slice(self.dof_ids[1:])
        self.drift = (FrictionDrift(config.drift, 6, rng) if config.drift is not None else None)
        lin = [config.linear[n] for n in names.linear]
        dd = [config.direct[n] for n in names.direct]
        self._lin, self._dd = lin, dd
        # cached views into MuJoCo's arrays (attribute access costs ~0.3 us each)
        self._ten_fl, self._dof_fl = model.tendon_frictionloss, model.dof_frictionloss
        self._ten_damp, self._dof_damp = model.tendon_damping, model.dof_damping
        self._qfrc_applied = data.qfrc_applied
        self.coulomb = np.zeros(6)   # Coulomb level in force this step (>= 0)
        self.viscous = np.zeros(6)   # viscous coefficient this step
        self.lugre = LuGreState(3) if config.form == "lugre" else None
        self._tmp = np.zeros(6)
        # rows exist from the first forward on (levels are set per step by apply())
        model.tendon_frictionloss[self._tens] = np.maximum(model.tendon_frictionloss[self._tens], _FLOOR)
        model.dof_frictionloss[self._dofs] = np.maximum(model.dof_frictionloss[self._dofs], _FLOOR)

    def reset(self):
        if self.lugre is not None:
            self.lugre.reset()

    def apply(self, now: float, v, f_load, tau_dd, brake, dt: float) -> None:
        """Set this step's friction. v: channel velocities (6); f_load: load-cell
        forces of la_a, la_b, la_j3 (3, the static load of eq. 1); tau_dd: motor
        torques of j4..j6 (3, eq. 2); brake: extra holding level per channel (6).

        Scalar Python on purpose: for six channels it is several times faster than
        numpy's per-call overhead (this runs 1000 times per simulated second)."""
        form = self.config.form
        c = [0.0] * 6
        visc = [0.0] * 6
        if form != "none":
            vl = v.tolist()
            fl_ = f_load.tolist()
            tl = tau_dd.tolist()
            for i, p in enumerate(self._lin):
                s = p.b1 + p.b2 * (1.0 - math.exp(-p.b3 * abs(vl[i])))
                c[i] = (p.a2 + p.a1 * abs(fl_[i])) * s
                visc[i] = p.a3
            for k, p in enumerate(self._dd):
                tau = tl[k]
                level = max(p.a2 + p.a3 * abs(tau) + p.a4 * tau * tau, 0.0)
                visc[3 + k] = p.a1 * level
                if form == "stribeck":
                    st = self.config.stribeck
                    x = vl[3 + k] / st.v_stribeck
                    level *= 1.0 + (st.static_ratio - 1.0) * math.exp(-x * x)
                c[3 + k] = level
        self.coulomb[:] = c
        self.viscous[:] = visc
        if self.drift is not None and form != "none":
            kc, kv = self.drift.advance(now)
            self.coulomb *= kc
            self.viscous *= kv
        fl = self._tmp
        np.add(self.coulomb, brake, out=fl)
        if self.lugre is not None:
            # LuGre carries the J4-J6 Coulomb part explicitly; frictionloss = brake only
            f = self.lugre.update(v[3:], self.coulomb[3:], self.config.lugre, dt)
            self._qfrc_applied[self._dd_dofs] = f
            fl[3:] = brake[3:]
        np.maximum(fl, _FLOOR, out=fl)
        self._ten_fl[self._tens] = fl[:2]
        self._dof_fl[self._dofs] = fl[2:]
        self._ten_damp[self._tens] = self.viscous[:2]
        self._dof_damp[self._dofs] = self.viscous[2:]

    def check_rows(self) -> None:
        """Verify (after mj_step1/mj_forward) that the efc friction rows are where
        realised() reads them: j3..j6 dofs first, then tendons la_a, la_b."""
        d = self.data
        nf = 6
        types = d.efc_type[:nf].tolist()
        ids = d.efc_id[:nf].tolist()
        want_t = [int(mujoco.mjtConstraint.mjCNSTR_FRICTION_DOF)] * 4 + [
            int(mujoco.mjtConstraint.mjCNSTR_FRICTION_TENDON)] * 2
        want_i = self.dof_ids.tolist() + self.ten_ids.tolist()
        if types != want_t or ids != want_i:
            raise RuntimeError(f"unexpected friction constraint rows {types} {ids}")

    def realised(self, v: np.ndarray, out: np.ndarray) -> np.ndarray:
        """Signed friction force per channel that acted during the last step:
        constraint (Coulomb/stiction, including a holding brake when engaged) +
        viscous damping + explicit LuGre. Call after mj_step2."""
        f = self.data.efc_force
        out[:2] = f[4:6]
        out[2:] = f[:4]
        np.multiply(self.viscous, v, out=self._tmp)
        out -= self._tmp
        if self.lugre is not None:
            out[3:] += self.lugre.force
        return out


def _as_slice(ids: np.ndarray):
    """Contiguous index arrays become slices: basic indexing writes through views
    without allocating."""
    if len(ids) and np.all(np.diff(ids) == 1):
        return slice(int(ids[0]), int(ids[-1]) + 1)
    return ids
