# Types for the compiled form of signal_plan.py (Cython pure-Python mode; see setup.py).
cimport cython

from heavylift.dbc.generated_codec cimport crc16
from heavylift.gateway.capture.chunk cimport ChunkBuffer

cdef int _OK, _KIND_INT


@cython.final
cdef class SignalPlan:
    cdef readonly object name
    cdef readonly int first
    cdef readonly int shift
    cdef readonly int span
    cdef readonly bint extra
    cdef readonly int length
    cdef readonly unsigned long long mask
    cdef readonly bint signed
    cdef readonly int kind
    cdef readonly long long iscale
    cdef readonly long long ioffset
    cdef readonly double scale
    cdef readonly double offset
    cdef readonly bint add_offset
    cdef readonly object type
    cdef readonly int size
    cdef readonly object labels
    cdef readonly list fields


@cython.final
cdef class MessagePlan:
    cdef readonly object codec
    cdef readonly int index
    cdef readonly object name
    cdef readonly unsigned int frame_id
    cdef readonly bint extended
    cdef readonly int length
    cdef readonly bint is_fd
    cdef readonly bint e2e
    cdef readonly unsigned int crc_seed
    cdef readonly list signals
    cdef readonly int n
    cdef readonly Py_ssize_t fixed_size
    cdef long long[::1] _ints
    cdef double[::1] _floats
    cdef list _labels
    cdef readonly object schema

    @cython.locals(n=Py_ssize_t, p="const unsigned char*")
    cpdef int check(self, bytes data, bint is_fd)
    @cython.locals(p="const unsigned char*", size=Py_ssize_t, pos=Py_ssize_t, i=int, b=int, s=SignalPlan,
                   v="unsigned long long", sv="long long", iv="long long", fv=double, label=bytes)
    cpdef void write(self, ChunkBuffer chunk, int channel_id, unsigned long long sequence,
                     unsigned long long log_time, bytes data)


@cython.final
cdef class Plans:
    cdef readonly list plans
    cdef readonly dict unsupported
    cdef list _standard
    cdef dict _extended

    cpdef object find(self, unsigned int frame_id, bint extended)
