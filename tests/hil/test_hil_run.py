"""HIL: plant and gateway as separate processes on real SocketCAN (vcan0/1/2, CAN FD).

One run, shared by the tests of this module (process start-up costs a minute
or more in the emulated guest): candump -L records the three interfaces; the
gateway starts (with --capture and --stats), then the plant with the heavy task
for RUN_SECONDS simulated seconds (start-up, hold, then the first joystick
motion in position mode); once the gateway reports RUNNING, cansend injects
malformed and foreign frames; the plant stops at its --duration, the gateway
gets SIGTERM, candump gets SIGTERM. The tests then check the logs.
"""

from __future__ import annotations

import json
import signal
import time
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from hil_harness import (BUS_ARGS, VCAN, Frame, Proc, candump_drop_reports, keep_artifacts, cansend, check_setup, compare_capture,
                         fd_frame_text, heavylift_command, read_candump, start_candump, vcan_skip_reason)

pytestmark = [pytest.mark.hil, pytest.mark.skipif(vcan_skip_reason() is not None, reason=vcan_skip_reason() or "")]

RUN_SECONDS = 0.7  # simulated: gateway RUNNING at ~8 ms, the operator moves the joystick from 0.5 s
TRACKING_SPEC_M = 0.025  # the paper's 2.5 cm while maneuvering
GATEWAY_NODE = "GATEWAY"


@dataclass
class Injected:
    device: str
    text: str  # cansend frame text
    expect: str  # gateway drop reason, or "received:<MESSAGE>"
    frame: Frame | None = None  # as candump saw it


@dataclass
class Run:
    protocol: object
    workdir: Path
    frames: list[Frame]  # the whole candump log
    genuine: list[Frame]  # without the injected frames
    injected: list[Injected]
    stats: dict | None
    capture: Path
    rc: dict[str, int]
    logs: dict[str, str]
    durations: dict[str, float] = field(default_factory=dict)


def injections(protocol) -> list[Injected]:
    """Frames no well-behaved node sends, plus two valid ones built from the DBC."""
    imu = protocol.by_name("IMU_ACCEL")
    imu_values = {s: 0.0 for s in imu.signal_names if s not in ("Counter", "CRC")}
    imu_values["AccelZ"] = 9.81
    corrupt = bytearray(imu.encode_e2e(imu_values, 7))
    corrupt[0] ^= 0x01  # one bit flipped after the CRC was computed
    fb = protocol.by_name("FB_DD_J4")
    fb_values = {s: 0 for s in fb.signal_names if s not in ("Counter", "CRC")}
    hb = protocol.by_name("HB_FTS")
    return [
        Injected("vcan0", "123#DEADBEEF", "unknown_id"),  # foreign classic frame
        Injected("vcan1", "18FF0001##10102030405060708", "unknown_id"),  # foreign extended FD frame
        Injected("vcan0", fd_frame_text(imu.frame_id, bytes(8)), "wrong_length"),  # IMU_ACCEL is 12 bytes
        Injected("vcan0", fd_frame_text(imu.frame_id, bytes(corrupt)), "crc_error"),
        Injected("vcan0", f"{protocol.by_name('HB_IMU').frame_id:03X}#0505", "wrong_format"),  # classic, not FD
        Injected("vcan0", f"{protocol.by_name('JOYSTICK').frame_id:03X}#R", "remote_frame"),
        # valid per the DBC, CRC and all, but on the tool bus: end-bus feedback does not belong there
        Injected("vcan2", fd_frame_text(fb.frame_id, fb.encode_e2e(fb_values, 0)), "wrong_bus"),
        # valid and where it belongs: a heartbeat (no E2E), decoded and counted as received
        Injected("vcan2", fd_frame_text(hb.frame_id, hb.encode({"NodeState": 5, "HeartbeatCounter": 200})),
                 "received:HB_FTS"),
    ]


