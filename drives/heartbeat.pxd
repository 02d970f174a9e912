# Types for the compiled form of heartbeat.py (Cython pure-Python mode; see setup.py).

cdef class Heartbeat:
    cdef object _codec
    cdef readonly double period_s
    cdef int _count
    cdef object _next_due  # float, or None before BOOTUP

    cdef object _frame(self, object state)
    cpdef list boot(self, double now)
    cpdef list poll(self, double now, object state)
