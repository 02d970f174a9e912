"""The plant as its own process on any python-can buses (`heavylift plant`).

The same PlantHost as in `heavylift sim`, driven by a loop instead of the
lockstep network. With the simulated clock a cycle ends when every drive has
received its setpoint for it (or after `wait_s` of wall time, so a missing
gateway slows the plant down instead of stopping it): the run is paced by the
bus, as fast as the host allows or as slowly as a software-emulated guest needs.
With `realtime` it paces to the wall clock and counts overruns.
"""

from __future__ import annotations

import logging
import select
import threading
import time
from dataclasses import dataclass

import can

from virtual_bus.plant.host import PlantHost

log = logging.getLogger("heavylift.plant")


@dataclass
class PlantStats:
    cycles: int = 0
    waits_timed_out: int = 0
    overruns: int = 0
    frames_in: int = 0


class PlantProcess:
    def __init__(self, host: PlantHost, buses: dict[str, can.BusABC], *, realtime: bool = False,
                 wait_s: float = 0.2):
        self.host = host
        self.buses = buses
        self.realtime = realtime
        self.wait_s = wait_s
        self.stats = PlantStats()
        self._setpoint_ids = {host.protocol.by_name(f"SP_{d}").frame_id for d in host.drives}
        self._fds = self._filenos(buses)

    @staticmethod
    def _filenos(buses: dict[str, can.BusABC]) -> list[int] | None:
        """The buses' sockets if every bus has one (SocketCAN): then waiting is one select
        over all of them instead of polling, which would take the CPU from the gateway."""
        try:
            return sorted({bus.fileno() for bus in buses.values()})
        except (NotImplementedError, AttributeError, OSError):
            return None

    def _send(self, frames) -> None:
        for bus, frame in frames:
            target = self.buses.get(bus)
            if target is None:
                continue
            try:
                target.send(frame.to_message())
            except can.CanError as e:
                log.warning("send on %s failed: %s", bus, e)

    def _receive(self, now: float, timeout: float, pending: set[int]) -> None:
        """Feed received frames to the drives until every pending setpoint arrived or timeout."""
        deadline = time.monotonic() + timeout
        while True:
            got = False
            for name, bus in self.buses.items():
                msg = bus.recv(0)
                if msg is None:
                    continue
                got = True
                self.stats.frames_in += 1
                if msg.is_error_frame or msg.is_remote_frame:
                    continue
                pending.discard(msg.arbitration_id)
                self._send(self.host.on_frame(now, name, msg.arbitration_id, bytes(msg.data), msg.is_fd))
            if not pending and not self.realtime:
                return
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return
            if not got and self._fds is not None:
                select.select(self._fds, [], [], min(remaining, 0.05))  # until any bus has a frame
            elif not got:
                # block briefly on one bus rather than spin
                bus_name, bus = next(iter(self.buses.items()))
                msg = bus.recv(min(remaining, 0.002))
                if msg is not None:
                    self.stats.frames_in += 1
                    if not (msg.is_error_frame or msg.is_remote_frame):
                        pending.discard(msg.arbitration_id)
                        self._send(self.host.on_frame(now, bus_name, msg.arbitration_id, bytes(msg.data), msg.is_fd))

    def run(self, stop: threading.Event, duration_s: float | None = None) -> PlantStats:
        period = self.host.period
        self._send(self.host.start(0.0))
        wall_start = time.monotonic()
        k = 0
        while not stop.is_set() and (duration_s is None or k * period < duration_s - 1e-12):
            now = k * period
            self._send(self.host.begin_cycle(now))
            self.host.physics_step(now)
            pending = set(self._setpoint_ids)
            if self.realtime:
                budget = wall_start + (k + 1) * period - time.monotonic()
                if budget < 0:
                    self.stats.overruns += 1
                self._receive(now, max(budget, 0.0), pending)
            else:
                self._receive(now, self.wait_s, pending)
                if pending:
                    self.stats.waits_timed_out += 1
            k += 1
            self.stats.cycles = k
            if k % 1000 == 0:
                log.info("plant at %.1f s simulated (%d cycles, %d waits timed out, %d overruns)",
                         now, k, self.stats.waits_timed_out, self.stats.overruns)
        return self.stats
