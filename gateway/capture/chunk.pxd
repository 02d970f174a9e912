# Types for the compiled form of chunk.py (Cython pure-Python mode; see setup.py).
cimport cython

cdef bint _LITTLE_ENDIAN


@cython.final
cdef class ChunkBuffer:
    cdef object _storage
    cdef unsigned char[::1] _buf
    cdef Py_ssize_t _capacity
    cdef object _scratch
    cdef unsigned char[::1] _scratch_bytes
    cdef double[::1] _scratch_double
    cdef readonly Py_ssize_t size
    cdef readonly Py_ssize_t count
    cdef readonly unsigned long long start_time
    cdef readonly unsigned long long end_time
    cdef readonly int max_channel
    cdef Py_ssize_t _index_capacity
    cdef unsigned short[::1] _channels
    cdef unsigned long long[::1] _times
    cdef unsigned long long[::1] _offsets

    cdef void _grow(self, Py_ssize_t need)
    @cython.locals(n=Py_ssize_t, channels="unsigned short[::1]", times="unsigned long long[::1]",
                   offsets="unsigned long long[::1]")
    cdef void _grow_index(self)
    @cython.locals(need=Py_ssize_t, pos=Py_ssize_t, i=Py_ssize_t)
    cpdef Py_ssize_t begin(self, int channel_id, unsigned long long sequence, unsigned long long log_time,
                           Py_ssize_t length)
    @cython.locals(n=Py_ssize_t, pos=Py_ssize_t)
    cpdef void add(self, int channel_id, unsigned long long sequence, unsigned long long log_time, object data,
                   unsigned long long publish_time)
    cpdef void put_u8(self, Py_ssize_t pos, unsigned int value)
    cpdef void put_u16(self, Py_ssize_t pos, unsigned int value)
    cpdef void put_u32(self, Py_ssize_t pos, unsigned long value)
    @cython.locals(k=int)
    cpdef void put_u64(self, Py_ssize_t pos, unsigned long long value)
    @cython.locals(k=int)
    cpdef void put_int(self, Py_ssize_t pos, long long value, int size)
    @cython.locals(k=int)
    cpdef void put_f64(self, Py_ssize_t pos, double value)
    @cython.locals(n=Py_ssize_t, k=Py_ssize_t, p="const unsigned char*")
    cpdef void put_bytes(self, Py_ssize_t pos, bytes data)
    @cython.locals(n_channels=Py_ssize_t, counts="unsigned long long[::1]", starts="unsigned long long[::1]",
                   i=Py_ssize_t, c=Py_ssize_t, n=Py_ssize_t, total=Py_ssize_t)
    cpdef tuple message_indexes(self)
    @cython.locals(i=Py_ssize_t, c=Py_ssize_t, at=Py_ssize_t, k=int, t="unsigned long long", o="unsigned long long")
    cdef void _entries(self, unsigned char[::1] out, unsigned long long[::1] starts)
    cpdef void clear(self)
