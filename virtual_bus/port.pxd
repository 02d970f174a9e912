# Types for the compiled form of port.py (Cython pure-Python mode; see setup.py).

from heavylift.virtual_bus.frame cimport Frame


cdef class ReceiveQueue:
    cdef readonly object channel
    cdef list _entries
    cdef Py_ssize_t _head

    cpdef void push(self, tuple entry)
    cpdef void clear(self)
    cpdef object pop_raw(self)
    cpdef object popleft(self)
    cdef void _advance(self, Py_ssize_t head)
    cdef object _message(self, tuple entry)


cdef class Port:
    cdef public object medium
    cdef public object node
    cdef public object channel
    cdef public bint receive_own_messages
    cdef public bint receive_error_frames
    cdef public bint fd
    cdef public Py_ssize_t rx_limit
    cdef public Py_ssize_t tx_limit
    cdef public object tx
    cdef readonly ReceiveQueue rx
    cdef public long long tx_frames
    cdef public long long rx_frames
    cdef public long long rx_dropped
    cdef public long long tx_errors
    cdef public bint attached
    cdef public object controller
    cdef public tuple controllers
    cdef public dict owners
    cdef public bint bus_error_reporting
    cdef public bint offline
    cdef public bint unplugged
    cdef public bint accepting
    cdef frozenset _rx_blocked
    cdef object _exact_keys
    cdef tuple _masked
    cdef readonly bint _accepts_everything

    cdef void _update_fast_path(self)
    cpdef bint accepts(self, Frame frame)
    cpdef int deliver(self, Frame frame, double timestamp, object data, bint own)
