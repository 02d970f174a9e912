# Types for the compiled form of encoder_check.py (Cython pure-Python mode; see setup.py).

from libc cimport math
cimport cython


cdef class EncoderCheck:
    cdef readonly object config
    cdef double _tolerance
    cdef double _leak_s
    cdef public double gap
    cdef double _last_position

    cpdef void reset(self)
    @cython.locals(last=cython.double)
    cpdef bint step(self, double dt, double encoder_position, double motor_velocity)
