"""The window faults of a bus: a stuck-dominant bus, an unplugged node, a babbling node.

A `FaultInjector`'s window rules (fault_injection.py) act over a time window rather
than per transmission. `WindowFaults` plays them on the medium's timeline: a window
opens or closes, a stuck-bus error period, an unplugged node's next attempt. What
they do to the error counters is the confinement's business (`stuck_error_period`,
`ack_error`, `bus_stuck`, `bus_released`); what they do to the wire is done
through the medium's `Bus` methods listed below.

- stuck: nothing is transmitted; every 8 bit times each controller with a frame
  to send gets TEC += 8 and each other one REC += 8.
- unplug: the node's port receives nothing and its frames are not acknowledged;
  each attempt ends in an ACK error, retried until the window ends.
- babble: a port of its own (a `SilentPort`) sends one ID back to back.
"""

from __future__ import annotations

import math
from collections import deque
from typing import Protocol

from heavylift.virtual_bus.can_controller import REC_MAX, STUCK_ERROR_INCREMENT, SUSPEND_BITS, ErrorState
from heavylift.virtual_bus.confinement import EPS_BITS, ErrorConfinement
from heavylift.virtual_bus.fault_injection import BABBLE, STUCK, UNPLUG, FaultInjector, FaultRule
from heavylift.virtual_bus.frame import Frame, frame_from_template, template_of
from heavylift.virtual_bus.port import Port, SilentPort

_BUS_OFF = ErrorState.BUS_OFF
_PASSIVE = ErrorState.ERROR_PASSIVE

# timeline event kinds (on the medium's timeline, handed back to on_event)
STUCK_ON, STUCK_STEP, STUCK_OFF = "stuck_on", "stuck_step", "stuck_off"
UNPLUG_ON, UNPLUG_ATTEMPT, UNPLUG_OFF = "unplug_on", "unplug_attempt", "unplug_off"
_RETRY_KINDS = (UNPLUG_ATTEMPT, UNPLUG_OFF, STUCK_OFF)


class Bus(Protocol):
    """What the window faults ask of their medium."""

    channel: str
    ports: list[Port]
    now: float
    error_frames: int
    bus_free_at: float

    def port_named(self, node: str) -> Port: ...

    def attach_port(self, port: Port) -> Port: ...

    def make_frame(self, arbitration_id: int, extended: bool, remote: bool, error: bool, fd: bool, brs: bool,
                   esi: bool, data: bytes, dlc: int, submit_time: float) -> Frame: ...

    def wire(self) -> tuple[Frame | None, float]: ...

    def abort_transmission(self, t: float) -> None: ...

    def release_wire(self, t: float) -> None: ...

    def schedule(self, time: float, owner, kind: str, payload) -> None: ...

    def unschedule(self, drop) -> None: ...

    def refresh_contention(self, port: Port) -> None: ...


class _Stuck:
    """An open stuck-dominant window."""

    def __init__(self, rule: FaultRule, injector, start: float):
        self.rule, self.injector, self.start = rule, injector, start
        self.step = 0  # error periods counted so far
        self.scheduled = False  # a STUCK_STEP event is pending


class _Unplug:
    def __init__(self, rule: FaultRule, injector, port):
        self.rule, self.injector, self.port = rule, injector, port
        self.token = 0  # the pending attempt's token (stale attempts are ignored)
        self.attempt_end: float | None = None


class BabbleQueue(deque):
    """A babbling port's transmit FIFO: every frame taken re-queues the next one, ready at
    once, until the window ends. Only this port pays for it."""

    def __init__(self, bus: Bus, port, template: tuple, data: bytes, end: float, injector):
        super().__init__()
        self.bus, self.port, self.template, self.data, self.end, self.injector = bus, port, template, data, end, injector

    def popleft(self):
        frame = deque.popleft(self)
        start = max(self.bus.bus_free_at, frame.submit_time)
        if start < self.end and not self:
            nxt = frame_from_template(self.template, self.data, start)
            nxt.port = self.port
            deque.append(self, nxt)
            self.injector.counts[BABBLE] += 1
        return frame


