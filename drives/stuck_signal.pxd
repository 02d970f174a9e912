# Types for the compiled form of stuck_signal.py (Cython pure-Python mode; see setup.py).

from libc cimport math


cdef class StuckSignal:
    cdef readonly int samples
    cdef readonly long long repeats
    cdef double _last

    cpdef void reset(self)
    cpdef bint step(self, double value)