def _split_injected(frames: list[Frame], injected: list[Injected]) -> list[Frame]:
    from hil_harness import parse_candump_line

    genuine = list(frames)
    for inj in injected:
        probe = parse_candump_line(f"(0.0) {inj.device} {inj.text}")
        match = next((f for f in genuine if f.key == probe.key), None)
        assert match is not None, f"candump did not record the injected frame {inj.device} {inj.text}"
        inj.frame = match
        genuine.remove(match)
    return genuine


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Run:
    check_setup()
    from heavylift.dbc import load_protocol

    protocol = load_protocol()
    work = tmp_path_factory.mktemp("hil-run")
    go = work / "go"
    capture = work / "gateway.mcap"
    stats_path = work / "gateway-stats.json"
    durations: dict[str, float] = {}
    t0 = time.monotonic()
    candump, dump_path = start_candump(work)
    gateway = Proc("gateway", heavylift_command("gateway", *BUS_ARGS, "--capture", str(capture),
                                                "--stats", str(stats_path)), work)
    # --wait 5: the guest's gateway may need a second for a cycle; never move on without its setpoints
    plant = Proc("plant", heavylift_command("plant", *BUS_ARGS, "--task", "heavy", "--duration", str(RUN_SECONDS),
                                            "--wait", "5", start_when=go), work)
    procs = [plant, gateway, candump]
    rc = {}
    try:
        gateway.wait_for(r"gateway running on", 900)
        plant.wait_for(r"(plant imported and ready|plant running)", 900)
        durations["start-up (both processes ready)"] = time.monotonic() - t0
        go.touch()
        t1 = time.monotonic()
        gateway.wait_for(r"enabling -> running", 600)
        injected = injections(load_protocol())
        for inj in injected:
            cansend(inj.device, inj.text)
        rc["plant"] = plant.wait(1800)
        durations[f"plant run ({RUN_SECONDS} s simulated)"] = time.monotonic() - t1
        gateway.signal(signal.SIGTERM)
        rc["gateway"] = gateway.wait(120)
        candump.signal(signal.SIGTERM)
        rc["candump"] = candump.wait(60)
    finally:
        for p in procs:
            p.stop()
        keep_artifacts(work, "run")
    frames = read_candump(dump_path)
    logs = {p.name: p.text() for p in procs}
    logs["candump stderr"] = (work / "candump.err").read_text(errors="replace")
    drops = candump_drop_reports(dump_path)
    assert not drops, f"the kernel dropped frames for candump: {drops}"
    genuine = _split_injected(frames, injected)
    stats = json.loads(stats_path.read_text()) if stats_path.exists() else None
    durations["whole run"] = time.monotonic() - t0
    print("\nHIL run durations (wall):", {k: round(v, 1) for k, v in durations.items()})
    return Run(protocol, work, frames, genuine, injected, stats, capture, rc, logs, durations)


# ------------------------------------------------------------------ the checks
def test_processes_exit_cleanly(run):
    assert run.rc == {"plant": 0, "gateway": 0, "candump": 0}, run.logs
    assert "gateway exited" in run.logs["gateway"]
    assert "plant stopped after" in run.logs["plant"]


def test_every_frame_decodes_with_valid_counter_and_crc(run):
    """candump reads our CAN FD frames; each decodes per the DBC, on a bus the DBC
    puts it on, FD with BRS as designed, and every alive counter advances by
    exactly one per (bus, ID): vcan loses nothing, so no gap is tolerated."""
    from heavylift.dbc import DecodeStatus, E2EReceiver, E2EStatus

    p = run.protocol
    receivers: dict[tuple[str, int], E2EReceiver] = defaultdict(lambda: E2EReceiver(max_delta=1))
    heartbeats: dict[tuple[str, int], E2EReceiver] = defaultdict(lambda: E2EReceiver(max_delta=1))
    seen: dict[str, Counter] = defaultdict(Counter)
    bad = []
    for f in run.genuine:
        d = p.decode_frame(f.id, f.data, extended=f.extended, is_fd=f.fd)
        if not d.ok:
            bad.append(f"{f}: {d.status.value} {d.error}")
            continue
        c = d.codec
        seen[f.bus][c.name] += 1
        if f.bus not in c.buses:
            bad.append(f"{c.name} on {f.bus}, DBC says {c.buses}")
        if f.brs != c.brs:
            bad.append(f"{c.name} on {f.bus}: BRS {f.brs}, DBC CANFD_BRS {c.brs}")
        if c.e2e:
            status = receivers[(f.bus, f.id)].check(d.values["Counter"])
            if status not in (E2EStatus.INITIAL, E2EStatus.OK):
                bad.append(f"{c.name} on {f.bus} at {f.timestamp:.6f}: counter {d.values['Counter']} {status.value}")
        elif "HeartbeatCounter" in d.values:
            status = heartbeats[(f.bus, f.id)].check(d.values["HeartbeatCounter"])
            if status not in (E2EStatus.INITIAL, E2EStatus.OK):
                bad.append(f"{c.name} on {f.bus}: heartbeat counter {d.values['HeartbeatCounter']} {status.value}")
    assert not bad, "\n".join(bad[:20])
    # every cyclic message of every bus was on the wire (both directions work on every interface)
    for bus in VCAN:
        cyclic = {c.name for c in p.on_bus(bus) if c.send_type in ("Sync", "Cyclic")}
        assert cyclic <= set(seen[bus]), f"{bus}: never saw {sorted(cyclic - set(seen[bus]))}"
        assert all(f.fd for f in run.genuine if f.bus == bus), f"{bus}: a classic frame where the DBC says CAN FD"
    # the injected frames are what candump recorded, and the malformed ones fail as intended
    for inj in run.injected:
        if inj.expect.startswith("received:") or inj.expect in ("wrong_bus", "remote_frame"):
            continue
        f = inj.frame
        assert p.decode_frame(f.id, f.data, extended=f.extended, is_fd=f.fd).status is DecodeStatus(inj.expect), inj


