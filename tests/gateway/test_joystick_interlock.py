"""The joystick's zero-position interlock: motion resumes only from a lever seen at neutral."""

import pytest

from heavylift.gateway.joystick_interlock import NEUTRAL_BAND, ZeroPositionInterlock

DEFLECTED = (0.12, 0.0, -0.03, 0.0, 0.02, 0.0)  # mid-maneuver: m/s, rad/s
NEUTRAL = (0.0,) * 6


def test_a_lever_held_over_when_motion_becomes_permitted_is_refused_until_it_returns_to_neutral():
    lock = ZeroPositionInterlock()
    assert not lock.step(True, DEFLECTED) and lock.waiting
    assert not lock.step(True, DEFLECTED)
    assert lock.blocked_cycles == 2
    assert lock.step(True, NEUTRAL) and not lock.waiting
    assert lock.step(True, DEFLECTED)  # released: the operator's next move is obeyed


@pytest.mark.parametrize("axis", range(6))
def test_every_axis_counts_and_the_band_is_inclusive(axis):
    lock = ZeroPositionInterlock()
    over = [0.0] * 6
    over[axis] = -1.01 * NEUTRAL_BAND
    assert not lock.step(True, over)
    at_edge = [0.0] * 6
    at_edge[axis] = NEUTRAL_BAND
    assert lock.step(True, at_edge)


@pytest.mark.parametrize("interruption", ["not permitted", "no joystick"])
def test_any_interruption_rearms_it(interruption):
    lock = ZeroPositionInterlock()
    assert lock.step(True, NEUTRAL)
    if interruption == "not permitted":  # safe hold, another mode, the deadman let go
        assert not lock.step(False, DEFLECTED)
    else:  # the joystick's frames went stale
        assert not lock.step(True, None)
    assert not lock.waiting  # not permitted is not waiting: nothing is being refused
    assert not lock.step(True, DEFLECTED) and lock.waiting
    assert lock.step(True, NEUTRAL)


def test_the_band_must_be_positive():
    with pytest.raises(ValueError, match="neutral_band must be > 0"):
        ZeroPositionInterlock(0.0)
