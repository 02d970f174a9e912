"""Invariants of the medium under random traffic from several nodes."""

from can import Message
from hypothesis import given, settings
from hypothesis import strategies as st

from heavylift.virtual_bus.frame import priority_of
from heavylift.virtual_bus.medium import Medium

submission = st.tuples(
    st.integers(0, 3),  # node
    st.integers(0, 0x7FF),  # identifier
    st.booleans(),  # extended
    st.integers(0, 8),  # length
    st.integers(0, 400),  # submit time in microseconds
)


@settings(max_examples=150, deadline=None)
@given(st.lists(submission, min_size=1, max_size=40), st.booleans())
def test_random_traffic_obeys_can_arbitration(submissions, run_in_steps):
    bus = Medium()
    nodes = [bus.attach(f"n{i}") for i in range(4)]
    listener = bus.attach("listener")
    records = []
    bus.add_monitor(records.append)
    # submit in time order, as nodes do, each frame tagged with a sequence number
    ordered = sorted(enumerate(submissions), key=lambda item: item[1][4])
    for seq, (node, ident, extended, length, micros) in ordered:
        t = micros * 1e-6
        # stop just short of t: arbitration at t is decided only after everything
        # submitted at t is queued (a frame submitted after run_until(t) is "too late")
        if t - 1e-9 > bus.now:
            bus.run_until(t - 1e-9)
        arbitration_id = (ident << 18 | seq) if extended else ident
        data = seq.to_bytes(2, "little")[: max(length, 0)] + bytes(max(0, length - 2))
        bus.submit(nodes[node], Message(arbitration_id=arbitration_id, is_extended_id=extended, data=data), t)
    if run_in_steps:
        while (t := bus.next_event_time()) is not None:
            bus.run_until(t)
    else:
        bus.run_until(1.0)

    assert len(records) == len(submissions)  # every frame exactly once
    assert len(listener.rx) == len(submissions)
    for previous, record in zip(records, records[1:]):
        assert record.start_time >= previous.end_time - 1e-12  # one frame at a time
    for record in records:
        assert record.start_time >= record.submit_time - 1e-12
    # FIFO per node
    by_node = {}
    for record in records:
        by_node.setdefault(record.sender, []).append(record.submit_time)
    assert all(times == sorted(times) for times in by_node.values())
    # the winner of each idle bus had the lowest arbitration field among the heads ready then
    for index, record in enumerate(records):
        waiting = [r for r in records[index:] if r.submit_time <= record.start_time + 1e-12]
        heads = {}
        for r in waiting:  # the first waiting frame of each node is its head
            heads.setdefault(r.sender, r)
        winner = priority_of(record.arbitration_id, record.is_extended_id, False)
        assert winner == min(priority_of(r.arbitration_id, r.is_extended_id, False) for r in heads.values())
    # receive timestamps are end-of-frame times, in bus order
    assert [m.timestamp for m in listener.rx] == [r.end_time for r in records]
