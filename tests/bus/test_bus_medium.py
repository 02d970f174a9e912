import math

import pytest
from can import Message

from heavylift.dbc.frame_time import error_frame_bits, frame_seconds
from heavylift.virtual_bus.fault_injection import CORRUPT, DELAY, DROP, ERROR, FaultInjector, FaultRule, IdSelector, parse_fault
from heavylift.virtual_bus.medium import Medium, TransmitQueueFull


def std(ident, data=bytes(8), **kw):
    return Message(arbitration_id=ident, is_extended_id=False, data=data, **kw)


def ext(ident, data=bytes(8), **kw):
    return Message(arbitration_id=ident, is_extended_id=True, data=data, **kw)


def drain(medium):
    while (t := medium.next_event_time()) is not None:
        medium.run_until(t)


def received(port):
    out = list(port.rx)
    port.rx.clear()
    return out


def test_arbitration_lowest_id_first_fifo_within_a_node():
    bus = Medium()
    a, b, c, listener = (bus.attach(n) for n in "abcl")
    bus.submit(a, std(0x300), 0.0)
    bus.submit(a, std(0x050), 0.0)  # behind 0x300 in a's FIFO: cannot overtake it
    bus.submit(b, std(0x100), 0.0)
    bus.submit(c, std(0x200), 0.0)
    drain(bus)
    assert [m.arbitration_id for m in received(listener)] == [0x100, 0x200, 0x300, 0x050]


def test_standard_beats_extended_with_same_base_and_data_beats_remote():
    bus = Medium()
    a, b, c, listener = (bus.attach(n) for n in "abcl")
    bus.submit(a, ext(0x100 << 18), 0.0)
    bus.submit(b, std(0x100, data=None, is_remote_frame=True, dlc=8), 0.0)
    bus.submit(c, std(0x100), 0.0)
    drain(bus)
    got = [(m.is_extended_id, m.is_remote_frame) for m in received(listener)]
    assert got == [(False, False), (False, True), (True, False)]


def test_extended_remote_loses_to_extended_data():
    bus = Medium()
    a, b, listener = (bus.attach(n) for n in "abl")
    bus.submit(a, ext(0x1234, data=None, is_remote_frame=True), 0.0)
    bus.submit(b, ext(0x1234), 0.0)
    drain(bus)
    assert [m.is_remote_frame for m in received(listener)] == [False, True]


@pytest.mark.parametrize("stuffing, micros", [(True, 135), (False, 111)])
def test_classic_8_byte_frame_duration_and_end_of_frame_timestamp(stuffing, micros):
    bus = Medium(bitrate=1_000_000, stuffing=stuffing)
    a, b = bus.attach("a"), bus.attach("b")
    bus.submit(a, std(0x10), 0.001)
    assert bus.next_event_time() == pytest.approx(0.001 + micros * 1e-6)
    bus.run_until(0.001 + micros * 1e-6 - 1e-9)
    assert not b.rx  # not before end of frame
    bus.run_until(0.01)
    (msg,) = received(b)
    assert msg.timestamp == pytest.approx(0.001 + micros * 1e-6, abs=1e-12)


@pytest.mark.parametrize("length", [8, 16, 64])
def test_fd_durations_with_brs(length):
    bus = Medium(bitrate=1_000_000, data_bitrate=5_000_000)
    a, b = bus.attach("a"), bus.attach("b")
    bus.submit(a, std(0x10, data=bytes(length), is_fd=True, bitrate_switch=True), 0.0)
    bus.submit(a, std(0x10, data=bytes(length), is_fd=True), 0.0)
    drain(bus)
    with_brs, without = received(b)
    brs_seconds = frame_seconds(length, bitrate=1e6, data_bitrate=5e6, fd=True, brs=True)
    assert with_brs.timestamp == pytest.approx(brs_seconds)
    assert without.timestamp - with_brs.timestamp == pytest.approx(frame_seconds(length, bitrate=1e6, fd=True))
    assert with_brs.is_fd and with_brs.bitrate_switch and brs_seconds < frame_seconds(length, bitrate=1e6, fd=True)


def test_queueing_latency_is_observable():
    bus = Medium()
    a, b, _ = bus.attach("a"), bus.attach("b"), bus.attach("l")
    records = []
    bus.add_monitor(records.append)
    bus.submit(a, std(0x200), 0.0)
    bus.submit(b, std(0x100), 0.0)
    drain(bus)
    frame = frame_seconds(8, bitrate=1e6)
    assert [(r.arbitration_id, r.start_time - r.submit_time) for r in records] == [(0x100, 0.0), (0x200, pytest.approx(frame))]
    assert bus.statistics().id_statistics(0x200).max_latency == pytest.approx(frame)