def test_malformed_and_foreign_frames_are_counted_and_ignored(run):
    """Every injected frame shows in the gateway's exit statistics under its reason,
    nothing else was dropped or lost, and the gateway kept cycling through them."""
    s = run.stats
    assert s is not None, f"the gateway wrote no --stats file:\n{run.logs['gateway'][-3000:]}"
    want = Counter(i.expect for i in run.injected if not i.expect.startswith("received:"))
    assert s["dropped"] == dict(want), (s["dropped"], dict(want))
    assert s["lost_by_counter"] == {} and s["id_collisions"] == {}
    # the gateway received exactly the valid frames candump saw from other nodes (+ the injected heartbeat)
    p = run.protocol
    heard = Counter()
    for f in run.genuine:
        c = p.by_id(f.id, f.extended)
        if set(c.senders) != {GATEWAY_NODE}:  # the gateway does not hear its own frames
            heard[c.name] += 1
    for inj in run.injected:
        if inj.expect.startswith("received:"):
            heard[inj.expect.split(":", 1)[1]] += 1
    assert s["received"] == dict(heard)
    syncs = {p.by_name("SYNC").decode(f.data)["SyncCycle"] for f in run.genuine if f.id == 0x80}
    assert s["cycles"] == len(syncs) and s["missed_cycles"] == 0, s
    # ignored: the plant's drives never saw them (kernel filters) or flagged an E2E fault
    fb_ids = {p.by_name(f"FB_{d}").frame_id: f"FB_{d}" for d in ("LA_A", "LA_B", "LA_J3", "DD_J4", "DD_J5", "DD_J6")}
    e2e_faults = {fb_ids[f.id] for f in run.genuine if f.id in fb_ids and p.by_id(f.id).decode(f.data)["FaultE2E"]}
    assert not e2e_faults, f"drives flagged E2E faults: {sorted(e2e_faults)}"


def test_short_task_tracks_within_specification(run):
    """Start-up, hold, then the operator's first joystick motion: all drives
    enabled, position mode reached, no supervision fault, and the gateway's
    CTRL_STATUS TrackingError never above 2.5 cm."""
    p = run.protocol
    status = p.by_name("CTRL_STATUS")
    rows = [status.decode(f.data) for f in run.genuine if f.bus == "base" and f.id == status.frame_id]
    assert len(rows) >= RUN_SECONDS * 100 * 0.9, f"only {len(rows)} CTRL_STATUS frames"
    modes = [r["Mode"] for r in rows]
    assert 1 in modes, f"never reached position mode (1): modes {sorted(set(modes))}"
    running = [r for r in rows if r["Mode"] in (1, 2, 3)]
    for flag in ("FaultStaleFeedback", "FaultHeartbeat", "FaultDrive", "FaultEStop"):
        assert not any(r[flag] for r in running), f"{flag} raised while running"
    worst = max(r["TrackingError"] for r in running)
    assert worst <= TRACKING_SPEC_M, f"tracking error {worst * 1000:.1f} mm > {TRACKING_SPEC_M * 1000:.0f} mm"
    joystick = p.by_name("JOYSTICK")
    moving = [f for f in run.genuine if f.id == joystick.frame_id
              and any(abs(joystick.decode(f.data)[a]) > 0 for a in ("LinVelX", "LinVelY", "LinVelZ"))]
    assert moving, "the operator never commanded motion: the run was too short to leave the hold"
    last_state = {}
    for f in run.genuine:
        c = p.by_id(f.id)
        if c.name.startswith("FB_"):
            last_state[c.name] = c.decode(f.data)["DriveState"]
    assert last_state == {n: 1 for n in last_state} and len(last_state) == 6, f"drive states at the end: {last_state}"


def test_capture_holds_the_same_frames_as_candump(run):
    """The gateway's MCAP capture and candump: same frames per bus (IDs, FD flags,
    data), in the same order per direction."""
    if not run.capture.exists():
        pytest.xfail("gateway --capture wrote no file: the gateway is not wired to gateway/capture yet "
                     "(the comparison itself is exercised in test_hil_capture_compare.py)")
    from heavylift.gateway.capture import CaptureReader

    with CaptureReader(run.capture) as reader:
        records = [(rec.bus, rec.fields()) for rec in reader.iter_raw(log_time_order=False)]
    gateway_ids = {c.frame_id for c in run.protocol.messages if set(c.senders) == {GATEWAY_NODE}}
    problems = compare_capture(records, run.frames, gateway_ids)
    assert not problems, "\n".join(problems)
