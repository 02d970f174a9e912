# Types for the compiled form of reception.py (Cython pure-Python mode; see setup.py).

from heavylift.dbc.e2e cimport E2EReceiver


cdef class Received:
    cdef readonly str kind
    cdef readonly object values  # dict of the decoded signals


cdef class _Stream:
    cdef readonly str kind
    cdef readonly str name
    cdef readonly Py_ssize_t length
    cdef readonly bint is_fd
    cdef readonly bint e2e
    cdef readonly object crc_ok
    cdef readonly object decode
    cdef readonly E2EReceiver counter


cdef class FrameGate:
    cdef object _protocol
    cdef object _diag
    cdef dict _kinds
    cdef dict _counters
    cdef dict _streams
    cdef int _max_delta
    cdef public long long rejections

    cpdef void reset_counters(self)
    cdef void _reject(self, object message, object reason)
    cpdef Received receive(self, object frame_id, object data, object is_fd=*)


cpdef bint _values_ok(str kind, object values)
