"""Per-cycle observation of a running fault: what every detector did, and where the payload is.

Once armed (at the injection) the Monitor timestamps each detector's first
reaction:

    gateway supervisor  the phase leaves RUNNING (SAFE_HOLD, or a restarted gateway's WAIT_NODES)
    drive watchdog      a drive reports TIMEOUT
    drive fault         a drive latches FAULT (sensor fault, e-stop)
    gateway E2E         the gateway's input store drops a frame (CRC, counter)
    drive E2E           a drive rejects a frame (CRC, counter)
    collision monitor   the gateway hears its own IDs from another node
    contact detector    the controller reports contact (observer frozen)

Every cycle it records the true payload position and the tracking error: the
true payload against the payload position of the controller's latest desired
joints. On a cycle without a new command (the gateway dead or not computing)
the desired position is the last one commanded, which is what the drives were
last told to do.
"""

from __future__ import annotations

import math

import numpy as np

from heavylift.dbc.enums import DriveState
from heavylift.virtual_bus.rig.faults.rules import COLLISION, CONTACT, DRIVE, DRIVE_E2E, GATEWAY, GATEWAY_E2E, RATE_HZ, WATCHDOG

DEAD = "dead"  # phase shown while the gateway process is killed


class Monitor:
    def __init__(self, sim):
        self.sim = sim
        self.t: list[float] = []
        self.err: list[float] = []
        self.phase: list[str] = []
        self.mode: list[str] = []
        self.payload: list[np.ndarray] = []
        self.first: dict[str, float] = {}
        self.onset: dict[str, float] = {}  # per detector: the last valid frame it had before it reacted
        self.armed_at: float | None = None
        self.drive_events: list[str] = []
        self._base: dict = {}
        self._cycle_obj = None
        self._trace_len = len(sim.trace.t)
        self._x_des: np.ndarray | None = None  # payload position of the last command
        self._x_des_of = -1  # trace length it was computed for

    def counters(self) -> dict:
        sim = self.sim
        store = sim.cycle.store
        return {
            GATEWAY_E2E: sum(store.dropped.values()) - store.dropped.get("id_collision", 0),
            COLLISION: sum(store.collisions.values()),
            DRIVE_E2E: sum(d.diagnostics.rejected_total for d in sim.host.drives.values()),
            CONTACT: int(bool(getattr(sim.controller.friction, "in_contact", False))),
        }

    def arm(self, t: float) -> None:
        self.armed_at = t
        self._base = self.counters()
        self._cycle_obj = self.sim.cycle

    @property
    def base(self) -> dict:
        return self._base

    def gateway_alive(self) -> bool:
        return getattr(self.sim.gateway, "cycle", None) is not None

    def _desired(self) -> np.ndarray | None:
        """Payload position of the last desired joints (computed only when a cycle had no command)."""
        tr = self.sim.trace
        if not len(tr.q_des):
            return None
        if self._x_des_of != len(tr.q_des):

            self._x_des = self.sim.controller.model.frame_position(tr.q_des[-1])
            self._x_des_of = len(tr.q_des)
        return self._x_des

    def sample(self) -> None:
        sim = self.sim
        t = sim.k / RATE_HZ
        truth = sim.plant.payload_pose()[0].copy()
        tr = sim.trace
        if len(tr.t) > self._trace_len:  # this cycle produced a command: its error is in the trace
            self._trace_len = len(tr.t)
            err = tr.tracking_error[-1]
        else:
            x_des = self._desired()
            err = math.nan if x_des is None else float(np.linalg.norm(x_des - truth))
        cycle = sim.cycle
        phase = cycle.supervisor.phase.value if self.gateway_alive() else DEAD
        self.t.append(t)
        self.err.append(err)
        self.phase.append(phase)
        self.mode.append(cycle.supervisor.mode.value)
        self.payload.append(truth)
        if self.armed_at is None:
            return
        first = self.first
        if cycle is not self._cycle_obj:  # the gateway restarted: its counters started again
            self._cycle_obj = cycle
            self._base = {**self.counters(), DRIVE_E2E: self._base[DRIVE_E2E]}
        if GATEWAY not in first and phase not in ("running", DEAD):
            first[GATEWAY] = t
            stale = self._stale_since(cycle)
            if stale is not None:
                self.onset[GATEWAY] = stale
        for name, drive in sim.host.drives.items():
            state = int(drive.state)
            if state == DriveState.TIMEOUT and WATCHDOG not in first:
                first[WATCHDOG] = t
                self.onset[WATCHDOG] = drive.watchdog.last_valid
                self.drive_events.append(f"{name} TIMEOUT")
            if state == DriveState.FAULT and DRIVE not in first:
                first[DRIVE] = t
                self.drive_events.append(f"{name} FAULT")
        now = self.counters()
        for key in (GATEWAY_E2E, COLLISION, DRIVE_E2E, CONTACT):
            if key not in first and now[key] > self._base.get(key, 0):
                first[key] = t

    @staticmethod
    def _stale_since(cycle) -> float | None:
        """Bus time of the oldest last-valid frame among the streams the gateway finds stale."""
        number = cycle.cycle if cycle.cycle is not None else 0
        limit = cycle.config.supervision.feedback_stale_cycles
        times = [latest.timestamp for name, latest in cycle.store.latest.items()
                 if (name.startswith("FB_") or name == "IMU_ACCEL") and number - latest.cycle > limit]
        return min(times) if times else None

    def window(self, t0: float, t1: float, *, inclusive: bool = True) -> list[int]:
        return [i for i, t in enumerate(self.t) if t0 <= t and (t <= t1 if inclusive else t < t1)]
