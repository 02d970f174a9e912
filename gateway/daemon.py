"""The gateway's I/O loop: python-can buses in and out, around a pure GatewayCycle.

The same loop serves `socketcan:can0` on the ship, `socketcan:vcan0` in the HIL
tests and the `heavylift` virtual bus: it only ever sees `can.BusABC` objects.
Inside, a frame is its raw fields `(timestamp, arbitration_id, flags, data)`
(flags: heavylift.dbc.frame_flags): a bus that carries them natively (`recv_raw`,
`send_raw`: the in-process virtual bus) makes no python-can Message at all, any
other is adapted (raw_bus.py). Two ways to drive it:

- `poll()`: non-blocking, used by an in-process simulation in lockstep with the
  simulated bus;
- `run(stop)`: one thread for every bus and the cycle: it waits in select() on
  all the buses' file descriptors, takes every frame they hold, and handles them in
  arrival order across the buses. On `stop` the arm is brought to a safe hold and
  the drives are disabled, and what the buses still hold is handled (and captured)
  before it returns. `rx_counters()` says per bus how many frames were received and
  how many handed to the capture.

Why not a receive thread per bus (the earlier design): under load the threads
contend for the GIL, and one of them could wait 10-25 ms for it while another
queued SYNC after SYNC. In the real-time soak the gateway then ran up to nine
cycles on the `end` bus's old feedback and declared it stale: 8 of the 12 safe
holds of a 600 s run. A bus without a file descriptor makes the loop poll it
(1 ms) instead.
"""

from __future__ import annotations

import bisect
import gc
import logging
import math
import select
import threading
import time
from collections import Counter
from collections.abc import Callable

import can
import numpy as np

from heavylift.dbc.cycle_deadline import compute_deadline_s
from heavylift.dbc.enums import DriveState
from heavylift.dbc.frame_flags import message_flags
from heavylift.gateway.cycle import CycleResult, GatewayCycle
from heavylift.gateway.raw_bus import raw_view
from heavylift.gateway.supervision import Phase
from heavylift.gateway.transforms import CycleTelemetry

log = logging.getLogger("heavylift.gateway")


