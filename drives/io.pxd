# Types for the compiled form of io.py (Cython pure-Python mode; see setup.py).

cdef class DriveSensors:
    cdef readonly double position
    cdef readonly double velocity
    cdef readonly bint finite


cdef class LinearActuatorSensors(DriveSensors):
    cdef readonly double load_cell_force
    cdef readonly double stroke
    cdef readonly double stroke_velocity


cdef class DirectDriveSensors(DriveSensors):
    cdef readonly object motor_velocity  # float, or None: no back-EMF estimate


cdef class ActuatorCommand:
    cdef readonly double motor_torque
    cdef readonly bint brake_engaged
