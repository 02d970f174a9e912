# Types for the compiled form of sensor_nodes.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.dbc.e2e cimport AliveCounter


cdef class _Node:
    cdef readonly object codec
    cdef readonly str bus
    cdef int _frame_id
    cdef AliveCounter _counter
    cdef object _hb
    cdef int _hb_counter
    cdef double _hb_period
    cdef double _hb_next
    cdef bint _booted
    cdef double[::1] _lo
    cdef double[::1] _hi
    cdef bint _has_status
    cdef object _encode
    cdef public object status  # a SensorStatus
    cdef public long long saturated

    @cython.locals(saturated=cython.bint, i=Py_ssize_t, v=cython.double, lo=cython.double, hi=cython.double)
    cdef object _frame(self, list values)
    cpdef list heartbeats(self, double now)


cdef class WrenchNode(_Node):
    @cython.locals(i=Py_ssize_t)
    cpdef tuple frame(self, object wrench)


cdef class AccelerometerNode(_Node):
    @cython.locals(i=Py_ssize_t)
    cpdef tuple frame(self, object accel)


cdef class JoystickNode(_Node):
    pass


cdef class SyncMaster:
    cdef readonly object codec
    cdef object _encode
    cdef _HeartbeatOnly _heartbeat

    cpdef list frames(self, object cycle)
    cpdef list heartbeats(self, double now)


cdef class _HeartbeatOnly(_Node):
    pass


@cython.locals(i=Py_ssize_t, w=cython.double[::1])
cpdef void rotate_into(double[::1] rotation, double[::1] wrench_world, double[::1] out)
