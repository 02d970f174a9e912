# Types for the compiled form of resolved_rate.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math

from heavylift.control.vecmath cimport (clip, copy, dot, invert, limit_norm3, matmul3, matmul3_transposed,
                                        matrix_to_numpy, matvec, read_matrix, read_vector, to_numpy)

cdef double NAN
cdef double INF

@cython.locals(fro=double)
cpdef bint inverse_solve(const double[:] jac, const double[:] twist, double threshold, double[::1] inv,
                         double[::1] work, double[::1] out, Py_ssize_t n) noexcept
@cython.locals(r00=double, r01=double, r02=double, r10=double, r11=double, r12=double, r20=double, r21=double,
               r22=double, cos=double, angle=double, wx=double, wy=double, wz=double, f=double)
cpdef void rotation_log_into(const double[:] r, double[::1] out, Py_ssize_t at) except *
@cython.locals(angle=double, s=double, c=double)
cpdef void rotation_exp_into(double x, double y, double z, double[::1] out) noexcept


cdef class ResolvedRate:
    cdef readonly Py_ssize_t n
    cdef object _kinematics
    cdef object _params
    cdef double[::1] q_des_buffer
    cdef double[::1] qd_des_buffer
    cdef double[::1] _lower
    cdef double[::1] _upper
    cdef double[::1] _qd_max
    cdef double _speed_max, _rate_max, _clik_gain, _max_drift, _damping_max, _singular_threshold
    cdef bint _ref_valid
    cdef double[::1] _ref_pos
    cdef double[::1] _ref_rot
    cdef double _sigma, _damping, _scale
    cdef double[::1] _at_limit
    cdef object _status_jacobian
    cdef bint _status_jacobian_is_full
    cdef double[::1] _full_jacobian
    cdef double[::1] _twist, _command, _error, _qd, _r1, _r2, _inv, _work, _pos, _rot, _jac

    @cython.locals(i=Py_ssize_t)
    cpdef void update_seed(self, const double[:] q_des) noexcept
    @cython.locals(i=Py_ssize_t)
    cpdef void update_hold(self) noexcept
    @cython.locals(i=Py_ssize_t, qd="double[::1]", scale=double, free=double, nxt=double)
    cpdef void update_joint(self, double dt, const double[:] qd_cmd) except *
    @cython.locals(i=Py_ssize_t, v="double[::1]", ref_pos="double[::1]", ref_rot="double[::1]", e="double[::1]",
                   cmd="double[::1]", g=double, scale=double)
    cpdef void update_twist(self, double dt, const double[:] twist, const double[:] pos, const double[:] rot,
                            const double[:] jac) except *
    @cython.locals(n=Py_ssize_t, qd="double[::1]", crossing=bint, i=Py_ssize_t, nxt=double, scale=double)
    cdef void _solve_with_limits(self, double dt, const double[:] jac, const double[:] twist) except *
    cdef void _set_status(self, double sigma, double damping, double scale, object jacobian, bint full_jacobian)
    @cython.locals(i=Py_ssize_t)
    cdef void _integrate(self, double dt, const double[:] qd) noexcept


@cython.locals(ratio=double, r=double, i=Py_ssize_t)
cdef double _common_scale(const double[:] qd, const double[:] qd_max, Py_ssize_t n) noexcept
