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
        self.ten_ids = np.array([model.tendon(n).id for n in names.tendons], dtype=np.intp)
        self.dof_ids = np.array([model.joint(names.drive_joint[n]).dofadr[0]
                                 for n in names.drives if n in names.drive_joint], dtype=np.intp)
        self._n_ten = len(self.ten_ids)
        self._ten_index, self._dof_index = self.ten_ids, self.dof_ids
        self._dd_dofs = _as_slice(self.dof_ids[1:])
        self.drift = (FrictionDrift(config.drift, 6, rng) if config.drift is not None else None)
        lin = [config.linear[n] for n in names.linear]
        dd = [config.direct[n] for n in names.direct]
        self._lin, self._dd = lin, dd
        self._n_lin = len(lin)
        # the equations' parameters per channel, one row each (read every step)
        self._eq1 = np.array([[p.a1, p.a2, p.a3, p.b1, p.b2, p.b3] for p in lin], dtype=float).reshape(-1, 6)
        self._eq2 = np.array([[p.a1, p.a2, p.a3, p.a4] for p in dd], dtype=float).reshape(-1, 4)
        self._frictionless = config.form == "none"
        self._stribeck = config.form == "stribeck"
        self._static_ratio, self._v_stribeck = config.stribeck.static_ratio, config.stribeck.v_stribeck
        # MuJoCo's arrays this writes every step (views, stable for the life of model and data)
        self._ten_fl, self._dof_fl = model.tendon_frictionloss, model.dof_frictionloss
        self._ten_damp, self._dof_damp = model.tendon_damping, model.dof_damping
        self._qfrc_applied = data.qfrc_applied
        self._coulomb = np.zeros(6)  # Coulomb level in force this step (>= 0)
        self._viscous = np.zeros(6)  # viscous coefficient this step
        self.lugre = LuGreState(3) if config.form == "lugre" else None
        self._level = np.zeros(6)  # frictionloss this step: Coulomb (unless LuGre) + brake, floored
        # rows exist from the first forward on (levels are set per step by apply())
        tens, dofs = _as_slice(self.ten_ids), _as_slice(self.dof_ids)
        model.tendon_frictionloss[tens] = np.maximum(model.tendon_frictionloss[tens], _FLOOR)
        model.dof_frictionloss[dofs] = np.maximum(model.dof_frictionloss[dofs], _FLOOR)

    @property
    def coulomb(self) -> np.ndarray:
        """Coulomb level per channel this step (>= 0; a view)."""
        return np.asarray(self._coulomb)

    @property
    def viscous(self) -> np.ndarray:
        """Viscous coefficient per channel this step (a view)."""
        return np.asarray(self._viscous)

    def reset(self):
        if self.lugre is not None:
            self.lugre.reset()

    def apply(self, now: float, v, f_load, tau_dd, brake, dt: float) -> None:
        """Set this step's friction. v: channel velocities (6); f_load: load-cell
        forces of la_a, la_b, la_j3 (3, the static load of eq. 1); tau_dd: motor
        torques of j4..j6 (3, eq. 2); brake: extra holding level per channel (6)."""
        c, visc, n_lin = self._coulomb, self._viscous, self._n_lin
        for i in range(6):
            c[i] = visc[i] = 0.0
        if not self._frictionless:
            for i in range(n_lin):  # eq. (1)
                p = self._eq1[i]
                a1, a2, a3, b1, b2, b3 = p[0], p[1], p[2], p[3], p[4], p[5]
                shaping = b1 + b2 * (1.0 - math.exp(-b3 * abs(v[i])))
                c[i] = (a2 + a1 * abs(f_load[i])) * shaping
                visc[i] = a3
            for k in range(len(self._dd)):  # eq. (2)
                p = self._eq2[k]
                a1, a2, a3, a4 = p[0], p[1], p[2], p[3]
                tau = tau_dd[k]
                level = max(a2 + a3 * abs(tau) + a4 * tau * tau, 0.0)
                visc[n_lin + k] = a1 * level
                if self._stribeck:
                    x = v[n_lin + k] / self._v_stribeck
                    level *= 1.0 + (self._static_ratio - 1.0) * math.exp(-x * x)
                c[n_lin + k] = level
            if self.drift is not None:
                kc, kv = self.drift.advance(now)
                for i in range(6):
                    c[i] *= kc[i]
                    visc[i] *= kv[i]
        fl = self._level
        for i in range(6):
            fl[i] = c[i] + brake[i]
        if self.lugre is not None:
            # LuGre carries the J4-J6 Coulomb part explicitly; frictionloss = brake only
            f = self.lugre.update(np.asarray(v)[3:], self.coulomb[3:], self.config.lugre, dt)
            self._qfrc_applied[self._dd_dofs] = f
            for i in range(3, 6):
                fl[i] = brake[i]
        for i in range(6):
            fl[i] = max(fl[i], _FLOOR)
        n_ten = self._n_ten
        for i in range(n_ten):  # channels: the tendons first, then the dofs
            self._ten_fl[self._ten_index[i]] = fl[i]
            self._ten_damp[self._ten_index[i]] = visc[i]
        for i in range(6 - n_ten):
            self._dof_fl[self._dof_index[i]] = fl[n_ten + i]
            self._dof_damp[self._dof_index[i]] = visc[n_ten + i]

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

    def realised(self, v, out) -> None:
        """Signed friction force per channel that acted during the last step:
        constraint (Coulomb/stiction, including a holding brake when engaged) +
        viscous damping + explicit LuGre. Call after mj_step2."""
        f = self.data.efc_force  # its size follows the constraints: read anew after each step
        out[0], out[1] = f[4], f[5]
        for i in range(4):
            out[2 + i] = f[i]
        for i in range(6):
            out[i] = out[i] - self._viscous[i] * v[i]
        if self.lugre is not None:
            for i in range(3):
                out[3 + i] = out[3 + i] + self.lugre.force[i]


def _as_slice(ids: np.ndarray):
    """Contiguous index arrays become slices: basic indexing writes through views
    without allocating."""
    if len(ids) and np.all(np.diff(ids) == 1):
        return slice(int(ids[0]), int(ids[-1]) + 1)
    return ids
