"""Every (state, event) pair of the drive state machine, table-driven."""
import pytest

from heavylift.dbc.enums import DriveState as S
from heavylift.drives.state_machine import DriveStateMachine, Event as E

R = "refused"
# expected next state for every state x event; R = refused (state unchanged, counted)
EXPECTED = {
    S.DISABLED: {E.CMD_ENABLE: S.ENABLED, E.CMD_DISABLE: S.DISABLED, E.CMD_RESET: S.DISABLED,
                 E.REQ_OPERATE: S.DISABLED, E.REQ_HOLD: S.DISABLED, E.REQ_DISABLE: S.DISABLED,
                 E.ESTOP: S.FAULT, E.WATCHDOG: S.DISABLED, E.SENSOR_FAULT: S.FAULT},
    S.ENABLED: {E.CMD_ENABLE: S.ENABLED, E.CMD_DISABLE: S.DISABLED, E.CMD_RESET: S.ENABLED,
                E.REQ_OPERATE: S.ENABLED, E.REQ_HOLD: S.HOLD, E.REQ_DISABLE: S.DISABLED,
                E.ESTOP: S.FAULT, E.WATCHDOG: S.TIMEOUT, E.SENSOR_FAULT: S.FAULT},
    S.HOLD: {E.CMD_ENABLE: S.ENABLED, E.CMD_DISABLE: S.DISABLED, E.CMD_RESET: S.HOLD,
             E.REQ_OPERATE: S.ENABLED, E.REQ_HOLD: S.HOLD, E.REQ_DISABLE: S.DISABLED,
             E.ESTOP: S.FAULT, E.WATCHDOG: S.TIMEOUT, E.SENSOR_FAULT: S.FAULT},
    S.FAULT: {E.CMD_ENABLE: R, E.CMD_DISABLE: R, E.CMD_RESET: S.DISABLED,
              E.REQ_OPERATE: S.FAULT, E.REQ_HOLD: S.FAULT, E.REQ_DISABLE: S.FAULT,
              E.ESTOP: S.FAULT, E.WATCHDOG: S.FAULT, E.SENSOR_FAULT: S.FAULT},
    S.TIMEOUT: {E.CMD_ENABLE: R, E.CMD_DISABLE: R, E.CMD_RESET: S.DISABLED,
                E.REQ_OPERATE: S.TIMEOUT, E.REQ_HOLD: S.TIMEOUT, E.REQ_DISABLE: S.TIMEOUT,
                E.ESTOP: S.FAULT, E.WATCHDOG: S.TIMEOUT, E.SENSOR_FAULT: S.FAULT},
}


def machine_in(state: S) -> DriveStateMachine:
    m = DriveStateMachine()
    path = {S.DISABLED: [], S.ENABLED: [E.CMD_ENABLE], S.HOLD: [E.CMD_ENABLE, E.REQ_HOLD],
            S.FAULT: [E.ESTOP], S.TIMEOUT: [E.CMD_ENABLE, E.WATCHDOG]}[state]
    for event in path:
        m.handle(event)
    assert m.state is state
    return m


CASES = [(s, e, t) for s, row in EXPECTED.items() for e, t in row.items()]


def test_table_covers_every_pair():
    assert len(CASES) == len(S) * len(E)


@pytest.mark.parametrize("state,event,expected", CASES, ids=[f"{s.name}-{e.name}" for s, e, _ in CASES])
def test_transition(state, event, expected):
    m = machine_in(state)
    outcome = m.handle(event)
    if expected == R:
        assert outcome.refused and m.state is state
    else:
        assert not outcome.refused and m.state is expected


def test_only_reset_clears_latches():
    m = machine_in(S.TIMEOUT)
    assert m.watchdog_latched
    for event in (E.CMD_ENABLE, E.CMD_DISABLE, E.REQ_OPERATE, E.REQ_DISABLE, E.WATCHDOG):
        m.handle(event)
        assert m.state is S.TIMEOUT and m.watchdog_latched
    m.handle(E.CMD_RESET)
    assert m.state is S.DISABLED and not m.watchdog_latched


def test_estop_latches_and_escalates_timeout():
    m = machine_in(S.TIMEOUT)
    m.handle(E.ESTOP)
    assert m.state is S.FAULT and m.estop_latched and m.watchdog_latched
    m.handle(E.CMD_RESET)
    assert m.state is S.DISABLED and not m.estop_latched and not m.watchdog_latched


def test_reset_refused_while_estop_active():
    m = machine_in(S.DISABLED)
    m.estop_active = True
    m.handle(E.ESTOP)
    outcome = m.handle(E.CMD_RESET)
    assert outcome.refused and m.state is S.FAULT and m.estop_latched
    m.estop_active = False
    assert not m.handle(E.CMD_RESET).refused and m.state is S.DISABLED
