# Types for the compiled form of safe_action.py (Cython pure-Python mode; see setup.py).

cdef class PositionHold:
    cdef readonly object config
    cdef double _stiffness
    cdef double _damping
    cdef public object anchor  # float, or None: not holding
    cdef public double bias

    cpdef void capture(self, double position, double bias)
    cpdef void release(self)
    cpdef double effort(self, double position, double velocity) except? -1.0
