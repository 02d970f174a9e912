"""`ErrorConfinement` driven through its own interface, without a medium: the standard's
thresholds and transitions (ISO 11898-1 fault confinement), what it reports to the
listeners, and what it asks of its bus (`confinement.Bus`)."""

from __future__ import annotations

import pytest

from heavylift.virtual_bus.can_controller import (
    BUS_OFF_RECOVERY_BITS,
    RECOVERY_OCCURRENCES,
    RECOVERY_RUN_BITS,
    BusOffError,
    ErrorState,
    state_for,
)
from heavylift.virtual_bus.confinement import RECOVER, RESUME, ErrorConfinement
from heavylift.virtual_bus.error_frames import CAN_ERR_CNT, CAN_ERR_CRTL_TX_PASSIVE, CAN_ERR_PROT_LOC_ACK, describe_error_frame
from heavylift.virtual_bus.fault_injection import BIT_ERROR, ERROR
from heavylift.virtual_bus.frame import Frame
from heavylift.virtual_bus.port import Port, SilentPort
from heavylift.virtual_bus.socketcan_frame import CAN_ERR_ACK, CAN_ERR_BUSOFF, CAN_ERR_RESTARTED

BIT = 1e-6  # 1 Mbit/s
ERROR_FRAME_S = 20e-6


class FakeBus:
    """The medium as the confinement sees it: ports, the wire, a timeline, contention."""

    def __init__(self):
        self.channel = "can0"
        self.ports: list[Port] = []
        self.on_wire: Frame | None = None
        self.wire_end = 0.0
        self.events: list[tuple] = []  # (time, owner, kind, payload), in scheduling order
        self.contention: list[Port] = []  # refresh_contention calls

    def attach(self, node: str, **options) -> Port:
        port = Port(self, node, **options)
        self.ports.append(port)
        return port

    def port_named(self, node: str) -> Port:
        return next(p for p in self.ports if p.node == node)

    def wire(self):
        return self.on_wire, self.wire_end

    def schedule(self, time, owner, kind, payload) -> None:
        self.events.append((time, owner, kind, payload))

    def refresh_contention(self, port) -> None:
        self.contention.append(port)

    def fire(self, kind: str) -> tuple:
        """Hand the earliest pending event of `kind` back to its owner."""
        event = min((e for e in self.events if e[2] == kind), key=lambda e: e[0])
        self.events.remove(event)
        time, owner, kind, payload = event
        owner.on_event(kind, payload, time)
        return event


def frame(port, arbitration_id=0x10, t=0.0):
    f = Frame(arbitration_id << 21, arbitration_id, arbitration_id, 0, arbitration_id, False, False, False, False,
              False, False, bytes(8), 8, 100e-6, t)
    f.port = port
    return f


def setup(**options):
    bus = FakeBus()
    confinement = ErrorConfinement(bus, bitrate=1e6, error_frame_seconds=ERROR_FRAME_S)
    return bus, confinement, bus.attach("a", **options), bus.attach("b")


def error_frames(port):
    return [m for m in port.rx if m.is_error_frame]


def fail(confinement, port, end, kind=ERROR):
    """One failed transmission of `port`'s head frame (as the medium hands it over: popped)."""
    f = port.tx.popleft() if port.tx else frame(port, t=end)
    return confinement.transmission_failed(f, end, kind)


@pytest.mark.parametrize(("tec", "rec", "state"), [
    (0, 0, ErrorState.ERROR_ACTIVE), (95, 95, ErrorState.ERROR_ACTIVE),
    (96, 0, ErrorState.ERROR_WARNING), (0, 96, ErrorState.ERROR_WARNING),
    (127, 127, ErrorState.ERROR_WARNING), (128, 0, ErrorState.ERROR_PASSIVE), (0, 128, ErrorState.ERROR_PASSIVE),
    (255, 255, ErrorState.ERROR_PASSIVE), (256, 0, ErrorState.BUS_OFF),
])
def test_the_standards_thresholds(tec, rec, state):
    assert state_for(tec, rec) is state


