"""Node heartbeat (HB_x), CANopen style: BOOTUP once at start, then every 100 ms.

NodeState reports the drive's availability to the gateway (the DBC's choices):
PRE_OPERATIONAL (127) while DISABLED (alive, configurable, not driving),
OPERATIONAL (5) while ENABLED or HOLD, STOPPED (4) while latched in FAULT or
TIMEOUT (needs a RESET_FAULT). BOOTUP (0) is sent once, first. The heartbeat has
no E2E (it is its own liveness check); HeartbeatCounter counts +1 per heartbeat.
"""
from __future__ import annotations

from heavylift.dbc import MessageCodec
from heavylift.dbc.enums import DriveState, NodeState
from heavylift.drives.io import Frame


def node_state(state: DriveState) -> NodeState:
    if state in (DriveState.ENABLED, DriveState.HOLD):
        return NodeState.OPERATIONAL
    if state in (DriveState.FAULT, DriveState.TIMEOUT):
        return NodeState.STOPPED
    return NodeState.PRE_OPERATIONAL


class Heartbeat:
    def __init__(self, codec: MessageCodec, period_s: float = 0.1):
        if not period_s > 0:
            raise ValueError(f"heartbeat period must be > 0 s, got {period_s}")
        self._codec = codec
        self.period_s = period_s
        self._count = 0
        self._next_due: float | None = None  # None: BOOTUP not sent yet

    def _frame(self, state: NodeState) -> Frame:
        data = self._codec.encode({"NodeState": int(state), "HeartbeatCounter": self._count})
        self._count = (self._count + 1) & 0xFF
        return Frame(self._codec.frame_id, data)

    def boot(self, now: float) -> list[Frame]:
        self._next_due = now + self.period_s
        return [self._frame(NodeState.BOOTUP)]

    def poll(self, now: float, state: DriveState) -> list[Frame]:
        if self._next_due is None:
            return self.boot(now)
        if now + 1e-9 < self._next_due:
            return []
        # next beat on the grid, not now + period: no drift, and no burst after a gap
        while self._next_due <= now + 1e-9:
            self._next_due += self.period_s
        return [self._frame(node_state(state))]
