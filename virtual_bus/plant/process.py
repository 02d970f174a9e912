"""The plant as its own process on any python-can buses (`heavylift plant`).

The same PlantHost as in `heavylift sim`, driven by a loop instead of the
lockstep network. With the simulated clock a cycle ends when every drive has
received its setpoint for it (or after `wait_s` of wall time, so a missing
gateway slows the plant down instead of stopping it): the run is paced by the
bus, as fast as the host allows or as slowly as a software-emulated guest needs.

With `realtime` it paces to the wall clock as a hardware SYNC master does: a
cycle starts one period after the one before, and a cycle that overran (the
plant is slower than real time on a loaded machine) is not made up by firing
the next ones back to back: the schedule slips, so no SYNC ever comes less than
one period after the last, and the plant's time falls behind the wall clock by
`PlantStats.slip_s`. Every cycle handles every frame already received, so a
plant that falls behind never builds a receive backlog.
"""

from __future__ import annotations

import logging
import select
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass

import can

from heavylift.virtual_bus.plant.host import PlantHost

log = logging.getLogger("heavylift.plant")


@dataclass
class PlantStats:
    cycles: int = 0
    waits_timed_out: int = 0
    overruns: int = 0  # real time: cycles whose physics left no time to receive (late at the deadline)
    frames_in: int = 0
    slip_s: float = 0.0  # real time: wall time the schedule slipped, in all (cycles that ended past their deadline)
    longest_cycle_s: float = 0.0  # real time: the longest cycle, SYNC to the next cycle's start
    wall_s: float = 0.0

    def as_dict(self, period: float) -> dict:
        """For `heavylift plant --stats`: the counters, the simulated and wall time, the longest cycle in ms."""
        d = asdict(self)
        d["longest_cycle_ms"] = d.pop("longest_cycle_s") * 1e3
        return d | {"sim_seconds": self.cycles * period}


class PlantProcess:
    def __init__(self, host: PlantHost, buses: dict[str, can.BusABC], *, realtime: bool = False,
                 wait_s: float = 0.2, clock: Callable[[], float] = time.monotonic):
        self.host = host
        self._clock = clock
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

    def _handle(self, now: float, name: str, msg: can.Message, pending: set[int]) -> None:
        self.stats.frames_in += 1
        if msg.is_error_frame or msg.is_remote_frame:
            return
        pending.discard(msg.arbitration_id)
        self._send(self.host.on_frame(now, name, msg.arbitration_id, bytes(msg.data), msg.is_fd))

    def _receive(self, now: float, timeout: float, pending: set[int]) -> None:
        """Feed received frames to the drives until every pending setpoint arrived or timeout;
        every frame already received is handled, even with no time left."""
        deadline = self._clock() + timeout
        while True:
            got = False
            for name, bus in self.buses.items():
                while (msg := bus.recv(0)) is not None:
                    got = True
                    self._handle(now, name, msg, pending)
            if not pending and not self.realtime:
                return
            remaining = deadline - self._clock()
            if remaining <= 0:
                return
            if not got and self._fds is not None:
                select.select(self._fds, [], [], min(remaining, 0.05))  # until any bus has a frame
            elif not got:
                # block briefly on one bus rather than spin
                bus_name, bus = next(iter(self.buses.items()))
                msg = bus.recv(min(remaining, 0.002))
                if msg is not None:
                    self._handle(now, bus_name, msg, pending)

    def run(self, stop: threading.Event, duration_s: float | None = None) -> PlantStats:
        period = self.host.period
        self._send(self.host.start(0.0))
        wall_start = start = self._clock()
        k = 0
        while not stop.is_set() and (duration_s is None or k * period < duration_s - 1e-12):
            now = k * period
            self._send(self.host.begin_cycle(now))
            self.host.physics_step(now)
            pending = set(self._setpoint_ids)
            if self.realtime:
                deadline = start + period
                budget = deadline - self._clock()
                if budget < 0:
                    self.stats.overruns += 1
                self._receive(now, max(budget, 0.0), pending)
                end = self._clock()
                self.stats.longest_cycle_s = max(self.stats.longest_cycle_s, end - start)
                self.stats.slip_s += max(0.0, end - deadline)
                start = max(deadline, end)  # slip, never catch up: the next SYNC a period or more after this one
            else:
                self._receive(now, self.wait_s, pending)
                if pending:
                    self.stats.waits_timed_out += 1
            k += 1
            self.stats.cycles = k
            self.stats.wall_s = self._clock() - wall_start
            if k % 1000 == 0:
                log.info("plant at %.1f s simulated (%d cycles, %d waits timed out, %d overruns, %.1f s slipped)",
                         now, k, self.stats.waits_timed_out, self.stats.overruns, self.stats.slip_s)
        return self.stats
