# Types for the compiled form of raw_frame.py (Cython pure-Python mode; see setup.py): the part
# CaptureWriter.write_frame runs on the caller's thread.

cdef int _flag_bit(object value, int bit) except? -2
cpdef int flags_of(object msg) except? -2
cpdef object snapshot(object data)
