# Types for the compiled form of vecmath.py (Cython pure-Python mode; see setup.py).
# libc's math is the libm behind Python's math module (the same bits); it raises no
# domain errors, and no argument here is outside the domain.

cimport cython
from libc cimport math

@cython.locals(view="double[::1]", i=Py_ssize_t)
cpdef object to_numpy(const double[:] buf, Py_ssize_t at, Py_ssize_t n)
cpdef object matrix_to_numpy(const double[:] buf, Py_ssize_t rows, Py_ssize_t cols)
@cython.locals(v="const double[:]", i=Py_ssize_t)
cpdef bint read_vector(object src, double[::1] buf, Py_ssize_t n) except -1
@cython.locals(m="const double[:, :]", i=Py_ssize_t, j=Py_ssize_t)
cpdef void read_matrix(object src, double[::1] buf, Py_ssize_t rows, Py_ssize_t cols) except *
@cython.locals(i=Py_ssize_t)
cpdef void copy(const double[:] src, Py_ssize_t at, double[::1] dst, Py_ssize_t to, Py_ssize_t n) noexcept
@cython.locals(s=double, k=Py_ssize_t)
cpdef double dot(const double[:] a, Py_ssize_t at_a, const double[:] b, Py_ssize_t at_b, Py_ssize_t n) noexcept
cpdef double norm3(const double[:] a, Py_ssize_t at) noexcept
@cython.locals(norm=double, k=double, i=Py_ssize_t)
cpdef void limit_norm3(double[::1] v, Py_ssize_t at, double limit) noexcept
cpdef double clip(double x, double lo, double hi) noexcept
cpdef (double, double, double) cross(double a0, double a1, double a2, double b0, double b1, double b2) noexcept
@cython.locals(x0=double, x1=double, x2=double, i=Py_ssize_t, k=Py_ssize_t)
cpdef void matvec3(const double[:] r, Py_ssize_t at_r, const double[:] x, Py_ssize_t at_x, double[::1] out,
                   Py_ssize_t at_out) noexcept
@cython.locals(i=Py_ssize_t, j=Py_ssize_t)
cpdef void matmul3(const double[:] a, const double[:] b, double[::1] out) noexcept
@cython.locals(i=Py_ssize_t, j=Py_ssize_t)
cpdef void matmul3_transposed(const double[:] a, const double[:] b, double[::1] out) noexcept
@cython.locals(i=Py_ssize_t)
cpdef void matvec(const double[:] m, const double[:] x, double[::1] out, Py_ssize_t rows, Py_ssize_t cols) noexcept
@cython.locals(k=Py_ssize_t, i=Py_ssize_t, j=Py_ssize_t, r=Py_ssize_t, col=Py_ssize_t, pivot=Py_ssize_t,
               best=double, v=double, d=double, f=double)
cpdef bint invert(const double[:] a, double[::1] inv, double[::1] work, Py_ssize_t n) noexcept
