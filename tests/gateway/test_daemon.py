"""The daemon's I/O loop around a stand-in cycle: whole-run compute statistics, every received frame
handled and captured by the time run() returns, the configured capture rotation."""

import queue
import socket
import threading
import time
from types import SimpleNamespace

import can
import numpy as np
import pytest

from heavylift.dbc import load_protocol
from heavylift.gateway.daemon import ComputeTimes, GatewayDaemon
from heavylift.gateway.supervision import Phase


def test_compute_times_cover_the_whole_run_in_bounded_memory():
    rng = np.random.default_rng(0)
    # a long run's first part slow, its last 65536 cycles fast: a ring of the last cycles would see only the latter
    samples = np.concatenate([rng.uniform(150e-6, 400e-6, 150_000), rng.uniform(20e-6, 30e-6, 70_000)])
    samples[1234] = 0.0042  # one slow cycle early on
    times = ComputeTimes(deadline_s=300e-6, budget_s=250e-6)
    size = times._counts.nbytes
    for s in samples:
        times.add(float(s))
    assert times._counts.nbytes == size  # bounded: the histogram, not the samples
    summary = times.summary()
    assert summary["cycles"] == len(samples) and summary["overruns"] == int((samples > 300e-6).sum())
    assert summary["over_budget"] == int((samples > 250e-6).sum()) > summary["overruns"] > 0
    assert summary["deadline_us"] == pytest.approx(300.0) and summary["budget_us"] == pytest.approx(250.0)
    assert summary["max_us"] == pytest.approx(4200.0) and summary["mean_us"] == pytest.approx(samples.mean() * 1e6)
    for q in (50, 99):
        exact = np.percentile(samples, q, method="inverted_cdf") * 1e6
        # the upper edge of the bin holding the percentile: never below it, high by at most the bin width
        assert exact <= summary[f"p{q}_us"] <= exact * (1 + ComputeTimes.RESOLUTION), q
    assert summary["p50_us"] > 150  # the whole run's median, from its slow part
    assert "3.7%" in summary["percentiles"]


def test_compute_times_outside_the_histogram():
    times = ComputeTimes()
    assert times.summary() == {"cycles": 0}
    times.add(0.2e-6)
    assert times.summary()["p50_us"] == pytest.approx(0.2)  # below 1 us: at most the maximum
    for _ in range(3):
        times.add(2.5)
    s = times.summary()
    assert s["p50_us"] == pytest.approx(2.5e6) and s["max_us"] == pytest.approx(2.5e6) and s["over_1s"] == 3
    assert "overruns" not in s and "over_budget" not in s  # no threshold given: nothing counted against one


def test_compute_times_refuse_a_threshold_that_is_not_a_time():
    with pytest.raises(ValueError, match="deadline_s must be > 0 s or None, got 0"):
        ComputeTimes(deadline_s=0.0)


class FakeBus:
    """A bus that hands out its frames then blocks in recv like a quiet socket."""

    def __init__(self, name, n):
        self.channel_info = name
        self.frames = queue.Queue()
        for i in range(n):
            self.frames.put(can.Message(timestamp=i * 1e-3, arbitration_id=0x100 + i % 7, data=bytes([i % 256])))
        self.sent = []

    def recv(self, timeout=None):
        try:
            return self.frames.get(timeout=timeout) if timeout else self.frames.get_nowait()
        except queue.Empty:
            return None

    def send(self, msg):
        self.sent.append(msg)


class FakeCycle:
    """What GatewayDaemon reads of a GatewayCycle; already disabled, so run() stops at once when asked."""

    rate_hz = 1000.0
    cycle = None

    def __init__(self):
        self.protocol = load_protocol()  # the daemon's deadline comes from its schedule
        self.supervisor = SimpleNamespace(phase=Phase.DISABLED)
        self.stop_requested = False
        self.frames = 0

    def on_frame(self, bus, timestamp, frame_id, data, flags):
        self.frames += 1
        return None

    def drive_states(self):
        return {"LA_A": 0}


class FakeCapture:
    def __init__(self):
        self.frames = []

    def write_raw(self, bus, timestamp, frame_id, data, flags, rx):
        self.frames.append((bus, frame_id, bytes(data)))


def test_run_hands_every_received_frame_to_the_capture_before_it_returns():
    # the stop is already set: the loop ends on its first pass, while the receive threads are still
    # reading; what they queued and what is still in the buses must be handled all the same
    buses = {"base": FakeBus("base", 3000), "end": FakeBus("end", 2000), "tool": FakeBus("tool", 1)}
    cycle, capture = FakeCycle(), FakeCapture()
    daemon = GatewayDaemon(cycle, buses, capture=capture)
    stop = threading.Event()
    stop.set()
    daemon.run(stop)
    assert cycle.frames == 5001 and len(capture.frames) == 5001
    assert all(b.frames.empty() for b in buses.values())
    assert daemon.rx_counters() == {"base": {"received": 3000, "to_capture": 3000},
                                    "end": {"received": 2000, "to_capture": 2000},
                                    "tool": {"received": 1, "to_capture": 1}}
    assert [f for f in capture.frames if f[0] == "end"] == [("end", 0x100 + i % 7, bytes([i % 256]))
                                                            for i in range(2000)]  # in order, per bus


