# Types for the compiled form of frame.py (Cython pure-Python mode; see setup.py).

from heavylift.dbc.frame_flags cimport flags_of

cdef class Frame:
    cdef public long long priority
    cdef public long long filter_key
    cdef public long long can_id
    cdef public int fd_flags
    cdef public long long arbitration_id
    cdef public int flags
    cdef public bint is_extended_id
    cdef public bint is_remote_frame
    cdef public bint is_error_frame
    cdef public bint is_fd
    cdef public bint bitrate_switch
    cdef public bint error_state_indicator
    cdef public object data
    cdef public int dlc
    cdef public double duration
    cdef public double submit_time
    cdef public object port

    cpdef Frame with_data(self, object data, double submit_time)


cpdef long long priority_of(long long arbitration_id, bint extended, bint remote)