def test_a_frame_submitted_while_the_bus_is_busy_waits():
    bus = Medium()
    a, b, listener = bus.attach("a"), bus.attach("b"), bus.attach("l")
    bus.submit(a, std(0x700), 0.0)
    bus.run_until(10e-6)  # 0x700 is on the wire
    bus.submit(b, std(0x001), 10e-6)
    drain(bus)
    assert [m.arbitration_id for m in received(listener)] == [0x700, 0x001]


def test_bus_load_of_a_periodic_schedule():
    bus = Medium(load_window=0.1)
    a, b, _ = bus.attach("a"), bus.attach("b"), bus.attach("l")
    schedule = [(a, 0x100, 8, 1e-3), (b, 0x200, 4, 2e-3), (b, 0x300, 2, 5e-3)]
    horizon = 1.0
    events = sorted(
        (k * period, port.node, ident, length) for port, ident, length, period in schedule for k in range(round(horizon / period))
    )
    ports = {"a": a, "b": b}
    for t, node, ident, length in events:
        bus.run_until(t)
        bus.submit(ports[node], std(ident, data=bytes(length)), t)
    bus.run_until(horizon)
    expected = sum(frame_seconds(length, bitrate=1e6) / period for _, _, length, period in schedule)
    stats = bus.statistics()
    assert stats.load == pytest.approx(expected, rel=0.01)
    assert stats.window_load == pytest.approx(expected, rel=0.01)
    per = stats.id_statistics(0x200)
    assert per.count == 500 and per.bytes == 2000
    assert per.min_interval == pytest.approx(2e-3, abs=frame_seconds(8, bitrate=1e6))


def test_receive_own_messages_only_when_asked():
    bus = Medium()
    quiet, echoing, other = bus.attach("q"), bus.attach("e", receive_own_messages=True), bus.attach("o")
    bus.submit(quiet, std(0x1), 0.0)
    bus.submit(echoing, std(0x2), 0.0)
    drain(bus)
    assert [m.arbitration_id for m in received(quiet)] == [0x2]
    own = received(echoing)
    assert [(m.arbitration_id, m.is_rx) for m in own] == [(0x1, True), (0x2, False)]
    assert len(received(other)) == 2


def test_filters_exact_masked_and_extended():
    bus = Medium()
    sender = bus.attach("s")
    exact = bus.attach("exact")
    exact.set_filters([{"can_id": 0x181, "can_mask": 0x7FF, "extended": False}])
    masked = bus.attach("masked")
    masked.set_filters([{"can_id": 0x200, "can_mask": 0x700}])
    extended = bus.attach("ext")
    extended.set_filters([{"can_id": 0x181, "can_mask": 0x1FFFFFFF, "extended": True}])
    for msg in (std(0x181), std(0x182), std(0x2AB), ext(0x181), ext(0x2AB)):
        bus.submit(sender, msg, bus.now)
    drain(bus)
    assert [(m.arbitration_id, m.is_extended_id) for m in received(exact)] == [(0x181, False)]
    assert [(m.arbitration_id, m.is_extended_id) for m in received(masked)] == [(0x2AB, False), (0x2AB, True)]
    assert [(m.arbitration_id, m.is_extended_id) for m in received(extended)] == [(0x181, True)]


def test_injected_error_frames_are_delivered_and_take_bus_time():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b", receive_error_frames=False)
    bus.inject_error_frame(0.0)
    bus.submit(a, std(0x1), 0.0)
    drain(bus)
    error_time = error_frame_bits().seconds(1e6, 1e6)
    (err,) = [m for m in received(a)]
    assert err.is_error_frame and err.timestamp == pytest.approx(error_time)
    (data,) = received(b)  # b ignores error frames
    assert data.timestamp == pytest.approx(error_time + frame_seconds(8, bitrate=1e6))
    assert bus.statistics().error_frames == 1


def test_error_fault_fails_the_transmission_and_the_sender_retries():
    bus = Medium(faults=FaultInjector([FaultRule(ERROR, IdSelector.of([0x10]), probability=1.0)], seed=1))
    a, b = bus.attach("a"), bus.attach("b")
    bus.submit(a, std(0x10), 0.0)
    bus.run_until(1e-9)  # the first attempt is on the wire, doomed
    bus.faults = None  # so that the retry goes through
    drain(bus)
    first_attempt = frame_seconds(8, bitrate=1e6) + error_frame_bits().seconds(1e6, 1e6)
    err, good = received(b)
    assert err.is_error_frame and err.timestamp == pytest.approx(first_attempt)
    assert not good.is_error_frame and good.timestamp == pytest.approx(first_attempt + frame_seconds(8, bitrate=1e6))
    assert a.tx_errors == 1


def run_with_faults(seed, rules, count=400):
    bus = Medium(faults=FaultInjector(rules, seed=seed))
    a, b = bus.attach("a"), bus.attach("b")
    for i in range(count):
        bus.submit(a, std(0x100 + i % 16, data=i.to_bytes(8, "little")), bus.now)
        drain(bus)
    return [int.from_bytes(m.data, "little") for m in received(b)], bus


