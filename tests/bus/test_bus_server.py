"""Across processes: `heavylift bus serve` subprocesses and clients in and out of this process.

Every subprocess is killed by its fixture's finalizer. Waiting is on conditions
(a ready line, server statistics), each with a deadline, never a bare sleep.
"""

import os
import signal
import subprocess
import sys
import time
import uuid

import can
import pytest

from heavylift.dbc.frame_time import frame_seconds
from heavylift.virtual_bus.client import RemoteLink

PYTHON = sys.executable
CLI = [PYTHON, "-m", "heavylift.gateway.cli"]
ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}


def unique_channel() -> str:
    return "test-" + uuid.uuid4().hex[:8]


def start(command, request, ready_text):
    """Start a subprocess, wait for `ready_text` on its stdout, kill it at teardown."""
    # SIGINT back to its default: a CI job started in the background inherits SIGINT ignored,
    # and Python then never installs KeyboardInterrupt, so can.logger would not stop on it
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))

    def stop():
        if process.poll() is None:
            process.kill()
        process.wait(5)
        process.stdout.close()
        process.stderr.close()

    request.addfinalizer(stop)
    line = process.stdout.readline()  # returns '' at once if the process dies
    if ready_text not in line:
        process.kill()
        pytest.fail(f"{command} did not start: {line!r} {process.stderr.read()!r}")
    return process


def serve(request, *extra):
    channel = unique_channel()
    process = start([*CLI, "bus", "serve", "--channel", channel, *extra], request, "serving on")
    return channel, process


@pytest.fixture(scope="module")
def shared_bus(request):
    """One served bus (sim clock) for the tests that need nothing special: each
    server start pays for the whole `heavylift` CLI's imports."""
    channel, _ = serve(request)
    return channel


def wait_for(condition, timeout=10.0, what="condition"):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.01)


def test_joining_a_bus_that_is_not_running_fails_at_once():
    channel = unique_channel()
    started = time.monotonic()
    with pytest.raises(can.CanInitializationError) as raised:
        can.Bus(interface="heavylift", channel=channel)
    assert time.monotonic() - started < 1.0
    assert str(raised.value) == (
        f"no heavylift bus {channel!r} is running; start one with: heavylift bus serve --channel {channel}"
    )


SENDER = """
import sys, can
count = int(sys.argv[2])
with can.Bus(interface="heavylift", channel=sys.argv[1], node="sender") as bus:
    msg = can.Message(arbitration_id=0x123, is_extended_id=False, data=bytearray(8))
    for i in range(count):
        msg.data[:4] = i.to_bytes(4, "little")
        bus.send(msg)
    bus.statistics()  # a round trip: everything sent before it has reached the server
"""


def test_two_processes_exchange_10000_frames_in_order(shared_bus):
    channel = shared_bus
    count = 10_000
    with can.Bus(interface="heavylift", channel=channel, node="receiver") as receiver:
        sender = subprocess.run([PYTHON, "-c", SENDER, channel, str(count)], timeout=30, capture_output=True, text=True)
        assert sender.returncode == 0, sender.stderr
        values, stamps = [], []
        while len(values) < count:
            msg = receiver.recv(timeout=5.0)
            assert msg is not None, f"lost frames: got {len(values)} of {count}"
            values.append(int.from_bytes(msg.data[:4], "little"))
            stamps.append(msg.timestamp)
        assert values == list(range(count))
        # sim clock: back to back, each frame one frame time after the previous
        assert stamps[-1] - stamps[0] == pytest.approx((count - 1) * frame_seconds(8, bitrate=1e6), rel=1e-9)
        stats = receiver.statistics()
        assert stats.frames >= count
        assert all(port.rx_dropped == 0 for port in stats.ports)


