# Types for the compiled form of actuators.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math

from heavylift.control.vecmath cimport matrix_to_numpy, read_matrix, read_vector, to_numpy

cdef double INF


cdef class BaseActuators:
    cdef readonly object model
    cdef public double max_condition
    cdef readonly tuple boom_frames
    cdef object _base_points
    cdef double[::1] _base  # the two base sites, base frame
    cdef object _boom_ids
    cdef Py_ssize_t _c1, _c2  # the pair's joints in the model's joint order

    cpdef void moment_arms_into(self, const double[:] positions, Py_ssize_t at_a, Py_ssize_t at_b,
                                const double[:] jacobians, Py_ssize_t jac_a, Py_ssize_t jac_b, Py_ssize_t n,
                                double[::1] arms) noexcept
    @cython.locals(d0=double, d1=double, d2=double, length=double, u0=double, u1=double, u2=double,
                   c1=Py_ssize_t, c2=Py_ssize_t)
    cdef void _arm_row(self, Py_ssize_t i, const double[:] boom, Py_ssize_t at_p, const double[:] jac, Py_ssize_t at_j,
                       Py_ssize_t n, double[::1] arms) noexcept
    @cython.locals(a00=double, a01=double, a10=double, a11=double, det=double, fro2=double, disc=double,
                   smax2=double, cond=double)
    cdef void _check(self, const double[:] arms) except *
    @cython.locals(a00=double, a01=double, a10=double, a11=double, t1=double, t2=double, det=double)
    cpdef void setpoints_into(self, const double[:] joint_torque, const double[:] arms, double[::1] out) except *
    @cython.locals(v1=double, v2=double)
    cpdef void stroke_rates_into(self, const double[:] qd, const double[:] arms, double[::1] out) noexcept
    @cython.locals(f1=double, f2=double)
    cpdef void joint_torques_into(self, const double[:] forces, const double[:] arms, double[::1] out) noexcept
