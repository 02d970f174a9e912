"""The writer thread's core: the inbox's items as MCAP records in the open chunk.

`Recorder.write(items)` takes what `inbox.Inbox` queued, in order:

- a frame (its fields: bus, timestamp in seconds or ns, ID, data, FLAG_* bitmask,
  rx, DLC): checked (`raw_frame.normalize`'s rules), numbered per bus (MCAP
  `sequence`, from 1, modulo 2**32), written as a raw record (`raw_frame`'s
  layout) and, when the DBC knows it and it passes the checks, as a decoded
  record with the same log time and number (`signal_plan`);
- a frame known to be unwritable at the producer (no message at all): numbered
  and counted;
- a telemetry record: bytes already in its channel's encoding are written as
  they are; anything else goes to the `telemetry` callback (JSON).

A malformed frame never raises: it is counted by reason and, when the encoding
cannot represent it, left out with its sequence number skipped (`notes` lists
them per call). Channels are registered through the callbacks, so a rotated
file registers its own. The common frame (exact types, in range) is checked and
written in C when compiled (recorder.pxd); anything else takes
`raw_frame.normalize`, in both builds.
"""

from __future__ import annotations

import operator

from heavylift.gateway.capture import raw_frame
from heavylift.gateway.capture.chunk import ChunkBuffer
from heavylift.gateway.capture.signal_plan import STATUS_NAMES, UNKNOWN_ID, Plans

# item kinds (the first field of every inbox item)
FRAME, FRAME_NS, UNWRITABLE, TELEMETRY = 0, 1, 2, 3
_FRAME, _FRAME_NS, _TELEMETRY = FRAME, FRAME_NS, TELEMETRY  # typed copies for the compiled module
BAD_BUS = "bad_bus"  # unwritable: frames handed over with a bus name that is not a non-empty string

_SEQUENCE_MASK = 0xFFFFFFFF
_MAX_NS = (1 << 64) - 1
_FAST_SECONDS = 9.2e9  # below, a time in ns fits a C long long (2**63 ns is 9.22e9 s); later ones take Python's way
_HEAD = raw_frame.HEAD_SIZE
_FD_DLC = bytes(raw_frame.FD_DLC_OF_LEN)  # by length 0..64
_FD_LENGTH = bytes(raw_frame.FD_LENGTHS)  # by DLC
_FLAG_FD = raw_frame.FLAG_FD
_FLAG_ID29 = raw_frame.FLAG_EXTENDED | raw_frame.FLAG_ERROR  # 29-bit ID range
_FLAG_EXTENDED = raw_frame.FLAG_EXTENDED
_FLAG_NOT_DECODED = raw_frame.FLAG_ERROR | raw_frame.FLAG_REMOTE


def ns_of_seconds(seconds: float) -> int:
    """`raw_frame.timestamp_ns` of a float time in 0 <= seconds < 9.2e9 (-1 outside, NaN too): the
    same arithmetic, Python's round() (half to even) included, in C and in Python."""
    if not (seconds >= 0.0 and seconds < _FAST_SECONDS):
        return -1
    whole = int(seconds)
    r = (seconds - whole) * 1e9
    fraction = int(r)
    rest = r - fraction
    if rest > 0.5 or (rest == 0.5 and fraction % 2 == 1):
        fraction += 1
    return whole * 1_000_000_000 + fraction


def _checked_ns(ns):
    """An integer nanosecond log time, or None."""
    try:
        ns = operator.index(ns)
    except TypeError:
        return None
    return ns if 0 <= ns <= _MAX_NS else None


class BusState:
    """One bus's numbering (across files) and channels (in the open file; 0: not registered yet)."""

    def __init__(self, name: str, n_plans: int, sequence: int = 0):
        self.name = name
        self.sequence = sequence & _SEQUENCE_MASK  # the last number given out
        self.frames = 0  # raw frames written
        self.raw_channel = 0
        self.decoded = [0] * n_plans  # channel id by plan index

    def forget_channels(self) -> None:
        self.raw_channel = 0
        self.decoded = [0] * len(self.decoded)


