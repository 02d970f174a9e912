"""Raw frames (timestamp, arbitration_id, flags, data): the same frames and timing as python-can Messages."""

import can
import pytest
from can import Message

from heavylift.dbc.frame_flags import (FLAG_BRS, FLAG_ERROR, FLAG_ESI, FLAG_EXTENDED, FLAG_FD, FLAG_REMOTE, flags_of,
                                       message_flags, message_of)
from heavylift.dbc.frame_time import frame_seconds
from heavylift.gateway.raw_bus import RawBus, raw_view
from heavylift.virtual_bus.network import Network

FRAME_8 = frame_seconds(8, bitrate=1e6)


@pytest.fixture
def network():
    with Network(["base"]) as net:
        yield net


def test_flags_are_distinct_bits_and_round_trip_through_a_message():
    bits = [FLAG_EXTENDED, FLAG_FD, FLAG_BRS, FLAG_ESI, FLAG_ERROR, FLAG_REMOTE]
    assert len(set(bits)) == 6 and all(b & (b - 1) == 0 for b in bits)
    for flags in range(64):
        msg = message_of(1.5, 0x123, flags, b"\x01\x02", is_rx=False)
        assert message_flags(msg) == flags
        assert flags_of(msg.is_extended_id, msg.is_fd, msg.bitrate_switch, msg.error_state_indicator,
                        msg.is_error_frame, msg.is_remote_frame) == flags
        assert (msg.timestamp, msg.arbitration_id, bytes(msg.data), msg.dlc, msg.is_rx) == (1.5, 0x123, b"\x01\x02", 2, False)


def test_raw_send_and_receive_carry_the_same_frame_and_timing_as_messages(network):
    raw_tx, raw_rx = network.bus("base", node="raw-tx"), network.bus("base", node="raw-rx")
    raw_tx.send_raw(0x181, bytes(range(8)), 0)
    assert raw_rx.recv_raw(0) is None  # nothing before end of frame
    network.run_until(network.next_event_time())
    assert raw_rx.recv_raw(0) == (pytest.approx(FRAME_8), 0x181, 0, bytes(range(8)))
    # the same frame sent as a Message: received raw and as a Message, one end-of-frame later
    raw_tx.send(Message(arbitration_id=0x181, is_extended_id=False, data=bytes(range(8))))
    raw_tx.send_raw(0x1ABCDE, b"\xff" * 12, FLAG_EXTENDED | FLAG_FD | FLAG_BRS)
    network.run_until(network.now + 1e-3)
    first = raw_rx.recv_raw(0)
    assert first[1:] == (0x181, 0, bytes(range(8))) and first[0] == pytest.approx(2 * FRAME_8)
    msg = raw_rx.recv(0)
    assert (msg.arbitration_id, msg.is_extended_id, msg.is_fd, msg.bitrate_switch, bytes(msg.data), msg.dlc,
            msg.channel) == (0x1ABCDE, True, True, True, b"\xff" * 12, 12, "base")
    assert raw_rx.recv_raw(0) is None


def test_raw_frames_are_validated_like_messages(network):
    sender = network.bus("base", node="tx")
    classic = network.bus("base", node="classic", fd=False)
    with pytest.raises(can.CanOperationError, match="invalid frame"):
        sender.send_raw(0x800, bytes(8), 0)  # an 11-bit ID above 0x7FF
    with pytest.raises(can.CanOperationError, match="invalid frame"):
        sender.send_raw(0x100, bytes(9), 0)  # 9 bytes without FD
    with pytest.raises(can.CanOperationError, match="invalid frame"):
        sender.send_raw(0x100, bytes(8), 1 << 6)  # a flag bit that does not exist
    with pytest.raises(can.CanOperationError, match="fd=False"):
        classic.send_raw(0x100, bytes(12), FLAG_FD)


def test_a_frame_id_sent_in_another_shape_is_derived_again(network):
    sender, receiver = network.bus("base", node="tx"), network.bus("base", node="rx")
    sender.send_raw(0x100, bytes(8), 0)
    sender.send_raw(0x100, bytes(2), 0)  # same ID, another length: another duration
    sender.send_raw(0x100, bytes(12), FLAG_FD)
    network.run_until(1e-3)
    frames = [receiver.recv_raw(0) for _ in range(3)]
    assert [(f[1], f[2], len(f[3])) for f in frames] == [(0x100, 0, 8), (0x100, 0, 2), (0x100, FLAG_FD, 12)]
    ends = [f[0] for f in frames]
    assert ends[1] - ends[0] == pytest.approx(frame_seconds(2, bitrate=1e6))


def test_remote_and_own_frames_received_raw_drop_what_the_raw_form_has_no_field_for(network):
    sender = network.bus("base", node="tx", receive_own_messages=True)
    receiver = network.bus("base", node="rx")
    sender.send(Message(arbitration_id=0x300, is_extended_id=False, is_remote_frame=True, dlc=4))
    network.run_until(1e-3)
    assert receiver.recv_raw(0)[1:] == (0x300, FLAG_REMOTE, b"")
    own = sender.recv(0)  # a Message still has the requested length and is_rx=False
    assert own.is_remote_frame and own.dlc == 4 and own.is_rx is False
    sender.send_raw(0x301, b"", FLAG_REMOTE)  # raw: requests 0 bytes
    network.run_until(2e-3)
    assert receiver.recv(0).dlc == 0
    assert sender.recv_raw(0)[1:] == (0x301, FLAG_REMOTE, b"")


def test_raw_view_uses_a_bus_that_has_the_raw_path_and_adapts_any_other(network):
    heavylift_bus = network.bus("base", node="gw")
    assert raw_view(heavylift_bus) is heavylift_bus
    channel = f"raw-{id(network)}"
    with can.Bus(interface="virtual", channel=channel) as a, can.Bus(interface="virtual", channel=channel) as b:
        view = raw_view(a)
        assert isinstance(view, RawBus)
        view.send_raw(0x10, b"\x01\x02\x03", FLAG_FD | FLAG_BRS)
        msg = b.recv(1.0)
        assert (msg.arbitration_id, bytes(msg.data), msg.is_fd, msg.bitrate_switch) == (0x10, b"\x01\x02\x03", True, True)
        b.send(Message(arbitration_id=0x1234, is_extended_id=True, data=b"\x09"))
        frame = view.recv_raw(1.0)
        assert frame[1:] == (0x1234, FLAG_EXTENDED, b"\x09")
        assert view.recv_raw(0) is None
