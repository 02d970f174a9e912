# Types for the compiled form of inputs.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.dbc.e2e cimport E2EReceiver
from heavylift.dbc.generated_codec cimport crc16


cdef class Latest:
    cdef readonly object codec
    cdef readonly str name
    cdef public bytes data
    cdef public long long cycle
    cdef public double timestamp
    cdef public long long received

    cpdef bint fresh(self, long long cycle, long long max_age)


cdef class Field:
    cdef readonly Latest latest
    cdef readonly str name
    cdef int first, nbytes, shift
    cdef long long mask, sign, iscale, ioffset
    cdef readonly bint integer
    cdef readonly double scale, offset

    @cython.locals(data=bytes, b="const unsigned char *", r="long long", k=int)
    cpdef long long raw(self)
    cpdef long long integer_value(self)
    cpdef double value(self)


cdef class _Inlet:
    cdef Latest latest
    cdef str name
    cdef Py_ssize_t length
    cdef bint fd
    cdef tuple buses
    cdef bint own
    cdef bint e2e
    cdef unsigned int crc_seed
    cdef dict receivers


cdef class InputStore:
    cdef readonly object protocol
    cdef readonly int max_counter_delta
    cdef public dict latest
    cdef public object dropped
    cdef public object lost_by_counter
    cdef public object collisions
    cdef readonly long long collision_count
    cdef dict _streams
    cdef dict _receivers
    cdef set _own_ids
    cdef dict _inlets

    cpdef Latest receive(self, str bus, double timestamp, object frame_id, object data, int flags, long long cycle)
    @cython.locals(inlet=_Inlet, receiver=E2EReceiver, b="const unsigned char *", n=Py_ssize_t, lost_before="long")
    cdef Latest _take(self, str bus, object frame_id, object data, int flags, bint check_format, long long cycle,
                      double timestamp)
    cdef Latest _keep(self, Latest latest, bytes data, long long cycle, double timestamp)
