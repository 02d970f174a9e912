"""Seams on the plant side's signal paths: where a fault campaign puts a block between two
ports (as between Drake's systems) instead of patching the objects on either side.

- `SensorFilter`: a sensor sample on its way from the plant to the drives and the
  sensor nodes (`PlantHost.sensor_filters`).
- `DriveTap`: one drive's connection to its bus: which frames reach it, which of
  its frames leave it (`PlantHost.drive_taps[name]`).
- `TransmitFilter`: the plant side's frames on their way to the buses
  (`Simulation.transmit_filters`).

Each seam is a list, applied in order and empty by default; installing a block is
appending it, removing it is removing it. An empty seam costs one test per use.
"""

from __future__ import annotations

from typing import Protocol

from heavylift.drives.io import Frame
from heavylift.virtual_bus.plant.sensors import SensorSample


class SensorFilter(Protocol):
    def __call__(self, now: float, sample: SensorSample) -> SensorSample:
        """The sample the readers get instead of `sample` (which it may alter in place)."""


class DriveTap(Protocol):
    def hears(self, now: float, frame_id: int, data: bytes) -> bool:
        """Whether the frame reaches the drive (False: the drive never sees it)."""

    def sends(self, now: float, frames: list[Frame]) -> list[Frame]:
        """The frames that leave the drive, of those it sent."""


class TransmitFilter(Protocol):
    def __call__(self, now: float, frames: list[tuple[str, Frame]]) -> list[tuple[str, Frame]]:
        """The (bus, frame) pairs that go out instead of `frames`."""


def hears(taps: list[DriveTap], now: float, frame_id: int, data: bytes) -> bool:
    return all(tap.hears(now, frame_id, data) for tap in taps)


def sends(taps: list[DriveTap], now: float, frames: list[Frame]) -> list[Frame]:
    for tap in taps:
        frames = tap.sends(now, frames)
    return frames
