# Types for the compiled form of supervision.py (Cython pure-Python mode; see setup.py).

cimport cython


cdef class SupervisorOutputs:
    cdef readonly object phase
    cdef readonly object mode
    cdef readonly object state_request
    cdef readonly tuple drive_commands
    cdef readonly frozenset faults
    cdef readonly tuple events
    cdef readonly tuple warnings


cdef class Supervisor:
    cdef public dict drive_buses
    cdef public double hold_before_disable_s
    cdef public double startup_timeout_s
    cdef public double recovery_s
    cdef public double command_retry_s
    cdef public object phase
    cdef public object mode
    cdef public bint estop_latched
    cdef public double stable_s
    cdef public bint shutting_down
    cdef double _since
    cdef object _comms_ok_since
    cdef double _held_since
    cdef object _running_since
    cdef double _backoff
    cdef int _recoveries
    cdef dict _last_command
    cdef bint _operator_asked
    cdef list _pending_events
    cdef int _startup_reported

    @cython.locals(events=list, comms_ok=bint, commands=list)
    cpdef SupervisorOutputs step(self, object inp)
    cdef tuple _startup_warning(self, object inp)
    cdef set _faults(self, object inp)
    cdef bint _all_enabled(self, object inp)
    cdef bint _any_drive_faulted(self, object inp)
    cdef void _enter(self, object phase, double now, list events, object faults=*)
    cdef bint _may_recover(self, object inp)
    cdef void _follow_operator(self, object request, list events)
    @cython.locals(commands=list, used=set)
    cdef list _send_once_per_bus(self, double now, dict wanted)
    @cython.locals(wanted=dict)
    cdef list _enable_commands(self, object inp)
    cdef list _disable_commands(self, object inp)
