"""The medium's error-confinement machinery: counting errors, state changes, bus-off and
recovery, and the window faults (stuck-dominant bus, unplugged node, babbling node).

Mixed into `Medium` (medium.py stays the fast path; this is the cold one). The
rules themselves are in error_confinement.py; the fault kinds in faults.py.

Timeline: things that happen at a time rather than per frame (a window opens or
closes, a stuck-bus error period, an unplugged node's next attempt, the end of
an error-passive node's suspend-transmission, a bus-off recovery) are events in
`_timeline`, a heap of (time, seq, kind, payload). While it is non-empty the
medium plays the bus with `_play_timed`, which interleaves them with frames; once
empty the fast loop takes over again.

Ordering at equal times: frames ending at T, then timeline events at T, then
frames starting at T.
"""

from __future__ import annotations

import heapq
import logging
import math
from collections import deque

from heavylift.virtual_bus.error_confinement import (
    AUTO,
    BUS_OFF_LIMIT,
    CAN_ERR_PROT_BIT,
    CAN_ERR_PROT_BIT1,
    CAN_ERR_PROT_FORM,
    CAN_ERR_PROT_LOC_ACK,
    CAN_ERR_PROT_STUFF,
    CAN_ERR_PROT_TX,
    CAN_ERR_PROT_UNSPEC,
    PASSIVE_LIMIT,
    REC_AFTER_PASSIVE,
    REC_MAX,
    RECOVERY_OCCURRENCES,
    RECOVERY_RUN_BITS,
    RX_ERROR_INCREMENT,
    STUCK_ERROR_INCREMENT,
    SUSPEND_BITS,
    TX_ERROR_INCREMENT,
    BusOffError,
    Controller,
    ErrorState,
    StateChange,
    crtl_bits,
    error_frame_payload,
    keys_of,
    state_for,
)
from heavylift.virtual_bus.faults import BABBLE, BIT_ERROR, STUCK, UNPLUG, FaultInjector, FaultRule
from heavylift.virtual_bus.frame import frame_from_template, template_of
from heavylift.virtual_bus.socketcan_frame import CAN_ERR_ACK, CAN_ERR_BUSERROR, CAN_ERR_BUSOFF, CAN_ERR_PROT, CAN_ERR_RESTARTED

LOG = logging.getLogger(__name__)

_BUS_OFF = ErrorState.BUS_OFF
_PASSIVE = ErrorState.ERROR_PASSIVE
_EPS_BITS = 1e-6  # float slack when counting whole bit periods

# timeline event kinds
_STUCK_ON, _STUCK_STEP, _STUCK_OFF = "stuck_on", "stuck_step", "stuck_off"
_UNPLUG_ON, _UNPLUG_ATTEMPT, _UNPLUG_OFF = "unplug_on", "unplug_attempt", "unplug_off"
_RESUME, _RECOVER = "resume", "recover"


class _Stuck:
    """An open stuck-dominant window."""

    def __init__(self, rule: FaultRule, injector, start: float):
        self.rule, self.injector, self.start = rule, injector, start
        self.step = 0  # error periods counted so far
        self.scheduled = False  # a _STUCK_STEP event is pending


class _Unplug:
    def __init__(self, rule: FaultRule, injector, port):
        self.rule, self.injector, self.port = rule, injector, port
        self.token = 0  # the pending attempt's token (stale attempts are ignored)
        self.attempt_end: float | None = None


class _SilentPort:
    """Mixin marker: a port that receives nothing (babblers)."""


class _BabbleQueue(deque):
    """A babbling port's transmit FIFO: every frame taken re-queues the next one, ready at
    once, until the window ends. Only this port pays for it."""

    def __init__(self, medium, port, template: tuple, data: bytes, end: float, injector):
        super().__init__()
        self.medium, self.port, self.template, self.data, self.end, self.injector = medium, port, template, data, end, injector

    def popleft(self):
        frame = deque.popleft(self)
        start = max(self.medium._bus_free_at, frame.submit_time)
        if start < self.end and not self:
            nxt = frame_from_template(self.template, self.data, start)
            nxt.port = self.port
            deque.append(self, nxt)
            self.injector.counts[BABBLE] += 1
        return frame


