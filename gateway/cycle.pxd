# Types for the compiled form of cycle.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.gateway.frames cimport FrameBuilder
from heavylift.gateway.inputs cimport Field, InputStore, Latest
from heavylift.gateway.joystick_interlock cimport ZeroPositionInterlock
from heavylift.gateway.supervision cimport Supervisor, SupervisorOutputs


cdef class CycleResult:
    cdef readonly list frames
    cdef readonly SupervisorOutputs supervisor
    cdef readonly object commands
    cdef readonly object measurements


cdef class GatewayCycle:
    cdef dict __dict__  # the rest, and instrumentation: a benchmark may wrap on_frame or run_cycle per instance
    cdef readonly double rate_hz
    cdef readonly InputStore store
    cdef readonly Supervisor supervisor
    cdef readonly FrameBuilder frames
    cdef public object cycle
    cdef public bint stop_requested
    cdef public ZeroPositionInterlock interlock
    cdef long long _heartbeat_cycles, _stale_cycles, _joystick_max_age
    cdef bint _estop_frame, _estop_relayed
    cdef list _node_names, _heartbeats, _drive_names, _feedback, _drive_state
    cdef list _measured, _ft_fields, _handle_fields, _axes, _joystick_buttons
    cdef Latest _imu, _joystick, _handle, _ft, _sync, _estop
    cdef Field _sync_cycle, _estop_active
    cdef object _inputs

    @cython.locals(latest=Latest, number="long long")
    cpdef object on_frame(self, str bus, double timestamp, object frame_id, object data, int flags)
    @cython.locals(joystick=bint, pressed=bint, heartbeat=Latest, feedback=Latest, state=Field, imu=Latest,
                   complete=bint, alive=dict, states=dict, fresh=dict, sup=SupervisorOutputs, frames=list,
                   estop_button=Field, mode_request=Field, state_request=int, stale="long long")
    cpdef CycleResult run_cycle(self, long long number)
    @cython.locals(ft_fresh=bint, handle_fresh=bint, k=Py_ssize_t, signal=Field, out="double[::1]",
                   control_space=Field, deadman_button=Field, deadman=bint, stale="long long")
    cpdef object _build_measurements(self, long long number, SupervisorOutputs sup, bint joystick)
