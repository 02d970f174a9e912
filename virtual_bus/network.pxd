# Types for the compiled form of network.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.virtual_bus.clock cimport SimulatedClock
from heavylift.virtual_bus.medium cimport Medium
from heavylift.virtual_bus.port cimport Port, ReceiveQueue


cdef class LocalLink:
    cdef readonly object network
    cdef readonly Port port
    cdef readonly Medium medium
    cdef readonly ReceiveQueue rx
    cdef public double reaction_delay
    cdef SimulatedClock _clock

    cpdef void send(self, object msg, object timeout=*) except *
    cpdef void send_raw(self, object arbitration_id, object data, object flags) except *
    cpdef object recv_raw(self)


cdef class Network:
    cdef readonly SimulatedClock clock
    cdef dict _defaults
    cdef dict _media
    cdef list _playing
    cdef list _buses

    @cython.locals(earliest=object, medium=Medium, t=object)
    cpdef object next_event_time(self)
    @cython.locals(delivered=cython.longlong, medium=Medium)
    cpdef long long run_until(self, double t) except? -1
    @cython.locals(stops=cython.longlong, t=object)
    cpdef long long play(self, double before, object after_delivery) except? -1
