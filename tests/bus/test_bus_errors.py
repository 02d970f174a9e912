"""CAN error confinement on the virtual bus: counters, states, bus-off and recovery,
SocketCAN error frames, and the window faults (stuck bus, unplugged node, babbler)."""

from __future__ import annotations

import errno

import can
import pytest
from can import Message

from heavylift.dbc.frame_time import error_frame_bits, frame_seconds
from heavylift.virtual_bus.can_controller import BUS_OFF_RECOVERY_BITS, BusOffError, ErrorState
from heavylift.virtual_bus.error_frames import (
    CAN_ERR_CNT,
    CAN_ERR_CRTL_ACTIVE,
    CAN_ERR_CRTL_RX_PASSIVE,
    CAN_ERR_CRTL_TX_PASSIVE,
    CAN_ERR_PROT_BIT,
    CAN_ERR_PROT_LOC_ACK,
    CAN_ERR_PROT_TX,
    describe_error_frame,
)
from heavylift.virtual_bus.fault_injection import BIT_ERROR, ERROR, FaultInjector, FaultRule, IdSelector, parse_fault
from heavylift.virtual_bus.medium import Medium
from heavylift.virtual_bus.network import Network
from heavylift.virtual_bus.socketcan_frame import (
    CAN_ERR_ACK,
    CAN_ERR_BUSERROR,
    CAN_ERR_BUSOFF,
    CAN_ERR_CRTL,
    CAN_ERR_PROT,
    CAN_ERR_RESTARTED,
)

BIT = 1e-6  # 1 Mbit/s
FRAME8 = frame_seconds(8, bitrate=1e6)
ERRFRAME = error_frame_bits().seconds(1e6, 1e6)


def std(i, data=bytes(8)):
    return Message(arbitration_id=i, is_extended_id=False, data=data)


def drain(bus):
    while (t := bus.next_event_time()) is not None:
        bus.run_until(t)


def errors(port):
    out = [m for m in port.rx if m.is_error_frame]
    return out


def take(port):
    out = list(port.rx)
    port.rx.clear()
    return out


def biterrors(node=None, ids=None, **kw):
    return FaultInjector([FaultRule(BIT_ERROR, IdSelector.of(ids), node=node, **kw)], seed=0)


def run_until_bus_off(bus, port):
    """Step the medium event by event until `port`'s controller is bus-off."""
    while not port.controller.bus_off:
        bus.run_until(bus.next_event_time())


# -- counters ------------------------------------------------------------------------------


def test_counters_follow_the_rules_on_a_scripted_sequence():
    bus = Medium()
    a, b, c = bus.attach("a"), bus.attach("b"), bus.attach("c")
    bus.faults = biterrors("a", end=3 * (FRAME8 + ERRFRAME) - 1e-9)  # three failed attempts, then it goes through
    bus.submit(a, std(0x10), 0.0)
    for attempt in range(1, 4):
        bus.run_until(bus.now + FRAME8 + ERRFRAME)
        assert a.controller.counters == (8 * attempt - (attempt == 3 and 0), 0)
        assert (b.controller.rec, c.controller.rec) == (attempt, attempt)
    drain(bus)
    assert a.controller.counters == (23, 0) and b.controller.rec == 2 == c.controller.rec
    for i in range(30):  # 23 more successes bring TEC to 0, never below
        bus.submit(a, std(0x10), bus.now)
        drain(bus)
    assert a.controller.counters == (0, 0) and b.controller.rec == 0
    assert bus.confinement.counting == {}  # all pristine: the success path is free again
    assert a.tx_errors == 3 and bus.statistics().ports[0].tec == 0


def test_error_passive_at_128_and_bus_off_at_256():
    bus = Medium()
    a, b = bus.attach("a", recovery="manual"), bus.attach("b")
    bus.faults = biterrors("a")
    bus.submit(a, std(0x10), 0.0)
    seen = []
    while a.controller.state is not ErrorState.BUS_OFF:
        bus.run_until(bus.next_event_time())
        seen.append((a.controller.tec, a.controller.state))
    states = dict((tec, st) for tec, st in seen)
    assert states[120] is ErrorState.ERROR_WARNING and states[128] is ErrorState.ERROR_PASSIVE
    assert states[248] is ErrorState.ERROR_PASSIVE and states[256] is ErrorState.BUS_OFF
    assert [(ch.old, ch.new, ch.tec) for ch in a.controller.history] == [
        (ErrorState.ERROR_ACTIVE, ErrorState.ERROR_WARNING, 96),
        (ErrorState.ERROR_WARNING, ErrorState.ERROR_PASSIVE, 128),
        (ErrorState.ERROR_PASSIVE, ErrorState.BUS_OFF, 256),
    ]
    assert a.tx_errors == 32 and not a.tx  # bus-off discards the FIFO
    assert b.controller.rec == 32 and b.controller.state is ErrorState.ERROR_ACTIVE