class ComputeTimes:
    """Per-cycle compute time over the whole run, in bounded memory (the benchmark and the operator's log).

    A fixed histogram of log-spaced bins from `LOW_S` (1 us) to `HIGH_S` (1 s),
    `BINS_PER_DECADE` per decade, plus one bin below and one above, with the
    exact count, sum, maximum and overruns: the same few kilobytes after a
    minute or after a month. p50/p99 are the upper edge of the bin that holds
    them (never above the exact maximum), so they read high by at most
    `RESOLUTION` (the bins' relative width, 3.7 %); a percentile in the bin
    above 1 s reads as the maximum, one below 1 us as 1 us.
    """

    LOW_S, HIGH_S, BINS_PER_DECADE = 1e-6, 1.0, 64
    RESOLUTION = 10 ** (1 / BINS_PER_DECADE) - 1
    _DECADES = 6  # log10(HIGH_S / LOW_S)

    def __init__(self, *, deadline_s: float | None = None, budget_s: float | None = None):
        """deadline_s: a cycle that computes longer overruns (its setpoints miss the next SYNC);
        budget_s: the compute target, counted apart (`over_budget`). None: not counted."""
        for name, v in (("deadline_s", deadline_s), ("budget_s", budget_s)):
            if v is not None and not v > 0:
                raise ValueError(f"ComputeTimes {name} must be > 0 s or None, got {v}")
        self.deadline_s = math.inf if deadline_s is None else deadline_s
        self.budget_s = math.inf if budget_s is None else budget_s
        n = self._DECADES * self.BINS_PER_DECADE
        self._counts = np.zeros(n + 2, dtype=np.int64)  # [0]: below LOW_S, [n + 1]: at or above HIGH_S
        self._edges = self.LOW_S * 10.0 ** (np.arange(n + 1) / self.BINS_PER_DECADE)  # bin i: [edges[i-1], edges[i])
        self._edge_list = self._edges.tolist()  # the same edges for bisect: a tenth of np.searchsorted's call
        self._n = 0
        self._sum = 0.0
        self._max = 0.0
        self.overruns = 0
        self.over_budget = 0

    def add(self, seconds: float) -> None:
        self._counts[bisect.bisect_right(self._edge_list, seconds)] += 1
        self._n += 1
        self._sum += seconds
        if seconds > self._max:
            self._max = seconds
        if seconds > self.budget_s:
            self.over_budget += 1
        if seconds > self.deadline_s:
            self.overruns += 1

    def percentile(self, q: float) -> float:
        """Seconds: the upper edge of the bin holding the q-th percentile (0 < q <= 100), at most the maximum."""
        rank = max(1, int(np.ceil(q / 100 * self._n)))
        i = int(np.searchsorted(np.cumsum(self._counts), rank))
        if i == 0:
            return self.LOW_S if self._max >= self.LOW_S else self._max
        return float(min(self._edges[i], self._max)) if i < len(self._edges) else self._max

    def summary(self) -> dict:
        if not self._n:
            return {"cycles": 0}
        thresholds = {}
        if self.deadline_s < math.inf:
            thresholds.update(overruns=self.overruns, deadline_us=self.deadline_s * 1e6)
        if self.budget_s < math.inf:
            thresholds.update(over_budget=self.over_budget, budget_us=self.budget_s * 1e6)
        return {"cycles": self._n, "p50_us": self.percentile(50) * 1e6, "p99_us": self.percentile(99) * 1e6,
                "max_us": self._max * 1e6, "mean_us": self._sum / self._n * 1e6, **thresholds,
                "over_1s": int(self._counts[-1]),
                "percentiles": f"whole run, log histogram {self.LOW_S * 1e6:g} us to {self.HIGH_S:g} s, "
                               f"{self.BINS_PER_DECADE} bins a decade: p50/p99 read high by at most "
                               f"{self.RESOLUTION:.1%}; max, mean, overruns, over budget exact"}


def _selectable(buses: dict[str, can.BusABC]) -> list[int] | None:
    """The buses' file descriptors if every one has one (socketcan, the heavylift virtual bus), else None."""
    fds = []
    for bus in buses.values():
        try:
            fd = bus.fileno()
        except (NotImplementedError, AttributeError, OSError):
            return None
        if not isinstance(fd, int) or fd < 0:
            return None
        fds.append(fd)
    return fds


_DRIVES_AT_REST = (DriveState.DISABLED, DriveState.FAULT, DriveState.TIMEOUT)


def _arrival(item) -> tuple:
    return item[0], item[1]


