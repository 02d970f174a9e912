"""The live view: `heavylift sim --live` serves the capture's channels to a Foxglove WebSocket client.

A real run as a subprocess on a free port, and a small client (the `websockets` package's) speaking the
Foxglove WebSocket protocol: the server's advertisement, a subscription, binary messageData frames
(opcode 1, subscription id, log time, the message) decoded from the channels' own schemas.

foxglove-sdk 0.30 negotiates the protocol under its current name, `foxglove.sdk.v1` (the
`foxglove.websocket.v1` messages under a new name: it refuses a client that offers only the old one),
so the client offers both, as Foxglove does.
"""

from __future__ import annotations

import json
import signal
import socket
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest
from websockets.sync.client import connect

from heavylift.dbc import load_protocol
from heavylift.gateway.capture import ros1

BIN = Path(sys.executable).parent
SUBPROTOCOLS = ["foxglove.websocket.v1", "foxglove.sdk.v1"]
EXPECTED = ("/can/base/raw", "/can/end/raw", "/can/tool/raw", "/can/base/FB_LA_A", "/controller/state", "/tf")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start_sim(tmp_path: Path, port: int, duration: float):
    argv = [str(BIN / "heavylift"), "sim", "--payload", "light", "--duration", str(duration), "--no-plot",
            "--out", str(tmp_path / "run"), "--progress", "none", "--live", f"127.0.0.1:{port}"]
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _connect(port: int, proc, **kwargs):
    deadline = time.monotonic() + 60
    while True:
        try:
            return connect(f"ws://127.0.0.1:{port}", subprotocols=SUBPROTOCOLS, open_timeout=5, **kwargs)
        except OSError:
            if proc.poll() is not None or time.monotonic() > deadline:
                raise AssertionError(f"no live server on {port}: {proc.communicate()[1][-2000:]}") from None
            time.sleep(0.2)


def _advertised(ws, topics, timeout: float = 60) -> dict[str, dict]:
    """The channels advertised (by topic) once every one of `topics` is."""
    channels: dict[str, dict] = {}
    deadline = time.monotonic() + timeout
    while not set(topics) <= set(channels):
        assert time.monotonic() < deadline, f"advertised {sorted(channels)}"
        message = ws.recv(timeout=deadline - time.monotonic())
        if isinstance(message, str):
            op = json.loads(message)
            if op["op"] == "advertise":
                channels.update({c["topic"]: c for c in op["channels"]})
    return channels


def _advertised_all(ws, channels: dict, quiet_s: float = 1.0) -> dict:
    """`channels` with whatever else is advertised until nothing new comes for `quiet_s`."""
    channels = dict(channels)
    while True:
        try:
            message = ws.recv(timeout=quiet_s)
        except TimeoutError:
            return channels
        if isinstance(message, str) and json.loads(message)["op"] == "advertise":
            channels.update({c["topic"]: c for c in json.loads(message)["channels"]})


def _subscribe(ws, channels) -> dict[int, dict]:
    """Subscribe to `channels` (subscription id = channel id); by subscription id."""
    ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": c["id"], "channelId": c["id"]} for c in channels]}))
    return {c["id"]: c for c in channels}


def _message_data(frame: bytes) -> tuple[int, int, bytes]:
    """A messageData frame: (subscription id, log time ns, message)."""
    assert frame[0] == 1  # opcode MessageData
    sid, log_time = struct.unpack_from("<IQ", frame, 1)
    return sid, log_time, frame[13:]


