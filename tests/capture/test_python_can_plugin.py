"""can.Logger / can.LogReader find the .mcap plugin through its entry points."""

import can

from capture_frames import edge_case_frames, frame_key


def test_logger_and_logreader(tmp_path):
    path = tmp_path / "plugin.mcap"
    frames = edge_case_frames()
    with can.Logger(str(path)) as logger:
        for m in frames:
            m.channel = "vcan0"
            logger.on_message_received(m)
    back = list(can.LogReader(str(path)))
    assert [frame_key(m) for m in back] == sorted((frame_key(m) for m in frames), key=lambda k: k[0])
    assert {m.channel for m in back} == {"vcan0"}


def test_logger_on_a_virtual_bus_with_notifier(tmp_path):
    path = tmp_path / "live.mcap"
    with can.Bus(interface="virtual", channel="cap-test", receive_own_messages=False) as rx, \
            can.Bus(interface="virtual", channel="cap-test") as tx:
        logger = can.Logger(str(path))
        seen = can.BufferedReader()
        notifier = can.Notifier(rx, [logger, seen])
        for i in range(100):
            tx.send(can.Message(arbitration_id=0x700 + i % 4, is_extended_id=False, data=bytes([i])))
        received = [seen.get_message(5.0) for _ in range(100)]
        assert all(m is not None for m in received)
        notifier.stop()
        logger.stop()
    assert len(list(can.LogReader(str(path)))) == 100