def test_python_can_logger_records_a_served_bus(request, tmp_path, shared_bus):
    channel = shared_bus
    log_file = tmp_path / "out.log"
    logger = start(
        [PYTHON, "-m", "can.logger", "-i", "heavylift", "-c", channel, "-f", str(log_file)], request, "Connected to"
    )
    count = 100
    with can.Bus(interface="heavylift", channel=channel, node="sender") as sender:
        for i in range(count):
            sender.send(can.Message(arbitration_id=0x200 + i, is_extended_id=False, data=[i]))

        def logger_has_read_everything():
            ports = {p.node: p for p in sender.statistics().ports}
            logger_port = ports[f"pid{logger.pid}"]  # the default node name of a client
            return logger_port.rx_frames == count and logger_port.rx_pending == 0

        wait_for(logger_has_read_everything, what="the logger to read all frames")
        # then for it to be back in its receive wait (state S), i.e. done writing them
        wait_for(lambda: open(f"/proc/{logger.pid}/stat").read().split(")")[1].split()[0] == "S", what="logger idle")
    logger.send_signal(signal.SIGINT)
    logger.wait(10)
    recorded = list(can.LogReader(str(log_file)))
    assert [m.arbitration_id for m in recorded] == [0x200 + i for i in range(count)]
    assert [m.data[0] for m in recorded] == list(range(count))


def test_stats_and_list_commands(shared_bus, capsys):
    from heavylift.gateway.cli import main

    channel = shared_bus
    with can.Bus(interface="heavylift", channel=channel, node="talker") as bus:
        bus.send(can.Message(arbitration_id=0x321, is_extended_id=False, data=bytes(8)))
        bus.statistics()
        assert main(["bus", "list"]) == 0
        assert channel in capsys.readouterr().out.split()
        assert main(["bus", "stats", "--channel", channel]) == 0
        out = capsys.readouterr().out
        assert "0x321" in out and "talker" in out and "load" in out
        from heavylift.virtual_bus.interface import HeavyliftBus

        assert {"interface": "heavylift", "channel": channel} in HeavyliftBus._detect_available_configs()
    assert main(["bus", "stats", "--channel", unique_channel()]) == 1
    assert "heavylift bus serve --channel" in capsys.readouterr().err


def test_a_second_server_for_the_same_channel_is_refused(shared_bus, capsys):
    from heavylift.gateway.cli import main

    assert main(["bus", "serve", "--channel", shared_bus]) == 1
    assert "already running" in capsys.readouterr().err


def test_bad_fault_spec_is_refused_with_the_choices(capsys):
    from heavylift.gateway.cli import main

    assert main(["bus", "serve", "--channel", unique_channel(), "--fault", "melt:p=1"]) == 2
    assert "drop, delay, corrupt, error" in capsys.readouterr().err


def test_real_clock_paces_the_bus_and_faults_apply(request):
    channel, _ = serve(request, "--clock", "real", "--fault", "drop:ids=0x300:p=1", "--seed", "5")
    frame = frame_seconds(8, bitrate=1e6)
    with can.Bus(interface="heavylift", channel=channel, node="rx") as receiver, \
         can.Bus(interface="heavylift", channel=channel, node="tx", receive_own_messages=True) as sender:
        started = time.monotonic()
        for ident in (0x100, 0x300, 0x101, 0x102):
            sender.send(can.Message(arbitration_id=ident, is_extended_id=False, data=bytes(8)))
        got = [receiver.recv(timeout=5.0) for _ in range(3)]
        elapsed = time.monotonic() - started
        assert [m.arbitration_id for m in got] == [0x100, 0x101, 0x102]  # 0x300 dropped
        assert elapsed >= 4 * frame  # the bus was really busy for every frame
        # delivered at end of frame on the bus clock: 0x101 and 0x102 back to back
        assert got[2].timestamp - got[1].timestamp == pytest.approx(frame, abs=1e-6)
        assert abs(got[0].timestamp - time.time()) < 5  # real clock stamps look like epoch time
        echoes = [sender.recv(timeout=5.0) for _ in range(4)]
        assert [m.is_rx for m in echoes] == [False] * 4
        assert receiver.statistics().faults["drop"] == 1


