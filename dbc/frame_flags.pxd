# Types for the compiled form of frame_flags.py (Cython pure-Python mode; see setup.py).

cpdef int flags_of(bint extended, bint fd, bint brs, bint esi, bint error, bint remote) noexcept
cpdef int message_flags(object msg) except? -1
