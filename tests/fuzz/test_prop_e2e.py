"""E2E alive counter: accepted exactly when the counter advanced 1..max_delta; a
repeated frame never moves the reference; never raises."""

from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import FUZZ_SETTINGS
from heavylift.dbc import AliveCounter, E2EReceiver, E2EStatus


@FUZZ_SETTINGS
@given(st.integers(1, 127), st.integers(1, 5), st.lists(st.integers(0, 255), max_size=50))
def test_receiver_accepts_exactly_forward_steps(max_delta, resync_after, counters):
    rx = E2EReceiver(max_delta=max_delta, resync_after=resync_after)
    for c in counters:
        last = rx.last
        status = rx.check(c)
        assert isinstance(status, E2EStatus)
        if last is None:
            assert status is E2EStatus.INITIAL and rx.last == c
            continue
        delta = (c - last) & 0xFF
        assert status.accepted == (1 <= delta <= max_delta)
        if status.accepted:
            assert rx.last == c
        elif rx.last != last:
            assert rx.last == c  # only a resync moves the reference, and only to the sender's counter


@FUZZ_SETTINGS
@given(st.integers(), st.integers(1, 600))
def test_alive_counter_wraps(start, n):
    tx = AliveCounter(start)
    rx = E2EReceiver()
    seen = [tx.next() for _ in range(n)]
    assert all(0 <= c <= 255 for c in seen)
    assert [rx.check(c) for c in seen][1:] == [E2EStatus.OK] * (n - 1)
