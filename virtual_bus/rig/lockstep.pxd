# Types for the compiled form of lockstep.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.virtual_bus.network cimport LocalLink, Network
from heavylift.virtual_bus.port cimport ReceiveQueue


cdef class Lockstep:
    cdef readonly Network network
    cdef public object host
    cdef readonly object raw_sink
    cdef readonly object frame_sink
    cdef tuple _plant
    cdef dict _plant_links
    cdef tuple _taps
    cdef readonly list transmit_filters
    cdef public long long send_errors
    cdef readonly object gateway
    cdef object _gateway_rx

    cpdef void attach_gateway(self, object gateway) except *
    cpdef long long play(self, double before) except? -1
    @cython.locals(link=LocalLink, rx=ReceiveQueue, frame=tuple, flags=long, now=object)
    cpdef void poll(self) except *
    @cython.locals(rx=ReceiveQueue, frame=tuple)
    cdef void _poll_taps(self) except *
    @cython.locals(links=dict, link=LocalLink)
    cpdef void send(self, object frames) except *
