import can
import pytest
from can import Message

from heavylift.dbc.frame_time import frame_seconds
from heavylift.virtual_bus.fault_injection import FaultInjector, parse_fault
from heavylift.virtual_bus.interface import HeavyliftBus
from heavylift.virtual_bus.network import Network

FRAME_8 = frame_seconds(8, bitrate=1e6)


@pytest.fixture
def network():
    with Network(["base", "end", "tool"]) as net:
        yield net


def std(ident, data=bytes(8)):
    return Message(arbitration_id=ident, is_extended_id=False, data=data)


def test_can_bus_factory_joins_in_process(network):
    with can.Bus(interface="heavylift", channel="base", network=network, node="gateway") as gateway, \
         network.bus("base", node="drive") as drive:
        assert isinstance(gateway, HeavyliftBus)
        gateway.send(std(0x201))
        assert drive.recv(timeout=0) is None  # nothing before end of frame
        assert network.run_until(network.next_event_time()) == 1
        msg = drive.recv(timeout=0)
        assert msg.arbitration_id == 0x201 and msg.channel == "base" and msg.timestamp == pytest.approx(FRAME_8)
        assert gateway.recv(timeout=None) is None  # never blocks in lockstep, not even with None


def test_reaction_delay_shifts_submission(network):
    fast = network.bus("base", node="fast")
    slow = network.bus("base", node="slow", reaction_delay=50e-6)
    listener = network.bus("base", node="listener")
    network.run_until(1e-3)
    slow.send(std(0x001))  # lower ID, but submitted 50 us later
    fast.send(std(0x700))
    while (t := network.next_event_time()) is not None:
        network.run_until(t)
    first, second = listener.recv(0), listener.recv(0)
    assert (first.arbitration_id, second.arbitration_id) == (0x700, 0x001)
    assert first.timestamp == pytest.approx(1e-3 + FRAME_8)
    assert second.timestamp == pytest.approx(1e-3 + 2 * FRAME_8)
    for bus in (fast, slow, listener):
        bus.shutdown()


def test_lockstep_loop_across_three_buses(network):
    """The simulator's loop: deliver up to the next event, let nodes react, repeat."""
    gateway = {ch: network.bus(ch, node="gateway") for ch in network.channels}
    drives = {ch: network.bus(ch, node=f"drive-{ch}", reaction_delay=20e-6) for ch in network.channels}
    log = []
    t_end, tick, next_tick = 0.01, 1e-3, 0.0
    while network.now < t_end:
        t = network.next_event_time()
        step = next_tick if t is None else min(t, next_tick)
        network.run_until(step)
        for ch, drive in drives.items():  # drives answer every setpoint with feedback
            while (msg := drive.recv(0)) is not None:
                drive.send(std(msg.arbitration_id + 0x80))
        for ch, bus in gateway.items():
            while (msg := bus.recv(0)) is not None:
                log.append((ch, msg.arbitration_id, msg.timestamp))
        if step == next_tick:
            for i, (ch, bus) in enumerate(gateway.items()):
                bus.send(std(0x200 + i))
            next_tick += tick
    assert len(log) == 3 * 10
    for ch in network.channels:
        # setpoint on the wire, drive reaction, feedback on the wire: every cycle alike
        stamps = [stamp for c, _, stamp in log if c == ch]
        assert stamps == pytest.approx([k * tick + 2 * FRAME_8 + 20e-6 for k in range(10)])
    assert {ident for _, ident, _ in log} == {0x280, 0x281, 0x282}
    loads = network.statistics()
    assert loads["base"].frames == 20 and loads["base"].load == pytest.approx(20 * FRAME_8 / network.now, rel=1e-6)
    for bus in (*gateway.values(), *drives.values()):
        bus.shutdown()


def test_unknown_channel_lists_the_valid_ones(network):
    with pytest.raises(can.CanInitializationError, match="channels: base, end, tool"):
        network.bus("bsae", node="x")


def test_bitrate_mismatch_is_refused(network):
    with pytest.raises(can.CanInitializationError, match="runs at bitrate=1000000"):
        can.Bus(interface="heavylift", channel="base", network=network, node="x", bitrate=500000)


def test_filters_and_error_frames_through_the_bus(network):
    sender = network.bus("base", node="s")
    only_181 = network.bus("base", node="f", can_filters=[{"can_id": 0x181, "can_mask": 0x7FF, "extended": False}])
    no_errors = network.bus("base", node="n", ignore_rx_error_frames=True)
    for ident in (0x180, 0x181, 0x182):
        sender.send(std(ident))
    network.medium("base").inject_error_frame(network.now)
    while (t := network.next_event_time()) is not None:
        network.run_until(t)
    got = []
    while (msg := only_181.recv(0)) is not None:
        got.append((msg.arbitration_id, msg.is_error_frame))
    assert got == [(0x88, True), (0x181, False)]  # error frames bypass ID filters, as in SocketCAN
    assert [m.is_error_frame for m in iter(lambda: no_errors.recv(0), None)] == [False, False, False]
    only_181.set_filters(None)
    assert only_181.rx_pending == 0
    for bus in (sender, only_181, no_errors):
        bus.shutdown()


def test_fd_needs_fd_and_listen_only_cannot_send(network):
    classic = network.bus("base", node="c", fd=False)
    with pytest.raises(can.CanOperationError, match="fd=True"):
        classic.send(Message(arbitration_id=1, is_fd=True, data=bytes(16)))
    classic.state = can.BusState.PASSIVE
    with pytest.raises(can.CanOperationError, match="listen-only"):
        classic.send(std(1))
    with pytest.raises(ValueError, match="ACTIVE or BusState.PASSIVE"):
        classic.state = can.BusState.ERROR
    with pytest.raises(can.CanOperationError, match="11-bit"):
        network.bus("base", node="d").send(std(0x800))


def test_faults_per_channel_and_statistics_on_the_bus():
    network = Network(["base", "tool"], faults={"tool": FaultInjector([parse_fault("drop:p=1")], seed=0)})
    a, b = network.bus("tool", node="a"), network.bus("tool", node="b")
    a.send(std(0x10))
    network.run_until(1.0)
    assert b.recv(0) is None
    stats = a.statistics()
    assert stats.faults["drop"] == 1 and stats.frames == 1 and 0 < a.load() < 1
    assert "0x010" in stats.format_table()
    with pytest.raises(ValueError, match="unknown channels"):
        Network(["base"], faults={"bsae": FaultInjector()})
    a.shutdown()
    b.shutdown()
