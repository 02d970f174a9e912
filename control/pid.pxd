# Types for the compiled form of pid.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math

from heavylift.control.vecmath cimport clip, read_vector, to_numpy

cdef double NAN


cdef class JointPid:
    cdef readonly Py_ssize_t n
    cdef double[::1] _integral
    cdef double[::1] _qd_filtered
    cdef bint _filtering
    cdef double[::1] _kp
    cdef double[::1] _ki
    cdef double[::1] _kd
    cdef double[::1] _bound
    cdef object _gains
    cdef double _weight
    cdef bint _filtered
    cdef double _alpha_dt
    cdef double _alpha

    @cython.locals(i=Py_ssize_t)
    cpdef void _use_gains(self, object gains) except *
    @cython.locals(i=Py_ssize_t, torque=double)
    cpdef void set_gains(self, object gains) except *
    @cython.locals(i=Py_ssize_t)
    cpdef void reset(self)
    @cython.locals(i=Py_ssize_t, filtering=bint, alpha=double, weight=double, error=double, f=double, velocity=double,
                   increment=double, c=double, s=double)
    cpdef void update(self, double dt, const double[:] q_des, const double[:] q, const double[:] qd,
                      const double[:] qd_des, const double[:] saturated, double[::1] out) except *