def test_error_passive_sender_suspends_8_bits_before_retrying():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    bus.confinement.set_counters(a.controller, 0.0, tec=200)  # scripted: already passive
    bus.faults = biterrors("a", end=1e-9)  # only the first attempt fails
    bus.submit(a, std(0x10), 0.0)
    bus.submit(b, std(0x20), FRAME8)  # ready during a's failed attempt
    drain(bus)
    # b's frame is ready when the error frame ends; a, passive, waits 8 more bits: b goes first
    first_end = FRAME8 + ERRFRAME
    (b_frame,) = [m for m in a.rx if not m.is_error_frame]
    (a_frame,) = [m for m in b.rx if not m.is_error_frame]
    assert b_frame.arbitration_id == 0x20 and b_frame.timestamp == pytest.approx(first_end + FRAME8)
    assert a_frame.timestamp == pytest.approx(first_end + 2 * FRAME8)

    # without the suspension (a error-active) a's retry, ID 0x10, would win
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    bus.faults = biterrors("a", end=1e-9)
    bus.submit(a, std(0x10), 0.0)
    bus.submit(b, std(0x20), FRAME8)
    drain(bus)
    assert [m.arbitration_id for m in b.rx if not m.is_error_frame] == [0x10]
    assert [m.timestamp for m in a.rx if not m.is_error_frame] == [pytest.approx(first_end + 2 * FRAME8)]


def test_bus_off_node_cannot_send_and_recovers_after_128x11_bits_of_idle():
    with Network(["base"]) as network:
        gw = network.bus("base", node="gateway")
        other = network.bus("base", node="drive")
        network.medium("base").faults = biterrors("gateway")
        gw.send(std(0x100))
        while not gw.bus_off:
            network.run_until(network.medium("base").next_event_time())
        t_off = network.now
        assert gw.state is can.BusState.ERROR and gw.error_state is ErrorState.BUS_OFF
        assert gw.error_counters.tec >= 256
        with pytest.raises(can.CanOperationError, match="bus-off") as info:
            gw.send(std(0x100))
        assert info.value.error_code == errno.ENETDOWN
        network.medium("base").faults = None
        recovery = BUS_OFF_RECOVERY_BITS * BIT
        network.run_until(t_off + recovery - 1e-9)
        assert gw.bus_off
        other.send(std(0x300))  # a frame from another node is ignored by the bus-off gateway
        network.run_until(t_off + recovery - 1e-9 + FRAME8 * 0)  # (nothing yet: the frame ends later)
        assert gw.bus_off
        network.run_until(network.now + 1e-3)
        assert not gw.bus_off and gw.error_counters == (0, 0) and gw.state is can.BusState.ACTIVE
        (restart,) = [m for m in iter(lambda: gw.recv(0), None) if m.arbitration_id & CAN_ERR_RESTARTED]
        assert restart.is_error_frame
        gw.send(std(0x100))
        network.run_until(network.now + 1e-3)
        assert [m.arbitration_id for m in iter(lambda: other.recv(0), None) if not m.is_error_frame] == [0x100]


def test_recovery_takes_exactly_128x11_bit_times_of_idle():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    bus.faults = biterrors("a")
    bus.submit(a, std(0x10), 0.0)
    run_until_bus_off(bus, a)
    t_off = bus.now
    bus.faults = None
    assert bus.next_event_time() == pytest.approx(t_off + BUS_OFF_RECOVERY_BITS * BIT)
    bus.run_until(t_off + (BUS_OFF_RECOVERY_BITS - 0.5) * BIT)
    assert a.controller.bus_off
    bus.run_until(t_off + BUS_OFF_RECOVERY_BITS * BIT)
    assert a.controller.state is ErrorState.ERROR_ACTIVE
    assert a.controller.history[-1].time == pytest.approx(t_off + BUS_OFF_RECOVERY_BITS * BIT)


