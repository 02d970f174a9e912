"""The heavylift protocol, loaded from `dbc/heavylift.dbc`.

`load_protocol()` parses the DBC with cantools in strict mode and builds one
`MessageCodec` per message (its generated functions: generated_codec.py), plus the schedule attributes the DBC
carries (which buses a message is on, how it is triggered, its cycle time).
Callers keep the returned `Protocol`; there is no module-level instance.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from pathlib import Path

import cantools

from heavylift.dbc.codec import MessageCodec

DEFAULT_DBC = Path(__file__).with_name("heavylift.dbc")
SEND_TYPES = ("Sync", "Cyclic", "Event")


class DecodeStatus(enum.Enum):
    OK = "ok"
    UNKNOWN_ID = "unknown_id"
    WRONG_LENGTH = "wrong_length"
    WRONG_FORMAT = "wrong_format"  # classic where FD is defined, extended vs standard, remote
    CRC_ERROR = "crc_error"


@dataclass(frozen=True, slots=True)
class Decoded:
    """What became of one received frame. Never raised: counted and dropped by callers."""

    status: DecodeStatus
    codec: MessageCodec | None = None
    values: dict | None = None
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.status is DecodeStatus.OK


@dataclass(frozen=True)
class BusSpec:
    name: str
    bitrate: int
    data_bitrate: int


class Protocol:
    """Every message of the system, by name and by (bus, ID)."""

    def __init__(self, db: cantools.database.can.Database, path: Path):
        self.path = path
        self.db = db
        attrs = db.dbc.attributes if db.dbc else {}
        bitrate = int(attrs["Baudrate"].value) if "Baudrate" in attrs else 1_000_000
        data_bitrate = int(attrs["BaudrateCANFD"].value) if "BaudrateCANFD" in attrs else 5_000_000
        self.nodes: dict[str, int] = {
            n.name: int(n.dbc.attributes["HL_NodeId"].value) for n in db.nodes if n.dbc and "HL_NodeId" in n.dbc.attributes
        }
        codecs = []
        for m in db.messages:
            a = m.dbc.attributes
            buses = tuple(a["HL_Buses"].value.split()) if "HL_Buses" in a else ()
            if not buses:
                raise ValueError(f"{path}: message {m.name} has no HL_Buses attribute (which buses carry it?)")
            send_type = SEND_TYPES[int(a["HL_SendType"].value)] if "HL_SendType" in a else "Event"
            brs = bool(int(a["CANFD_BRS"].value)) if "CANFD_BRS" in a else False
            codecs.append(MessageCodec(m, buses=buses, send_type=send_type, cycle_ms=m.cycle_time, brs=brs and bool(m.is_fd)))
        self.messages: tuple[MessageCodec, ...] = tuple(codecs)
        self._by_name = {c.name: c for c in codecs}
        self._by_id = {}
        for c in codecs:
            key = (c.frame_id, c.is_extended)
            if key in self._by_id:
                raise ValueError(f"{path}: {c.name} and {self._by_id[key].name} share ID 0x{c.frame_id:X}")
            self._by_id[key] = c
        names = sorted({b for c in codecs for b in c.buses})
        self.buses: dict[str, BusSpec] = {b: BusSpec(b, bitrate, data_bitrate) for b in names}

    def by_name(self, name: str) -> MessageCodec:
        try:
            return self._by_name[name]
        except KeyError:
            raise KeyError(f"no message {name!r} in {self.path.name}; messages are {sorted(self._by_name)}") from None

    def by_id(self, frame_id: int, extended: bool = False) -> MessageCodec | None:
        return self._by_id.get((frame_id, extended))

    def on_bus(self, bus: str) -> tuple[MessageCodec, ...]:
        if bus not in self.buses:
            raise KeyError(f"no bus {bus!r}; buses are {sorted(self.buses)}")
        return tuple(c for c in self.messages if bus in c.buses)

    def decode_frame(self, frame_id: int, data: bytes, *, extended: bool = False, is_fd: bool | None = None) -> Decoded:
        """Decode one frame; every failure is a status, never an exception."""
        codec = self._by_id.get((frame_id, extended))
        if codec is None:
            return Decoded(DecodeStatus.UNKNOWN_ID, error=f"unknown {'extended' if extended else 'standard'} ID 0x{frame_id:X}")
        if len(data) != codec.length:
            return Decoded(DecodeStatus.WRONG_LENGTH, codec,
                           error=f"{codec.name} (0x{frame_id:03X}) is {codec.length} bytes, got {len(data)}")
        if is_fd is not None and is_fd != codec.is_fd:
            want = "CAN FD" if codec.is_fd else "classic CAN"
            return Decoded(DecodeStatus.WRONG_FORMAT, codec, error=f"{codec.name} is a {want} frame")
        if codec.e2e and not codec.crc_ok(data):
            return Decoded(DecodeStatus.CRC_ERROR, codec, error=f"{codec.name} (0x{frame_id:03X}) failed its CRC")
        return Decoded(DecodeStatus.OK, codec, codec.decode(data))


def load_database(path: str | Path | None = None) -> cantools.database.can.Database:
    """Parse the DBC (strict), default the packaged heavylift.dbc."""
    path = Path(path) if path is not None else DEFAULT_DBC
    try:
        return cantools.database.load_file(str(path), database_format="dbc", strict=True)
    except FileNotFoundError:
        raise FileNotFoundError(f"DBC file not found: {path}") from None


def load_protocol(path: str | Path | None = None) -> Protocol:
    """Parse the DBC (strict) and build its codecs."""
    path = Path(path) if path is not None else DEFAULT_DBC
    return Protocol(load_database(path), path)
