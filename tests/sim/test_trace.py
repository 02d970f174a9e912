"""The runner's Trace: preallocated arrays written by index, read as the rows so far."""

import numpy as np

from heavylift.virtual_bus.rig.runner import Trace, maneuver_errors


def _row(trace: Trace, k: int, mode: str = "position") -> None:
    v = np.arange(6.0) + k
    trace.append(k * 1e-3, mode, 0.1 * k, payload=v[:3], q=v, q_des=v + 1, qd=v + 2, a_hat=v[:4], motor_torque=v + 3,
                 friction_true=v[3:])


def test_rows_read_back_as_written_and_the_row_is_copied_in():
    trace = Trace()
    trace.reserve(3)
    v = np.zeros(6)
    trace.append(0.0, "position", 0.5, payload=v[:3], q=v, q_des=v, qd=v, a_hat=v[:4], motor_torque=v, friction_true=v[3:])
    v[:] = 7.0  # the caller's array changes afterwards: the trace keeps the value it had
    _row(trace, 1, "hold")
    assert len(trace) == 2
    assert trace.t.tolist() == [0.0, 1e-3] and trace.mode.tolist() == ["position", "hold"]
    assert trace.tracking_error.tolist() == [0.5, 0.1]
    assert trace.q.shape == (2, 6) and trace.a_hat.shape == (2, 4) and trace.payload.shape == (2, 3)
    assert trace.q[0].tolist() == [0.0] * 6 and trace.q_des[1].tolist() == (np.arange(6.0) + 2).tolist()


def test_a_run_past_its_reservation_grows_and_keeps_every_row():
    trace = Trace()
    trace.reserve(2)
    for k in range(150):
        _row(trace, k)
    assert len(trace) == 150
    assert trace.t.tolist() == [k * 1e-3 for k in range(150)]
    assert trace.motor_torque[:, 0].tolist() == [k + 3.0 for k in range(150)]


def test_arrays_are_copies_with_mode_as_str_and_feed_the_maneuver_errors():
    trace = Trace(4)
    for k, mode in enumerate(["position", "hold", "position"]):
        _row(trace, k, mode)
    arrays = trace.arrays()
    assert set(arrays) == set(Trace.FIELDS)
    assert arrays["mode"].dtype.kind == "U" and arrays["mode"].tolist() == ["position", "hold", "position"]
    arrays["t"][0] = 99.0
    assert trace.t[0] == 0.0
    worst, rms = maneuver_errors(trace)
    assert worst == 0.2 and rms == float(np.sqrt(np.mean(np.array([0.0, 0.2]) ** 2)))


def test_an_empty_trace_has_no_maneuver_errors():
    worst, rms = maneuver_errors(Trace())
    assert np.isnan(worst) and np.isnan(rms)
