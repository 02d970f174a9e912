# Types for the compiled form of direct_drive_drive.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.drives.direct_drive cimport MotorModel, MotorOutput
from heavylift.drives.encoder_check cimport EncoderCheck
from heavylift.drives.io cimport ActuatorCommand, DirectDriveSensors
from heavylift.drives.node cimport DriveNode


cdef class DirectDriveDrive(DriveNode):
    cdef readonly object config
    cdef readonly MotorModel motor
    cdef readonly EncoderCheck encoder_check
    cdef ActuatorCommand _command

    cpdef double measured_effort(self) except? -1.0
    @cython.locals(s=DirectDriveSensors, dt=cython.double, wanted=cython.double, brake=cython.bint, out=MotorOutput)
    cpdef ActuatorCommand control_step(self, double now, object sensors)
    cdef void _check_encoder(self, double now, double dt, DirectDriveSensors sensors) except *
