"""Operator and sensor inputs on the bus: for any float the produced frame decodes and
its value is within the DBC range (and the configured limit); clamps are counted."""

from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import FUZZ_SETTINGS, check_sensor_node, check_setpoints

DRIVES = ["LA_A", "LA_B", "LA_J3", "DD_J4", "DD_J5", "DD_J6"]
any_float = st.one_of(st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True), st.floats(-1e6, 1e6),
                      st.integers(-(10**400), 10**400))


@FUZZ_SETTINGS
@given(force_limit=st.floats(1.0, 400_000.0), torque_limit=st.floats(1.0, 50_000.0),
       setpoints=st.dictionaries(st.sampled_from(DRIVES), any_float, min_size=1), state_request=st.integers(0, 2))
def test_setpoints_are_always_within_range(force_limit, torque_limit, setpoints, state_request):
    check_setpoints(force_limit, torque_limit, setpoints, state_request)


sensor_floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.floats(-200_000, 200_000),
                          st.floats(-40, 40))


@FUZZ_SETTINGS
@given(kind=st.sampled_from(["imu", "joystick", "ft", "handle"]), values=st.lists(sensor_floats, min_size=6,
                                                                                   max_size=6),
       mode=st.integers(-3, 10), joint_space=st.booleans(), deadman=st.booleans(), estop=st.booleans())
def test_sensor_frames_are_always_within_range(kind, values, mode, joint_space, deadman, estop):
    check_sensor_node(kind, values, (mode, joint_space, deadman, estop))