class SelectableBus(FakeBus):
    """A FakeBus with a file descriptor that is readable while it holds frames, as a socket is."""

    def __init__(self, name, frames):
        super().__init__(name, 0)
        self._r, self._w = socket.socketpair()
        for ts, arbitration_id in frames:
            self.put(can.Message(timestamp=ts, arbitration_id=arbitration_id, data=b""))

    def put(self, msg):
        self.frames.put(msg)
        self._w.send(b"x")

    def recv(self, timeout=None):
        msg = super().recv(timeout)
        if msg is not None:
            self._r.recv(1)
        return msg

    def fileno(self):
        return self._r.fileno()


class RecordingCycle(FakeCycle):
    def __init__(self):
        super().__init__()
        self.order = []

    def on_frame(self, bus, timestamp, frame_id, data, flags):
        self.order.append((bus, frame_id))
        return None


def test_run_handles_the_frames_of_all_buses_in_arrival_order():
    # SYNC on base arrived after the end bus's feedback: handled first, the cycle would run on older feedback
    base = SelectableBus("base", [(2.0, 0x80), (4.0, 0x191)])
    end = SelectableBus("end", [(1.0, 0x194), (3.0, 0x80)])
    cycle = RecordingCycle()
    cycle.supervisor.phase = Phase.RUNNING
    stop = threading.Event()
    daemon = GatewayDaemon(cycle, {"base": base, "end": end})
    waiter = threading.Thread(target=daemon.run, args=(stop,), kwargs={"shutdown_timeout_s": 0.1})
    waiter.start()
    for _ in range(500):  # the loop is in select() on both buses once the first batch is handled
        if len(cycle.order) == 4:
            break
        time.sleep(0.01)
    assert cycle.order == [("end", 0x194), ("base", 0x80), ("end", 0x80), ("base", 0x191)]
    end.put(can.Message(timestamp=5.0, arbitration_id=0x195, data=b""))  # select wakes for it
    for _ in range(500):
        if len(cycle.order) == 5:
            break
        time.sleep(0.01)
    stop.set()
    waiter.join(5)
    assert cycle.order[-1] == ("end", 0x195) and not waiter.is_alive()


class TrickleBus(FakeBus):
    """SYNC frames every `period` s of wall time, as a SYNC master slower than real time sends them."""

    def __init__(self, name, period):
        super().__init__(name, 0)
        self.period = period

    def recv(self, timeout=None):
        if not timeout:
            return None  # the drain after the stop: nothing already waiting
        time.sleep(self.period)  # the bus's pace, not the test's: the daemon reads it from its thread
        return can.Message(arbitration_id=0x80, data=b"\0\0\0\0")


class HoldingCycle(FakeCycle):
    """Running until stopped, then a safe hold of `hold_cycles` SYNC cycles, then disabled."""

    def __init__(self, hold_cycles):
        super().__init__()
        self.supervisor = SimpleNamespace(phase=Phase.RUNNING)
        self.cycle = 0
        self.hold_cycles = hold_cycles
        self._held = 0

    def on_frame(self, bus, timestamp, frame_id, data, flags):
        self.cycle += 1
        if self.stop_requested:
            self._held += 1
            self.supervisor.phase = Phase.SAFE_HOLD if self._held < self.hold_cycles else Phase.DISABLED
        return None


def test_the_shutdown_waits_for_a_hold_that_outlasts_its_timeout_while_cycles_run():
    # 40 cycles at 10 ms: 0.4 s of hold against a 0.15 s stall timeout; the SYNC keeps coming
    cycle = HoldingCycle(hold_cycles=40)
    daemon = GatewayDaemon(cycle, {"base": TrickleBus("base", 0.01)})
    stop = threading.Event()
    stop.set()
    daemon.run(stop, shutdown_timeout_s=0.15, shutdown_limit_s=5.0)
    assert cycle.supervisor.phase is Phase.DISABLED and cycle._held >= 40  # (+ what was queued at the end)


