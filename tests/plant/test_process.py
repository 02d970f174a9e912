"""`PlantProcess` in real time, on an injected clock and stand-in buses (no sleeps): every frame already
received is handled each cycle, and a late cycle slips the SYNC schedule instead of catching up."""

import collections
import threading
from types import SimpleNamespace

import can
import pytest

from heavylift.virtual_bus.plant.process import PlantProcess

PERIOD = 1e-3


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


class Bus:
    """Frames queued by the test; recv with a timeout waits by advancing the clock."""

    def __init__(self, clock):
        self.clock = clock
        self.rx = collections.deque()

    def recv(self, timeout=None):
        if self.rx:
            return self.rx.popleft()
        if timeout:
            self.clock.t += timeout
        return None

    def send(self, msg):
        pass


class Host:
    """What PlantProcess reads of a PlantHost: SYNC times, frames handled, a physics step of a given cost."""

    period = PERIOD
    drives = {"LA_A": None}

    def __init__(self, clock, step_costs):
        self.clock = clock
        self.protocol = SimpleNamespace(by_name=lambda name: SimpleNamespace(frame_id=0x200))
        self.step_costs = list(step_costs)
        self.syncs, self.frames = [], []

    def start(self, now):
        return []

    def begin_cycle(self, now):
        self.syncs.append(self.clock.t)
        return []

    def physics_step(self, now):
        self.clock.t += self.step_costs[len(self.syncs) - 1]

    def on_frame(self, now, bus, frame_id, data, is_fd):
        self.frames.append((now, bus, data))
        return []


def setpoint(i):
    return can.Message(arbitration_id=0x200, data=bytes([i]))


def test_a_plant_behind_the_wall_clock_still_handles_every_frame_each_cycle():
    clock = Clock()
    host = Host(clock, [3 * PERIOD] * 3)  # every cycle's physics takes three periods: no time left to receive
    buses = {"base": Bus(clock), "end": Bus(clock)}
    for i in range(9):  # three cycles' setpoints already waiting on each bus
        buses["base"].rx.append(setpoint(i))
        buses["end"].rx.append(setpoint(100 + i))
    process = PlantProcess(host, buses, realtime=True, clock=clock)
    stats = process.run(threading.Event(), duration_s=PERIOD)  # one cycle
    assert stats.cycles == 1 and stats.overruns == 1
    assert stats.frames_in == 18 and not buses["base"].rx and not buses["end"].rx
    assert [d[0] for _, b, d in host.frames if b == "end"] == list(range(100, 109))  # in order


def test_a_late_cycle_slips_the_schedule_instead_of_catching_up():
    clock = Clock()
    costs = [0.2 * PERIOD, 2.5 * PERIOD, 0.2 * PERIOD, 1.4 * PERIOD, 0.2 * PERIOD, 0.2 * PERIOD, 0.2 * PERIOD]
    host = Host(clock, costs)
    process = PlantProcess(host, {"base": Bus(clock)}, realtime=True, clock=clock)
    stats = process.run(threading.Event(), duration_s=len(costs) * PERIOD)
    assert stats.cycles == len(costs)
    gaps = [b - a for a, b in zip(host.syncs, host.syncs[1:])]
    assert min(gaps) >= PERIOD - 1e-12  # never two SYNCs closer than a period, as from a hardware SYNC master
    assert gaps == pytest.approx([PERIOD, 2.5 * PERIOD, PERIOD, 1.4 * PERIOD, PERIOD, PERIOD])
    assert stats.overruns == 2
    assert stats.slip_s == pytest.approx(1.5 * PERIOD + 0.4 * PERIOD)
    assert stats.longest_cycle_s == pytest.approx(2.5 * PERIOD)
    assert stats.wall_s == pytest.approx(len(costs) * PERIOD + stats.slip_s)
    d = stats.as_dict(PERIOD)
    assert d["sim_seconds"] == pytest.approx(len(costs) * PERIOD) and d["longest_cycle_ms"] == pytest.approx(2.5)
    assert {"cycles", "overruns", "slip_s", "wall_s", "frames_in", "waits_timed_out"} <= set(d)


def test_an_on_time_plant_keeps_the_period():
    clock = Clock()
    host = Host(clock, [0.3 * PERIOD] * 50)
    stats = PlantProcess(host, {"base": Bus(clock)}, realtime=True, clock=clock).run(threading.Event(), 50 * PERIOD)
    assert stats.overruns == 0 and stats.slip_s == pytest.approx(0.0, abs=1e-12)
    assert host.syncs[-1] - host.syncs[0] == pytest.approx(49 * PERIOD)


def test_the_patrol_goes_there_and_back():
    from heavylift.virtual_bus.plant.physics import Plant
    from heavylift.virtual_bus.plant.tasks import TASKS, Patrol

    plant = Plant("light", seed=0)
    spec = TASKS["light"]()
    patrol = Patrol(spec, plant, start_delay_s=0.1, pause_s=0.1)
    assert [target for target, _ in patrol.tour] == [1, 2, 3, 2, 1, 0]
    assert patrol(0.0, plant).mode_request == 3  # hold until the start delay
    patrol(0.1, plant)  # the first leg begins
    cmd = patrol(0.1 + spec.segments[0].duration / 2, plant)
    assert cmd.deadman and cmd.mode_request == 1 and abs(cmd.axes).max() > 0  # maneuvering, position mode
    assert patrol.legs == 1 and patrol.laps == pytest.approx(1 / 6)


def test_heavylift_plant_offers_the_patrol_and_writes_stats():
    import argparse

    from heavylift.virtual_bus.commands import plant

    parser = argparse.ArgumentParser()
    plant.register(parser.add_subparsers())
    args = parser.parse_args(["plant", "--bus", "heavylift:x", "--task", "patrol", "--realtime", "--stats", "s.json"])
    assert (args.task, args.realtime, args.stats) == ("patrol", True, "s.json")
    with pytest.raises(SystemExit, match="payload none has none"):
        plant.build_operator("patrol", "none", None)
