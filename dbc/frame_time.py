"""How long a CAN or CAN FD frame occupies the bus, with worst-case bit stuffing.

One model shared by `heavylift busload` (the design-time budget) and the virtual
bus (the run-time medium), so the two can never disagree.

Classic frames follow can-utils' `canframelen.h`: 55 + 10 n bits for an 11-bit ID
and 80 + 10 n for a 29-bit ID at worst, 47 + 8 n and 67 + 8 n without stuffing,
each including the 3-bit interframe space.

CAN FD frames (ISO 11898-1:2015) have two phases. The arbitration phase (SOF, ID,
RRS/SRR, IDE, FDF, res, BRS) and the tail (CRC delimiter, ACK, ACK delimiter, EOF,
IFS) run at the nominal bitrate; with BRS, ESI, DLC, data and the CRC field run at
the data bitrate. Dynamic stuffing covers SOF to the end of data (one bit per four
at worst); the CRC field has fixed stuff bits instead: one before the stuff count
and one after every four bits of stuff count plus CRC.
"""

from __future__ import annotations

from dataclasses import dataclass

FD_LENGTHS = (0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64)

_TAIL_BITS = 13  # CRC delimiter 1, ACK slot 1, ACK delimiter 1, EOF 7, IFS 3
_ERROR_FRAME_BITS = 20  # error flag 6 + superposition up to 6 + delimiter 8
_ERROR_FRAME_IFS = 3


@dataclass(frozen=True)
class FrameBits:
    """Bits a frame spends at each rate, worst-case stuffed."""

    nominal: int
    data: int

    def seconds(self, bitrate: float, data_bitrate: float) -> float:
        return self.nominal / bitrate + self.data / data_bitrate


def _stuff_bits(stuffed_region: int) -> int:
    # worst case: the first stuff bit after 5 equal bits, then one every 4
    return max(0, (stuffed_region - 1) // 4)


def frame_bits(
    length: int,
    *,
    fd: bool = False,
    brs: bool = False,
    extended: bool = False,
    remote: bool = False,
    stuffing: bool = True,
) -> FrameBits:
    """Bit counts of one data (or remote) frame with `length` data bytes.

    `stuffing=False` gives the shortest possible frame, `True` the worst case.
    """
    if fd:
        if length not in FD_LENGTHS:
            raise ValueError(f"CAN FD frames carry one of {FD_LENGTHS} bytes, not {length}")
        if remote:
            raise ValueError("CAN FD has no remote frames")
        return _fd_bits(length, brs=brs, extended=extended, stuffing=stuffing)
    if not 0 <= length <= 8:
        raise ValueError(f"classic CAN frames carry 0..8 bytes, not {length}")
    if brs:
        raise ValueError("bit rate switching (BRS) exists only in CAN FD frames")
    data = 0 if remote else 8 * length
    # SOF..CRC (the stuffed region), then the fixed tail
    stuffed = (54 if extended else 34) + data
    bits = stuffed + _TAIL_BITS
    if stuffing:
        bits += _stuff_bits(stuffed)
    return FrameBits(nominal=bits, data=0)


def _fd_bits(length: int, *, brs: bool, extended: bool, stuffing: bool) -> FrameBits:
    arbitration = 36 if extended else 17  # SOF .. BRS
    control_and_data = 5 + 8 * length  # ESI, DLC, data
    crc_len = 17 if length <= 16 else 21
    crc_field = 4 + crc_len  # stuff count (3 gray-coded bits + parity) + CRC
    fixed_stuff = 1 + crc_field // 4
    nominal_stuff = data_stuff = 0
    if stuffing:
        total_dynamic = _stuff_bits(arbitration + control_and_data)
        nominal_stuff = _stuff_bits(arbitration)
        data_stuff = total_dynamic - nominal_stuff
    nominal = arbitration + nominal_stuff + _TAIL_BITS
    data = control_and_data + data_stuff + crc_field + fixed_stuff
    if not brs:
        return FrameBits(nominal=nominal + data, data=0)
    return FrameBits(nominal=nominal, data=data)


def error_frame_bits() -> FrameBits:
    """Worst-case error frame: flag, superposed flags, delimiter and IFS."""
    return FrameBits(nominal=_ERROR_FRAME_BITS + _ERROR_FRAME_IFS, data=0)


def frame_seconds(
    length: int,
    *,
    bitrate: float,
    data_bitrate: float | None = None,
    fd: bool = False,
    brs: bool = False,
    extended: bool = False,
    remote: bool = False,
    stuffing: bool = True,
) -> float:
    """Seconds one frame occupies the bus."""
    bits = frame_bits(length, fd=fd, brs=brs, extended=extended, remote=remote, stuffing=stuffing)
    return bits.seconds(bitrate, data_bitrate or bitrate)


def fd_length_for(payload: int) -> int:
    """The smallest CAN FD data length that holds `payload` bytes."""
    for n in FD_LENGTHS:
        if n >= payload:
            return n
    raise ValueError(f"a CAN FD frame carries at most 64 bytes, not {payload}")