def test_the_shutdown_ends_once_every_drive_is_out_of_the_setpoint_path(caplog):
    # disabled, or latched braked (a watchdog that tripped as the hold ran down): nothing left to wait for
    cycle = HoldingCycle(hold_cycles=1)
    cycle.drive_states = lambda: {"LA_A": 0, "DD_J4": 4, "DD_J5": 3, "DD_J6": None}
    stop = threading.Event()
    stop.set()
    GatewayDaemon(cycle, {"base": TrickleBus("base", 0.01)}).run(stop, shutdown_timeout_s=1.0, shutdown_limit_s=5.0)
    assert cycle.supervisor.phase is Phase.DISABLED and "shutdown:" not in caplog.text
    enabled = HoldingCycle(hold_cycles=1)
    enabled.drive_states = lambda: {"LA_A": 0, "DD_J4": 1}  # one still ENABLED: wait for it, up to the limit
    GatewayDaemon(enabled, {"base": TrickleBus("base", 0.01)}).run(stop, shutdown_timeout_s=0.1, shutdown_limit_s=0.3)
    assert "still in disabled after 0.3 s" in caplog.text


def test_the_shutdown_gives_up_when_the_sync_stops_or_at_its_limit(caplog):
    stalled = HoldingCycle(hold_cycles=40)
    daemon = GatewayDaemon(stalled, {"base": FakeBus("base", 0)})  # no SYNC at all
    stop = threading.Event()
    stop.set()
    daemon.run(stop, shutdown_timeout_s=0.1, shutdown_limit_s=5.0)
    assert stalled.supervisor.phase is Phase.RUNNING  # nothing could advance it
    assert "no SYNC for 0.1 s in running" in caplog.text
    slow = HoldingCycle(hold_cycles=10_000)
    GatewayDaemon(slow, {"base": TrickleBus("base", 0.01)}).run(stop, shutdown_timeout_s=0.1, shutdown_limit_s=0.3)
    assert slow.supervisor.phase is Phase.SAFE_HOLD and "still in safe_hold after 0.3 s" in caplog.text
    with pytest.raises(ValueError, match=r"need 0 < shutdown_timeout_s \(3\) <= shutdown_limit_s \(2\)"):
        daemon.run(stop, shutdown_timeout_s=3, shutdown_limit_s=2)


def test_the_gateway_capture_rotates_as_configured(tmp_path):
    from heavylift.dbc import load_protocol
    from heavylift.gateway.capture.reader import CaptureReader
    from heavylift.gateway.commands.gateway import open_capture
    from heavylift.gateway.config import parse_config

    config = parse_config({"capture": {"path": str(tmp_path / "g.mcap"), "max_size_mb": 1.0}})
    capture = open_capture(config, load_protocol())
    bus = FakeBus("base", 0)
    daemon = GatewayDaemon(FakeCycle(), {"base": bus}, capture=capture)
    rng = np.random.default_rng(0)
    n = 60_000
    for i in range(n):
        daemon.handle("base", can.Message(timestamp=i * 1e-4, arbitration_id=0x7F0, is_extended_id=False,
                                          data=rng.integers(0, 256, 8, dtype=np.uint8).tobytes()))
    stats = capture.close()
    assert len(stats.files) >= 2 and stats.files[0] == str(tmp_path / "g-0001.mcap")
    total = 0
    for path in stats.files:
        with CaptureReader(path) as reader:
            total += sum(1 for _ in reader.iter_frames())
    assert total == n == daemon.rx_counters()["base"]["to_capture"]
    assert open_capture(parse_config({}), None) is None


def test_a_restarted_gateway_keeps_the_capture_of_the_run_before(tmp_path):
    """systemd's Restart=on-failure: the new run's capture never replaces the old run's files."""
    from heavylift.dbc import load_protocol
    from heavylift.gateway.capture.reader import CaptureReader
    from heavylift.gateway.commands.gateway import open_capture
    from heavylift.gateway.config import parse_config

    protocol = load_protocol()

    def run(config, n):
        capture = open_capture(config, protocol)
        daemon = GatewayDaemon(FakeCycle(), {"base": FakeBus("base", 0)}, capture=capture)
        for i in range(n):
            daemon.handle("base", can.Message(timestamp=i * 1e-3, arbitration_id=0x7F0, is_extended_id=False,
                                              data=i.to_bytes(8, "little")))
        return capture.close()

    def frames(path):
        with CaptureReader(path) as reader:
            return [int.from_bytes(m.data, "little") for _b, m in reader.iter_frames(log_time_order=False)]

    rotating = parse_config({"capture": {"path": str(tmp_path / "g.mcap"), "rotate_seconds": 600.0}})
    assert run(rotating, 10).files == [str(tmp_path / "g-0001.mcap")]
    assert run(rotating, 20).files == [str(tmp_path / "g-0002.mcap")]  # the numbering goes on
    assert frames(tmp_path / "g-0001.mcap") == list(range(10)) and frames(tmp_path / "g-0002.mcap") == list(range(20))

    single = parse_config({"capture": {"path": str(tmp_path / "one.mcap")}})
    run(single, 5)
    stats = run(single, 7)
    assert stats.files == [str(tmp_path / "one.mcap")] and stats.set_aside == [str(tmp_path / "one.1.mcap")]
    assert frames(tmp_path / "one.1.mcap") == list(range(5)) and frames(tmp_path / "one.mcap") == list(range(7))