def test_failures_walk_the_transmitter_through_warning_and_passive_to_bus_off():
    bus, conf, a, b = setup(recovery="manual")
    t = 0.0
    for k in range(1, 33):
        t += 120e-6
        a.tx.append(frame(a, t=t))
        fail(conf, a, t, BIT_ERROR)
        assert a.controller.tec == 8 * k and b.controller.rec == k
    assert [(c.old, c.new, c.tec) for c in conf.state_changes if c.controller == "a"] == [
        (ErrorState.ERROR_ACTIVE, ErrorState.ERROR_WARNING, 96),
        (ErrorState.ERROR_WARNING, ErrorState.ERROR_PASSIVE, 128),
        (ErrorState.ERROR_PASSIVE, ErrorState.BUS_OFF, 256),
    ]
    assert a.controller.bus_off and a.offline and not a.accepting and not a.tx  # stopped, FIFO gone
    assert a.tx_errors == 32 and a.controller not in conf.counting  # a bus-off controller is not counting
    assert b.controller in conf.counting
    last = describe_error_frame(error_frames(a)[-1])
    assert last.bus_off and (last.tec, last.rec) == (255, 0)  # SocketCAN reports TEC in a byte
    assert error_frames(a)[-1].arbitration_id & (CAN_ERR_BUSOFF | CAN_ERR_CNT) == CAN_ERR_BUSOFF | CAN_ERR_CNT
    assert not [e for e in bus.events if e[2] == RECOVER]  # manual recovery: nothing scheduled
    with pytest.raises(BusOffError, match="call restart"):
        conf.admit(a, frame(a))


def test_a_failure_retries_the_frame_and_an_error_passive_sender_suspends_8_bits():
    bus, conf, a, b = setup()
    conf.set_counters(a.controller, 0.0, tec=120)
    assert a.controller.state is ErrorState.ERROR_WARNING and not error_frames(a)  # scripted: no error frame
    head = frame(a)
    a.tx.append(head)
    fail(conf, a, 1e-3)
    assert a.tx[0] is head  # retried at the head of its FIFO
    assert a.controller.state is ErrorState.ERROR_PASSIVE
    assert error_frames(a)[-1].data[1] == CAN_ERR_CRTL_TX_PASSIVE
    assert a in conf.suspended and bus.contention == [a]
    (resume,) = [e for e in bus.events if e[2] == RESUME]
    assert resume[0] == pytest.approx(1e-3 + 8 * BIT) and resume[3] is a
    bus.fire(RESUME)
    assert a not in conf.suspended and bus.contention == [a, a]


def test_successes_count_down_and_a_rec_above_127_drops_to_127():
    bus, conf, a, b = setup()
    conf.set_counters(a.controller, 0.0, tec=2)
    conf.set_counters(b.controller, 0.0, rec=200)
    assert set(conf.counting) == {a.controller, b.controller}
    conf.transmission_succeeded(frame(a), 1e-3)
    assert a.controller.counters == (1, 0) and b.controller.counters == (0, 127)
    assert b.controller.state is ErrorState.ERROR_WARNING  # 127 >= 96: error-active, warning band
    conf.transmission_succeeded(frame(a), 2e-3)
    assert a.controller.counters == (0, 0) and b.controller.rec == 126
    assert set(conf.counting) == {b.controller}  # pristine controllers leave the success path


def test_bus_off_recovers_after_128_times_11_recessive_bits_on_an_idle_bus():
    bus, conf, a, b = setup()
    conf.set_counters(a.controller, 0.0, tec=250)
    a.tx.append(frame(a))
    fail(conf, a, 1e-3)
    assert a.controller.bus_off and a.controller.recovering and conf.recovering == [a.controller]
    (recover,) = [e for e in bus.events if e[2] == RECOVER]
    assert recover[0] == pytest.approx(1e-3 + BUS_OFF_RECOVERY_BITS * BIT)
    bus.fire(RECOVER)
    assert a.controller.state is ErrorState.ERROR_ACTIVE and a.controller.counters == (0, 0)
    assert a.accepting and not a.offline and not conf.recovering
    assert error_frames(a)[-1].arbitration_id & CAN_ERR_RESTARTED
    assert conf.admit(a, frame(a))