class ErrorConfinementMixin:
    """Error counters, states and window faults for `Medium` (see module docstring)."""

    # -- set-up --------------------------------------------------------------------------

    def _init_confinement(self) -> None:
        self._timeline: list = []  # heap: (time, seq, kind, payload)
        self._timeline_seq = 0
        self._dirty: dict[Controller, None] = {}  # controllers with a non-zero counter, not bus-off
        self._recovering: list[Controller] = []
        self._stuck: _Stuck | None = None
        self._unplugs: dict[object, _Unplug] = {}  # port -> open unplug window
        self._suspended: set = set()
        self._babblers: list = []
        self.state_changes: list[StateChange] = []  # every controller's, in time order
        self._bit_time = 1.0 / self.bitrate

    @property
    def faults(self) -> FaultInjector | None:
        """The fault injector. Assigning one (also mid-run) binds its window rules to this
        bus from `now` on; replacing it ends the old one's open windows at `now`."""
        return self._faults

    @faults.setter
    def faults(self, injector: FaultInjector | None) -> None:
        old = self._faults
        if old is injector:
            return
        if old is not None:
            self._unbind(old)
        self._faults = injector
        if injector is not None:
            self._bind(injector)

    def _push(self, time: float, kind: str, payload) -> None:
        self._timeline_seq += 1
        heapq.heappush(self._timeline, (time, self._timeline_seq, kind, payload))

    def _bind(self, injector: FaultInjector) -> None:
        now = self.now
        for rule in injector.window_rules:
            if rule.end <= now:
                continue
            start = max(rule.start, now)
            if rule.kind == STUCK:
                self._push(start, _STUCK_ON, (rule, injector))
            elif rule.kind == UNPLUG:
                self._push(start, _UNPLUG_ON, (rule, injector))
            elif rule.kind == BABBLE:
                self._start_babbler(rule, injector, start)

    def _unbind(self, injector: FaultInjector) -> None:
        now = self.now
        kept = []
        for event in self._timeline:
            payload = event[3]
            if event[2] in (_STUCK_ON, _UNPLUG_ON) and payload[1] is injector:
                continue
            kept.append(event)
        heapq.heapify(kept)
        self._timeline = kept
        if self._stuck is not None and self._stuck.injector is injector:
            self._push(now, _STUCK_OFF, self._stuck)
        for window in list(self._unplugs.values()):
            if window.injector is injector:
                self._push(now, _UNPLUG_OFF, window)
        for queue in self._babblers:
            if queue.injector is injector and queue.end > now:
                queue.end = now
                while len(queue) and queue[-1].submit_time >= now:
                    queue.pop()

    def _start_babbler(self, rule: FaultRule, injector, start: float) -> None:
        from heavylift.virtual_bus.port import Port

        class BabblerPort(_SilentPort, Port):
            def deliver(self, frame, timestamp, data, own) -> int:
                return 0

        name = rule.node or "babbler"
        if any(p.node == name for p in self.ports):
            raise ValueError(f"babble fault: a node {name!r} is already on bus {self.channel!r}; give the babbler its own name (node=...)")
        port = self.attach_port(BabblerPort(self, name, receive_error_frames=False))
        arbitration_id = rule.babble_id
        data = bytes(8)
        first = self.make_frame(arbitration_id, arbitration_id > 0x7FF, False, False, False, False, False, data, 8, start)
        queue = _BabbleQueue(self, port, template_of(first), data, rule.end, injector)
        port.tx = queue
        first.port = port
        deque.append(queue, first)
        injector.counts[BABBLE] += 1
        self._babblers.append(queue)

    # -- controllers -----------------------------------------------------------------------

    def _port_named(self, node: str):
        for port in self.ports:
            if port.node == node:
                return port
        raise ValueError(f"no node {node!r} on bus {self.channel!r}; nodes: {', '.join(p.node for p in self.ports) or '(none)'}")

    def add_controller(self, node: str, name: str, *, tx_ids, rx_ids=(), extended: bool = False, recovery: str = AUTO) -> Controller:
        """A CAN controller of its own inside `node`'s port, owning the transmit IDs `tx_ids`:
        errors on those frames count on it, not on the port's controller, so one drive
        of the plant (which hosts all drives on one port) can go error-passive or
        bus-off alone. While it is bus-off its frames are discarded at submit
        (counted in `dropped`; the port's `send` does not fail) and the frames in
        `rx_ids` no longer reach the port. Its frames still share the port's FIFO,
        so its retries delay the port's other frames (head of line)."""
        port = self._port_named(node)
        if any(c.name == name for p in self.ports for c in p.controllers):
            raise ValueError(f"a controller named {name!r} already exists on bus {self.channel!r}")
        tx_keys, rx_keys = keys_of(tx_ids, extended), keys_of(rx_ids, extended)
        taken = tx_keys & set(port.owners)
        if taken:
            raise ValueError(f"IDs {sorted(k & 0x1FFFFFFF for k in taken)} already belong to another controller of {node!r}")
        controller = Controller(name, port, tx_keys=tx_keys, rx_keys=rx_keys, recovery=recovery)
        port.controllers = (*port.controllers, controller)
        port.owners = {**port.owners, **dict.fromkeys(tx_keys, controller)}
        return controller

    @property
    def controllers(self) -> tuple[Controller, ...]:
        return tuple(c for p in self.ports for c in p.controllers)

    def controller(self, name: str) -> Controller:
        """A controller by name: a port's node name, or a name given to add_controller."""
        for port in self.ports:
            for c in port.controllers:
                if c.name == name:
                    return c
        raise ValueError(f"no controller {name!r} on bus {self.channel!r}; controllers: {', '.join(c.name for c in self.controllers)}")

    def restart(self, controller: Controller | str, *, immediate: bool = False) -> bool:
        """Commanded bus-off recovery. Starts the 128 x 11 recessive-bit sequence now (or,
        with immediate=True, resets the controller at once, like
        `ip link set canX type can restart`). False if it was not bus-off."""
        if isinstance(controller, str):
            controller = self.controller(controller)
        if controller.state is not _BUS_OFF:
            return False
        if immediate:
            self._recover(controller, self.now)
        elif not controller.recovering:
            self._begin_recovery(controller, self.now)
        return True

    def _forget_port(self, port) -> None:
        self._suspended.discard(port)
        self._unplugs.pop(port, None)
        for c in port.controllers:
            self._dirty.pop(c, None)
            if c in self._recovering:
                self._recovering.remove(c)

    def _admit_while_bus_off(self, port, frame) -> bool:
        """submit_frame's slow path (some controller of the port is bus-off): raise for the
        port's own controller, discard a bus-off sub-controller's frame (False)."""
        owner = port.owner(frame)
        if owner.state is not _BUS_OFF:
            return True
        if owner is port.controller:
            raise BusOffError(
                f"node {port.node!r} is bus-off on bus {self.channel!r} (TEC > 255); it may not transmit until it "
                f"recovers ({'automatically after 128 x 11 recessive bits' if owner.recovery == AUTO else 'call restart()'})"
            )
        owner.dropped += 1
        return False

    def _update_contention(self, port) -> None:
        should = port.attached and not port.unplugged and port not in self._suspended
        present = port in self._contenders
        if should and not present:
            self._contenders.append(port)
        elif present and not should:
            self._contenders.remove(port)

    def _online(self, controller: Controller) -> bool:
        port = controller.port
        return port.attached and not port.unplugged and controller.state is not _BUS_OFF and not isinstance(port, _SilentPort)

    # -- counting --------------------------------------------------------------------------

    def _settle(self, controller: Controller, t: float, changes: list) -> None:
        """Recompute `controller`'s state from its counters; note a change."""
        old = controller.state
        new = state_for(controller.tec, controller.rec)
        if controller.tec or controller.rec:
            if new is not _BUS_OFF:
                self._dirty[controller] = None
        else:
            self._dirty.pop(controller, None)
        if new is old:
            return
        controller.state = new
        change = StateChange(t, controller.name, old, new, controller.tec, controller.rec)
        controller.history.append(change)
        self.state_changes.append(change)
        changes.append((controller, old, new))
        if new is _BUS_OFF:
            self._enter_bus_off(controller, t)

    def _enter_bus_off(self, controller: Controller, t: float) -> None:
        controller.bus_off_count += 1
        self._dirty.pop(controller, None)
        port = controller.port
        if controller is port.controller:
            controller.dropped += len(port.tx)
            port.tx.clear()  # the controller is stopped: what was queued is gone
        else:
            kept = [f for f in port.tx if port.owner(f) is not controller]
            controller.dropped += len(port.tx) - len(kept)
            port.tx.clear()
            port.tx.extend(kept)
        port._update_confinement()
        if controller.recovery == AUTO:
            self._begin_recovery(controller, t)

    def _begin_recovery(self, controller: Controller, t: float) -> None:
        controller.recovering = True
        controller._occurrences = 0
        if self._current is not None and self._current_end > t:
            controller._run_from, controller._run_bits = self._current_end, RECOVERY_RUN_BITS  # after the frame on the wire
        elif self._stuck is not None:
            controller._run_from, controller._run_bits = None, 0.0
        else:
            controller._run_from, controller._run_bits = t, 0.0
        self._recovering.append(controller)
        self._schedule_recovery(controller)

    def _schedule_recovery(self, controller: Controller) -> None:
        controller._token += 1
        if controller._run_from is None:
            return
        bits = (RECOVERY_OCCURRENCES - controller._occurrences) * RECOVERY_RUN_BITS - controller._run_bits
        self._push(controller._run_from + max(bits, 0.0) * self._bit_time, _RECOVER, (controller, controller._token))

    def _recovery_run_broken(self, start: float) -> None:
        """Something dominant starts at `start`: each recovering controller banks the
        11-bit occurrences of the recessive run that ends here."""
        for c in self._recovering:
            if c._run_from is not None:
                bits = c._run_bits + (start - c._run_from) * self.bitrate
                c._occurrences += int(bits / RECOVERY_RUN_BITS + _EPS_BITS)
                c._run_from = None
                c._token += 1

    def _recovery_frame(self, start: float, end: float) -> None:
        """A frame (or a failed one and its error frame) occupies [start, end): bank the
        recessive run before it; the next run begins at its end with the 11 recessive
        bits every frame ends with (ACK delimiter + EOF + intermission, or error
        delimiter + intermission)."""
        self._recovery_run_broken(start)
        self._recovery_run_begins(end, RECOVERY_RUN_BITS)

    def _recovery_run_begins(self, t: float, bits: float) -> None:
        for c in self._recovering:
            c._run_from, c._run_bits = t, bits
            self._schedule_recovery(c)

    def _recover(self, controller: Controller, t: float) -> None:
        old = controller.state
        controller.tec = controller.rec = 0
        controller.state = ErrorState.ERROR_ACTIVE
        controller.recovering = False
        controller._token += 1
        if controller in self._recovering:
            self._recovering.remove(controller)
        self._dirty.pop(controller, None)
        change = StateChange(t, controller.name, old, controller.state, 0, 0)
        controller.history.append(change)
        self.state_changes.append(change)
        port = controller.port
        port._update_confinement()
        if controller is port.controller and port.attached:
            cls, data = error_frame_payload(CAN_ERR_RESTARTED)
            self._deliver_error(port, cls, data, t)

    def _deliver_error(self, port, error_class: int, data: bytes, t: float) -> int:
        frame = self.make_frame(error_class, False, False, True, False, False, False, data, 8, t)
        frame.port = port
        return port.deliver(frame, t, data, False)

    def _report(self, t: float, changes: list, *, bus_error: int = 0, rx_prot: tuple = (0, 0), tx_prot: tuple = (0, 0),
                sender=None, reached: list | None = None) -> int:
        """Error frames at `t`: a bus-error frame (class `bus_error`; protocol type and
        location `rx_prot`, or `tx_prot` for the `sender`) to every port in `reached`
        that reports bus errors, merged with its controller's state change if it has
        one; state changes alone to the other ports that have one."""
        changed = {c.port: (old, new) for c, old, new in changes if c is c.port.controller}
        delivered = 0
        done = set()
        for port in reached or ():
            done.add(port)
            change = changed.get(port)
            berr = bus_error if port.bus_error_reporting else 0
            if berr or change is not None:
                prot = tx_prot if port is sender else rx_prot
                delivered += self._deliver_error(port, *self._payload(port, berr, prot, change), t)
        for port, change in changed.items():
            if port not in done and port.attached:
                delivered += self._deliver_error(port, *self._payload(port, 0, (0, 0), change), t)
        return delivered

    @staticmethod
    def _payload(port, bus_error: int, prot: tuple, change) -> tuple[int, bytes]:
        c = port.controller
        cls, crtl = bus_error, 0
        if change is not None:
            old, new = change
            crtl = crtl_bits(old, new, c.tec, c.rec)
            if new is _BUS_OFF:
                cls |= CAN_ERR_BUSOFF
        prot_type, location = prot if bus_error else (0, 0)
        return error_frame_payload(cls, crtl=crtl, prot_type=prot_type, prot_location=location, tec=c.tec, rec=c.rec)

    def _fail_transmission(self, frame, end: float, kind: str = "error") -> int:
        """The transmission of `frame` failed: the transmitter's TEC += 8, every other
        on-line controller's REC += 1, every node sees an error frame (with its own
        counters), and the sender retries the frame at the head of its FIFO unless it
        went bus-off. An error-passive sender then waits 8 bit times (suspend)."""
        port = frame.port
        port.tx_errors += 1
        self.error_frames += 1
        owner = port.owner(frame)
        reached = [p for p in self.ports if not p.offline]  # who is on the bus for this error
        changes: list = []
        for p in reached:
            for c in p.controllers:
                if c is owner or c.state is _BUS_OFF or isinstance(p, _SilentPort):
                    continue
                c.rec = min(REC_MAX, c.rec + RX_ERROR_INCREMENT)
                self._settle(c, end, changes)
        owner.tec += TX_ERROR_INCREMENT
        self._settle(owner, end, changes)
        if port.attached and owner.state is not _BUS_OFF:
            port.tx.appendleft(frame)
            if owner.state is _PASSIVE:
                self._suspend(port, end)
        if kind == BIT_ERROR:  # the sender saw its bit flipped; receivers see its error flag break the frame
            rx_prot, tx_prot = (CAN_ERR_PROT_FORM, 0), (CAN_ERR_PROT_BIT | CAN_ERR_PROT_TX, 0)
        else:
            rx_prot, tx_prot = (CAN_ERR_PROT_UNSPEC, 0), (CAN_ERR_PROT_UNSPEC | CAN_ERR_PROT_TX, 0)
        return self._report(
            end, changes, bus_error=CAN_ERR_PROT | CAN_ERR_BUSERROR, rx_prot=rx_prot,
            sender=port if owner is port.controller else None, tx_prot=tx_prot, reached=reached,
        )

    def _suspend(self, port, t: float) -> None:
        if port in self._suspended:
            return
        self._suspended.add(port)
        self._update_contention(port)
        self._push(t + SUSPEND_BITS * self._bit_time, _RESUME, port)

    def _count_success(self, frame, end: float) -> None:
        """A frame went through while some counter is non-zero: TEC -1 for its
        transmitter, REC -1 (or 127 if above) for every other on-line controller."""
        owner = frame.port.owner(frame)
        changes: list = []
        for c in list(self._dirty):
            if c is owner:
                if c.tec:
                    c.tec -= 1
                else:
                    continue
            elif not c.rec or not self._online(c):
                continue
            elif c.rec >= PASSIVE_LIMIT:
                c.rec = REC_AFTER_PASSIVE
            else:
                c.rec -= 1
            self._settle(c, end, changes)
        if changes:
            self._report(end, changes)

    # -- the timed loop --------------------------------------------------------------------

    def _poll_windows(self) -> None:
        """Schedule what new submissions started: a stuck-bus error period for a node that
        now has something to send, an unplugged node's first attempt."""
        stuck = self._stuck
        if stuck is not None and not stuck.scheduled:
            due = self._stuck_due()
            if due is not None:
                self._schedule_stuck_step(stuck, max(due, self.now))
        for window in self._unplugs.values():
            if window.attempt_end is None and window.port.tx:
                self._schedule_attempt(window, self.now)

    def _play_timed(self, t: float) -> int:
        delivered = 0
        idle_run = t == math.inf  # run_until_idle: stop where only perpetual timeline activity remains
        self._poll_windows()
        while True:
            timeline = self._timeline
            if self._babblers:
                self._babblers = [q for q in self._babblers if q or q.end > self._bus_free_at]
            if not timeline and self._stuck is None and not self._babblers and (self._faults is None or not self._faults.can_fail):
                return delivered + self._play_fast(t)  # back to the fast loop
            te = timeline[0][0] if timeline else math.inf
            delayed = self._delayed
            current = self._current
            if delayed and delayed[0][0] <= t and delayed[0][0] <= te and (current is None or delayed[0][0] <= self._current_end):
                due, _, frame, data = heapq.heappop(delayed)
                self._last_delayed_delivery = due
                delivered += self._deliver_others(frame, due, data)
                continue
            if current is not None:
                if self._current_end <= t and self._current_end <= te:
                    delivered += self._finish()
                    continue
                if te <= t and te < self._current_end:
                    delivered += self._handle_event(heapq.heappop(timeline))
                    continue
                break
            if self._stuck is None:
                winner = self._arbitrate()
                if winner is not None and idle_run and isinstance(winner.port, _SilentPort) and not self._others_pending(winner.port):
                    winner = None  # run_until_idle (the sim-clock server): a babbler alone does not keep the bus running
                if winner is not None:
                    start = max(self._bus_free_at, winner.submit_time)
                    if start <= t and start < te:
                        self._start(winner, start)
                        if self._recovering:
                            self._recovery_frame(start, self._current_end)
                        continue
            if te <= t and te != math.inf:
                if idle_run and timeline[0][2] == _UNPLUG_ATTEMPT and not self._bus_pending() and all(
                    e[2] in (_UNPLUG_ATTEMPT, _UNPLUG_OFF, _STUCK_OFF) or e[0] == math.inf for e in timeline
                ):
                    break  # only an unplugged node's endless retries are left
                delivered += self._handle_event(heapq.heappop(timeline))
                continue
            break
        return delivered

    def _others_pending(self, babbler) -> bool:
        return any(p.tx for p in self._contenders if p is not babbler) or bool(self._delayed)

    def _bus_pending(self) -> bool:
        return (any(p.tx for p in self.ports if not p.unplugged and not isinstance(p, _SilentPort))
                or bool(self._delayed) or self._current is not None)

    def _handle_event(self, event) -> int:
        time, _, kind, payload = event
        if kind == _RECOVER:
            controller, token = payload
            if token == controller._token and controller.recovering:
                self._recover(controller, time)
            return 0
        if kind == _RESUME:
            self._suspended.discard(payload)
            self._update_contention(payload)
            return 0
        if kind == _STUCK_STEP:
            return self._stuck_step(payload, time)
        if kind == _UNPLUG_ATTEMPT:
            window, token = payload
            if token == window.token and self._unplugs.get(window.port) is window:
                return self._unplug_attempt(window, time)
            return 0
        if kind == _STUCK_ON:
            return self._stuck_on(*payload, time)
        if kind == _STUCK_OFF:
            return self._stuck_off(payload, time)
        if kind == _UNPLUG_ON:
            return self._unplug_on(*payload, time)
        if kind == _UNPLUG_OFF:
            return self._unplug_off(payload, time)
        raise AssertionError(f"unknown timeline event {kind!r}")

    # -- stuck-dominant bus ------------------------------------------------------------------

    def _stuck_on(self, rule: FaultRule, injector, t: float) -> int:
        if self._stuck is not None:
            return 0  # overlapping stuck windows: the open one rules
        injector.counts[STUCK] += 1
        if self._current is not None and self._current_start < t:
            # the frame on the wire cannot finish: back to the head of its FIFO, retried later
            frame = self._current
            self._current = None
            self.busy_time += t - self._current_start
            self._bus_free_at = t
            frame.port.tx.appendleft(frame)
        if self._recovering:
            self._recovery_run_broken(t)
        stuck = self._stuck = _Stuck(rule, injector, t)
        self._push(rule.end, _STUCK_OFF, stuck)
        due = self._stuck_due()
        self._schedule_stuck_step(stuck, t if due is None else max(due, t), first=True)
        return 0

    def _schedule_stuck_step(self, stuck: _Stuck, after: float, *, first: bool = False) -> None:
        period = STUCK_ERROR_INCREMENT * self._bit_time
        k = max(stuck.step + 1, math.ceil((after - stuck.start) / period - _EPS_BITS))
        when = stuck.start + k * period
        if when >= stuck.rule.end:
            return
        stuck.scheduled = True
        self._push(when, _STUCK_STEP, stuck)

    def _transmitting(self, controller: Controller, by: float) -> bool:
        port = controller.port
        if controller is port.controller and not port.owners:
            return bool(port.tx) and port.tx[0].submit_time <= by
        return any(f.submit_time <= by and port.owner(f) is controller for f in port.tx)

    def _stuck_due(self) -> float | None:
        """The earliest time some on-line controller's counters would change on the stuck bus."""
        due = None
        for port in self.ports:
            for c in port.controllers:
                if not self._online(c):
                    continue
                if c.rec < REC_MAX and not port.tx:
                    return self.now  # a listener still counting up
                owned = [f.submit_time for f in port.tx if port.owner(f) is c]
                if owned:
                    first = min(owned)
                    due = first if due is None or first < due else due
                elif c.rec < REC_MAX:
                    return self.now
        return due

    def _stuck_step(self, stuck: _Stuck, t: float) -> int:
        if self._stuck is not stuck:
            return 0
        stuck.scheduled = False
        stuck.step = round((t - stuck.start) / (STUCK_ERROR_INCREMENT * self._bit_time))
        changes: list = []
        reached = [p for p in self.ports if not p.offline and not isinstance(p, _SilentPort)]
        senders = set()
        for port in reached:
            for c in port.controllers:
                if c.state is _BUS_OFF:
                    continue
                if self._transmitting(c, t):
                    c.tec += STUCK_ERROR_INCREMENT
                    senders.add(port)
                elif c.rec < REC_MAX:
                    c.rec = min(REC_MAX, c.rec + STUCK_ERROR_INCREMENT)
                else:
                    continue
                self._settle(c, t, changes)
        self.error_frames += 1
        delivered = 0
        for port in reached:
            change = next(((old, new) for c, old, new in changes if c is port.controller), None)
            if not port.bus_error_reporting and change is None:
                continue
            prot = (CAN_ERR_PROT_BIT1 | CAN_ERR_PROT_TX, 0) if port in senders else (CAN_ERR_PROT_STUFF, 0)
            berr = (CAN_ERR_PROT | CAN_ERR_BUSERROR) if port.bus_error_reporting else 0
            delivered += self._deliver_error(port, *self._payload(port, berr, prot, change), t)
        due = self._stuck_due()
        if due is not None:
            self._schedule_stuck_step(stuck, max(due, t))
        return delivered

    def _stuck_off(self, stuck: _Stuck, t: float) -> int:
        if self._stuck is not stuck:
            return 0
        self._stuck = None
        self._bus_free_at = max(self._bus_free_at, t)
        if self._recovering:
            self._recovery_run_begins(t, 0.0)
        return 0

    # -- unplugged node ----------------------------------------------------------------------

    def _unplug_on(self, rule: FaultRule, injector, t: float) -> int:
        port = self._port_named(rule.node)
        if port in self._unplugs:
            return 0
        injector.counts[UNPLUG] += 1
        window = self._unplugs[port] = _Unplug(rule, injector, port)
        port.unplugged = True
        port._update_confinement()
        self._update_contention(port)
        self._push(rule.end, _UNPLUG_OFF, window)
        start = t if self._current is None or self._current.port is not port else self._current_end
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
        self._push(end, _UNPLUG_ATTEMPT, (window, window.token))

    def _unplug_attempt(self, window: _Unplug, t: float) -> int:
        port = window.port
        window.attempt_end = None
        if not port.tx:
            return 0
        owner = port.owner(port.tx[0])
        port.tx_errors += 1
        changes: list = []
        if owner.state is not _PASSIVE:  # ISO exception: a passive transmitter's ACK error leaves TEC alone
            owner.tec += TX_ERROR_INCREMENT
            self._settle(owner, t, changes)
        delivered = self._report(
            t, changes, bus_error=CAN_ERR_PROT | CAN_ERR_BUSERROR | CAN_ERR_ACK, sender=port,
            tx_prot=(CAN_ERR_PROT_UNSPEC | CAN_ERR_PROT_TX, CAN_ERR_PROT_LOC_ACK),
            reached=[port] if owner is port.controller else [],
        )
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
        port._update_confinement()
        self._update_contention(port)
        return 0
