"""HIL: SIGKILL the gateway; every drive latches TIMEOUT within its watchdog time.

The plant runs without a task (the gateway enables the drives and holds). Once
all six drives report ENABLED for a while, the gateway process is killed with
SIGKILL: no safe hold, no disable, its setpoints just stop. The plant keeps
sending SYNC (each cycle now waits --wait wall seconds for setpoints that never
come). From the candump log, per drive: after its last setpoint, its FB_* frame
must report DriveState 4 (TIMEOUT) with FaultWatchdog by the SYNC that counts
the 5th missed cycle (watchdog 5 cycles; the 10 ms backstop never comes first),
and stay there.
"""

from __future__ import annotations

import signal
import time

import pytest

from hil_harness import (BUS_ARGS, Proc, candump_drop_reports, keep_artifacts, check_setup, heavylift_command, read_candump,
                         start_candump, vcan_skip_reason, wait_until)

pytestmark = [pytest.mark.hil, pytest.mark.skipif(vcan_skip_reason() is not None, reason=vcan_skip_reason() or "")]

DRIVES = ("LA_A", "LA_B", "LA_J3", "DD_J4", "DD_J5", "DD_J6")
WATCHDOG_CYCLES = 5
BACKSTOP_CYCLES = 10  # 10 ms at 1 kHz
ENABLED, TIMEOUT = 1, 4
ENABLED_CYCLES_BEFORE_KILL = 20
CYCLES_AFTER_KILL = 15


def _analyse(frames, protocol):
    """Per drive: SYNCs on its bus after its last setpoint until its FB first says TIMEOUT."""
    sync = protocol.by_name("SYNC")
    out = {}
    for d in DRIVES:
        sp, fb = protocol.by_name(f"SP_{d}"), protocol.by_name(f"FB_{d}")
        bus = sp.buses[0]
        on_bus = [f for f in frames if f.bus == bus]
        last_sp = max((i for i, f in enumerate(on_bus) if f.id == sp.frame_id), default=None)
        if last_sp is None:
            out[d] = None
            continue
        syncs, first_timeout, states_after, watchdog_bit = 0, None, [], None
        for f in on_bus[last_sp + 1:]:
            if f.id == sync.frame_id:
                syncs += 1
            elif f.id == fb.frame_id:
                v = fb.decode(f.data)
                states_after.append(v["DriveState"])
                if v["DriveState"] == TIMEOUT and first_timeout is None:
                    first_timeout, watchdog_bit = syncs, v["FaultWatchdog"]
        out[d] = {"syncs_to_timeout": first_timeout, "syncs_after": syncs, "states_after": states_after,
                  "fault_watchdog": watchdog_bit}
    return out


def _enabled_long_enough(dump_path, protocol):
    frames = read_candump(dump_path)
    sync = protocol.by_name("SYNC")
    counts = {d: 0 for d in DRIVES}
    for f in frames:
        if f.id == sync.frame_id:
            continue
        for d in DRIVES:
            fb = protocol.by_name(f"FB_{d}")
            if f.id == fb.frame_id:
                counts[d] = counts[d] + 1 if fb.decode(f.data)["DriveState"] == ENABLED else 0
    return all(n >= ENABLED_CYCLES_BEFORE_KILL for n in counts.values())


def _timed_out_everywhere(dump_path, protocol):
    a = _analyse(read_candump(dump_path), protocol)
    return all(v is not None and v["syncs_after"] >= CYCLES_AFTER_KILL for v in a.values())


def test_sigkill_gateway_drives_latch_timeout_within_watchdog(tmp_path):
    check_setup()
    from heavylift.dbc import load_protocol

    protocol = load_protocol()
    go = tmp_path / "go"
    t0 = time.monotonic()
    candump, dump_path = start_candump(tmp_path)
    gateway = Proc("gateway", heavylift_command("gateway", *BUS_ARGS), tmp_path)
    # --wait 1: after the kill every cycle waits 1 s (wall) for setpoints; a live guest gateway is faster
    plant = Proc("plant", heavylift_command("plant", *BUS_ARGS, "--wait", "1", start_when=go), tmp_path)
    procs = [plant, gateway, candump]
    try:
        gateway.wait_for(r"gateway running on", 900)
        plant.wait_for(r"(plant imported and ready|plant running)", 900)
        go.touch()
        t1 = time.monotonic()
        wait_until(lambda: _enabled_long_enough(dump_path, protocol), 900, "all six drives ENABLED", procs)
        gateway.popen.kill()  # SIGKILL
        assert gateway.popen.wait(60) == -signal.SIGKILL
        t2 = time.monotonic()
        wait_until(lambda: _timed_out_everywhere(dump_path, protocol), 600,
                   f"{CYCLES_AFTER_KILL} SYNC cycles after the gateway's last setpoints", [plant, candump])
        t3 = time.monotonic()
        plant.signal(signal.SIGTERM)
        assert plant.wait(120) == 0, plant.tail()
        candump.signal(signal.SIGTERM)
        assert candump.wait(60) == 0
    finally:
        for p in procs:
            p.stop()
        keep_artifacts(tmp_path, "watchdog")
    print(f"\nHIL watchdog durations (wall): start-up {t1 - t0:.1f} s, to enabled {t2 - t1:.1f} s, "
          f"after kill {t3 - t2:.1f} s, total {time.monotonic() - t0:.1f} s")
    assert not candump_drop_reports(dump_path)
    result = _analyse(read_candump(dump_path), protocol)
    problems = []
    for d, r in result.items():
        if r is None:
            problems.append(f"{d}: never got a setpoint")
            continue
        n = r["syncs_to_timeout"]
        # SYNC 1 after the last setpoint consumes it; SYNCs 2..6 are the 5 missed cycles
        if n is None or n > WATCHDOG_CYCLES + 1:
            problems.append(f"{d}: TIMEOUT after {n} SYNCs (watchdog {WATCHDOG_CYCLES} cycles): {r}")
        elif n > BACKSTOP_CYCLES:
            problems.append(f"{d}: later than the {BACKSTOP_CYCLES}-cycle backstop: {r}")
        if r["fault_watchdog"] != 1:
            problems.append(f"{d}: FaultWatchdog not set with TIMEOUT: {r}")
        states = r["states_after"]
        if TIMEOUT in states and any(s != TIMEOUT for s in states[states.index(TIMEOUT):]):
            problems.append(f"{d}: TIMEOUT did not stay latched: {r['states_after']}")
    assert not problems, "\n".join(problems)
    print("syncs from last setpoint to TIMEOUT:", {d: r["syncs_to_timeout"] for d, r in result.items()})
