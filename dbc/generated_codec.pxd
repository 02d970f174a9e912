# Types for the compiled form of generated_codec.py (Cython pure-Python mode; see setup.py).
# Generated with it by `python -m heavylift.dbc.generate_codec`: do not edit by hand.

cimport cython

cdef unsigned int CRC_TABLE[256]

@cython.locals(b="const unsigned char *", i=Py_ssize_t)
cpdef unsigned int crc16(object data, Py_ssize_t n, unsigned int crc) except? 0xFFFFFFFF
@cython.locals(crc="unsigned int")
cpdef bytearray seal(bytearray buf, Py_ssize_t n, unsigned int seed)
@cython.locals(i="long long", f=double)
cpdef long long round_half_even(double x)

# ESTOP
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long')
cpdef dict decode_ESTOP(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', buf=bytearray)
cpdef bytearray encode_args_ESTOP(object v0, object v1, object v2, object v3, object values=*)
cpdef bytearray encode_buf_ESTOP(object values)
cpdef bytes encode_ESTOP(object values)
cpdef bint crc_ok_ESTOP(object data) except -1

# SYNC
@cython.locals(b='const unsigned char *', r0='long long')
cpdef dict decode_SYNC(object data)
@cython.locals(r0='long long', buf=bytearray)
cpdef bytearray encode_args_SYNC(object v0, object values=*)
cpdef bytearray encode_buf_SYNC(object values)
cpdef bytes encode_SYNC(object values)

# SP_LA_A
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long')
cpdef dict decode_SP_LA_A(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', x0=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_SP_LA_A(object v0, object v1, object v2, object v3, object v4, object values=*)
cpdef bytearray encode_buf_SP_LA_A(object values)
cpdef bytes encode_SP_LA_A(object values)
cpdef bint crc_ok_SP_LA_A(object data) except -1

# FB_LA_A
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_FB_LA_A(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_FB_LA_A(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_FB_LA_A(object values)
cpdef bytes encode_FB_LA_A(object values)
cpdef bint crc_ok_FB_LA_A(object data) except -1

# SP_LA_B
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long')
cpdef dict decode_SP_LA_B(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', x0=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_SP_LA_B(object v0, object v1, object v2, object v3, object v4, object values=*)
cpdef bytearray encode_buf_SP_LA_B(object values)
cpdef bytes encode_SP_LA_B(object values)
cpdef bint crc_ok_SP_LA_B(object data) except -1

# FB_LA_B
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_FB_LA_B(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_FB_LA_B(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_FB_LA_B(object values)
cpdef bytes encode_FB_LA_B(object values)
cpdef bint crc_ok_FB_LA_B(object data) except -1

# SP_LA_J3
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long')
cpdef dict decode_SP_LA_J3(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', x0=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_SP_LA_J3(object v0, object v1, object v2, object v3, object v4, object values=*)
cpdef bytearray encode_buf_SP_LA_J3(object values)
cpdef bytes encode_SP_LA_J3(object values)
cpdef bint crc_ok_SP_LA_J3(object data) except -1

# FB_LA_J3
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_FB_LA_J3(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_FB_LA_J3(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_FB_LA_J3(object values)
cpdef bytes encode_FB_LA_J3(object values)
cpdef bint crc_ok_FB_LA_J3(object data) except -1

# SP_DD_J4
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long')
cpdef dict decode_SP_DD_J4(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', x0=double, buf=bytearray)
cpdef bytearray encode_args_SP_DD_J4(object v0, object v1, object v2, object v3, object values=*)
cpdef bytearray encode_buf_SP_DD_J4(object values)
cpdef bytes encode_SP_DD_J4(object values)
cpdef bint crc_ok_SP_DD_J4(object data) except -1

# FB_DD_J4
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_FB_DD_J4(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_FB_DD_J4(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_FB_DD_J4(object values)
cpdef bytes encode_FB_DD_J4(object values)
cpdef bint crc_ok_FB_DD_J4(object data) except -1

# SP_DD_J5
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long')
cpdef dict decode_SP_DD_J5(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', x0=double, buf=bytearray)
cpdef bytearray encode_args_SP_DD_J5(object v0, object v1, object v2, object v3, object values=*)
cpdef bytearray encode_buf_SP_DD_J5(object values)
cpdef bytes encode_SP_DD_J5(object values)
cpdef bint crc_ok_SP_DD_J5(object data) except -1

# FB_DD_J5
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_FB_DD_J5(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_FB_DD_J5(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_FB_DD_J5(object values)
cpdef bytes encode_FB_DD_J5(object values)
cpdef bint crc_ok_FB_DD_J5(object data) except -1

# SP_DD_J6
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long')
cpdef dict decode_SP_DD_J6(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', x0=double, buf=bytearray)
cpdef bytearray encode_args_SP_DD_J6(object v0, object v1, object v2, object v3, object values=*)
cpdef bytearray encode_buf_SP_DD_J6(object values)
cpdef bytes encode_SP_DD_J6(object values)
cpdef bint crc_ok_SP_DD_J6(object data) except -1

# FB_DD_J6
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_FB_DD_J6(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_FB_DD_J6(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_FB_DD_J6(object values)
cpdef bytes encode_FB_DD_J6(object values)
cpdef bint crc_ok_FB_DD_J6(object data) except -1

# IMU_ACCEL
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long')
cpdef dict decode_IMU_ACCEL(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', x0=double, x1=double, x2=double, buf=bytearray)
cpdef bytearray encode_args_IMU_ACCEL(object v0, object v1, object v2, object v3, object v4, object v5, object values=*)
cpdef bytearray encode_buf_IMU_ACCEL(object values)
cpdef bytes encode_IMU_ACCEL(object values)
cpdef bint crc_ok_IMU_ACCEL(object data) except -1

# JOYSTICK
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long')
cpdef dict decode_JOYSTICK(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', x0=double, x1=double, x2=double, x3=double, x4=double, x5=double, buf=bytearray)
cpdef bytearray encode_args_JOYSTICK(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object values=*)
cpdef bytearray encode_buf_JOYSTICK(object values)
cpdef bytes encode_JOYSTICK(object values)
cpdef bint crc_ok_JOYSTICK(object data) except -1

# HANDLE_WRENCH
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long')
cpdef dict decode_HANDLE_WRENCH(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', x0=double, x1=double, x2=double, x3=double, x4=double, x5=double, buf=bytearray)
cpdef bytearray encode_args_HANDLE_WRENCH(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object values=*)
cpdef bytearray encode_buf_HANDLE_WRENCH(object values)
cpdef bytes encode_HANDLE_WRENCH(object values)
cpdef bint crc_ok_HANDLE_WRENCH(object data) except -1

# FT_WRENCH
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long')
cpdef dict decode_FT_WRENCH(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', x0=double, x1=double, x2=double, x3=double, x4=double, x5=double, buf=bytearray)
cpdef bytearray encode_args_FT_WRENCH(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object values=*)
cpdef bytearray encode_buf_FT_WRENCH(object values)
cpdef bytes encode_FT_WRENCH(object values)
cpdef bint crc_ok_FT_WRENCH(object data) except -1

# CTRL_STATUS
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long')
cpdef dict decode_CTRL_STATUS(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', r3='long long', r4='long long', r5='long long', r6='long long', r7='long long', r8='long long', r9='long long', r10='long long', r11='long long', r12='long long', r13='long long', x11=double, buf=bytearray)
cpdef bytearray encode_args_CTRL_STATUS(object v0, object v1, object v2, object v3, object v4, object v5, object v6, object v7, object v8, object v9, object v10, object v11, object v12, object v13, object values=*)
cpdef bytearray encode_buf_CTRL_STATUS(object values)
cpdef bytes encode_CTRL_STATUS(object values)
cpdef bint crc_ok_CTRL_STATUS(object data) except -1

# DRIVE_CMD_LA_A
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long')
cpdef dict decode_DRIVE_CMD_LA_A(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', buf=bytearray)
cpdef bytearray encode_args_DRIVE_CMD_LA_A(object v0, object v1, object v2, object values=*)
cpdef bytearray encode_buf_DRIVE_CMD_LA_A(object values)
cpdef bytes encode_DRIVE_CMD_LA_A(object values)
cpdef bint crc_ok_DRIVE_CMD_LA_A(object data) except -1

# DRIVE_CMD_LA_B
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long')
cpdef dict decode_DRIVE_CMD_LA_B(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', buf=bytearray)
cpdef bytearray encode_args_DRIVE_CMD_LA_B(object v0, object v1, object v2, object values=*)
cpdef bytearray encode_buf_DRIVE_CMD_LA_B(object values)
cpdef bytes encode_DRIVE_CMD_LA_B(object values)
cpdef bint crc_ok_DRIVE_CMD_LA_B(object data) except -1

# DRIVE_CMD_LA_J3
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long')
cpdef dict decode_DRIVE_CMD_LA_J3(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', buf=bytearray)
cpdef bytearray encode_args_DRIVE_CMD_LA_J3(object v0, object v1, object v2, object values=*)
cpdef bytearray encode_buf_DRIVE_CMD_LA_J3(object values)
cpdef bytes encode_DRIVE_CMD_LA_J3(object values)
cpdef bint crc_ok_DRIVE_CMD_LA_J3(object data) except -1

# DRIVE_CMD_DD_J4
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long')
cpdef dict decode_DRIVE_CMD_DD_J4(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', buf=bytearray)
cpdef bytearray encode_args_DRIVE_CMD_DD_J4(object v0, object v1, object v2, object values=*)
cpdef bytearray encode_buf_DRIVE_CMD_DD_J4(object values)
cpdef bytes encode_DRIVE_CMD_DD_J4(object values)
cpdef bint crc_ok_DRIVE_CMD_DD_J4(object data) except -1

# DRIVE_CMD_DD_J5
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long')
cpdef dict decode_DRIVE_CMD_DD_J5(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', buf=bytearray)
cpdef bytearray encode_args_DRIVE_CMD_DD_J5(object v0, object v1, object v2, object values=*)
cpdef bytearray encode_buf_DRIVE_CMD_DD_J5(object values)
cpdef bytes encode_DRIVE_CMD_DD_J5(object values)
cpdef bint crc_ok_DRIVE_CMD_DD_J5(object data) except -1

# DRIVE_CMD_DD_J6
@cython.locals(b='const unsigned char *', r0='long long', r1='long long', r2='long long')
cpdef dict decode_DRIVE_CMD_DD_J6(object data)
@cython.locals(r0='long long', r1='long long', r2='long long', buf=bytearray)
cpdef bytearray encode_args_DRIVE_CMD_DD_J6(object v0, object v1, object v2, object values=*)
cpdef bytearray encode_buf_DRIVE_CMD_DD_J6(object values)
cpdef bytes encode_DRIVE_CMD_DD_J6(object values)
cpdef bint crc_ok_DRIVE_CMD_DD_J6(object data) except -1

# HB_GATEWAY
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_GATEWAY(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_GATEWAY(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_GATEWAY(object values)
cpdef bytes encode_HB_GATEWAY(object values)

# HB_SYNC_MASTER
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_SYNC_MASTER(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_SYNC_MASTER(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_SYNC_MASTER(object values)
cpdef bytes encode_HB_SYNC_MASTER(object values)

# HB_LA_A
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_LA_A(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_LA_A(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_LA_A(object values)
cpdef bytes encode_HB_LA_A(object values)

# HB_LA_B
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_LA_B(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_LA_B(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_LA_B(object values)
cpdef bytes encode_HB_LA_B(object values)

# HB_LA_J3
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_LA_J3(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_LA_J3(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_LA_J3(object values)
cpdef bytes encode_HB_LA_J3(object values)

# HB_DD_J4
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_DD_J4(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_DD_J4(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_DD_J4(object values)
cpdef bytes encode_HB_DD_J4(object values)

# HB_DD_J5
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_DD_J5(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_DD_J5(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_DD_J5(object values)
cpdef bytes encode_HB_DD_J5(object values)

# HB_DD_J6
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_DD_J6(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_DD_J6(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_DD_J6(object values)
cpdef bytes encode_HB_DD_J6(object values)

# HB_IMU
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_IMU(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_IMU(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_IMU(object values)
cpdef bytes encode_HB_IMU(object values)

# HB_JOYSTICK
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_JOYSTICK(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_JOYSTICK(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_JOYSTICK(object values)
cpdef bytes encode_HB_JOYSTICK(object values)

# HB_HANDLE
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_HANDLE(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_HANDLE(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_HANDLE(object values)
cpdef bytes encode_HB_HANDLE(object values)

# HB_FTS
@cython.locals(b='const unsigned char *', r0='long long', r1='long long')
cpdef dict decode_HB_FTS(object data)
@cython.locals(r0='long long', r1='long long', buf=bytearray)
cpdef bytearray encode_args_HB_FTS(object v0, object v1, object values=*)
cpdef bytearray encode_buf_HB_FTS(object values)
cpdef bytes encode_HB_FTS(object values)
