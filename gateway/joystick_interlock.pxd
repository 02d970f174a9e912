# Types for the compiled form of joystick_interlock.py (Cython pure-Python mode; see setup.py).

cimport cython


cdef class ZeroPositionInterlock:
    cdef readonly double neutral_band
    cdef public bint released
    cdef public bint waiting
    cdef public long long blocked_cycles

    cpdef bint step(self, bint permitted, object axes)
