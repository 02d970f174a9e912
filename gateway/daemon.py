"""The gateway's I/O loop: python-can buses in and out, around a pure GatewayCycle.

The same loop serves `socketcan:can0` on the ship, `socketcan:vcan0` in the HIL
tests and the `heavylift` virtual bus: it only ever sees `can.BusABC` objects.
Two ways to drive it:

- `poll()`: non-blocking, used by an in-process simulation in lockstep with the
  simulated bus;
- `run(stop)`: one receive thread per bus feeding one queue, the cycle on the
  calling thread; on `stop` the arm is brought to a safe hold and the drives are
  disabled before it returns.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable

import can
import numpy as np

from gateway.cycle import CycleResult, GatewayCycle
from gateway.supervision import Phase
from gateway.telemetry import SCHEMA, TOPIC, telemetry_values

log = logging.getLogger("heavylift.gateway")


class ComputeTimes:
    """Per-cycle compute time, for the benchmark and the operator's log (bounded memory)."""

    def __init__(self, keep: int = 1 << 16):
        self._samples = np.zeros(keep)
        self._n = 0
        self.overruns = 0

    def add(self, seconds: float, budget: float) -> None:
        self._samples[self._n % len(self._samples)] = seconds
        self._n += 1
        if seconds > budget:
            self.overruns += 1

    def summary(self) -> dict:
        s = self._samples[: min(self._n, len(self._samples))]
        if not len(s):
            return {"cycles": 0}
        return {"cycles": self._n, "p50_us": float(np.percentile(s, 50) * 1e6),
                "p99_us": float(np.percentile(s, 99) * 1e6), "max_us": float(s.max() * 1e6),
                "overruns": self.overruns}


class GatewayDaemon:
    def __init__(self, cycle: GatewayCycle, buses: dict[str, can.BusABC], *, capture=None,
                 on_cycle: Callable[[CycleResult], None] | None = None,
                 clock: Callable[[], float] = time.perf_counter):
        self.cycle = cycle
        self.buses = buses
        self.capture = capture
        self.on_cycle = on_cycle
        self.compute = ComputeTimes()
        self.send_errors = 0
        self._clock = clock
        self._budget = 0.25 / cycle.rate_hz  # a quarter of the cycle, the benchmark's target
        self._last_rx_timestamp = 0.0  # sent frames are stamped with the SYNC that caused them

    def handle(self, bus_name: str, msg: can.Message) -> CycleResult | None:
        self._last_rx_timestamp = msg.timestamp
        if self.capture is not None:
            # received, whatever python-can says: SocketCAN flags frames from other local
            # sockets (vcan, a co-located plant) MSG_DONTROUTE, which python-can reports as is_rx=False
            msg.is_rx = True
            self.capture.write_frame(bus_name, msg)
        start = self._clock()
        result = self.cycle.on_frame(bus_name, msg)
        if result is None:
            return None
        self.compute.add(self._clock() - start, self._budget)
        for name, out in result.frames:
            self._send(name, out)
        if self.capture is not None:
            self.capture.add_telemetry(TOPIC, round(msg.timestamp * 1e9), telemetry_values(result, self.cycle.cycle),
                                       SCHEMA)
        if self.on_cycle is not None:
            self.on_cycle(result)
        return result

    def _send(self, bus_name: str, msg: can.Message) -> None:
        bus = self.buses.get(bus_name)
        if bus is None:
            return
        try:
            bus.send(msg)
        except can.CanError as e:  # a full queue or bus-off must not stop the cycle
            self.send_errors += 1
            log.warning("send on %s failed: %s", bus_name, e)
            return
        if self.capture is not None:
            msg.is_rx = False
            msg.timestamp = self._last_rx_timestamp
            self.capture.write_frame(bus_name, msg)

    def poll(self) -> int:
        """Handle every frame already received; never blocks."""
        n = 0
        for name, bus in self.buses.items():
            while (msg := bus.recv(0)) is not None:
                self.handle(name, msg)
                n += 1
        return n

    def run(self, stop: threading.Event, *, shutdown_timeout_s: float = 2.0) -> None:
        inbox: queue.Queue = queue.Queue(maxsize=100_000)
        alive = threading.Event()
        alive.set()

        def receive(name: str, bus: can.BusABC) -> None:
            while alive.is_set():
                try:
                    msg = bus.recv(0.05)
                except can.CanError as e:
                    log.error("receive on %s failed: %s", name, e)
                    time.sleep(0.05)
                    continue
                if msg is not None:
                    inbox.put((name, msg))

        threads = [threading.Thread(target=receive, args=item, name=f"rx-{item[0]}", daemon=True)
                   for item in self.buses.items()]
        for t in threads:
            t.start()
        log.info("gateway running on %s", ", ".join(f"{n}={b.channel_info}" for n, b in self.buses.items()))
        deadline = None
        try:
            while True:
                if stop.is_set() and deadline is None:
                    log.info("stop requested: bringing the arm to a safe hold and disabling the drives")
                    self.cycle.stop_requested = True
                    deadline = time.monotonic() + shutdown_timeout_s
                if deadline is not None and (self.cycle.supervisor.phase is Phase.DISABLED
                                             and self._all_drives_disabled() or time.monotonic() > deadline):
                    break
                try:
                    name, msg = inbox.get(timeout=0.05)
                except queue.Empty:
                    continue
                self.handle(name, msg)
        finally:
            alive.clear()
            for t in threads:
                t.join(timeout=0.5)
            log.info("gateway stopped: %s", self.compute.summary())

    def _all_drives_disabled(self) -> bool:
        states = self.cycle.drive_states().values()
        return all(s in (0, None) for s in states)
