# Types for the compiled form of screw_friction.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math


cdef class ScrewFriction:
    cdef readonly object config
    cdef double _adaptation_time_s
    cdef double _learn_speed
    cdef double _rest_speed
    cdef double _reference_speed
    cdef double _force_scale
    cdef double _speed_scale
    cdef double _max_level
    cdef double _residual_limit_n
    cdef double _regressor_limit
    cdef double _breakaway_ratio
    cdef double _centring_time_s
    cdef public double c0
    cdef public double c1
    cdef public double cv
    cdef bint _centred
    cdef double _load_centre
    cdef double _speed_centre

    cpdef double level(self, double load_cell_force)
    @cython.locals(alpha=cython.double, fc=cython.double, vc=cython.double, s=cython.double, gain=cython.double,
                   mean_level=cython.double, bound=cython.double, load_x=cython.double, speed_x=cython.double)
    cdef void _learn(self, double dt, double velocity, double speed, double load, double residual)
    @cython.locals(speed=cython.double, level=cython.double, sliding=cython.double, at_rest=cython.double,
                   intended=cython.double, direction=cython.double)
    cpdef double step(self, double dt, double velocity, double velocity_ref, double load_cell_force,
                      double integral_force, bint learning=*)