def test_frames_on_the_bus_count_one_occurrence_each_towards_recovery():
    bus, conf, a, b = setup()
    conf.set_counters(a.controller, 0.0, tec=250)
    a.tx.append(frame(a))
    fail(conf, a, 0.0)
    t = 0.0
    for _ in range(10):  # back-to-back 100 us frames: each ends with the 11 recessive bits of one occurrence
        conf.frame_on_bus(t, t + 100e-6)
        t += 100e-6
    # the first frame starts where the run began (0 bits); the last one's 11 bits are in the open run
    assert a.controller.occurrences == 9 and a.controller.run_bits == RECOVERY_RUN_BITS
    pending = [e for e in bus.events if e[2] == RECOVER and e[3][1] == a.controller.token]
    assert [e[0] for e in pending] == [pytest.approx(t + (RECOVERY_OCCURRENCES - 10) * RECOVERY_RUN_BITS * BIT)]
    stale = [e for e in bus.events if e[2] == RECOVER and e[3][1] != a.controller.token]
    assert len(stale) == 10  # superseded: on_event ignores them
    for _ in stale:
        bus.fire(RECOVER)
    assert a.controller.bus_off


def test_a_stuck_bus_holds_recovery_until_it_is_released():
    bus, conf, a, b = setup()
    conf.set_counters(a.controller, 0.0, tec=250)
    conf.bus_stuck(0.0)
    a.tx.append(frame(a))
    fail(conf, a, 0.0)
    assert a.controller.run_from is None and not [e for e in bus.events if e[2] == RECOVER]
    conf.bus_released(5e-3)
    (recover,) = [e for e in bus.events if e[2] == RECOVER]
    assert recover[0] == pytest.approx(5e-3 + BUS_OFF_RECOVERY_BITS * BIT)


def test_recovery_waits_for_the_frame_on_the_wire():
    bus, conf, a, b = setup()
    conf.set_counters(a.controller, 0.0, tec=250)
    bus.on_wire, bus.wire_end = frame(b), 2e-3
    assert conf.restart(a.controller, 1e-3) is False  # not bus-off: nothing to restart
    a.tx.append(frame(a))
    fail(conf, a, 1e-3)
    (recover,) = [e for e in bus.events if e[2] == RECOVER]
    assert recover[0] == pytest.approx(2e-3 + (BUS_OFF_RECOVERY_BITS - RECOVERY_RUN_BITS) * BIT)


def test_stuck_error_periods_count_8_for_senders_and_listeners_and_leave_babblers_out():
    bus, conf, a, b = setup()
    babbler = SilentPort(bus, "babbler")
    bus.ports.append(babbler)
    a.tx.append(frame(a))
    for k in range(1, 17):
        conf.stuck_error_period(k * 8 * BIT)
    assert a.controller.counters == (128, 0) and a.controller.state is ErrorState.ERROR_PASSIVE
    assert b.controller.counters == (0, 128) and babbler.controller.counters == (0, 0)
    for k in range(17, 40):
        conf.stuck_error_period(k * 8 * BIT)
    assert a.controller.bus_off and b.controller.rec == 255  # REC is held at 255


def test_ack_errors_stop_counting_at_error_passive():
    bus, conf, a, b = setup()
    a.tx.append(frame(a))
    for k in range(40):
        conf.ack_error(a, k * 1e-4)
    assert a.controller.counters == (128, 0) and a.controller.state is ErrorState.ERROR_PASSIVE  # never bus-off
    assert a.tx_errors == 40 and b.controller.rec == 0 and not error_frames(b)  # nobody else saw it
    info = describe_error_frame(error_frames(a)[-1])
    assert info.ack and info.prot_location == CAN_ERR_PROT_LOC_ACK
    assert error_frames(a)[-1].arbitration_id & CAN_ERR_ACK


def test_a_sub_controller_goes_bus_off_alone_and_its_frames_are_discarded():
    bus, conf, plant, gateway = setup()
    drive = conf.add_controller("a", "DD_J5", tx_ids=[0x195], rx_ids=[0x115])
    assert conf.controller("DD_J5") is drive and conf.controllers == (plant.controller, drive, gateway.controller)
    with pytest.raises(ValueError, match="already exists"):
        conf.add_controller("b", "DD_J5", tx_ids=[0x300])
    conf.set_counters(drive, 0.0, tec=250)
    plant.tx.extend([frame(plant, 0x195), frame(plant, 0x194), frame(plant, 0x195)])
    fail(conf, plant, 1e-3)
    assert drive.bus_off and not plant.controller.bus_off
    assert [f.arbitration_id for f in plant.tx] == [0x194] and drive.dropped == 1
    assert conf.admit(plant, frame(plant, 0x194)) and not conf.admit(plant, frame(plant, 0x195))
    assert drive.dropped == 2
    conf.port_detached(plant)
    assert drive not in conf.recovering
