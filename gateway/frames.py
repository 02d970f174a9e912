"""The gateway's outgoing frames, built purely: values in, (bus, can.Message) out.

Sending is someone else's job (the daemon's I/O loop, or a test that only checks
the bytes). Each message keeps its own alive counter, as the E2E profile needs.
Values are clamped to the configured limits and to the DBC range before encoding,
and every clamp is counted: an out-of-range number never reaches the bus.
"""

from __future__ import annotations

from collections import Counter

import can

from heavylift.dbc import Protocol
from heavylift.dbc.codec import COUNTER_SIGNAL
from heavylift.dbc.e2e import AliveCounter
from heavylift.dbc.generated_codec import seal
from heavylift.dbc.machine import Machine

_new_message = can.Message.__new__  # make_message fills the slots directly: a third of Message(...)'s cost


class FrameBuilder:
    """force_limit_n bounds the linear actuators' setpoints, torque_limit_nm the direct drives'."""

    def __init__(self, protocol: Protocol, machine: Machine, *, force_limit_n: float, torque_limit_nm: float):
        self.protocol = protocol
        self._counters: dict[tuple[str, str], AliveCounter] = {}
        own_limit = {"linear_actuator": force_limit_n, "direct_drive": torque_limit_nm}
        self._limits = {}
        for d in machine.drives:
            spec = protocol.by_name(d.setpoint).signal(d.setpoint_signal)
            self._limits[d.name] = min(own_limit[d.kind], spec.maximum, -spec.minimum)
        # the motion reference beside a setpoint, for the drives that take one: the actuators'
        # drives take their friction feed-forward's breakaway direction from it
        self.reference_drives = tuple(d.name for d in machine.drives if d.reference_signal is not None)
        self._no_references = (0.0,) * len(self.reference_drives)
        self._reference_limits = {}
        for d in machine.drives:
            if d.reference_signal is not None:
                spec = protocol.by_name(d.setpoint).signal(d.reference_signal)
                self._reference_limits[d.name] = (f"{d.name}.{d.reference_signal}", min(spec.maximum, -spec.minimum))
        self.clamped: Counter[str] = Counter()
        self._heartbeat_counter = 0
        # per drive (codec, setpoint signal, reference signal) of its setpoint message: no name
        # lookups in the 1 kHz path
        self._setpoint_codecs = {d.name: (protocol.by_name(d.setpoint), d.setpoint_signal, d.reference_signal)
                                 for d in machine.drives}
        self._command_messages = {d.name: d.command for d in machine.drives}
        self._codecs: dict[str, object] = {}
        # the 1 kHz path, per drive in the machine's order: what setpoint_frames needs, with the
        # same alive counter as _message uses
        self._setpoint_plan = []
        for drive, (codec, signal, reference) in self._setpoint_codecs.items():
            bus = codec.buses[0]
            counter = self._counters.setdefault((codec.name, bus), AliveCounter())
            ref = None if reference is None else (self.reference_drives.index(drive), *self._reference_limits[drive])
            self._setpoint_plan.append(_Setpoint(drive, self._limits[drive], codec, signal, reference, counter, bus, ref))

    def _clamp(self, name: str, value: float, limit: float) -> float:
        if -limit <= value <= limit:  # False for NaN
            return value
        self.clamped[name] += 1
        return 0.0 if value != value else max(-limit, min(limit, value))

    def _message(self, name: str, values: dict, bus: str) -> tuple[str, can.Message]:
        codec = self._codecs.get(name)
        if codec is None:
            codec = self._codecs[name] = self.protocol.by_name(name)
        if codec.e2e:
            # one counter per (message, bus): receivers check each bus separately
            counter = self._counters.get((name, bus))
            if counter is None:
                counter = self._counters[(name, bus)] = AliveCounter()
            data = codec.encode_e2e(values, counter.next())
        else:
            data = codec.encode(values)
        return bus, make_message(codec.frame_id, data, codec.is_extended, codec.is_fd, codec.brs)

    def setpoints(self, setpoints: dict[str, float], state_request: int,
                  references: dict[str, float] | None = None) -> list[tuple[str, can.Message]]:
        """SP_<drive> for each drive: force (N) for LA_*, torque (N*m) for DD_*; references:
        stroke velocity references (m/s) of the LA_* drives (missing: 0, no direction).
        A clamped reference is counted as "<drive>.StrokeVelocityRef"."""
        frames = []
        references = references or {}
        for drive, value in setpoints.items():
            value = self._clamp(drive, value, self._limits[drive])
            codec, signal, reference = self._setpoint_codecs[drive]
            values = {signal: value, "StateRequest": state_request}
            if reference is not None:
                name, limit = self._reference_limits[drive]
                values[reference] = self._clamp(name, references.get(drive, 0.0), limit)
            frames.append(self._message(codec.name, values, codec.buses[0]))
        return frames

    def setpoint_frames(self, values, state_request: int, references=None) -> list[tuple[str, can.Message]]:
        """setpoints() for every drive, values (floats) in the machine's drive order and references
        in `reference_drives` order (None: all 0): the same frames, clamps and counters, without
        the mappings."""
        if references is None:
            references = self._no_references
        frames = []
        for plan, value in zip(self._setpoint_plan, values):
            if not -plan.limit <= value <= plan.limit:  # also catches NaN
                value = self._clamp(plan.drive, value, plan.limit)
            reference = 0.0
            if plan.reference_index >= 0:
                reference = references[plan.reference_index]
                if not -plan.reference_limit <= reference <= plan.reference_limit:
                    reference = self._clamp(plan.reference_name, reference, plan.reference_limit)
            frames.append((plan.bus, plan.frame(value, reference, state_request)))
        return frames

    def drive_command(self, drive: str, command: int) -> tuple[str, can.Message]:
        codec = self.protocol.by_name(self._command_messages[drive])
        return self._message(codec.name, {"Command": command}, codec.buses[0])

    def heartbeats(self, node_state: int) -> list[tuple[str, can.Message]]:
        counter = self._heartbeat_counter
        self._heartbeat_counter = (counter + 1) & 0xFF
        codec = self.protocol.by_name("HB_GATEWAY")
        return [self._message(codec.name, {"NodeState": node_state, "HeartbeatCounter": counter}, bus)
                for bus in codec.buses]

    def status(self, values: dict) -> list[tuple[str, can.Message]]:
        codec = self.protocol.by_name("CTRL_STATUS")
        return [self._message(codec.name, values, bus) for bus in codec.buses]

    def estop(self, active: bool, source_node: int) -> list[tuple[str, can.Message]]:
        codec = self.protocol.by_name("ESTOP")
        return [self._message(codec.name, {"EStopActive": int(active), "EStopSource": source_node}, bus)
                for bus in codec.buses]


