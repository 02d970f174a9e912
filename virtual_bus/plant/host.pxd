# Types for the compiled form of host.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.drives.io cimport ActuatorCommand
from heavylift.drives.node cimport DriveNode
from heavylift.virtual_bus.plant.physics cimport Plant
from heavylift.virtual_bus.plant.sensor_nodes cimport AccelerometerNode, SyncMaster, WrenchNode, rotate_into
from heavylift.virtual_bus.plant.sensors cimport SensorSample


cdef class PlantHost:
    cdef readonly object protocol
    cdef readonly Plant plant
    cdef public object operator
    cdef readonly double period
    cdef readonly tuple drive_names
    cdef readonly dict drives
    cdef tuple _drive_list
    cdef dict _drive_bus
    cdef dict _routes
    cdef readonly SyncMaster sync
    cdef readonly AccelerometerNode imu
    cdef readonly WrenchNode ft
    cdef readonly WrenchNode handle
    cdef readonly object joystick
    cdef tuple _sensor_nodes
    cdef int _sync_id
    cdef Py_ssize_t _handle_site
    cdef Py_ssize_t[::1] _position_at
    cdef Py_ssize_t[::1] _velocity_at
    cdef Py_ssize_t[::1] _load_cell_at
    cdef Py_ssize_t[::1] _tendon_of
    cdef Py_ssize_t[::1] _rotor_dof_of
    cdef double[::1] _ten_length
    cdef double[::1] _ten_velocity
    cdef double[::1] _qvel
    cdef double[:, ::1] _site_xmat
    cdef public list sensor_filters
    cdef readonly dict drive_taps
    cdef double _next_joystick
    cdef object _operator_input
    cdef double[::1] _torques
    cdef double[::1] _brakes
    cdef double[::1] _handle_local
    cdef public SensorSample sample
    cdef public long long cycle
    cdef public long long unrouted
    cdef object _records_of
    cdef double _records_t
    cdef double _records_time
    cdef tuple _records

    cpdef SensorSample read_sensors(self, double now)
    @cython.locals(k=Py_ssize_t, drive=DriveNode, values=cython.double[::1], records=tuple, frames=list)
    cpdef list begin_cycle(self, double now)
    @cython.locals(drive=DriveNode)
    cpdef list on_frame(self, double now, str bus, object frame_id, object data, object is_fd=*)
    @cython.locals(k=Py_ssize_t, drive=DriveNode, command=ActuatorCommand, records=tuple, sample=SensorSample)
    cpdef void physics_step(self, double now) except *
    @cython.locals(s=SensorSample, k=Py_ssize_t)
    cdef tuple _drive_records(self)
    @cython.locals(load_cell=Py_ssize_t, t=Py_ssize_t, position=cython.double, velocity=cython.double)
    cdef object _read_drive_sensors(self, Py_ssize_t k, double[::1] values)


@cython.locals(i=Py_ssize_t)
cdef list _floats(double[::1] values, Py_ssize_t start, Py_ssize_t n)