def test_sim_live_advertises_the_capture_channels_and_streams_them(tmp_path):
    port = _free_port()
    proc = _start_sim(tmp_path, port, duration=5.0)
    try:
        with _connect(port, proc) as ws:
            assert ws.subprotocol in SUBPROTOCOLS
            channels = _advertised(ws, EXPECTED)
            channels = _advertised_all(ws, channels)
            raw = channels["/can/base/raw"]
            assert (raw["encoding"], raw["schemaName"], raw["schemaEncoding"]) == ("ros1", "heavylift/CanFrame", "ros1msg")
            assert channels["/tf"]["schemaName"] == "foxglove.FrameTransforms"
            assert channels["/controller/state"]["schemaName"] == "heavylift/ControllerState"
            wanted = _subscribe(ws, [channels[t] for t in EXPECTED])
            got: dict[str, list[tuple[int, bytes]]] = {t: [] for t in EXPECTED}
            deadline = time.monotonic() + 60
            while any(len(v) < 5 for v in got.values()):
                assert time.monotonic() < deadline, {t: len(v) for t, v in got.items()}
                frame = ws.recv(timeout=30)
                if isinstance(frame, bytes):
                    sid, log_time, data = _message_data(frame)
                    got[wanted[sid]["topic"]].append((log_time, data))
    finally:
        out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err[-2000:]

    # a raw frame, decoded from the schema the server sent: a frame the DBC puts on that bus
    protocol = load_protocol()
    base_ids = {c.frame_id: c for c in protocol.on_bus("base")}
    frame = ros1.Layout(raw["schema"]).decode(got["/can/base/raw"][0][1])
    assert frame["id"] in base_ids and not frame["extended"] and not frame["error"] and not frame["remote"]
    assert frame["fd"] and len(frame["data"]) == base_ids[frame["id"]].length and 0 <= frame["dlc"] <= 15
    # log times are the simulation's: 1 ms cycles from 0
    assert all(0 <= t <= 5.0e9 for t, _ in got["/can/base/raw"])
    feedback = ros1.Layout(channels["/can/base/FB_LA_A"]["schema"]).decode(got["/can/base/FB_LA_A"][0][1])
    assert set(feedback) >= {s.name for s in protocol.by_name("FB_LA_A").signals}
    state = ros1.Layout(channels["/controller/state"]["schema"]).decode(got["/controller/state"][-1][1])
    assert state["phase"] and isinstance(state["faults"], list)
    tf = json.loads(got["/tf"][0][1])
    names = [(t["parent_frame_id"], t["child_frame_id"]) for t in tf["transforms"]]
    assert names[0] == ("world", "base") and ("tool", "payload") in names and len(names) == 9
    # the channels are the capture's: the same topics with the same schemas, byte for byte
    from mcap.reader import make_reader

    with open(tmp_path / "run" / "capture.mcap", "rb") as f:
        summary = make_reader(f).get_summary()
    captured = {c.topic: summary.schemas[c.schema_id] for c in summary.channels.values()}
    assert set(captured) == set(channels)
    for topic, schema in captured.items():
        live = channels[topic]
        assert (live["schemaName"], live["schema"], live["encoding"]) == (
            schema.name, schema.data.decode(), summary.channels[next(
                i for i, c in summary.channels.items() if c.topic == topic)].message_encoding), topic
    stamps = sorted(t for t, _ in got["/tf"])
    assert all(b - a >= 20_000_000 for a, b in zip(stamps, stamps[1:]))  # 50 Hz at most: every 20th cycle


def test_a_client_that_never_reads_does_not_hold_up_the_run_or_the_other_clients(tmp_path):
    """One client subscribes to everything and stops reading (its socket fills); another keeps reading.
    The run ends on time with no missed cycle, and the reader gets the run's last second."""
    port, duration = _free_port(), 4.0
    proc = _start_sim(tmp_path, port, duration)
    try:
        # max_queue: the stuck client's library stops reading the socket once 2 messages wait unread
        with _connect(port, proc, max_queue=2) as stuck, _connect(port, proc) as reader:
            stuck.socket.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            channels = _advertised(stuck, EXPECTED)
            _subscribe(stuck, channels.values())
            state = _advertised(reader, ["/controller/state"])["/controller/state"]
            _subscribe(reader, [state])
            last = 0
            while True:
                try:
                    frame = reader.recv(timeout=60)
                except Exception:  # noqa: BLE001 - the server closed when the run ended
                    break
                if isinstance(frame, bytes):
                    last = max(last, _message_data(frame)[1])
    finally:
        out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err[-2000:]
    assert last >= (duration - 0.5) * 1e9, f"the reading client's last message at {last / 1e9:.3f} s"
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["missed_cycles"] == 0 and summary["cycles"] == round(duration * 1000)
    assert summary["capture"]["dropped_frames"] == 0


@pytest.mark.parametrize("text, expected", [("8765", ("127.0.0.1", 8765)), ("0.0.0.0:9000", ("0.0.0.0", 9000)),
                                            ("[::1]:8765", ("::1", 8765))])
def test_live_addresses(text, expected):
    from heavylift.gateway.live import live_address

    address = live_address(text)
    assert (address.host, address.port) == expected