class GcPolicy:
    """Python's cyclic garbage collector on the cycle's terms, as real-time Python daemons run it.

    Measured (`benchmarks/bench_gateway.py`, GC rows; a shared 2-core machine): the
    gateway process tracks ~84,000 container objects after start-up (pinocchio, numpy,
    the codecs, the capture), and a full (generation-2) collection walks all of them:
    20-60 ms, four to twelve times the drives' 5-cycle watchdog; after `gc.freeze()`
    0.2-0.8 ms. The automatic collector starts one whenever its thresholds are crossed,
    wherever that happens: inside the cycle, or in the capture's writer thread, which
    holds the GIL meanwhile. The cycle itself leaves 0.02 container objects a cycle
    behind (an automatic young collection every ~35 s); with a capture, the queue of
    its writer thread fills the young generation: about one young collection every
    2 s, 0.1-0.4 ms each. (The 6-9 ms stalls of the soak did not reproduce as GC
    pauses: in the benchmark's real-time replay no collection inside a cycle took
    more than 0.4 ms, and the same stalls appear with the collector's work moved
    out of the cycle.)

    `start()` (once, when the loop starts): one full collection, then `gc.freeze()`
    (everything allocated at start-up goes to the permanent generation and is never
    walked again) and automatic collection off. `idle()` (after each cycle's
    setpoints are sent, and when the loop waits for frames): at most one collection
    per call, only when the young generation holds `young_threshold` objects; every
    `older_every`-th is of the next older generation, as CPython's own thresholds
    do. After the freeze an old collection walks only what survived since start-up.
    `pauses` holds the time each collection took. `stop()` restores the collector.
    """

    def __init__(self, young_threshold: int = 700, older_every: int = 10, clock: Callable[[], float] = time.perf_counter):
        if young_threshold < 1 or older_every < 1:
            raise ValueError(f"GcPolicy thresholds must be >= 1, got {young_threshold}, {older_every}")
        self.young_threshold = young_threshold
        self.older_every = older_every
        self.pauses = ComputeTimes()
        self.collections = [0, 0, 0]  # per generation
        self.active = False
        self._clock = clock
        self._was_enabled = True

    def start(self) -> None:
        if self.active:
            return
        self._was_enabled = gc.isenabled()
        gc.collect()
        gc.freeze()
        gc.disable()
        self.active = True

    def idle(self) -> None:
        if not self.active:
            return
        young, older, oldest = gc.get_count()  # allocations since gen 0's collection, gen 0 / gen 1 collections since
        if young < self.young_threshold:
            return
        generation = (2 if oldest >= self.older_every else 1) if older >= self.older_every else 0
        start = self._clock()
        gc.collect(generation)
        self.pauses.add(self._clock() - start)
        self.collections[generation] += 1

    def stop(self) -> None:
        if not self.active:
            return
        self.active = False
        gc.unfreeze()
        if self._was_enabled:
            gc.enable()

    def summary(self) -> dict:
        return {"collections_by_generation": list(self.collections), **{
            k: v for k, v in self.pauses.summary().items() if k in ("p50_us", "p99_us", "max_us")}}