def test_a_lagging_receiver_gets_backpressure_not_losses(request, shared_bus):
    channel = shared_bus
    count = 60_000  # about 5 MB for the receiver: far past the server's 1 MiB high-water mark
    with can.Bus(interface="heavylift", channel=channel, node="laggard") as receiver:
        sender = subprocess.Popen([PYTHON, "-c", SENDER, channel, str(count)], stderr=subprocess.PIPE, text=True)
        request.addfinalizer(sender.kill)

        # watch from a separate connection: the receiver's own statistics() call
        # would read its socket while waiting for the reply
        observer = RemoteLink(channel, node="observer", receive=False)
        request.addfinalizer(observer.close)

        def backlog_built_up():
            ports = {p.node: p for p in observer.statistics().ports}
            return ports["laggard"].rx_pending * 85 > (1 << 20)

        # the receiver reads nothing until the server holds a backlog for it
        wait_for(backlog_built_up, what="a backlog for the lagging receiver")
        assert sender.poll() is None  # held back by the server, not finished
        values = []
        while len(values) < count:
            msg = receiver.recv(timeout=5.0)
            assert msg is not None, f"lost frames: got {len(values)} of {count}"
            values.append(int.from_bytes(msg.data[:4], "little"))
        assert values == list(range(count))
        assert sender.wait(30) == 0
        assert all(port.rx_dropped == 0 for port in receiver.statistics().ports)


def test_a_stalled_receiver_stops_holding_the_bus_back_and_its_drops_are_counted():
    """Small limits, server in a thread: the stall rule is wall-clock based by nature."""
    import threading

    from heavylift.virtual_bus.server import BusServer

    channel = unique_channel()
    server = BusServer(channel, high_water=64 << 10, max_buffer=256 << 10, stall_seconds=0.2).open()
    stop = threading.Event()
    thread = threading.Thread(target=server.serve, args=(stop.is_set,), daemon=True)
    thread.start()
    try:
        stalled = RemoteLink(channel, node="stalled")  # never reads
        with can.Bus(interface="heavylift", channel=channel, node="sender") as sender:
            count = 50_000  # 4 MB for the stalled node: past the socket buffers (2 MB) and its 256 KiB allowance
            msg = can.Message(arbitration_id=0x10, is_extended_id=False, data=bytes(8))
            for _ in range(count):
                sender.send(msg, timeout=10)  # held back at first, then let through
            ports = {p.node: p for p in sender.statistics().ports}
        assert ports["sender"].tx_frames == count
        assert ports["stalled"].rx_dropped > 0
        assert ports["stalled"].rx_frames + ports["stalled"].rx_dropped == count  # every frame accounted for
        stalled.close()
    finally:
        stop.set()
        thread.join(5)
        server.close()


def test_the_server_rejects_a_malformed_frame_and_says_why(shared_bus):
    from heavylift.virtual_bus import wire

    link = RemoteLink(shared_bus, node="sloppy")
    try:
        bad = wire.FRAME_RECORD.pack(wire.FRAME_BODY_SIZE, wire.FRAME, 0.0, 0x123, 8, 0, 1, 0, bytes(64))  # __res0 = 1
        link._send_all(bad, 5.0)
        with pytest.raises(can.CanOperationError, match="frame rejected: __res0: reserved byte must be 0"):
            link.recv(timeout=5.0)
        assert link.statistics().frames >= 0  # the connection is still usable
    finally:
        link.close()


def test_a_served_bus_can_be_waited_on_with_select(shared_bus):
    """The gateway's loop waits in select() on every bus's fileno(): readable when a frame arrived."""
    import select

    with can.Bus(interface="heavylift", channel=shared_bus, node="waiter") as waiter, \
            can.Bus(interface="heavylift", channel=shared_bus, node="talker") as talker:
        while waiter.recv(0) is not None:  # what the bus held before
            pass
        assert select.select([waiter.fileno()], [], [], 0.05)[0] == []  # nothing to read: select blocks
        talker.send(can.Message(arbitration_id=0x123, is_extended_id=False, data=b"\x01"))
        assert select.select([waiter.fileno()], [], [], 5.0)[0] == [waiter.fileno()]
        msg = waiter.recv(0)
        assert msg is not None and msg.arbitration_id == 0x123


