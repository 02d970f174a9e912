# Types for the compiled form of clock.py (Cython pure-Python mode; see setup.py).

cdef class SimulatedClock:
    cdef double _now

    cpdef double now(self)
    cpdef void advance_to(self, double t) except *
    cpdef void advance(self, double dt) except *
    cpdef void sleep_until(self, double t)