class Recorder:
    """Writes inbox items into a file's open chunk (see the module docstring). Writer thread only.

    `register_raw(bus) -> channel id` (ValueError for a name that is no bus),
    `register_decoded(bus, plan) -> channel id` and `telemetry(item) -> bool` (written) are
    the writer's; `attach` points the recorder at a new file's chunk."""

    def __init__(self, plans: Plans | None, register_raw, register_decoded, telemetry):
        self._plans = plans
        self._n_plans = len(plans.plans) if plans is not None else 0
        self._register_raw = register_raw
        self._register_decoded = register_decoded
        self._telemetry = telemetry
        self._chunk = None
        self._finish_chunk = None
        self._limit = 0
        self._buses: dict[str, BusState] = {}
        self._last_bus = None
        self._last_state = None
        self._topics: dict[str, int] = {}  # telemetry topics whose records arrive encoded: channel id
        self.notes: list[tuple[int, str, bool]] = []  # malformed frames of the last write(): (index, reason, written)
        self.frames = 0
        self.decoded = 0
        self.undecoded = 0
        self.telemetry = 0
        self.unwritable_telemetry = 0
        self.undecoded_by_status: dict[str, int] = {}
        self.unwritable_by_reason: dict[str, int] = {}
        self.irregular_by_reason: dict[str, int] = {}

    # ---- set-up -----------------------------------------------------------------------------
    def attach(self, chunk: ChunkBuffer, finish_chunk, limit: int) -> None:
        """Write into `chunk` from now on, calling `finish_chunk()` once it holds more than `limit`
        bytes; the channels registered so far belong to the previous file."""
        self._chunk = chunk
        self._finish_chunk = finish_chunk
        self._limit = limit
        for state in self._buses.values():
            state.forget_channels()
        self._last_bus = None
        self._last_state = None
        self._topics.clear()

    def set_sequence(self, bus: str, last: int) -> None:
        """Make `last` the bus's last sequence number given out (the next frame is last + 1)."""
        self._state(bus).sequence = last & _SEQUENCE_MASK

    def set_topic_channel(self, topic: str, channel_id: int) -> None:
        """Records of `topic` that arrive as bytes go on `channel_id` as they are."""
        self._topics[topic] = channel_id

    def frames_by_bus(self) -> dict[str, int]:
        return {name: state.frames for name, state in self._buses.items() if state.frames}

    def sequences(self) -> dict[str, int]:
        """The last sequence number given out per bus."""
        return {name: state.sequence for name, state in self._buses.items()}

    def _state(self, bus: str) -> BusState:
        state = self._buses.get(bus)
        if state is None:
            state = BusState(bus, self._n_plans)
            self._buses[bus] = state
        return state

    def _open_bus(self, bus):
        """The bus's state with its raw channel registered in the open file; None for no bus name."""
        if not isinstance(bus, str) or not bus:
            return None
        state = self._state(bus)
        if state.raw_channel == 0:
            state.raw_channel = self._register_raw(bus)
        self._last_bus = bus
        self._last_state = state
        return state

    # ---- counting ---------------------------------------------------------------------------
    def _count(self, counts: dict, key: str) -> None:
        counts[key] = counts.get(key, 0) + 1

    def _unwritable(self, index: int, reason: str) -> None:
        self._count(self.unwritable_by_reason, reason)
        self.notes.append((index, reason, False))

    # ---- the items --------------------------------------------------------------------------
    def write(self, items) -> None:
        """Every item of `items` (a list of inbox tuples) into the open chunk."""
        if self.notes:
            self.notes.clear()
        for index in range(len(items)):
            item = items[index]
            kind = item[0]
            if kind == _FRAME or kind == _FRAME_NS:
                self._frame(index, item)
            elif kind == _TELEMETRY:
                self._telemetry_record(item)
            else:
                self._unwritable_frame(index, item)
            if self._chunk.size > self._limit:
                self._finish_chunk()

    def _bus_of(self, bus):
        if bus is self._last_bus:
            return self._last_state
        try:
            return self._open_bus(bus)
        except TypeError:  # an unhashable "name"
            return None

    def _unwritable_frame(self, index: int, item: tuple) -> None:
        state = self._bus_of(item[1])
        if state is None:
            self._unwritable(index, BAD_BUS)
            return
        state.sequence = (state.sequence + 1) & _SEQUENCE_MASK
        self._unwritable(index, item[2])

    def _frame(self, index: int, item: tuple) -> None:
        state = self._bus_of(item[1])
        if state is None:
            self._unwritable(index, BAD_BUS)
            return
        state.sequence = (state.sequence + 1) & _SEQUENCE_MASK
        seq = state.sequence
        frame_id, data, flags, rx, dlc = item[3], item[4], item[5], item[6], item[7]
        irregular = None
        fast = False
        if (type(frame_id) is int and type(data) is bytes and type(flags) is int and (rx is True or rx is False)
                and (dlc is None or type(dlc) is int)):
            try:  # C conversions: an integer too large for them takes the careful path
                fid = frame_id
                fl = flags
                cdlc = -1 if dlc is None else dlc
                fast = True
            except OverflowError:
                pass
        if fast:
            n = len(data)
            fast = 0 <= fl <= 0x3F and 0 <= fid <= (0x1FFFFFFF if fl & _FLAG_ID29 else 0x7FF)
            if fast and fl & _FLAG_FD:
                fast = n <= 64
                if fast:
                    dlc_of_length, length_of_dlc = _FD_DLC, _FD_LENGTH
                    cdlc = dlc_of_length[n]
                    if length_of_dlc[cdlc] != n:
                        irregular = raw_frame.FD_LENGTH
            elif fast:
                fast = n <= 8 and cdlc <= 15
                if fast and cdlc < 0:
                    fast = dlc is None
                    cdlc = n
            crx = 1 if rx is True else 0
        if not fast:
            try:
                frame_id, data, flags, rx, dlc, irregular = raw_frame.normalize(frame_id, data, flags, rx, dlc)
            except raw_frame.UnwritableFrame as exc:
                self._unwritable(index, exc.reason)
                return
            except Exception:  # noqa: BLE001 - anything else a frame's fields can do: counted, never raised
                self._unwritable(index, raw_frame.UNENCODABLE)
                return
            fid, fl, crx, cdlc, n = frame_id, flags, rx, dlc, len(data)
        t = item[2]
        fast = False
        if item[0] == _FRAME and type(t) is float:
            seconds = t
            fast = 0.0 <= seconds < _FAST_SECONDS
        if fast:
            log_time = ns_of_seconds(seconds)
        else:
            ns = _checked_ns(t) if item[0] == _FRAME_NS else raw_frame.log_time_of(t)
            if ns is None:
                self._unwritable(index, raw_frame.BAD_TIMESTAMP)
                return
            log_time = ns
        if irregular is not None:
            self._count(self.irregular_by_reason, irregular)
            self.notes.append((index, irregular, True))
        chunk = self._chunk
        pos = chunk.begin(state.raw_channel, seq, log_time, _HEAD + n)
        chunk.put_u32(pos, fid)
        chunk.put_u8(pos + 4, fl & 1)
        chunk.put_u8(pos + 5, (fl >> 1) & 1)
        chunk.put_u8(pos + 6, (fl >> 2) & 1)
        chunk.put_u8(pos + 7, (fl >> 3) & 1)
        chunk.put_u8(pos + 8, (fl >> 4) & 1)
        chunk.put_u8(pos + 9, (fl >> 5) & 1)
        chunk.put_u8(pos + 10, crx)
        chunk.put_u8(pos + 11, cdlc)
        chunk.put_u32(pos + 12, n)
        chunk.put_bytes(pos + _HEAD, data)
        state.frames += 1
        self.frames += 1
        if self._plans is not None and not fl & _FLAG_NOT_DECODED:
            self._decode(state, seq, log_time, fid, data, fl)

    def _decode(self, state: BusState, seq: int, log_time: int, fid: int, data: bytes, fl: int) -> None:
        found = self._plans.find(fid, (fl & _FLAG_EXTENDED) != 0)
        if found is None:
            self.undecoded += 1
            self._count(self.undecoded_by_status, UNKNOWN_ID)
            return
        plan = found
        status = plan.check(data, (fl & _FLAG_FD) != 0)
        if status != 0:
            self.undecoded += 1
            self._count(self.undecoded_by_status, STATUS_NAMES[status])
            return
        cid = state.decoded[plan.index]
        if cid == 0:
            cid = self._register_decoded(state.name, plan)
            state.decoded[plan.index] = cid
        plan.write(self._chunk, cid, seq, log_time, data)
        self.decoded += 1

    def _telemetry_record(self, item: tuple) -> None:
        topic, values = item[1], item[3]
        if type(values) is bytes:
            cid = self._topics.get(topic, 0) if type(topic) is str else 0
            ns = item[2]
            if cid != 0 and type(ns) is int and 0 <= ns <= _MAX_NS:
                self._chunk.add(cid, 0, ns, values, ns)
                self.telemetry += 1
                return
        if self._telemetry(item):
            self.telemetry += 1
        else:
            self.unwritable_telemetry += 1


__all__ = ["BAD_BUS", "BusState", "FRAME", "FRAME_NS", "Recorder", "TELEMETRY", "UNWRITABLE", "ns_of_seconds"]
