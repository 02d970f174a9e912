# Types for the compiled form of direct_drive.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math


cdef class MotorOutput:
    cdef readonly double torque
    cdef readonly double measured_torque
    cdef readonly bint limited


cdef class MotorModel:
    cdef readonly object config
    cdef double _max_torque
    cdef double _time_constant_s
    cdef double _ripple_fraction
    cdef double _ripple_periods
    cdef double _torque

    cpdef void reset(self)
    @cython.locals(max_torque=cython.double, limited=cython.bint, target=cython.double, alpha=cython.double,
                   delivered=cython.double)
    cpdef MotorOutput step(self, double dt, double torque_command, double rotor_angle=*)
