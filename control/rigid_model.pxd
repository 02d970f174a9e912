# Types for the compiled form of rigid_model.py (Cython pure-Python mode; see setup.py).
# RigidModel stays a Python class: its queries are for set-up, tests and tools; the
# control cycle reads the model through ModelPass.

cimport cython

from heavylift.control.vecmath cimport cross


cdef class _FrameSlot:
    cdef const double[:] translation  # views of the frame's placement in the pass's data
    cdef const double[:, :] rotation
    cdef readonly Py_ssize_t jac_at
    cdef double[::1] moved_by


cdef class ModelPass:
    cdef readonly object model
    cdef readonly Py_ssize_t n
    cdef object _pin_model
    cdef object _data
    cdef readonly tuple frames
    cdef tuple _slots
    cdef int[::1] _to_pin
    cdef object _q_pin
    cdef double[::1] _q_pin_v
    cdef object _gravity
    cdef double[::1] _gravity_v
    cdef object _model_gravity
    cdef const double[:] _g
    cdef const double[:, :] _mass_pin
    cdef const double[:, :] _jac_pin
    cdef double[::1] q
    cdef double[::1] gravity_torque
    cdef double[::1] mass
    cdef double[::1] positions
    cdef double[::1] rotations
    cdef double[::1] jacobians
    cdef bint _valid

    cpdef Py_ssize_t slot(self, str frame) except -1
    cpdef Py_ssize_t jacobian_at(self, str frame) except? -2
    @cython.locals(i=Py_ssize_t, j=Py_ssize_t, n=Py_ssize_t, a=int, b=int, to_pin="int[::1]", g="const double[:]",
                   m_pin="const double[:, :]")
    cpdef void update(self, const double[:] q, const double[:] gravity) except *
    @cython.locals(i=Py_ssize_t, same=bint)
    cpdef void update_kinematics(self, const double[:] q) except *
    @cython.locals(i=Py_ssize_t)
    cdef void _set_q(self, const double[:] q) noexcept
    @cython.locals(n=Py_ssize_t, to_pin="int[::1]", jac_pin="const double[:, :]", k=Py_ssize_t, i=Py_ssize_t, j=Py_ssize_t, c=Py_ssize_t, col=int, at=Py_ssize_t,
                   slot=_FrameSlot, t="const double[:]", r="const double[:, :]", p0=double, p1=double, p2=double, v0=double, v1=double, v2=double,
                   w0=double, w1=double, w2=double, x0=double, x1=double, x2=double, out="double[::1]")
    cdef void _kinematics(self) except *