class GatewayDaemon:
    def __init__(self, cycle: GatewayCycle, buses: dict[str, can.BusABC], *, capture=None,
                 on_cycle: Callable[[CycleResult], None] | None = None,
                 clock: Callable[[], float] = time.perf_counter, gc_policy: GcPolicy | None = None):
        """gc_policy: how run() handles the garbage collector (default GcPolicy(); see there).
        poll() leaves the collector alone unless the caller has started the policy."""
        self.cycle = cycle
        self.buses = buses  # also their raw views (see the property)
        self.capture = capture  # a CaptureWriter, a live.LiveServer, or both (live.fan_out)
        self.on_cycle = on_cycle
        # what the capture gets after each cycle: the controller's state, and the arm's links at 50 Hz (from the
        # controller's model: a cycle without a controller, a test's stand-in, records the state alone)
        model = getattr(getattr(cycle, "controller", None), "model", None)
        self._telemetry = CycleTelemetry(capture, model, cycle.rate_hz) if capture is not None else None
        # overrun: the setpoints miss the next SYNC (dbc/cycle_deadline.py); the budget is
        # #4's target for the cycle's compute, a quarter of the period, counted beside it
        self.compute = ComputeTimes(deadline_s=compute_deadline_s(cycle.protocol, cycle.rate_hz),
                                    budget_s=0.25 / cycle.rate_hz)
        self.send_errors = 0
        self.frames_received: Counter[str] = Counter()  # per bus: frames handled, from the bus
        self.frames_to_capture: Counter[str] = Counter()  # per bus: of them, handed to the capture
        self._clock = clock
        self._last_rx_timestamp = 0.0  # sent frames are stamped with the SYNC that caused them
        self.gc_policy = GcPolicy() if gc_policy is None else gc_policy
        self._rx_retry_at: dict[str, float] = {}  # bus -> monotonic time a failed receive is retried

    @property
    def buses(self) -> dict[str, can.BusABC]:
        return self._buses

    @buses.setter
    def buses(self, buses: dict[str, can.BusABC]) -> None:
        self._buses = buses
        self._raw = {name: raw_view(bus) for name, bus in buses.items()}

    def handle(self, bus_name: str, msg: can.Message) -> CycleResult | None:
        """`handle_raw` for a python-can Message."""
        return self.handle_raw(bus_name, msg.timestamp, msg.arbitration_id, bytes(msg.data), message_flags(msg))

    def handle_raw(self, bus_name: str, timestamp: float, frame_id: int, data: bytes, flags: int) -> CycleResult | None:
        """One received frame: to the capture and the cycle; a cycle's frames out to the buses."""
        self._last_rx_timestamp = timestamp
        self.frames_received[bus_name] += 1
        if self.capture is not None:
            # received, whatever python-can says: SocketCAN flags frames from other local
            # sockets (vcan, a co-located plant) MSG_DONTROUTE, which python-can reports as is_rx=False
            self.capture.write_raw(bus_name, timestamp, frame_id, data, flags, True)
            self.frames_to_capture[bus_name] += 1
        start = self._clock()
        result = self.cycle.on_frame(bus_name, timestamp, frame_id, data, flags)
        if result is None:
            return None
        self.compute.add(self._clock() - start)
        for name, out in result.frames:
            self._send(name, out)
        if self._telemetry is not None:
            self._telemetry.add(result, self.cycle.cycle, round(timestamp * 1e9))
        if self.on_cycle is not None:
            self.on_cycle(result)
        self.gc_policy.idle()  # the cycle's idle time: setpoints sent (a no-op unless the policy is started)
        return result

    def _send(self, bus_name: str, msg: can.Message) -> None:
        """One frame of a cycle's result (a python-can Message) out, as its raw fields."""
        self._send_raw(bus_name, msg.arbitration_id, msg.data, message_flags(msg))

    def _send_raw(self, bus_name: str, frame_id: int, data, flags: int) -> None:
        bus = self._raw.get(bus_name)
        if bus is None:
            return
        try:
            bus.send_raw(frame_id, data, flags)
        except can.CanError as e:  # a full queue or bus-off must not stop the cycle
            self.send_errors += 1
            log.warning("send on %s failed: %s", bus_name, e)
            return
        if self.capture is not None:
            # stamped with the SYNC that caused it
            self.capture.write_raw(bus_name, self._last_rx_timestamp, frame_id, bytes(data), flags, False)

    def rx_counters(self) -> dict[str, dict[str, int]]:
        """Per bus: frames received (handled by the daemon) and handed to the capture; equal with a capture."""
        return {name: {"received": self.frames_received[name], "to_capture": self.frames_to_capture[name]}
                for name in self.buses}

    def poll(self) -> int:
        """Handle every frame already received; never blocks."""
        n = 0
        handle = self.handle_raw
        for name, bus in self._raw.items():
            recv = bus.recv_raw
            while (frame := recv(0)) is not None:
                timestamp, frame_id, flags, data = frame
                handle(name, timestamp, frame_id, data, flags)
                n += 1
        return n

    def run(self, stop: threading.Event, *, shutdown_timeout_s: float = 2.0, shutdown_limit_s: float = 8.0) -> None:
        """Until `stop`, then through the safe hold to disabled drives. The hold lasts a number of
        SYNC cycles (`supervision.hold_before_disable_s` of bus time), so the wait for it is bounded
        by progress, not by a fixed wall time: it gives up when no cycle has run for
        shutdown_timeout_s (the SYNC master is gone and nothing can finish the hold), or after
        shutdown_limit_s in all (under systemd's TimeoutStopSec, so the capture is still closed
        by this process). A fixed 2 s cut a configured hold longer than that short, and a SYNC
        master slower than real time (a plant stand-in at 0.3x) with it."""
        if not 0 < shutdown_timeout_s <= shutdown_limit_s:
            raise ValueError(f"need 0 < shutdown_timeout_s ({shutdown_timeout_s}) <= shutdown_limit_s ({shutdown_limit_s})")
        fds = _selectable(self.buses)
        log.info("gateway running on %s (%s)", ", ".join(f"{n}={b.channel_info}" for n, b in self.buses.items()),
                 "select on every bus" if fds is not None else "polling: a bus without fileno()")
        stopping_since = None  # monotonic time of the stop request
        progress = (None, 0.0)  # (cycle number, monotonic time it was first seen) while stopping
        self.gc_policy.start()  # start-up is over: freeze what it allocated, collect only in idle time
        try:
            while True:
                if stop.is_set() and stopping_since is None:
                    log.info("stop requested: bringing the arm to a safe hold and disabling the drives")
                    self.cycle.stop_requested = True
                    stopping_since = time.monotonic()
                    progress = (self.cycle.cycle, stopping_since)
                if stopping_since is not None:
                    now = time.monotonic()
                    if self.cycle.cycle != progress[0]:
                        progress = (self.cycle.cycle, now)
                    if self.cycle.supervisor.phase is Phase.DISABLED and self._all_drives_disabled():
                        break
                    if now - progress[1] > shutdown_timeout_s:
                        log.error("shutdown: no SYNC for %.1f s in %s; stopping without the drives disabled",
                                  shutdown_timeout_s, self.cycle.supervisor.phase.value)
                        break
                    if now - stopping_since > shutdown_limit_s:
                        log.error("shutdown: still in %s after %.1f s; stopping without the drives disabled",
                                  self.cycle.supervisor.phase.value, shutdown_limit_s)
                        break
                frames = self._received()
                if not frames:
                    self.gc_policy.idle()
                    frames = self._wait(fds, 0.05)
                for name, (timestamp, frame_id, flags, data) in frames:
                    self.handle_raw(name, timestamp, frame_id, data, flags)
        finally:
            # what the buses still hold is handled (and captured) before run() returns
            gc_summary = self.gc_policy.summary()
            self.gc_policy.stop()  # shutdown is not real-time work: the collector as it was, whatever follows
            drained = 0
            while frames := self._received():
                for name, (timestamp, frame_id, flags, data) in frames:
                    self.handle_raw(name, timestamp, frame_id, data, flags)
                drained += len(frames)
            log.info("gateway stopped (%d frames handled after the loop): %s; received %s; garbage collections %s",
                     drained, self.compute.summary(), self.rx_counters(), gc_summary)

    def _received(self) -> list[tuple[str, tuple]]:
        """Every frame the buses already hold, as (bus, raw frame), in arrival order across the buses
        (by timestamp; a tie keeps bus order). SYNC n on one bus must not be handled before the other
        bus's feedback that reached the gateway before it, or the cycle runs on the feedback before."""
        batch = []
        now = time.monotonic()
        for name, bus in self._raw.items():
            if self._rx_retry_at.get(name, 0.0) > now:
                continue
            try:
                while (frame := bus.recv_raw(0)) is not None:
                    batch.append((frame[0], len(batch), name, frame))
            except can.CanError as e:  # a failing bus must not stop the others: retry it in 50 ms
                log.error("receive on %s failed: %s", name, e)
                self._rx_retry_at[name] = now + 0.05
        batch.sort(key=_arrival)
        return [(name, frame) for _t, _k, name, frame in batch]

    def _wait(self, fds: list[int] | None, timeout: float) -> list[tuple[str, tuple]]:
        """Block until a bus has a frame (or timeout); frames a polling wait took are returned."""
        if fds is not None:
            select.select(fds, [], [], timeout)
            return []
        name, bus = next(iter(self._raw.items()))
        try:
            frame = bus.recv_raw(min(timeout, 1e-3))
        except can.CanError as e:
            log.error("receive on %s failed: %s", name, e)
            return []
        return [] if frame is None else [(name, frame)]

    def _all_drives_disabled(self) -> bool:
        """Every drive out of the setpoint path: disabled, or latched in FAULT or TIMEOUT (braked until
        an explicit reset; a drive whose watchdog tripped while the hold ran down never reports
        DISABLED, and the shutdown waited out its whole limit for it)."""
        states = self.cycle.drive_states().values()
        return all(s is None or s in _DRIVES_AT_REST for s in states)
