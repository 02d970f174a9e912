# Types for the compiled form of watchdog.py (Cython pure-Python mode; see setup.py).

cdef class SetpointWatchdog:
    cdef public object config
    cdef long long _cycles
    cdef double _backstop_s
    cdef public bint armed
    cdef public long long missed
    cdef bint _fresh
    cdef double _last_valid

    cpdef void arm(self, double now)
    cpdef void disarm(self)
    cpdef void setpoint_valid(self, double now)
    cpdef bint on_sync(self)
    cpdef bint check_time(self, double now)
