# Types for the compiled form of feedforward.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math

cdef double NAN

cdef class AccelerationEstimate:
    cdef readonly Py_ssize_t n
    cdef public double cutoff_hz
    cdef double[::1] qdd_buffer  # the estimate, rad/s^2
    cdef double[::1] _qd_prev
    cdef bint _primed
    cdef double _dt
    cdef double _alpha

    @cython.locals(i=Py_ssize_t)
    cpdef void reset(self)
    @cython.locals(i=Py_ssize_t, alpha=double, raw=double)
    cpdef void update(self, double dt, const double[:] qd_des)