class WindowFaults:
    """The open windows of one bus: `stuck` (the open stuck-dominant window, or None),
    the unplugged ports, `babblers` (the babbling ports' FIFOs)."""

    def __init__(self, bus: Bus, confinement: ErrorConfinement, *, bitrate: float, error_frame_seconds: float):
        self._bus = bus
        self._confinement = confinement
        self._bit_time = 1.0 / bitrate
        self._error_frame_seconds = error_frame_seconds
        self.stuck: _Stuck | None = None
        self._unplugs: dict[Port, _Unplug] = {}  # port -> open unplug window
        self.babblers: list[BabbleQueue] = []  # never rebound: the medium holds it for its per-run test

    # -- binding an injector -------------------------------------------------------------

    def bind(self, injector: FaultInjector, now: float) -> None:
        """Schedule `injector`'s window rules from `now` on."""
        for rule in injector.window_rules:
            if rule.end <= now:
                continue
            start = max(rule.start, now)
            if rule.kind == STUCK:
                self._bus.schedule(start, self, STUCK_ON, (rule, injector))
            elif rule.kind == UNPLUG:
                self._bus.schedule(start, self, UNPLUG_ON, (rule, injector))
            elif rule.kind == BABBLE:
                self._start_babbler(rule, injector, start)

    def unbind(self, injector: FaultInjector, now: float) -> None:
        """End `injector`'s windows at `now`; those not yet open never open."""
        self._bus.unschedule(lambda kind, payload: kind in (STUCK_ON, UNPLUG_ON) and payload[1] is injector)
        if self.stuck is not None and self.stuck.injector is injector:
            self._bus.schedule(now, self, STUCK_OFF, self.stuck)
        for window in list(self._unplugs.values()):
            if window.injector is injector:
                self._bus.schedule(now, self, UNPLUG_OFF, window)
        for queue in self.babblers:
            if queue.injector is injector and queue.end > now:
                queue.end = now
                while len(queue) and queue[-1].submit_time >= now:
                    queue.pop()

    def _start_babbler(self, rule: FaultRule, injector, start: float) -> None:
        bus = self._bus
        name = rule.node or "babbler"
        if any(p.node == name for p in bus.ports):
            raise ValueError(f"babble fault: a node {name!r} is already on bus {bus.channel!r}; give the babbler its own name (node=...)")
        port = bus.attach_port(SilentPort(bus, name, receive_error_frames=False))
        arbitration_id = rule.babble_id
        data = bytes(8)
        first = bus.make_frame(arbitration_id, arbitration_id > 0x7FF, False, False, False, False, False, data, 8, start)
        queue = BabbleQueue(bus, port, template_of(first), data, rule.end, injector)
        port.tx = queue
        first.port = port
        deque.append(queue, first)
        injector.counts[BABBLE] += 1
        self.babblers.append(queue)

    # -- what the medium asks -----------------------------------------------------------

    def endless(self) -> bool:
        """A babbler without an end: the bus never goes idle."""
        return any(q.end == math.inf for q in self.babblers)

    def prune_babblers(self, bus_free_at: float) -> None:
        """Forget the babblers whose window has ended and whose FIFO is empty."""
        self.babblers[:] = [q for q in self.babblers if q or q.end > bus_free_at]

    def only_retries_left(self, timeline: list) -> bool:
        """The timeline's next event is an unplugged node's attempt and nothing but such
        endless retries (and window ends) follows: run_until_idle stops there."""
        return timeline[0][2] == UNPLUG_ATTEMPT and all(e[2] in _RETRY_KINDS or e[0] == math.inf for e in timeline)

    def port_detached(self, port: Port) -> None:
        self._unplugs.pop(port, None)

    def poll(self, now: float) -> None:
        """Schedule what new submissions started: a stuck-bus error period for a node that
        now has something to send, an unplugged node's first attempt."""
        stuck = self.stuck
        if stuck is not None and not stuck.scheduled:
            due = self._stuck_due(now)
            if due is not None:
                self._schedule_stuck_step(stuck, max(due, now))
        for window in self._unplugs.values():
            if window.attempt_end is None and window.port.tx:
                self._schedule_attempt(window, now)

    def on_event(self, kind: str, payload, t: float) -> int:
        """One of the windows' timeline events, due at `t`; returns the frames delivered."""
        if kind == STUCK_STEP:
            return self._stuck_step(payload, t)
        if kind == UNPLUG_ATTEMPT:
            window, token = payload
            if token == window.token and self._unplugs.get(window.port) is window:
                return self._unplug_attempt(window, t)
            return 0
        if kind == STUCK_ON:
            return self._stuck_on(*payload, t)
        if kind == STUCK_OFF:
            return self._stuck_off(payload, t)
        if kind == UNPLUG_ON:
            return self._unplug_on(*payload, t)
        if kind == UNPLUG_OFF:
            return self._unplug_off(payload, t)
        raise AssertionError(f"unknown window event {kind!r}")

    # -- stuck-dominant bus ------------------------------------------------------------------

    def _stuck_on(self, rule: FaultRule, injector, t: float) -> int:
        if self.stuck is not None:
            return 0  # overlapping stuck windows: the open one rules
        injector.counts[STUCK] += 1
        self._bus.abort_transmission(t)
        self._confinement.bus_stuck(t)
        stuck = self.stuck = _Stuck(rule, injector, t)
        self._bus.schedule(rule.end, self, STUCK_OFF, stuck)
        due = self._stuck_due(self._bus.now)
        self._schedule_stuck_step(stuck, t if due is None else max(due, t))
        return 0

    def _schedule_stuck_step(self, stuck: _Stuck, after: float) -> None:
        period = STUCK_ERROR_INCREMENT * self._bit_time
        k = max(stuck.step + 1, math.ceil((after - stuck.start) / period - EPS_BITS))
        when = stuck.start + k * period
        if when >= stuck.rule.end:
            return
        stuck.scheduled = True
        self._bus.schedule(when, self, STUCK_STEP, stuck)

    def _stuck_due(self, now: float) -> float | None:
        """The earliest time some on-line controller's counters would change on the stuck bus."""
        online = self._confinement.online
        due = None
        for port in self._bus.ports:
            for c in port.controllers:
                if not online(c):
                    continue
                if c.rec < REC_MAX and not port.tx:
                    return now  # a listener still counting up
                owned = [f.submit_time for f in port.tx if port.owner(f) is c]
                if owned:
                    first = min(owned)
                    due = first if due is None or first < due else due
                elif c.rec < REC_MAX:
                    return now
        return due

    def _stuck_step(self, stuck: _Stuck, t: float) -> int:
        if self.stuck is not stuck:
            return 0
        stuck.scheduled = False
        stuck.step = round((t - stuck.start) / (STUCK_ERROR_INCREMENT * self._bit_time))
        delivered = self._confinement.stuck_error_period(t)
        self._bus.error_frames += 1
        due = self._stuck_due(self._bus.now)
        if due is not None:
            self._schedule_stuck_step(stuck, max(due, t))
        return delivered

    def _stuck_off(self, stuck: _Stuck, t: float) -> int:
        if self.stuck is not stuck:
            return 0
        self.stuck = None
        self._bus.release_wire(t)
        self._confinement.bus_released(t)
        return 0

    # -- unplugged node ----------------------------------------------------------------------

    def _unplug_on(self, rule: FaultRule, injector, t: float) -> int:
        port = self._bus.port_named(rule.node)
        if port in self._unplugs:
            return 0
        injector.counts[UNPLUG] += 1
        window = self._unplugs[port] = _Unplug(rule, injector, port)
        port.unplugged = True
        port.refresh_confinement()
        self._bus.refresh_contention(port)
        self._bus.schedule(rule.end, self, UNPLUG_OFF, window)
        on_wire, wire_end = self._bus.wire()
        start = t if on_wire is None or on_wire.port is not port else wire_end
        self._schedule_attempt(window, start)
        return 0

    def _schedule_attempt(self, window: _Unplug, after: float) -> None:
        port = window.port
        window.token += 1
        window.attempt_end = None
        if not port.tx or port.controller.state is _BUS_OFF:
            return
        head = port.tx[0]
        start = max(after, head.submit_time)
        end = start + head.duration + self._error_frame_seconds
        if end >= window.rule.end:
            return
        window.attempt_end = end
        self._bus.schedule(end, self, UNPLUG_ATTEMPT, (window, window.token))

    def _unplug_attempt(self, window: _Unplug, t: float) -> int:
        port = window.port
        window.attempt_end = None
        if not port.tx:
            return 0
        owner = port.owner(port.tx[0])
        delivered = self._confinement.ack_error(port, t)
        suspend = SUSPEND_BITS * self._bit_time if owner.state is _PASSIVE else 0.0
        self._schedule_attempt(window, t + suspend)
        return delivered

    def _unplug_off(self, window: _Unplug, t: float) -> int:
        port = window.port
        if self._unplugs.get(port) is not window:
            return 0
        del self._unplugs[port]
        window.token += 1
        port.unplugged = False
        port.refresh_confinement()
        self._bus.refresh_contention(port)
        return 0