# -- leaving the bus: a frame send() accepted is transmitted, or its loss is counted (issue 21) -------

def _count_received(receiver, expected):
    values = []
    while len(values) < expected:
        msg = receiver.recv(timeout=5.0)
        if msg is None:
            break
        values.append(int.from_bytes(msg.data[:4], "little"))
    return values


def test_shutdown_sends_every_queued_frame_first(request):
    """Real clock: 2,000 frames take 0.27 s of bus time, so most are still queued at the server when
    the sender shuts down; they used to be discarded there (1,489 of 2,000 arrived), uncounted."""
    channel, _ = serve(request, "--clock", "real")
    count = 2000
    with can.Bus(interface="heavylift", channel=channel, node="rx") as receiver:
        sender = can.Bus(interface="heavylift", channel=channel, node="tx")
        for i in range(count):
            sender.send(can.Message(arbitration_id=0x123, is_extended_id=False, data=i.to_bytes(8, "little")))
        sender.shutdown()
        assert sender.tx_discarded == 0
        assert _count_received(receiver, count) == list(range(count))
        stats = receiver.statistics()
        assert stats.tx_discarded == 0 and stats.frames == count


QUITTER = """
import os, sys, can
bus = can.Bus(interface="heavylift", channel=sys.argv[1], node="quitter")
for i in range(int(sys.argv[2])):
    bus.send(can.Message(arbitration_id=0x124, is_extended_id=False, data=i.to_bytes(8, "little")))
os._exit(0)  # no shutdown(): the kernel closes the socket with frames still queued at the server
"""


def test_a_client_that_exits_without_shutdown_still_has_its_frames_sent(request):
    channel, _ = serve(request, "--clock", "real")
    count = 2000
    with can.Bus(interface="heavylift", channel=channel, node="rx") as receiver:
        quitter = subprocess.run([PYTHON, "-c", QUITTER, channel, str(count)], timeout=30, capture_output=True, text=True)
        assert quitter.returncode == 0, quitter.stderr
        assert _count_received(receiver, count) == list(range(count))
        assert receiver.statistics().tx_discarded == 0


def test_frames_that_cannot_be_sent_before_the_drain_bound_are_counted(request, caplog):
    """A babbling node holds the bus with ID 0x001 for ever: the sender's 0x125 never wins arbitration.
    Shutdown waits its bound (0.3 s here), then the server discards the queue, says how many in its BYE,
    and counts them in the bus statistics."""
    channel, _ = serve(request, "--clock", "real", "--fault", "babble:ids=0x001")
    with can.Bus(interface="heavylift", channel=channel, node="observer") as observer:
        sender = can.Bus(interface="heavylift", channel=channel, node="tx", shutdown_timeout=0.3)
        for i in range(25):
            sender.send(can.Message(arbitration_id=0x125, is_extended_id=False, data=bytes(8)))
        started = time.monotonic()
        sender.shutdown()
        assert 0.3 <= time.monotonic() - started < 3.0
        assert sender.tx_discarded == 25
        assert "25 frames sent were never transmitted" in caplog.text
        stats = observer.statistics()
        assert stats.tx_discarded == 25 and stats.id_statistics(0x125) is None
        assert "25 frames discarded unsent" in stats.format_table()


def test_in_process_shutdown_counts_the_frames_it_discards():
    """In process time belongs to the simulation: shutdown cannot drain, so it counts."""
    from heavylift.virtual_bus.network import Network

    with Network(["base"]) as network:
        sender = network.bus("base", node="tx")
        for i in range(3):
            sender.send(can.Message(arbitration_id=0x126, is_extended_id=False, data=bytes(8)))
        network.run_until(frame_seconds(8, bitrate=1e6) * 1.5)  # the first is carried, the next is on the wire
        sender.shutdown()
        assert sender.tx_discarded == 1
        assert network.statistics()["base"].tx_discarded == 1
        assert network.statistics()["base"].frames == 1
