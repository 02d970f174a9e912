# Types for the compiled form of inbox.py (Cython pure-Python mode; see setup.py).
cimport cython
from heavylift.gateway.capture.raw_frame cimport flags_of, snapshot

cdef int _FRAME, _FRAME_NS, _TELEMETRY, _UNWRITABLE

cpdef tuple frame_item(object bus, object msg, object timestamp_ns=*)


cdef class Inbox:
    cdef object _queue
    cdef object _append
    cdef readonly Py_ssize_t capacity
    cdef bint _accepting
    cdef object _refused_lock
    cdef readonly long long refused_frames
    cdef readonly long long refused_telemetry

    cdef void _put(self, tuple item)
    cpdef void count_refused(self, long long frames, long long telemetry)
    @cython.locals(n=Py_ssize_t)
    cpdef list take(self, Py_ssize_t limit)
    cpdef void stop_accepting(self)
