# Types for the compiled form of frames.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.dbc.e2e cimport AliveCounter
from heavylift.dbc.generated_codec cimport seal


cdef class FrameBuilder:
    cdef readonly object protocol
    cdef dict _counters
    cdef readonly dict _limits  # read by the fuzz checks
    cdef readonly tuple reference_drives
    cdef tuple _no_references
    cdef dict _reference_limits
    cdef public object clamped
    cdef int _heartbeat_counter
    cdef dict _setpoint_codecs
    cdef dict _command_messages
    cdef dict _codecs
    cdef list _setpoint_plan

    cpdef double _clamp(self, str name, object value, double limit)  # value: any number, as in the pure path
    @cython.locals(plan=_Setpoint, value=double, reference=double)
    cpdef list setpoint_frames(self, object values, int state_request, object references=*)


cdef class _Setpoint:
    cdef readonly str drive
    cdef readonly double limit
    cdef object encode_args
    cdef list args
    cdef Py_ssize_t at_value, at_state, at_reference, at_counter
    cdef AliveCounter counter
    cdef Py_ssize_t crc_bytes
    cdef unsigned int crc_seed
    cdef object frame_id
    cdef bint extended, fd, brs
    cdef readonly str bus
    cdef Py_ssize_t reference_index
    cdef str reference_name
    cdef double reference_limit

    @cython.locals(args=list)
    cpdef object frame(self, double value, double reference, int state_request)


cdef object _call(object function, list args)
cpdef object make_message(object frame_id, object data, bint extended, bint fd, bint brs)