def test_each_frame_on_the_bus_counts_one_occurrence_of_11_recessive_bits():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    bus.faults = biterrors("a")
    bus.submit(a, std(0x10), 0.0)
    run_until_bus_off(bus, a)
    bus.faults = None
    t_off = bus.now
    for i in range(200):  # back to back: no idle at all, one occurrence per frame
        bus.submit(b, std(0x20), t_off)
    bus.run_until(t_off + 127 * FRAME8 + 1e-9)
    assert a.controller.bus_off  # 127 frames ended, 127 occurrences (the first run began at t_off)
    bus.run_until(t_off + 128 * FRAME8 + 1e-9)
    assert not a.controller.bus_off


def test_commanded_recovery_waits_for_restart():
    with Network(["base"]) as network:
        gw = network.bus("base", node="gateway", recovery="manual")
        network.bus("base", node="drive")
        medium = network.medium("base")
        medium.faults = biterrors("gateway", end=0.01)
        gw.send(std(0x100))
        network.run_until(0.5)
        assert gw.bus_off  # still, long after 128 x 11 bits
        assert gw.restart()
        t = network.now
        network.run_until(t + (BUS_OFF_RECOVERY_BITS - 1) * BIT)
        assert gw.bus_off
        network.run_until(t + BUS_OFF_RECOVERY_BITS * BIT)
        assert not gw.bus_off and gw.state is can.BusState.ACTIVE
        assert not gw.restart()  # not bus-off: nothing to do
        medium.faults = biterrors("gateway", end=network.now + 0.01)
        gw.send(std(0x100))
        network.run_until(network.now + 0.1)
        assert gw.bus_off
        gw.restart(immediate=True)
        assert not gw.bus_off and gw.error_counters == (0, 0)


# -- error frames --------------------------------------------------------------------------


def test_error_frames_carry_socketcan_classes_and_each_nodes_counters():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    bus.faults = biterrors("a")
    bus.submit(a, std(0x10), 0.0)
    bus.run_until(FRAME8 + ERRFRAME)
    (mine,), (theirs,) = errors(a), errors(b)
    assert mine.arbitration_id == CAN_ERR_PROT | CAN_ERR_BUSERROR | CAN_ERR_CNT
    assert mine.data[2] == CAN_ERR_PROT_BIT | CAN_ERR_PROT_TX and (mine.data[6], mine.data[7]) == (8, 0)
    assert (theirs.data[6], theirs.data[7]) == (0, 1) and not theirs.data[2] & CAN_ERR_PROT_TX
    assert mine.timestamp == pytest.approx(FRAME8 + ERRFRAME) and len(mine.data) == 8
    take(a), take(b)
    while not a.controller.state is ErrorState.ERROR_PASSIVE:
        bus.run_until(bus.next_event_time())
    passive = errors(a)[-1]
    assert passive.arbitration_id & CAN_ERR_CRTL and passive.data[1] == CAN_ERR_CRTL_TX_PASSIVE
    info = describe_error_frame(passive)
    assert info.error_passive and info.tec == 128 and info.bus_error
    run_until_bus_off(bus, a)
    off = errors(a)[-1]
    assert off.arbitration_id & CAN_ERR_BUSOFF and describe_error_frame(off).bus_off
    assert not any(m.arbitration_id & CAN_ERR_BUSOFF for m in errors(b))  # b's own state is its own business


def test_bus_error_reporting_off_sends_state_changes_only():
    bus = Medium()
    a = bus.attach("a", bus_error_reporting=False)
    bus.attach("b")
    bus.faults = biterrors("a")
    bus.submit(a, std(0x10), 0.0)
    run_until_bus_off(bus, a)
    classes = [m.arbitration_id & ~CAN_ERR_CNT for m in errors(a)]
    assert classes == [CAN_ERR_CRTL, CAN_ERR_CRTL, CAN_ERR_BUSOFF]  # warning, passive, bus-off


def test_receiver_goes_rx_passive_and_returns_to_active():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    bus.confinement.set_counters(b.controller, 0.0, rec=127)
    bus.faults = biterrors("a", end=1e-9)
    bus.submit(a, std(0x10), 0.0)
    bus.run_until(FRAME8 + ERRFRAME)
    assert b.controller.state is ErrorState.ERROR_PASSIVE and errors(b)[-1].data[1] == CAN_ERR_CRTL_RX_PASSIVE
    drain(bus)  # the retry succeeds: REC above 127 drops to 127 -> error-active (warning band)
    assert b.controller.rec == 127 and b.controller.state is ErrorState.ERROR_WARNING
    last = errors(b)[-1]
    assert last.data[1] == 0 or last.data[1] == CAN_ERR_CRTL_ACTIVE


# -- window faults -------------------------------------------------------------------------


