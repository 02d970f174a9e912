# Types for the compiled form of sensors.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math


cdef class SensorSample:
    cdef public double t
    cdef readonly object values  # numpy float64 (SAMPLE_SIZE,)


cdef inline double _rint(double x)


cdef class SensorModel:
    cdef readonly object config
    cdef object _rng
    cdef double[::1] _res  # quanta, per raw reading
    cdef double[::1] _sd  # noise standard deviations, per raw reading
    cdef bint _any_noise
    cdef bint _quantise
    cdef double[::1] _noise
    cdef Py_ssize_t _next_noise
    cdef double[::1] _q_prev
    cdef object _t_prev  # float, or None: no reading since reset
    cdef double _dt

    @cython.locals(j=Py_ssize_t, q=cython.double, first=Py_ssize_t)
    cpdef void reset(self, object q_true, object t=*) except *
    cdef Py_ssize_t _draws(self) except -1
    @cython.locals(m=cython.double[::1], k=Py_ssize_t, i=Py_ssize_t, x=cython.double, dt=cython.double,
                   q=cython.double, j=Py_ssize_t, q_at=Py_ssize_t, qd_at=Py_ssize_t)
    cpdef SensorSample measure(self, double t, double[::1] raw, SensorSample out)
