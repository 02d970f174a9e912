# Types for the compiled form of recorder.py (Cython pure-Python mode; see setup.py).
cimport cython

from heavylift.gateway.capture.chunk cimport ChunkBuffer
from heavylift.gateway.capture.signal_plan cimport MessagePlan, Plans

cdef int _FRAME, _FRAME_NS, _TELEMETRY
cdef unsigned long long _SEQUENCE_MASK
cdef double _FAST_SECONDS
cdef int _HEAD
cdef int _FLAG_FD, _FLAG_ID29, _FLAG_EXTENDED, _FLAG_NOT_DECODED


@cython.locals(whole="long long", r=double, fraction="long long", rest=double)
cpdef long long ns_of_seconds(double seconds)


@cython.final
cdef class BusState:
    cdef readonly object name
    cdef public unsigned int sequence
    cdef readonly long long frames
    cdef public int raw_channel
    cdef public list decoded

    cpdef void forget_channels(self)


@cython.final
cdef class Recorder:
    cdef Plans _plans
    cdef int _n_plans
    cdef object _register_raw
    cdef object _register_decoded
    cdef object _telemetry
    cdef ChunkBuffer _chunk
    cdef object _finish_chunk
    cdef Py_ssize_t _limit
    cdef dict _buses
    cdef object _last_bus
    cdef BusState _last_state
    cdef dict _topics
    cdef readonly list notes
    cdef readonly long long frames
    cdef readonly long long decoded
    cdef readonly long long undecoded
    cdef readonly long long telemetry
    cdef readonly long long unwritable_telemetry
    cdef readonly dict undecoded_by_status
    cdef readonly dict unwritable_by_reason
    cdef readonly dict irregular_by_reason

    @cython.locals(state=BusState)
    cpdef void attach(self, ChunkBuffer chunk, object finish_chunk, Py_ssize_t limit)
    cpdef void set_sequence(self, object bus, unsigned long long last)
    cpdef void set_topic_channel(self, object topic, int channel_id)
    @cython.locals(state=BusState)
    cdef BusState _state(self, object bus)
    @cython.locals(state=BusState)
    cdef BusState _open_bus(self, object bus)
    cdef void _count(self, dict counts, object key)
    cdef void _unwritable(self, Py_ssize_t index, object reason)
    @cython.locals(index=Py_ssize_t, item=tuple, kind=int)
    cpdef void write(self, list items)
    cdef BusState _bus_of(self, object bus)
    @cython.locals(state=BusState)
    cdef void _unwritable_frame(self, Py_ssize_t index, tuple item)
    @cython.locals(state=BusState, seq="unsigned int", fast=bint, fid="long long", fl="long long", cdlc=int,
                   crx=int, n=Py_ssize_t, log_time="unsigned long long", pos=Py_ssize_t, chunk=ChunkBuffer,
                   dlc_of_length="const unsigned char*", length_of_dlc="const unsigned char*", seconds=double)
    cdef void _frame(self, Py_ssize_t index, tuple item)
    @cython.locals(plan=MessagePlan, status=int, cid=int)
    cdef void _decode(self, BusState state, unsigned int seq, unsigned long long log_time, long long fid, bytes data,
                      long long fl)
    @cython.locals(cid=int)
    cdef void _telemetry_record(self, tuple item)
