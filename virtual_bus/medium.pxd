# Types for the compiled form of medium.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.virtual_bus.frame cimport Frame
from heavylift.virtual_bus.port cimport Port


from heavylift.dbc.frame_flags cimport message_flags


cdef class IdCounter:
    cdef public long long count
    cdef public long long nbytes
    cdef public double last_end
    cdef public double min_interval
    cdef public double max_interval
    cdef public double max_latency
    cdef public double sum_latency

    @cython.locals(interval=double)
    cpdef void add(self, long long nbytes, double end, double latency)


cdef class Spans:
    cdef double[::1] _start
    cdef double[::1] _end
    cdef Py_ssize_t _first
    cdef Py_ssize_t _count

    @cython.locals(capacity=Py_ssize_t, i=Py_ssize_t)
    cpdef void append(self, double start, double end)
    @cython.locals(capacity=Py_ssize_t)
    cpdef void drop_ended_before(self, double horizon)
    @cython.locals(busy=double, capacity=Py_ssize_t, i=Py_ssize_t, start=double, end=double)
    cpdef double busy_between(self, double since, double until)
    @cython.locals(capacity=Py_ssize_t, i=Py_ssize_t, k=Py_ssize_t, starts=cython.double[::1], ends=cython.double[::1])
    cdef void _grow(self)


cdef class Medium:
    cdef public object channel
    cdef public double bitrate
    cdef public double data_bitrate
    cdef public bint stuffing
    cdef object _faults
    cdef public double start_time
    cdef public double now
    cdef public double load_window
    cdef public list ports
    cdef dict _durations
    cdef dict _shapes
    cdef dict _templates
    cdef double _error_frame_seconds
    cdef Frame _current
    cdef double _current_start
    cdef double _current_end
    cdef object _current_fault
    cdef double _bus_free_at
    cdef readonly list _delayed
    cdef long long _delayed_seq
    cdef double _last_delayed_delivery
    cdef list _monitors
    cdef public long long frames
    cdef public long long error_frames
    cdef public long long tx_discarded
    cdef public double busy_time
    cdef readonly Spans _recent
    cdef dict _per_id
    cdef list _contenders
    cdef list _timeline
    cdef long long _timeline_seq
    cdef public object confinement
    cdef dict _counting
    cdef object _windows
    cdef list _babblers

    cpdef void submit(self, Port port, object msg, double t)
    cpdef void submit_raw(self, Port port, object arbitration_id, object data, long flags, double t)
    @cython.locals(length=Py_ssize_t, remote=cython.long, prototype=Frame, frame=Frame)
    cdef Frame _snapshot(self, object arbitration_id, bytes data, long flags, long dlc, double t)
    @cython.locals(tx=object, last=Frame)
    cpdef void submit_frame(self, Port port, Frame frame)

    @cython.locals(free_at=double, best=Frame, best_priority=cython.longlong, earliest=double, early_best=Frame,
                   early_priority=cython.longlong, port=Port, tx=object, head=Frame, submitted=double)
    cdef Frame _arbitrate(self)
    @cython.locals(winner=Frame)
    cpdef object next_event_time(self)
    @cython.locals(delivered=cython.longlong)
    cpdef long long run_until(self, double t) except? -1
    cdef long long _play(self, double t) except? -1
    @cython.locals(delivered=cython.longlong, current=Frame, winner=Frame, start=double, te=double, due=double,
                   frame=Frame, idle_run=bint)
    cdef long long _play_timed(self, double t) except? -1
    @cython.locals(delivered=cython.longlong, winner=Frame, start=double, due=double, frame=Frame)
    cdef long long _play_fast(self, double t) except? -1
    @cython.locals(sender=Port)
    cdef void _start(self, Frame frame, double start) except *
    @cython.locals(frame=Frame, start=double, end=double, delivered=cython.longlong, sender=Port, port=Port)
    cdef long long _finish(self) except? -1
    @cython.locals(sender=Port, port=Port, delivered=cython.longlong)
    cdef long long _deliver(self, Frame frame, double timestamp, object data, bint include_sender) except? -1
    @cython.locals(port=Port)
    cdef long long _deliver_own(self, Frame frame, double timestamp) except? -1
    @cython.locals(sender=Port, port=Port, delivered=cython.longlong)
    cdef long long _deliver_others(self, Frame frame, double timestamp, object data) except? -1
    @cython.locals(latency=double, nbytes=cython.longlong, counter=IdCounter)
    cdef void _count(self, Frame frame, double start, double end) except *
