# Types for the compiled form of admittance.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.control.vecmath cimport cross, limit_norm3, matvec3, norm3, read_matrix, read_vector, to_numpy

@cython.locals(norm=double, k=double, i=Py_ssize_t)
cdef void _deadband(double[::1] v, Py_ssize_t at, double width) noexcept


cdef class Admittance:
    cdef double[::1] twist_buffer  # the commanded payload twist [v, w], base frame
    cdef double[::1] _mass
    cdef double[::1] _damping
    cdef double[::1] _wrench
    cdef double[::1] _contact
    cdef object _params
    cdef double _force_deadband
    cdef double _torque_deadband
    cdef double _contact_force_deadband
    cdef double _contact_torque_deadband
    cdef double _max_linear_speed
    cdef double _max_angular_speed

    @cython.locals(i=Py_ssize_t, w="double[::1]", c="double[::1]", v="double[::1]")
    cpdef void update(self, double dt, const double[:] wrench, const double[:] contact) except *


@cython.locals(f0=double, f1=double, f2=double, c0=double, c1=double, c2=double)
cpdef void shift_wrench_into(const double[:] wrench, const double[:] p, Py_ssize_t at_p, const double[:] q,
                             Py_ssize_t at_q, double[::1] out) noexcept
cpdef void rotate_wrench_into(const double[:] r, Py_ssize_t at_r, const double[:] wrench, double[::1] out) noexcept
@cython.locals(m=double, w0=double, w1=double, w2=double, t0=double, t1=double, t2=double, s="const double[:]")
cpdef void contact_wrench_into(const double[:] ft_wrench_world, double payload_mass, const double[:] com,
                               Py_ssize_t at_com, const double[:] ft_point, Py_ssize_t at_ft, const double[:] gravity,
                               double[::1] out) noexcept
