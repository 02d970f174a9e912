# Types for the compiled form of linear_actuator.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.drives.force_loop cimport ForceLoop, ForceLoopOutput
from heavylift.drives.io cimport ActuatorCommand, LinearActuatorSensors
from heavylift.drives.node cimport DriveNode
from heavylift.drives.screw_friction cimport ScrewFriction
from heavylift.drives.stuck_signal cimport StuckSignal


cdef class LinearActuatorDrive(DriveNode):
    cdef readonly object config
    cdef readonly ForceLoop loop
    cdef double _torque_per_newton
    cdef double _max_torque
    cdef public StuckSignal load_cell_check  # or None: no check
    cdef public ScrewFriction friction  # or None: no feed-forward
    cdef bint _loop_limited
    cdef ActuatorCommand _command

    cpdef double measured_effort(self) except? -1.0
    @cython.locals(s=LinearActuatorSensors, dt=cython.double, friction=cython.double, out=ForceLoopOutput,
                   force=cython.double, brake=cython.bint, torque=cython.double)
    cpdef ActuatorCommand control_step(self, double now, object sensors)
    @cython.locals(check=StuckSignal)
    cdef void _check_load_cell(self, double now, LinearActuatorSensors sensors) except *
