# Types for the compiled form of base_motion.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math


cdef class BaseMotion:
    cdef readonly double tilt_roll
    cdef readonly double tilt_pitch
    cdef readonly object lever
    cdef bint _moving
    cdef object _g
    cdef object _w
    cdef object _phi
    cdef object _amp
    cdef object _arg
    cdef object _s

    @cython.locals(roll=cython.double, pitch=cython.double, ax=cython.double, ay=cython.double, az=cython.double,
                   vx=cython.double, vy=cython.double, vz=cython.double, cr=cython.double, sr=cython.double,
                   cp=cython.double, sp=cython.double, y1=cython.double, z1=cython.double)
    cpdef void gravity_into(self, double t, double[::1] out) except *