def _until(condition, what: str, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, what
        time.sleep(0.01)


def test_records_are_encoded_only_while_a_client_subscribes():
    """In process: nobody subscribed, the server lets records go unread; subscribed, it publishes the ones
    asked for; the client gone (its subscriptions with it), it lets them go again."""
    from heavylift.dbc.frame_flags import FLAG_BRS, FLAG_FD
    from heavylift.gateway.live import LiveAddress
    from heavylift.gateway.live.server import LiveServer

    codec = load_protocol().by_name("FB_LA_A")
    with LiveServer(LiveAddress("127.0.0.1", 0), ("base",)) as live:
        def frames(n):
            for i in range(n):
                live.write_raw("base", i * 1e-3, codec.frame_id, bytes(codec.length), FLAG_FD | FLAG_BRS, True)

        frames(100)
        _until(lambda: live.skipped == 100, "records taken")
        assert live.messages == 0
        with connect(f"ws://127.0.0.1:{live.address.port}", subprotocols=SUBPROTOCOLS) as ws:
            channels = _advertised(ws, ["/can/base/raw", "/can/base/FB_LA_A"])
            _subscribe(ws, [channels["/can/base/raw"]])
            _until(lambda: live._subscriptions.count == 1, "subscribed")
            frames(100)
            _until(lambda: live.messages == 100, "raw frames published (the decoded ones nobody asked for: not)")
            got = [ws.recv(timeout=10) for _ in range(100)]
            assert all(_message_data(m)[0] == channels["/can/base/raw"]["id"] for m in got)
        _until(lambda: live._subscriptions.count == 0, "unsubscribed when the client left")
        frames(50)
        _until(lambda: live.skipped == 150, "records let go again")
        assert live.messages == 100 and live.dropped == 0


def test_plant_live_publishes_the_true_poses_on_the_same_channel(tmp_path):
    """`heavylift plant --live`: MuJoCo's bodies on /tf, the same links with the same names as the gateway's
    (from the controller's model), and the frames the plant sends on the raw channels."""
    port = _free_port()
    # long enough for any machine to connect; stopped with SIGTERM once the messages are in
    argv = [str(BIN / "heavylift"), "plant", "--bus", "virtual:live-plant", "--duration", "600", "--wait", "0.001",
            "--live", f"127.0.0.1:{port}"]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        with _connect(port, proc) as ws:
            channels = _advertised(ws, ["/tf", "/can/base/raw"])
            assert channels["/tf"]["schemaName"] == "foxglove.FrameTransforms"
            wanted = _subscribe(ws, [channels["/tf"], channels["/can/base/raw"]])
            got: dict[str, bytes] = {}
            while len(got) < 2:
                frame = ws.recv(timeout=30)
                if isinstance(frame, bytes):
                    sid, _, data = _message_data(frame)
                    got.setdefault(wanted[sid]["topic"], data)
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=120)
    assert proc.returncode == 0
    links = [(t["parent_frame_id"], t["child_frame_id"]) for t in json.loads(got["/tf"])["transforms"]]
    chain = ["world", "base", "turret", "boom_root", "boom", "inner_boom", "wrist_pitch", "wrist_yaw", "tool", "payload"]
    assert links == list(zip(chain, chain[1:]))
    frame = ros1.Layout(channels["/can/base/raw"]["schema"]).decode(got["/can/base/raw"])
    assert frame["id"] in {c.frame_id for c in load_protocol().on_bus("base")}


def test_gateway_live_advertises_its_buses_and_stops_cleanly(tmp_path):
    """The daemon with --live on three python-can virtual buses (no plant: nothing arrives): its buses' raw
    and decoded channels are advertised at once, and SIGTERM stops it (safe hold, exit 0) with the server."""
    port = _free_port()
    argv = [str(BIN / "heavylift"), "gateway", "--bus", "base=virtual:live-gw-a", "--bus", "end=virtual:live-gw-b",
            "--bus", "tool=virtual:live-gw-c", "--stats", str(tmp_path / "stats.json"), "--live", str(port)]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        with _connect(port, proc) as ws:
            channels = _advertised(ws, ["/can/base/raw", "/can/end/raw", "/can/tool/raw", "/can/end/FB_DD_J4"])
            assert channels["/can/end/FB_DD_J4"]["schemaName"] == "heavylift_dbc/FB_DD_J4"
    finally:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err[-2000:]
    assert "live view on 127.0.0.1:%d stopped" % port in err
    assert json.loads((tmp_path / "stats.json").read_text())["cycles"] == 0
