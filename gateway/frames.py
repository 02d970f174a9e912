"""The gateway's outgoing frames, built purely: values in, (bus, can.Message) out.

Sending is someone else's job (the daemon's I/O loop, or a test that only checks
the bytes). Each message keeps its own alive counter, as the E2E profile needs.
Values are clamped to the configured limits and to the DBC range before encoding,
and every clamp is counted: an out-of-range number never reaches the bus.
"""

from __future__ import annotations

from collections import Counter

import can

from heavylift.dbc import AliveCounter, Protocol

_new_message = can.Message.__new__  # _message fills the slots directly: a third of Message(...)'s cost

SETPOINT_SIGNAL = {"LA_A": "ForceSetpoint", "LA_B": "ForceSetpoint", "LA_J3": "ForceSetpoint",
                   "DD_J4": "TorqueSetpoint", "DD_J5": "TorqueSetpoint", "DD_J6": "TorqueSetpoint"}
# the motion reference beside a setpoint: the actuators' drives take their friction
# feed-forward's breakaway direction from it (drives/screw_friction.py)
REFERENCE_SIGNAL = {"LA_A": "StrokeVelocityRef", "LA_B": "StrokeVelocityRef", "LA_J3": "StrokeVelocityRef"}
REFERENCE_DRIVES = tuple(REFERENCE_SIGNAL)
_NO_REFERENCES = (0.0,) * len(REFERENCE_DRIVES)


class FrameBuilder:
    def __init__(self, protocol: Protocol, *, force_limit_n: float, torque_limit_nm: float):
        self.protocol = protocol
        self._counters: dict[tuple[str, str], AliveCounter] = {}
        self._limits = {}
        for drive, signal in SETPOINT_SIGNAL.items():
            spec = protocol.by_name(f"SP_{drive}").signal(signal)
            own = force_limit_n if signal == "ForceSetpoint" else torque_limit_nm
            self._limits[drive] = min(own, spec.maximum, -spec.minimum)
        self._reference_limits = {}
        for drive, signal in REFERENCE_SIGNAL.items():
            spec = protocol.by_name(f"SP_{drive}").signal(signal)
            self._reference_limits[drive] = (f"{drive}.{signal}", min(spec.maximum, -spec.minimum))
        self.clamped: Counter[str] = Counter()
        self._heartbeat_counter = 0
        # per-drive (codec, signal, bus) of SP_<drive>: no name lookups in the 1 kHz path
        self._setpoint_codecs = {drive: (protocol.by_name(f"SP_{drive}"), signal)
                                 for drive, signal in SETPOINT_SIGNAL.items()}
        self._codecs: dict[str, object] = {}
        # the 1 kHz path, per drive in SETPOINT_SIGNAL order: what setpoint_frames needs,
        # with a straight-line encoder and the same alive counter as _message uses
        self._setpoint_plan = []
        for drive, (codec, signal) in self._setpoint_codecs.items():
            bus = codec.buses[0]
            counter = self._counters.setdefault((codec.name, bus), AliveCounter())
            reference = REFERENCE_SIGNAL.get(drive)
            names = (signal, "StateRequest") if reference is None else (signal, reference, "StateRequest")
            # (index into the references, clamp-counter name, limit), or None
            ref = None if reference is None else (REFERENCE_DRIVES.index(drive), *self._reference_limits[drive])
            self._setpoint_plan.append((drive, self._limits[drive], codec.encoder(names), counter,
                                        codec.frame_id, codec.is_extended, codec.is_fd, codec.brs, bus, ref))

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
        return bus, _message(codec.frame_id, data, codec.is_extended, codec.is_fd, codec.brs)

    def setpoints(self, setpoints: dict[str, float], state_request: int,
                  references: dict[str, float] | None = None) -> list[tuple[str, can.Message]]:
        """SP_<drive> for each drive: force (N) for LA_*, torque (N*m) for DD_*; references:
        stroke velocity references (m/s) of the LA_* drives (missing: 0, no direction).
        A clamped reference is counted as "<drive>.StrokeVelocityRef"."""
        frames = []
        references = references or {}
        for drive, value in setpoints.items():
            value = self._clamp(drive, value, self._limits[drive])
            codec, signal = self._setpoint_codecs[drive]
            values = {signal: value, "StateRequest": state_request}
            reference = REFERENCE_SIGNAL.get(drive)
            if reference is not None:
                name, limit = self._reference_limits[drive]
                values[reference] = self._clamp(name, references.get(drive, 0.0), limit)
            frames.append(self._message(codec.name, values, codec.buses[0]))
        return frames

    def setpoint_frames(self, values, state_request: int, references=_NO_REFERENCES) -> list[tuple[str, can.Message]]:
        """setpoints() for every drive, values (floats) in SETPOINT_SIGNAL order and references
        in REFERENCE_DRIVES order: the same frames, clamps and counters, without the mappings."""
        frames = []
        append = frames.append
        clamp = self._clamp
        for (drive, limit, encode, counter, frame_id, extended, fd, brs, bus, ref), value in zip(self._setpoint_plan,
                                                                                                  values):
            if not -limit <= value <= limit:  # also catches NaN
                value = clamp(drive, value, limit)
            if ref is None:
                data = encode(counter.next(), value, state_request)
            else:
                index, name, ref_limit = ref
                reference = references[index]
                if not -ref_limit <= reference <= ref_limit:
                    reference = clamp(name, reference, ref_limit)
                data = encode(counter.next(), value, reference, state_request)
            append((bus, _message(frame_id, data, extended, fd, brs)))
        return frames

    def drive_command(self, drive: str, command: int) -> tuple[str, can.Message]:
        codec = self.protocol.by_name(f"DRIVE_CMD_{drive}")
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


def _message(frame_id: int, data, extended: bool, fd: bool, brs: bool) -> can.Message:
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
