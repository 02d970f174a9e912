# Types for the compiled form of node.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math

from heavylift.drives.heartbeat cimport Heartbeat
from heavylift.drives.io cimport ActuatorCommand, DriveSensors
from heavylift.drives.reception cimport FrameGate, Received
from heavylift.drives.safe_action cimport PositionHold
from heavylift.drives.state_machine cimport DriveStateMachine
from heavylift.drives.watchdog cimport SetpointWatchdog


cdef class DriveNode:
    cdef readonly str name
    cdef readonly str setpoint_signal
    cdef readonly object reference_signal  # str, or None: this kind takes no motion reference
    cdef readonly str effort_signal
    cdef readonly object node_config
    cdef bint _brakes
    cdef readonly object diagnostics
    cdef readonly DriveStateMachine machine
    cdef readonly SetpointWatchdog watchdog
    cdef FrameGate _gate
    cdef tuple _fb_names
    cdef int _fb_id
    cdef object _fb_encode
    cdef double _position_min
    cdef double _position_max
    cdef double _velocity_min
    cdef double _velocity_max
    cdef double _effort_min
    cdef double _effort_max
    cdef int _fb_counter
    cdef Heartbeat _heartbeat
    cdef readonly PositionHold _hold
    cdef public object pending_setpoint  # float, or None
    cdef public object setpoint  # float, or None
    cdef public double pending_reference
    cdef public double reference
    cdef public object sync_cycle  # int, or None before the first SYNC
    cdef DriveSensors _sensors  # or None before the first sample
    cdef object _last_step  # float, or None before the first control step
    cdef bint _following
    cdef bint _flag_e2e
    cdef bint _flag_overload
    cdef bint _flag_rate
    cdef bint _flag_range
    cdef long long _rejected_seen

    cpdef void _event(self, double now, object event)
    cpdef list poll(self, double now)
    cpdef list on_frame(self, double now, object frame_id, object data, object sensors=*, object is_fd=*)
    cdef list _dispatch(self, double now, Received rx, object sensors)
    cdef list _on_sync(self, double now, object cycle, object sensors)
    cdef double _clamped(self, double value, double minimum, double maximum)
    cpdef double measured_effort(self) except? -1.0
    @cython.locals(position=cython.double, velocity=cython.double, effort=cython.double, m=DriveStateMachine,
                   s=DriveSensors)
    cdef tuple _feedback_signals(self)
    cpdef object feedback_frame(self)
    cpdef ActuatorCommand control_step(self, double now, object sensors)
    @cython.locals(dt=cython.double)
    cdef double _begin_step(self, double now, DriveSensors sensors) except? -1.0
    cdef tuple _safe_effort(self, double position, double velocity, double bias)
    cdef bint _start_following(self)
