"""The `heavylift` python-can interface against python-can's contract, in the spirit of python-can's
test/back2back_test.py: two nodes on one bus, every frame kind both ways, timestamps, own messages,
filters, FD with BRS/ESI, error and remote frames, fileno(), shutdown.

One test body runs on every transport (the `transport` fixture):
- in-process: a `Network` (simulated clock, lockstep);
- served-sim: `heavylift bus serve --clock sim` in a subprocess;
- served-real: `heavylift bus serve --clock real` in a subprocess.
Where the behaviour differs on purpose (timestamps, recv's wait, fileno) the test says so and asserts
each transport's documented behaviour (docs/virtual_bus.md).
"""

from __future__ import annotations

import os
import select
import signal
import subprocess
import sys
import time
import uuid

import can
import pytest
from can import CanProtocol, Message

from heavylift.dbc.frame_time import frame_seconds
from heavylift.virtual_bus.network import Network
from heavylift.virtual_bus.socketcan_frame import CAN_ERR_BUSERROR, CAN_ERR_PROT

ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}
TRANSPORTS = ("in-process", "served-sim", "served-real")


def _serve(clock: str):
    channel = "conf-" + uuid.uuid4().hex[:8]
    process = subprocess.Popen([sys.executable, "-m", "heavylift.gateway.cli", "bus", "serve", "--channel", channel,
                                "--clock", clock], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    line = process.stdout.readline()
    if "serving on" not in line:
        process.kill()
        pytest.fail(f"bus server did not start: {line!r} {process.stderr.read()!r}")
    return channel, process


@pytest.fixture(scope="module")
def servers():
    started = {clock: _serve(clock) for clock in ("sim", "real")}
    yield {clock: channel for clock, (channel, _) in started.items()}
    for _, process in started.values():
        process.kill()
        process.wait(5)
        process.stdout.close()
        process.stderr.close()


class Transport:
    """Opens the test's buses and brings the bus up to date, whatever runs it."""

    def __init__(self, name: str, channel: str | None):
        self.name = name
        self.local = name == "in-process"
        self.clock = "sim" if name != "served-real" else "real"
        self.network = Network(["conf"]) if self.local else None
        self.channel = "conf" if self.local else channel
        self._buses: list[can.BusABC] = []

    def bus(self, node: str, **options) -> can.BusABC:
        node = f"{node}-{uuid.uuid4().hex[:4]}"
        if self.local:
            bus = self.network.bus(self.channel, node=node, **options)
        else:
            bus = can.Bus(interface="heavylift", channel=self.channel, node=node, **options)
        self._buses.append(bus)
        return bus

    def settle(self, *buses: can.BusABC) -> None:
        """Carry everything sent so far into the receivers' queues: afterwards recv(0) sees it all.
        In process: play the network until idle. Served: a statistics round trip per bus (the server
        answers after it has handled, and on the sim clock carried, what the bus sent before), with a
        pause on the real clock for the frames' bus time."""
        if self.local:
            while (t := self.network.next_event_time()) is not None:
                self.network.run_until(t)
            return
        buses[0].statistics()  # the sender first: its frames reach the server before what follows
        if self.clock == "real":
            time.sleep(0.03)
        for bus in buses:
            bus.statistics()

    def received(self, bus: can.BusABC) -> list[Message]:
        out = []
        while (msg := bus.recv(0)) is not None:
            out.append(msg)
        return out

    def close(self) -> None:
        for bus in self._buses:
            bus.shutdown()
        if self.network is not None:
            self.network.close()


@pytest.fixture(params=TRANSPORTS)
def transport(request):
    if request.param == "in-process":
        t = Transport(request.param, None)
    else:
        t = Transport(request.param, request.getfixturevalue("servers")["sim" if request.param == "served-sim" else "real"])
    yield t
    t.close()


def _same_frame(got: Message, sent: Message, channel: str) -> None:
    assert got is not None, "no message received"
    assert got is not sent
    assert (got.arbitration_id, got.is_extended_id, got.is_remote_frame, got.is_error_frame, got.is_fd,
            got.bitrate_switch, got.error_state_indicator, got.dlc) == (
        sent.arbitration_id, sent.is_extended_id, sent.is_remote_frame, sent.is_error_frame, sent.is_fd,
        sent.bitrate_switch, sent.error_state_indicator, sent.dlc)
    if not sent.is_remote_frame:
        assert bytes(got.data) == bytes(sent.data)
    assert got.channel == channel


FRAMES = {
    "standard": dict(arbitration_id=0x100, is_extended_id=False, data=[1, 2, 3, 4, 5, 6, 7, 8]),
    "extended": dict(arbitration_id=0x123456, is_extended_id=True, data=[10, 11, 12, 13, 14, 15, 16, 17]),
    "remote": dict(arbitration_id=0x200, is_extended_id=False, is_remote_frame=True, dlc=4),
    "remote-extended": dict(arbitration_id=0x1ABCDE, is_extended_id=True, is_remote_frame=True, dlc=8),
    "dlc-less-than-8": dict(arbitration_id=0x300, is_extended_id=False, data=[4, 5, 6]),
    "empty": dict(arbitration_id=0x7FE, is_extended_id=False, data=[]),
    "fd-64": dict(arbitration_id=0x56789, is_extended_id=True, is_fd=True, data=[0xFF] * 64),
    "fd-brs": dict(arbitration_id=0x98765, is_extended_id=True, is_fd=True, bitrate_switch=True, data=[0xA5] * 48),
    "fd-esi": dict(arbitration_id=0x201, is_extended_id=False, is_fd=True, error_state_indicator=True, data=[1] * 12),
    "fd-brs-esi": dict(arbitration_id=0x202, is_extended_id=False, is_fd=True, bitrate_switch=True,
                       error_state_indicator=True, data=list(range(20))),
    "fd-empty": dict(arbitration_id=0x203, is_extended_id=False, is_fd=True, data=[]),
    # is_extended_id=False: an error frame's can_id has CAN_ERR_FLAG, not CAN_EFF_FLAG (python-can's socketcan
    # interface reports it so, whatever Message's default of True)
    "error": dict(arbitration_id=CAN_ERR_PROT | CAN_ERR_BUSERROR, is_extended_id=False, is_error_frame=True,
                  data=bytes(8)),
}


def test_the_bus_is_an_fd_bus_and_empty_at_first(transport):
    a = transport.bus("a")
    assert a.protocol is CanProtocol.CAN_FD
    assert a.channel_info.startswith(f"heavylift bus {transport.channel!r}")
    assert a.recv(0) is None


@pytest.mark.parametrize("kind", FRAMES)
def test_every_frame_kind_goes_both_ways(transport, kind):
    a, b = transport.bus("a"), transport.bus("b")
    msg = Message(**FRAMES[kind])
    a.send(msg)
    transport.settle(a, b)
    (got,) = transport.received(b)
    _same_frame(got, msg, transport.channel)
    assert got.is_rx
    # an error frame reaches its sender too (it is on the bus for every controller); data frames do not
    assert len(transport.received(a)) == (1 if msg.is_error_frame else 0)

    back = Message(**{**FRAMES[kind], "arbitration_id": msg.arbitration_id + 1})
    b.send(back)
    transport.settle(b, a)
    (got,) = transport.received(a)
    _same_frame(got, back, transport.channel)


def test_every_receiver_gets_its_own_message_object(transport):
    a, b, c = transport.bus("a"), transport.bus("b"), transport.bus("c")
    a.send(Message(arbitration_id=0x10, is_extended_id=False, data=b"\x01\x02"))
    transport.settle(a, b, c)
    (mb,), (mc,) = transport.received(b), transport.received(c)
    assert mb is not mc and mb.data is not mc.data
    mb.data[0] = 0xEE
    assert mc.data == bytearray(b"\x01\x02")


def test_own_messages_come_back_only_when_asked_for_and_marked_tx(transport):
    quiet, echo, other = transport.bus("quiet"), transport.bus("echo", receive_own_messages=True), transport.bus("o")
    quiet.send(Message(arbitration_id=0x11, is_extended_id=False, data=b"q"))
    echo.send(Message(arbitration_id=0x12, is_extended_id=False, data=b"e"))
    transport.settle(quiet, echo, other)
    transport.settle(echo, quiet, other)
    assert [m.arbitration_id for m in transport.received(quiet)] == [0x12]
    got = transport.received(echo)
    assert [(m.arbitration_id, m.is_rx) for m in got] == [(0x11, True), (0x12, False)]
    assert [(m.arbitration_id, m.is_rx) for m in transport.received(other)] == [(0x11, True), (0x12, True)]


def test_frames_keep_their_order_and_timestamps_increase(transport):
    a, b = transport.bus("a"), transport.bus("b")
    for i in range(50):
        a.send(Message(arbitration_id=0x40, is_extended_id=False, data=i.to_bytes(2, "little")))
    transport.settle(a, b)
    got = transport.received(b)
    assert [int.from_bytes(m.data, "little") for m in got] == list(range(50))
    one = frame_seconds(2, bitrate=1e6)
    gaps = [y.timestamp - x.timestamp for x, y in zip(got, got[1:])]
    if transport.clock == "sim":  # back to back: each frame exactly one frame time after the one before
        assert gaps == pytest.approx([one] * 49, abs=1e-9)
    else:  # the sends reach the server in one or more reads: never closer than a frame time
        assert min(gaps) >= one - 1e-6


def test_timestamps_are_bus_time(transport):
    """python-can's back2back test expects the wall time between two sends: true of the real clock
    only. The simulated clocks stamp simulated bus time (docs/virtual_bus.md)."""
    a, b = transport.bus("a"), transport.bus("b")
    msg = Message(arbitration_id=0x50, is_extended_id=False, data=bytes(8))
    one = frame_seconds(8, bitrate=1e6)
    if transport.local:
        start = transport.network.now
    a.send(msg)
    transport.settle(a, b)
    time.sleep(0.25)
    a.send(msg)
    transport.settle(a, b)
    first, second = transport.received(b)
    if transport.local:  # network time: the first frame ends one frame time after the send
        assert first.timestamp == pytest.approx(start + one, abs=1e-12)
        assert second.timestamp == pytest.approx(first.timestamp + one, abs=1e-12)  # the sleep is not bus time
    elif transport.clock == "sim":  # idle time takes no time on a sim-clock server
        assert second.timestamp - first.timestamp == pytest.approx(one, abs=1e-9)
    else:  # the real clock: the 0.25 s between the sends, and epoch-like stamps
        assert 0.24 <= second.timestamp - first.timestamp <= 0.5
        assert abs(first.timestamp - time.time()) < 5


def test_recv_waits_only_where_time_can_pass(transport):
    """Across processes recv(timeout) waits for a frame; in process nothing can arrive while a node
    waits (time moves only in network.run_until), so recv returns None at once."""
    a = transport.bus("a")
    started = time.monotonic()
    assert a.recv(0.2) is None
    waited = time.monotonic() - started
    if transport.local:
        assert waited < 0.05
    else:
        assert waited >= 0.19


def _python_can_match(filters, msg: Message) -> bool:
    """python-can's BusABC._matches_filters, plus SocketCAN's rule that error frames are passed by the
    error mask, never by the ID filters."""
    if msg.is_error_frame or not filters:
        return True
    for f in filters:
        if "extended" in f and f["extended"] != msg.is_extended_id:
            continue
        if (f["can_id"] ^ msg.arbitration_id) & f["can_mask"] == 0:
            return True
    return False


FILTER_SETS = {
    "exact-standard": [{"can_id": 0x100, "can_mask": 0x7FF}],
    "exact-standard-only": [{"can_id": 0x100, "can_mask": 0x7FF, "extended": False}],
    "masked": [{"can_id": 0x120, "can_mask": 0x7F0, "extended": False}],
    "extended": [{"can_id": 0x1234567, "can_mask": 0x1FFFFFFF, "extended": True}],
    "two": [{"can_id": 0x100, "can_mask": 0x7FF, "extended": False}, {"can_id": 0x300, "can_mask": 0x700}],
}
FILTER_TRAFFIC = [
    Message(arbitration_id=0x100, is_extended_id=False, data=b"\x01"),
    Message(arbitration_id=0x101, is_extended_id=False, data=b"\x02"),
    Message(arbitration_id=0x100, is_extended_id=True, data=b"\x03"),
    Message(arbitration_id=0x12A, is_extended_id=False, data=b"\x04"),
    Message(arbitration_id=0x13A, is_extended_id=False, data=b"\x05"),
    Message(arbitration_id=0x1234567, is_extended_id=True, data=b"\x06"),
    Message(arbitration_id=0x3FF, is_extended_id=False, is_remote_frame=True, dlc=2),
    Message(arbitration_id=0x120, is_extended_id=False, is_fd=True, data=bytes(12)),
    Message(**FRAMES["error"]),
]


@pytest.mark.parametrize("name", FILTER_SETS)
def test_filters_pass_what_python_can_passes_and_every_error_frame(transport, name):
    """The same frames arrive in process and across processes (issue 21: across processes an error
    frame was removed by the ID filters, python-can's client-side re-check)."""
    filters = FILTER_SETS[name]
    sender, receiver = transport.bus("tx"), transport.bus("rx", can_filters=filters)
    for msg in FILTER_TRAFFIC:
        sender.send(msg)
    transport.settle(sender, receiver)
    got = [(m.arbitration_id, m.is_extended_id, m.is_error_frame) for m in transport.received(receiver)]
    assert got == [(m.arbitration_id, m.is_extended_id, m.is_error_frame)
                   for m in FILTER_TRAFFIC if _python_can_match(filters, m)]
    assert (CAN_ERR_PROT | CAN_ERR_BUSERROR, False, True) in got


def test_set_filters_changes_what_arrives_and_none_passes_all(transport):
    sender, receiver = transport.bus("tx"), transport.bus("rx")
    receiver.set_filters([{"can_id": 0x300, "can_mask": 0x7FF}])
    for ident in (0x300, 0x301):
        sender.send(Message(arbitration_id=ident, is_extended_id=False))
    transport.settle(sender, receiver)
    assert [m.arbitration_id for m in transport.received(receiver)] == [0x300]
    receiver.set_filters(None)
    transport.settle(receiver)  # the new filters reach the server before the next frames
    for ident in (0x300, 0x301):
        sender.send(Message(arbitration_id=ident, is_extended_id=False))
    transport.settle(sender, receiver)
    assert [m.arbitration_id for m in transport.received(receiver)] == [0x300, 0x301]


def test_error_frames_are_ignored_only_when_asked(transport):
    sender, deaf = transport.bus("tx"), transport.bus("deaf", ignore_rx_error_frames=True)
    sender.send(Message(**FRAMES["error"]))
    sender.send(Message(**FRAMES["standard"]))
    transport.settle(sender, deaf)
    assert [(m.arbitration_id, m.is_error_frame) for m in transport.received(deaf)] == [(0x100, False)]


def test_a_classic_node_neither_sends_nor_sees_fd_frames(transport):
    fd_node, classic = transport.bus("fd"), transport.bus("classic", fd=False)
    assert classic.protocol is CanProtocol.CAN_20
    with pytest.raises(can.CanOperationError, match="fd=False"):
        classic.send(Message(**FRAMES["fd-brs"]))
    fd_node.send(Message(**FRAMES["fd-64"]))
    fd_node.send(Message(**FRAMES["standard"]))
    transport.settle(fd_node, classic)
    assert [m.arbitration_id for m in transport.received(classic)] == [0x100]


@pytest.mark.parametrize("bad, match", [
    (dict(arbitration_id=0x800, is_extended_id=False, data=b""), "11-bit"),
    (dict(arbitration_id=0x100, is_extended_id=False, is_fd=True, data=bytes(9)), "CAN FD frame carries one of"),
    (dict(arbitration_id=0x100, is_extended_id=False, bitrate_switch=True, data=b""), "exists? only in CAN FD"),
])
def test_invalid_frames_are_refused_with_the_reason(transport, bad, match):
    a, b = transport.bus("a"), transport.bus("b")
    with pytest.raises(can.CanOperationError, match=f"^invalid frame for bus {transport.channel!r}: .*{match}"):
        a.send(Message(**bad, check=False))
    transport.settle(a, b)
    assert transport.received(b) == []


def test_fileno_is_selectable_across_processes_only(transport):
    waiter, talker = transport.bus("waiter"), transport.bus("talker")
    if transport.local:
        with pytest.raises(NotImplementedError, match="lockstep"):
            waiter.fileno()
        return
    assert select.select([waiter.fileno()], [], [], 0.05)[0] == []
    talker.send(Message(arbitration_id=0x60, is_extended_id=False, data=b"\x01"))
    assert select.select([waiter.fileno()], [], [], 5.0)[0] == [waiter.fileno()]
    assert waiter.recv(0).arbitration_id == 0x60


def test_a_node_cannot_ask_for_another_bitrate(transport):
    with pytest.raises(can.CanInitializationError, match="runs at bitrate=1000000"):
        transport.bus("x", bitrate=500_000)


def test_shutdown_is_final_and_says_so_on_every_call(transport):
    a, b = transport.bus("a"), transport.bus("b")
    a.send(Message(arbitration_id=0x70, is_extended_id=False, data=b"\x01"))
    a.shutdown()
    a.shutdown()  # a second shutdown is a no-op
    assert a.tx_discarded == (1 if transport.local else 0)  # in process nothing carried it yet (lockstep)
    for call in (lambda: a.send(Message(arbitration_id=0x71, is_extended_id=False)), lambda: a.recv(0),
                 lambda: a.recv(0.1)):
        with pytest.raises(can.CanOperationError, match=f"^bus {transport.channel!r} is shut down$"):
            call()
    transport.settle(b)
    assert [m.arbitration_id for m in transport.received(b)] == ([] if transport.local else [0x70])


def test_the_bus_works_as_a_context_manager_and_with_a_notifier(transport):
    received = []
    with transport.bus("listener") as listener, transport.bus("talker") as talker:
        notifier = can.Notifier(listener, [received.append], timeout=0.05)
        try:
            for i in range(10):
                talker.send(Message(arbitration_id=0x80 + i, is_extended_id=False))
            if transport.local:  # the notifier's thread polls; time moves here
                transport.settle(talker)
            deadline = time.monotonic() + 5
            while len(received) < 10 and time.monotonic() < deadline:
                time.sleep(0.01)
        finally:
            notifier.stop()
    assert [m.arbitration_id for m in received] == [0x80 + i for i in range(10)]


def test_state_listen_only_and_what_lives_only_in_process(transport):
    a, b = transport.bus("a"), transport.bus("b")
    assert a.state is can.BusState.ACTIVE
    a.state = can.BusState.PASSIVE  # listen-only: python-can's PASSIVE
    with pytest.raises(can.CanOperationError, match="listen-only"):
        a.send(Message(arbitration_id=0x90, is_extended_id=False))
    a.state = can.BusState.ACTIVE
    b.send(Message(arbitration_id=0x91, is_extended_id=False))
    transport.settle(b, a)
    assert [m.arbitration_id for m in transport.received(a)] == [0x91]
    if transport.local:  # the controller (error counters) and the transmit queue are here
        assert a.error_counters.tec == 0 and a.bus_off is False
        a.send(Message(arbitration_id=0x92, is_extended_id=False))
        a.flush_tx_buffer()
        transport.settle(a, b)
        assert transport.received(b) == []
    else:  # the server keeps them
        with pytest.raises(NotImplementedError, match="kept by the bus server"):
            a.controller
        with pytest.raises(NotImplementedError, match="in process only"):
            a.flush_tx_buffer()
