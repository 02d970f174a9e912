"""CAN fault confinement on one bus (ISO 11898-1 clause 12): the rules that move every
controller's error counters, its state changes, bus-off and recovery, and the error
frames that tell the listeners.

Rules (the numbers of ISO 11898-1, in can_controller.py; what is simplified is said so):

- transmitter detects an error (bit error, or any error while it transmits):
  TEC += 8; every other on-line controller is then a receiver that saw the error
  flag: REC += 1. (The standard's "+8 for a receiver that sees a dominant bit
  right after its own error flag" is applied only on a stuck-dominant bus, where
  it is what happens; a single error counts +1 for receivers.)
- ACK error (nobody acknowledged: the node is unplugged): TEC += 8, except that an
  error-passive transmitter with an ACK error does not increase TEC (the
  standard's exception): an unplugged node stays error-passive, never bus-off.
- successful transmission: TEC -= 1 (not below 0); successful reception:
  REC -= 1 (not below 0), and a REC above 127 is set to 127 (the standard
  allows 119..127).
- REC is held at 255 (SocketCAN reports it in a byte); TEC above 255 is bus-off.
- error-warning at 96 (SocketCAN's CAN_ERROR_WARNING_THRESHOLD; reported, no
  effect on the bus), error-passive when TEC > 127 or REC > 127, back to
  error-active when both are <= 127, bus-off when TEC > 255.
- error-passive: passive error flags, and after its own failed transmission the
  node waits 8 more bit times ("suspend transmission") before it contends again.
- bus-off: the controller neither sends, receives nor acknowledges; its transmit
  queue is discarded and `send` fails (SocketCAN: ENETDOWN). Recovery: 128
  occurrences of 11 consecutive recessive bits. On an idle bus that is exactly
  128 * 11 bit times; each frame on the bus ends with 11 recessive bits (ACK
  delimiter, EOF, intermission) and so counts one occurrence, and an idle gap
  counts one per 11 bit times. Automatic (`recovery="auto"`, the ISO default,
  like SocketCAN's restart-ms) or commanded (`recovery="manual"`: stays bus-off
  until `restart()`, which starts the same 128 x 11 sequence; `restart(immediate=True)`
  is a forced controller reset, like `ip link set canX type can restart`).

The medium owns one `ErrorConfinement` and tells it what happened on the wire
(`transmission_failed`, `transmission_succeeded`, `frame_on_bus`, `bus_stuck`,
`bus_released`, `stuck_error_period`, `ack_error`, `port_detached`); it asks it
whether a port may submit (`admit`) and which ports sit out a suspension
(`suspended`). The confinement asks the medium only what `Bus` lists. Its
timed events (end of a suspension, end of a recovery) are on the medium's
timeline, handed back to `on_event`.
"""

from __future__ import annotations

from typing import Protocol

from heavylift.virtual_bus.can_controller import (
    AUTO,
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
    has_pending,
    keys_of,
    state_for,
)
from heavylift.virtual_bus.error_frames import (
    CAN_ERR_PROT_BIT,
    CAN_ERR_PROT_BIT1,
    CAN_ERR_PROT_FORM,
    CAN_ERR_PROT_LOC_ACK,
    CAN_ERR_PROT_STUFF,
    CAN_ERR_PROT_TX,
    CAN_ERR_PROT_UNSPEC,
    error_frame_payload,
    report_payload,
)
from heavylift.virtual_bus.fault_injection import BIT_ERROR
from heavylift.virtual_bus.frame import Frame, error_frame
from heavylift.virtual_bus.port import Port, SilentPort
from heavylift.virtual_bus.socketcan_frame import CAN_ERR_ACK, CAN_ERR_BUSERROR, CAN_ERR_PROT, CAN_ERR_RESTARTED

_BUS_OFF = ErrorState.BUS_OFF
_PASSIVE = ErrorState.ERROR_PASSIVE
EPS_BITS = 1e-6  # float slack when counting whole bit periods

# timeline event kinds (on the medium's timeline, handed back to on_event)
RESUME, RECOVER = "resume", "recover"


class Bus(Protocol):
    """What the confinement asks of its medium."""

    channel: str
    ports: list[Port]

    def port_named(self, node: str) -> Port: ...

    def wire(self) -> tuple[Frame | None, float]: ...

    def schedule(self, time: float, owner, kind: str, payload) -> None: ...

    def refresh_contention(self, port: Port) -> None: ...


