# Types for the compiled form of force_loop.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math


cdef class ForceLoopOutput:
    cdef readonly double torque
    cdef readonly double reference
    cdef readonly double error
    cdef readonly bint force_limited
    cdef readonly bint torque_limited
    cdef readonly bint rate_limited


cdef class ForceLoop:
    cdef readonly object config
    cdef double _ki
    cdef double _w_ref
    cdef double _max_force
    cdef double _max_torque
    cdef double _max_torque_rate
    cdef double _torque_per_newton
    cdef double _integral_limit
    cdef double _kp
    cdef double _viscous
    cdef bint _filtered
    cdef bint _feedforward
    cdef double _integral
    cdef double _reference
    cdef bint _restart
    cdef double _torque

    cpdef void reset(self, double load_cell_force=*)
    @cython.locals(max_force=cython.double, max_torque=cython.double, force_limited=cython.bint,
                   setpoint=cython.double, alpha=cython.double, error=cython.double, candidate=cython.double,
                   reference_ff=cython.double, force_cmd=cython.double, wanted=cython.double, torque=cython.double,
                   torque_limited=cython.bint, step_max=cython.double, slewed=cython.double, rate_limited=cython.bint,
                   held=cython.double)
    cpdef ForceLoopOutput step(self, double dt, double force_setpoint, double load_cell_force, double velocity=*,
                               double nut_feedforward=*)