class _Setpoint:
    """One drive's setpoint frame: its codec's encoder with the arguments in the DBC's order, and its counter."""

    def __init__(self, drive: str, limit: float, codec, signal: str, reference: str | None, counter: AliveCounter,
                 bus: str, ref):
        self.drive = drive
        self.limit = limit
        self.encode_args = codec.encode_args
        self.args = [0] * len(codec.encode_order)  # filled per frame; Counter and CRC kept apart
        order = codec.encode_order
        self.at_value, self.at_state = order.index(signal), order.index("StateRequest")
        self.at_reference = order.index(reference) if reference is not None else -1
        self.at_counter = order.index(COUNTER_SIGNAL)
        self.counter = counter
        self.crc_bytes, self.crc_seed = codec.length - 2, codec.crc_seed
        self.frame_id, self.extended, self.fd, self.brs = codec.frame_id, codec.is_extended, codec.is_fd, codec.brs
        self.bus = bus
        # (index into the references, clamp-counter name, limit), or none
        self.reference_index, self.reference_name, self.reference_limit = ref if ref is not None else (-1, "", 0.0)

    def frame(self, value: float, reference: float, state_request: int) -> can.Message:
        args = self.args
        args[self.at_value] = value
        args[self.at_state] = state_request
        if self.at_reference >= 0:
            args[self.at_reference] = reference
        args[self.at_counter] = self.counter.next()
        data = seal(_call(self.encode_args, args), self.crc_bytes, self.crc_seed)
        return make_message(self.frame_id, data, self.extended, self.fd, self.brs)


def _call(function, args: list):
    """function(*args) for the setpoint messages' arities, without building an argument tuple."""
    n = len(args)
    if n == 4:
        return function(args[0], args[1], args[2], args[3])
    if n == 5:
        return function(args[0], args[1], args[2], args[3], args[4])
    return function(*args)


def make_message(frame_id: int, data, extended: bool, fd: bool, brs: bool) -> can.Message:
    """can.Message(arbitration_id=frame_id, data=data, is_extended_id=extended, is_fd=fd,
    bitrate_switch=brs, check=False), slot by slot (same attribute values)."""
    msg = _new_message(can.Message)
    msg.timestamp = 0.0
    msg.arbitration_id = frame_id
    msg.is_extended_id = extended
    msg.is_remote_frame = False
    msg.is_error_frame = False
    msg.channel = None
    msg.is_fd = fd
    msg.is_rx = True
    msg.bitrate_switch = brs
    msg.error_state_indicator = False
    msg.data = data if isinstance(data, bytearray) else bytearray(data)
    msg.dlc = len(msg.data)
    return msg
