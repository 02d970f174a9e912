# Types for the compiled form of state_machine.py (Cython pure-Python mode; see setup.py).

cdef class DriveStateMachine:
    cdef public object state  # a DriveState
    cdef public bint estop_latched
    cdef public bint watchdog_latched
    cdef public bint sensor_latched
    cdef public bint estop_active