def test_stuck_dominant_bus_drives_everyone_passive_or_bus_off_and_nothing_is_delivered():
    bus = Medium(faults=FaultInjector([parse_fault("stuck:start=0.001:end=0.011")]))
    a, b, c = bus.attach("a"), bus.attach("b"), bus.attach("c")
    bus.submit(b, std(0x200), 0.0015)  # b has a frame waiting through the window
    refused = 0

    def play(until, t):
        nonlocal refused
        while t < until:  # a keeps sending every 0.5 ms
            try:
                bus.submit(a, std(0x100), t)
            except BusOffError:
                refused += 1
            bus.run_until(t)
            t += 0.0005
        return t

    t = play(0.0109, 0.0)
    assert a.controller.bus_off  # it kept trying to send: TEC +8 per 8 bits
    assert b.controller.bus_off  # so did b, with its one frame
    assert c.controller.state is ErrorState.ERROR_PASSIVE  # c only listened: REC +8 per 8 bits
    assert c.controller.rec == 255 and c.controller.tec == 0  # held at 255: never bus-off
    assert refused > 0
    delivered = [m for m in c.rx if not m.is_error_frame and 0.001 < m.timestamp < 0.011]
    assert delivered == []
    assert any(describe_error_frame(m).bus_off for m in errors(a))
    assert bus.statistics().frames == 2  # a's frames at 0 and 0.5 ms, before the window
    play(0.03, t)
    # after the window: a recovers (128 x 11 bits idle) and traffic flows again; c's REC falls
    assert not a.controller.bus_off and c.controller.rec < 127
    assert any(not m.is_error_frame and m.timestamp > 0.011 for m in c.rx)
    assert bus.faults.counts["stuck"] == 1


def test_unplugged_node_stays_error_passive_and_reaches_no_one():
    with Network(["base"], faults={"base": FaultInjector([parse_fault("unplug:node=gateway:start=0:end=0.05")])}) as network:
        gw = network.bus("base", node="gateway")
        drive = network.bus("base", node="drive")
        gw.send(std(0x100))
        for k in range(40):
            drive.send(std(0x200))
            network.run_until(network.now + 0.001)
        assert gw.error_state is ErrorState.ERROR_PASSIVE and gw.error_counters.tec == 128  # ACK exception
        assert not [m for m in iter(lambda: drive.recv(0), None) if not m.is_error_frame]  # nothing from the gateway
        got = list(iter(lambda: gw.recv(0), None))
        assert got and all(m.is_error_frame for m in got)  # and the gateway hears nothing of the bus
        acks = [m for m in got if m.arbitration_id & CAN_ERR_ACK]
        assert acks and acks[0].data[3] == CAN_ERR_PROT_LOC_ACK and len(acks) > 100
        assert drive.error_counters == (0, 0)  # the others never saw the gateway's attempts
        network.run_until(0.06)  # plugged back in: the waiting frame goes through, TEC starts to fall
        assert 0x100 in [m.arbitration_id for m in iter(lambda: drive.recv(0), None)]
        assert gw.error_counters.tec == 127 and gw.error_state is ErrorState.ERROR_WARNING


def test_babbling_node_starves_lower_priority_ids():
    def run(faults):
        bus = Medium(faults=faults)
        a = bus.attach("a")
        bus.attach("b")
        for k in range(100):  # 0x100 every 1 ms, 2 ms of traffic
            bus.submit(a, std(0x100), k * 1e-3)
            bus.run_until(k * 1e-3)
        bus.run_until(0.2)
        return bus.statistics().id_statistics(0x100), bus
    calm, _ = run(None)
    babbled, bus = run(FaultInjector([parse_fault("babble:ids=0x001:start=0.02:end=0.05")]))
    assert calm.max_latency < 1e-6 and calm.count == 100
    assert babbled.count == 100  # everything goes eventually: after the babbler stops
    assert babbled.max_latency == pytest.approx(0.03, abs=2 * FRAME8)  # waited out the whole window
    babble = bus.statistics().id_statistics(0x001)
    assert babble.count == pytest.approx(0.03 / FRAME8, abs=2)  # back to back


def test_babbler_lets_higher_priority_through():
    bus = Medium(faults=FaultInjector([parse_fault("babble:ids=0x050:start=0:end=0.01")]))
    a = bus.attach("a")
    bus.submit(a, std(0x010), 0.001)
    bus.run_until(0.02)
    assert bus.statistics().id_statistics(0x010).max_latency < FRAME8 + 1e-9  # only waits for the frame on the wire