def test_drop_faults_are_seeded():
    rules = [parse_fault("drop:ids=0x100-0x107:p=0.3")]
    first, bus = run_with_faults(7, rules)
    again, _ = run_with_faults(7, rules)
    other, _ = run_with_faults(8, rules)
    assert first == again and first != other
    dropped = set(range(400)) - set(first)
    assert dropped and all(0 <= i % 16 <= 7 for i in dropped)  # only the selected IDs
    assert bus.faults.counts[DROP] == len(dropped)
    assert bus.statistics().faults[DROP] == len(dropped)


def test_delay_fault_delays_delivery_not_the_bus():
    bus = Medium(faults=FaultInjector([parse_fault("delay:ids=0x100:seconds=0.002")], seed=0))
    a, b = bus.attach("a", receive_own_messages=True), bus.attach("b")
    bus.submit(a, std(0x100), 0.0)
    bus.submit(a, std(0x101), 0.0)
    drain(bus)
    frame = frame_seconds(8, bitrate=1e6)
    late, = [m for m in b.rx if m.arbitration_id == 0x100]
    assert [m.arbitration_id for m in b.rx] == [0x101, 0x100]
    assert late.timestamp == pytest.approx(frame + 0.002)
    assert bus.faults.counts[DELAY] == 1
    assert [(m.arbitration_id, m.timestamp) for m in a.rx] == [(0x100, pytest.approx(frame)), (0x101, pytest.approx(2 * frame))]


def test_corrupt_fault_flips_the_asked_bits():
    bus = Medium(faults=FaultInjector([parse_fault("corrupt:bits=3")], seed=3))
    a, b = bus.attach("a", receive_own_messages=True), bus.attach("b")
    bus.submit(a, std(0x100), 0.0)
    drain(bus)
    (msg,) = received(b)
    assert sum(bin(x).count("1") for x in msg.data) == 3
    assert bytes(received(a)[0].data) == bytes(8)  # the sender saw its frame as sent
    assert bus.faults.counts[CORRUPT] == 1


def test_fault_spec_errors_name_the_choices():
    with pytest.raises(ValueError, match="drop, delay, corrupt, error"):
        parse_fault("explode")
    with pytest.raises(ValueError, match="ids, p, seconds, bits"):
        parse_fault("drop:prob=1")
    with pytest.raises(ValueError, match="range LO-HI"):
        parse_fault("drop:ids=0x200-0x100")


def test_receive_queue_overflow_is_counted():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b", rx_limit=3)
    for i in range(5):
        bus.submit(a, std(i), 0.0)
    drain(bus)
    assert len(b.rx) == 3 and b.rx_dropped == 2
    assert bus.statistics().ports[1].rx_dropped == 2


def test_transmit_queue_full_and_time_going_back_raise():
    bus = Medium()
    a = bus.attach("a", tx_limit=2)
    bus.submit(a, std(1), 0.0)
    bus.submit(a, std(2), 0.0)
    with pytest.raises(TransmitQueueFull, match="full \\(2 frames\\)"):
        bus.submit(a, std(3), 0.0)
    bus.run_until(1.0)
    with pytest.raises(ValueError, match="already at"):
        bus.submit(a, std(4), 0.5)


def test_sender_mutating_its_message_after_send_changes_nothing():
    bus = Medium()
    a, b = bus.attach("a"), bus.attach("b")
    msg = std(0x10, data=bytearray(8))
    bus.submit(a, msg, 0.0)
    msg.data[0] = 0xFF
    msg.arbitration_id = 0x20
    drain(bus)
    (got,) = received(b)
    assert got.arbitration_id == 0x10 and got.data[0] == 0


def test_received_messages_match_message_init_field_by_field():
    """Port.deliver fills Message slots directly for speed; pin it against Message(...)."""
    bus = Medium("base")
    a, b = bus.attach("a"), bus.attach("b")
    sent = Message(arbitration_id=0x123, is_extended_id=True, is_fd=True, bitrate_switch=True,
                   error_state_indicator=True, data=bytes(range(12)))
    bus.submit(a, sent, 0.0)
    drain(bus)
    (fast,) = received(b)
    slow = Message(
        timestamp=fast.timestamp, arbitration_id=0x123, is_extended_id=True, is_remote_frame=False, is_error_frame=False,
        channel="base", dlc=12, data=bytes(range(12)), is_fd=True, is_rx=True, bitrate_switch=True, error_state_indicator=True,
    )
    for slot in Message.__slots__:
        if slot != "__weakref__":
            assert getattr(fast, slot) == getattr(slow, slot), slot
    assert isinstance(fast.data, bytearray)


def test_next_event_time_is_none_when_idle_and_not_nan():
    bus = Medium()
    assert bus.next_event_time() is None
    bus.run_until(5.0)
    assert bus.load() == 0.0 and not math.isnan(bus.load(0.1))
