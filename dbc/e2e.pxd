# Types for the compiled form of e2e.py (Cython pure-Python mode; see setup.py).

cdef class E2EReceiver:
    cdef public int max_delta
    cdef public int resync_after
    cdef public object last
    cdef int _rejected_in_row
    cdef public long lost

    cpdef object check(self, int counter)
    cpdef void reset(self)


cdef class AliveCounter:
    cdef int _next

    cpdef int next(self)