def test_sub_controller_lets_one_drive_go_bus_off_alone():
    with Network(["end"]) as network:
        medium = network.medium("end")
        gw = network.bus("end", node="gateway")
        plant = network.bus("end", node="plant")
        dd_j5 = medium.confinement.add_controller("plant", "DD_J5", tx_ids=[0x195, 0x715], rx_ids=[0x115])
        medium.faults = FaultInjector([parse_fault("biterror:node=plant:ids=0x195:start=0.001:end=0.008")])
        for k in range(10):
            t = k * 1e-3
            network.run_until(t)
            gw.send(std(0x115))
            gw.send(std(0x116))
            plant.send(std(0x194))
            plant.send(std(0x195))
            plant.send(std(0x715))
            network.run_until(t + 0.9e-3)
        assert dd_j5.bus_off_count == 1 and dd_j5.dropped > 0
        assert plant.error_state is not ErrorState.BUS_OFF and plant.error_counters.tec == 0
        ids = [m.arbitration_id for m in iter(lambda: gw.recv(0), None) if not m.is_error_frame]
        assert ids.count(0x194) == 10  # the other drive carried on
        assert 0 < ids.count(0x195) < 10
        assert medium.confinement.controller("DD_J5") is dd_j5


def test_windows_and_mid_run_injection_are_deterministic_for_a_seed():
    def run(seed):
        bus = Medium()
        a, b = bus.attach("a"), bus.attach("b")
        for k in range(400):
            if k == 100:
                bus.faults = FaultInjector(
                    [parse_fault("error:p=0.05:start=0.12:end=0.3"), parse_fault("biterror:node=b:p=0.03")], seed=seed)
            bus.submit(a, std(0x100 + k % 8), k * 1e-3)
            bus.submit(b, std(0x200), k * 1e-3)
            bus.run_until(k * 1e-3 + 0.5e-3)
        return [(m.arbitration_id, m.timestamp, bytes(m.data)) for m in b.rx], bus.statistics()
    first, s1 = run(5)
    again, s2 = run(5)
    other, _ = run(6)
    assert first == again and s1 == s2 and first != other
    assert s1.faults["error"] > 0 and s1.faults["biterror"] > 0


def test_busstate_mapping_and_spec_validation():
    assert ErrorState.ERROR_ACTIVE.bus_state is can.BusState.ACTIVE
    assert ErrorState.ERROR_WARNING.bus_state is can.BusState.ACTIVE
    assert ErrorState.ERROR_PASSIVE.bus_state is can.BusState.PASSIVE
    assert ErrorState.BUS_OFF.bus_state is can.BusState.ERROR
    rule = parse_fault("biterror:node=plant:ids=0x195,0x715:start=1.5:end=2")
    assert rule.node == "plant" and rule.start == 1.5 and rule.end == 2.0 and rule.ids.matches(0x715)
    with pytest.raises(ValueError, match="p must be 1"):
        parse_fault("stuck:p=0.5")
    with pytest.raises(ValueError, match="needs node"):
        parse_fault("unplug")
    with pytest.raises(ValueError, match="start < end"):
        parse_fault("error:start=2:end=1")
    with pytest.raises(ValueError, match="one ID"):
        parse_fault("babble:ids=0x1-0x5")
    with Network(["base"]) as network:
        bus = network.bus("base", node="n")
        bus.state = can.BusState.PASSIVE  # listen-only still works as before
        assert bus.state is can.BusState.PASSIVE and bus.error_state is ErrorState.ERROR_ACTIVE


def test_run_until_idle_terminates_with_endless_faults():
    """The sim-clock server plays with run_until_idle: endless windows must not hang it."""
    with pytest.raises(ValueError, match="endless babble"):
        Medium(faults=FaultInjector([parse_fault("babble:ids=0x001")])).run_until_idle()
    bus = Medium(faults=FaultInjector([parse_fault("babble:ids=0x001:end=0.01"), parse_fault("unplug:node=u"),
                                       parse_fault("error:ids=0x300:p=1")]))
    a, u = bus.attach("a"), bus.attach("u")
    bus.attach("b")
    bus.submit(a, std(0x100), 0.0)
    bus.submit(u, std(0x200), 0.0)
    bus.run_until_idle()
    assert bus.statistics().id_statistics(0x100).count == 1
    bus.submit(a, std(0x300), bus.now)  # fails forever: a goes bus-off, recovers, and the bus is idle
    bus.run_until_idle()
    assert a.controller.bus_off_count == 1 and not a.controller.bus_off