class ErrorConfinement:
    """Error counters, states, bus-off and recovery of every controller on one bus.

    `counting`: the controllers with a non-zero counter that are not bus-off (only
    those change on a successful transmission); the dict is never rebound, so the
    medium keeps a reference for its per-frame test. `recovering`: bus-off
    controllers counting recessive runs. `suspended`: error-passive ports waiting
    out their suspend-transmission. `state_changes`: every controller's, in time order.
    """

    def __init__(self, bus: Bus, *, bitrate: float, error_frame_seconds: float):
        self._bus = bus
        self._bitrate = bitrate
        self._bit_time = 1.0 / bitrate
        self._error_frame_seconds = error_frame_seconds
        self.counting: dict[Controller, None] = {}
        self.recovering: list[Controller] = []
        self.suspended: set[Port] = set()
        self.stuck = False  # the bus is stuck dominant: no recessive run counts
        self.state_changes: list[StateChange] = []

    # -- controllers -----------------------------------------------------------------------

    def add_controller(self, node: str, name: str, *, tx_ids, rx_ids=(), extended: bool = False,
                       recovery: str = AUTO) -> Controller:
        """A CAN controller of its own inside `node`'s port, owning the transmit IDs `tx_ids`:
        errors on those frames count on it, not on the port's controller, so one drive
        of the plant (which hosts all drives on one port) can go error-passive or
        bus-off alone. While it is bus-off its frames are discarded at submit
        (counted in `dropped`; the port's `send` does not fail) and the frames in
        `rx_ids` no longer reach the port. Its frames still share the port's FIFO,
        so its retries delay the port's other frames (head of line)."""
        port = self._bus.port_named(node)
        if any(c.name == name for c in self.controllers):
            raise ValueError(f"a controller named {name!r} already exists on bus {self._bus.channel!r}")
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
        return tuple(c for p in self._bus.ports for c in p.controllers)

    def controller(self, name: str) -> Controller:
        """A controller by name: a port's node name, or a name given to add_controller."""
        for port in self._bus.ports:
            for c in port.controllers:
                if c.name == name:
                    return c
        raise ValueError(f"no controller {name!r} on bus {self._bus.channel!r}; "
                         f"controllers: {', '.join(c.name for c in self.controllers)}")

    def restart(self, controller: Controller | str, t: float, *, immediate: bool = False) -> bool:
        """Commanded bus-off recovery at time `t`. Starts the 128 x 11 recessive-bit
        sequence (or, with immediate=True, resets the controller at once, like
        `ip link set canX type can restart`). False if it was not bus-off."""
        if isinstance(controller, str):
            controller = self.controller(controller)
        if controller.state is not _BUS_OFF:
            return False
        if immediate:
            self._recover(controller, t)
        elif not controller.recovering:
            self._begin_recovery(controller, t)
        return True

    def set_counters(self, controller: Controller, t: float, *, tec: int | None = None, rec: int | None = None) -> None:
        """Set `controller`'s counters and its state from them, as at time `t` (a scripted
        start, not an event on the bus: no error frame is sent)."""
        if tec is not None:
            controller.tec = tec
        if rec is not None:
            controller.rec = rec
        self._settle(controller, t, [])

    def online(self, controller: Controller) -> bool:
        """On the bus and able to receive: attached, plugged in, not bus-off, not a babbler."""
        port = controller.port
        return port.attached and not port.unplugged and controller.state is not _BUS_OFF and not isinstance(port, SilentPort)

    def port_detached(self, port: Port) -> None:
        self.suspended.discard(port)
        for c in port.controllers:
            self.counting.pop(c, None)
            if c in self.recovering:
                self.recovering.remove(c)

    def admit(self, port: Port, frame: Frame) -> bool:
        """Submit's slow path (some controller of the port is bus-off): raise for the
        port's own controller, discard a bus-off sub-controller's frame (False)."""
        owner = port.owner(frame)
        if owner.state is not _BUS_OFF:
            return True
        if owner is port.controller:
            raise BusOffError(
                f"node {port.node!r} is bus-off on bus {self._bus.channel!r} (TEC > 255); it may not transmit until it "
                f"recovers ({'automatically after 128 x 11 recessive bits' if owner.recovery == AUTO else 'call restart()'})"
            )
        owner.dropped += 1
        return False

    # -- what happens on the wire ----------------------------------------------------------

    def transmission_failed(self, frame: Frame, end: float, kind: str) -> int:
        """The transmission of `frame` failed (ending with its error frame at `end`): the
        transmitter's TEC += 8, every other on-line controller's REC += 1, every node
        sees an error frame (with its own counters), and the sender retries the frame
        at the head of its FIFO unless it went bus-off. An error-passive sender then
        waits 8 bit times (suspend). Returns the error frames delivered."""
        port = frame.port
        port.tx_errors += 1
        owner = port.owner(frame)
        reached = [p for p in self._bus.ports if not p.offline]  # who is on the bus for this error
        changes: list = []
        for p in reached:
            for c in p.controllers:
                if c is owner or c.state is _BUS_OFF or isinstance(p, SilentPort):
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

    def transmission_succeeded(self, frame: Frame, end: float) -> None:
        """A frame went through while some counter is non-zero: TEC -1 for its
        transmitter, REC -1 (or 127 if above) for every other on-line controller."""
        owner = frame.port.owner(frame)
        changes: list = []
        for c in list(self.counting):
            if c is owner:
                if c.tec:
                    c.tec -= 1
                else:
                    continue
            elif not c.rec or not self.online(c):
                continue
            elif c.rec >= PASSIVE_LIMIT:
                c.rec = REC_AFTER_PASSIVE
            else:
                c.rec -= 1
            self._settle(c, end, changes)
        if changes:
            self._report(end, changes)

    def frame_on_bus(self, start: float, end: float) -> None:
        """A frame (or a failed one and its error frame) occupies [start, end): bank the
        recessive run before it; the next run begins at its end with the 11 recessive
        bits every frame ends with (ACK delimiter + EOF + intermission, or error
        delimiter + intermission)."""
        self._recovery_run_broken(start)
        self._recovery_run_begins(end, RECOVERY_RUN_BITS)

    def bus_stuck(self, t: float) -> None:
        """The bus is stuck dominant from `t`: the recessive runs being counted end there."""
        if self.recovering:
            self._recovery_run_broken(t)
        self.stuck = True

    def bus_released(self, t: float) -> None:
        """The bus is recessive again from `t`: recovering controllers start a run."""
        self.stuck = False
        if self.recovering:
            self._recovery_run_begins(t, 0.0)

    def stuck_error_period(self, t: float) -> int:
        """One 8-bit error period on the stuck-dominant bus, ending at `t`: every on-line
        controller with a frame to send gets TEC += 8, every other one REC += 8 (held at
        255); each port sees the bus error and its state change. Returns the error
        frames delivered."""
        changes: list = []
        reached = [p for p in self._bus.ports if not p.offline and not isinstance(p, SilentPort)]
        senders = set()
        for port in reached:
            for c in port.controllers:
                if c.state is _BUS_OFF:
                    continue
                if has_pending(c, t):
                    c.tec += STUCK_ERROR_INCREMENT
                    senders.add(port)
                elif c.rec < REC_MAX:
                    c.rec = min(REC_MAX, c.rec + STUCK_ERROR_INCREMENT)
                else:
                    continue
                self._settle(c, t, changes)
        delivered = 0
        for port in reached:
            change = next(((old, new) for c, old, new in changes if c is port.controller), None)
            if not port.bus_error_reporting and change is None:
                continue
            prot = (CAN_ERR_PROT_BIT1 | CAN_ERR_PROT_TX, 0) if port in senders else (CAN_ERR_PROT_STUFF, 0)
            berr = (CAN_ERR_PROT | CAN_ERR_BUSERROR) if port.bus_error_reporting else 0
            delivered += self._deliver_error(port, *report_payload(port.controller, berr, prot, change), t)
        return delivered

    def ack_error(self, port: Port, t: float) -> int:
        """The head frame of an unplugged `port` was not acknowledged (its attempt ends at
        `t`): TEC += 8 unless its controller is error-passive (the ISO exception), and
        the port sees the ACK error. Returns the error frames delivered."""
        owner = port.owner(port.tx[0])
        port.tx_errors += 1
        changes: list = []
        if owner.state is not _PASSIVE:  # ISO exception: a passive transmitter's ACK error leaves TEC alone
            owner.tec += TX_ERROR_INCREMENT
            self._settle(owner, t, changes)
        return self._report(
            t, changes, bus_error=CAN_ERR_PROT | CAN_ERR_BUSERROR | CAN_ERR_ACK, sender=port,
            tx_prot=(CAN_ERR_PROT_UNSPEC | CAN_ERR_PROT_TX, CAN_ERR_PROT_LOC_ACK),
            reached=[port] if owner is port.controller else [],
        )

    def on_event(self, kind: str, payload, t: float) -> int:
        """One of this confinement's timeline events, due at `t`."""
        if kind == RECOVER:
            controller, token = payload
            if token == controller.token and controller.recovering:
                self._recover(controller, t)
            return 0
        if kind == RESUME:
            self.suspended.discard(payload)
            self._bus.refresh_contention(payload)
            return 0
        raise AssertionError(f"unknown confinement event {kind!r}")

    # -- counting --------------------------------------------------------------------------

    def _settle(self, controller: Controller, t: float, changes: list) -> None:
        """Recompute `controller`'s state from its counters; note a change."""
        old = controller.state
        new = state_for(controller.tec, controller.rec)
        if controller.tec or controller.rec:
            if new is not _BUS_OFF:
                self.counting[controller] = None
        else:
            self.counting.pop(controller, None)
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
        self.counting.pop(controller, None)
        port = controller.port
        if controller is port.controller:
            controller.dropped += len(port.tx)
            port.tx.clear()  # the controller is stopped: what was queued is gone
        else:
            kept = [f for f in port.tx if port.owner(f) is not controller]
            controller.dropped += len(port.tx) - len(kept)
            port.tx.clear()
            port.tx.extend(kept)
        port.refresh_confinement()
        if controller.recovery == AUTO:
            self._begin_recovery(controller, t)

    def _suspend(self, port: Port, t: float) -> None:
        if port in self.suspended:
            return
        self.suspended.add(port)
        self._bus.refresh_contention(port)
        self._bus.schedule(t + SUSPEND_BITS * self._bit_time, self, RESUME, port)

    # -- bus-off recovery ------------------------------------------------------------------

    def _begin_recovery(self, controller: Controller, t: float) -> None:
        controller.recovering = True
        controller.occurrences = 0
        on_wire, wire_end = self._bus.wire()
        if on_wire is not None and wire_end > t:
            controller.run_from, controller.run_bits = wire_end, RECOVERY_RUN_BITS  # after the frame on the wire
        elif self.stuck:
            controller.run_from, controller.run_bits = None, 0.0
        else:
            controller.run_from, controller.run_bits = t, 0.0
        self.recovering.append(controller)
        self._schedule_recovery(controller)

    def _schedule_recovery(self, controller: Controller) -> None:
        controller.token += 1
        if controller.run_from is None:
            return
        bits = (RECOVERY_OCCURRENCES - controller.occurrences) * RECOVERY_RUN_BITS - controller.run_bits
        self._bus.schedule(controller.run_from + max(bits, 0.0) * self._bit_time, self, RECOVER, (controller, controller.token))

    def _recovery_run_broken(self, start: float) -> None:
        """Something dominant starts at `start`: each recovering controller banks the
        11-bit occurrences of the recessive run that ends here."""
        for c in self.recovering:
            if c.run_from is not None:
                bits = c.run_bits + (start - c.run_from) * self._bitrate
                c.occurrences += int(bits / RECOVERY_RUN_BITS + EPS_BITS)
                c.run_from = None
                c.token += 1

    def _recovery_run_begins(self, t: float, bits: float) -> None:
        for c in self.recovering:
            c.run_from, c.run_bits = t, bits
            self._schedule_recovery(c)

    def _recover(self, controller: Controller, t: float) -> None:
        old = controller.state
        controller.tec = controller.rec = 0
        controller.state = ErrorState.ERROR_ACTIVE
        controller.recovering = False
        controller.token += 1
        if controller in self.recovering:
            self.recovering.remove(controller)
        self.counting.pop(controller, None)
        change = StateChange(t, controller.name, old, controller.state, 0, 0)
        controller.history.append(change)
        self.state_changes.append(change)
        port = controller.port
        port.refresh_confinement()
        if controller is port.controller and port.attached:
            cls, data = error_frame_payload(CAN_ERR_RESTARTED)
            self._deliver_error(port, cls, data, t)

    # -- error frames to listeners ------------------------------------------------------------

    def _deliver_error(self, port: Port, error_class: int, data: bytes, t: float) -> int:
        frame = error_frame(error_class, data, self._error_frame_seconds, t)
        frame.port = port
        return port.deliver(frame, t, data, False)

    def _report(self, t: float, changes: list, *, bus_error: int = 0, rx_prot: tuple = (0, 0), tx_prot: tuple = (0, 0),
                sender: Port | None = None, reached: list | None = None) -> int:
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
                delivered += self._deliver_error(port, *report_payload(port.controller, berr, prot, change), t)
        for port, change in changed.items():
            if port not in done and port.attached:
                delivered += self._deliver_error(port, *report_payload(port.controller, 0, (0, 0), change), t)
        return delivered

