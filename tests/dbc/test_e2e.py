from heavylift.dbc import AliveCounter, E2EReceiver, E2EStatus


def test_counter_sequence_and_gaps():
    rx = E2EReceiver(max_delta=3)
    assert rx.check(10) is E2EStatus.INITIAL
    assert rx.check(11) is E2EStatus.OK
    assert rx.check(13) is E2EStatus.OK_SOME_LOST and rx.lost == 1
    assert rx.check(13) is E2EStatus.REPEATED
    assert rx.check(12) is E2EStatus.WRONG_SEQUENCE  # replay of an older frame
    assert rx.check(14) is E2EStatus.OK


def test_wraps_modulo_256():
    rx = E2EReceiver()
    rx.check(255)
    assert rx.check(0) is E2EStatus.OK


def test_repeated_frames_never_move_the_reference():
    rx = E2EReceiver(resync_after=3)
    rx.check(5)
    for _ in range(10):
        assert rx.check(5) is E2EStatus.REPEATED
        assert not E2EStatus.REPEATED.accepted
    assert rx.check(6) is E2EStatus.OK


def test_resynchronises_to_a_restarted_sender():
    rx = E2EReceiver(max_delta=3, resync_after=3)
    rx.check(100)
    assert [rx.check(c) for c in (0, 1, 2)] == [E2EStatus.WRONG_SEQUENCE] * 3
    assert rx.check(3) is E2EStatus.OK


def test_alive_counter_wraps():
    c = AliveCounter(254)
    assert [c.next() for _ in range(4)] == [254, 255, 0, 1]
