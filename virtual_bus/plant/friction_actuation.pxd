# Types for the compiled form of friction_actuation.py (Cython pure-Python mode; see setup.py).

cimport cython
from libc cimport math


cdef class FrictionActuation:
    cdef readonly object model
    cdef readonly object data
    cdef readonly object config
    cdef readonly object ten_ids  # numpy intp: the channels' tendons
    cdef readonly object dof_ids  # numpy intp: the other channels' dofs
    cdef Py_ssize_t _n_ten
    cdef Py_ssize_t[::1] _ten_index
    cdef Py_ssize_t[::1] _dof_index
    cdef object _dd_dofs
    cdef readonly object drift
    cdef list _lin
    cdef list _dd
    cdef Py_ssize_t _n_lin
    cdef double[:, ::1] _eq1
    cdef double[:, ::1] _eq2
    cdef bint _frictionless
    cdef bint _stribeck
    cdef double _static_ratio
    cdef double _v_stribeck
    cdef double[::1] _ten_fl
    cdef double[::1] _dof_fl
    cdef double[::1] _ten_damp
    cdef double[::1] _dof_damp
    cdef object _qfrc_applied
    cdef double[::1] _coulomb
    cdef double[::1] _viscous
    cdef readonly object lugre
    cdef double[::1] _level

    @cython.locals(c=cython.double[::1], visc=cython.double[::1], fl=cython.double[::1], p=cython.double[::1],
                   n_lin=Py_ssize_t, n_ten=Py_ssize_t, i=Py_ssize_t, k=Py_ssize_t, a1=cython.double,
                   a2=cython.double, a3=cython.double, a4=cython.double, b1=cython.double, b2=cython.double,
                   b3=cython.double, shaping=cython.double, tau=cython.double, level=cython.double, x=cython.double)
    cpdef void apply(self, double now, double[::1] v, double[::1] f_load, double[::1] tau_dd, double[::1] brake,
                     double dt) except *
    @cython.locals(f=cython.double[::1], i=Py_ssize_t)
    cpdef void realised(self, double[::1] v, double[::1] out) except *
