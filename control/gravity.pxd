# Types for the compiled form of gravity.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math

from heavylift.control.vecmath cimport matvec3, read_matrix, read_vector, to_numpy

cdef double NAN


cdef class LowPass:
    cdef public double cutoff_hz
    cdef readonly Py_ssize_t n
    cdef double[::1] y  # the filtered value (n)
    cdef readonly bint primed  # y holds a value
    cdef double _gain
    cdef double _gain_dt
    cdef double _gain_fc

    @cython.locals(i=Py_ssize_t, gain=double)
    cpdef void update(self, double dt, const double[:] x) except *
    @cython.locals(i=Py_ssize_t)
    cdef void _seed(self, const double[:] x) except *


cdef class AccelGravity:
    cdef readonly LowPass filter
    cdef readonly object imu_rotation
    cdef double[::1] _rotation
    cdef double[::1] _f
    cdef double[::1] g

    @cython.locals(f="double[::1]", i=Py_ssize_t)
    cpdef void update(self, double dt, object specific_force) except *


cdef class GravityCompensation:
    cdef readonly object model
    cdef readonly AccelGravity gravity

    cpdef void update(self, double dt, object specific_force) except *
