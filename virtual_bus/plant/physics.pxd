# Types for the compiled form of physics.py (Cython pure-Python mode; see setup.py).

cimport cython

from heavylift.virtual_bus.plant.base_motion cimport BaseMotion
from heavylift.virtual_bus.plant.friction_actuation cimport FrictionActuation
from heavylift.virtual_bus.plant.sensors cimport SensorModel, SensorSample


cdef class Plant:
    cdef readonly object machine
    cdef readonly object names
    cdef readonly str payload
    cdef readonly object model
    cdef readonly object data
    cdef readonly double timestep
    cdef readonly BaseMotion base_motion
    cdef readonly dict linear
    cdef readonly dict direct
    cdef double[::1] _force_per_torque
    cdef double[::1] _max_force
    cdef double[::1] _reflected_mass
    cdef double[::1] _brake_level
    cdef Py_ssize_t[::1] _active_qpos
    cdef Py_ssize_t[::1] _active_dof
    cdef Py_ssize_t[::1] _flex_qpos
    cdef Py_ssize_t[::1] _flex_dof
    cdef Py_ssize_t _j3_dof
    cdef Py_ssize_t[::1] _channel_dofs
    cdef readonly object _dd_dofs  # numpy intp
    cdef Py_ssize_t[::1] _ten_ids
    cdef Py_ssize_t _n_ten
    cdef int _site_payload
    cdef int _site_handle
    cdef int _body_handle
    cdef int _body_payload
    cdef object _payload_geoms
    cdef Py_ssize_t _sens_f
    cdef Py_ssize_t _sens_t
    cdef Py_ssize_t _sens_a
    cdef readonly FrictionActuation friction
    cdef readonly SensorModel sensors
    cdef double[::1] _ctrl
    cdef double[::1] _tau_dd
    cdef double[::1] _brake
    cdef double[::1] _no_brake
    cdef double[::1] _v
    cdef double[::1] _v_old
    cdef double[::1] _dv
    cdef double[::1] _fric
    cdef double[::1] _lc
    cdef double[::1] _handle
    cdef double[::1] _raw
    cdef double[::1] _J
    cdef double[::1] _J_prev
    cdef Py_ssize_t[::1] _J_rowadr
    cdef Py_ssize_t[::1] _J_rownnz
    cdef Py_ssize_t[::1] _J_colind
    cdef double[::1] _mr_over_dt
    cdef bint _handle_on
    cdef double[::1] _qvel
    cdef double[::1] _qpos
    cdef double[::1] _d_ctrl
    cdef double[::1] _ten_J
    cdef double[::1] _grav
    cdef double[::1] _sensordata
    cdef double[:, ::1] _xfrc_applied
    cdef double[:, ::1] _site_xpos
    cdef double[:, ::1] _xipos
    cdef public double time

    @cython.locals(k=Py_ssize_t)
    cdef void _copy_ten_J(self)
    @cython.locals(t=Py_ssize_t, start=Py_ssize_t, k=Py_ssize_t, total=cython.double)
    cdef double _row_dot(self, double[::1] J, Py_ssize_t row, double[::1] x)
    @cython.locals(ctrl=cython.double[::1], qv=cython.double[::1], v=cython.double[::1], i=Py_ssize_t,
                   k=Py_ssize_t, r=Py_ssize_t, n_ten=Py_ssize_t, force=cython.double)
    cpdef void step_commands(self, double now, double[::1] motor_torque, double[::1] brake,
                             object handle_wrench=*) except *
    @cython.locals(h=cython.double[::1], xf=cython.double[:, ::1], i=Py_ssize_t, site=Py_ssize_t,
                   body=Py_ssize_t, rx=cython.double, ry=cython.double, rz=cython.double)
    cdef void _apply_handle(self, object w) except *
    @cython.locals(qv=cython.double[::1], dv=cython.double[::1], k=Py_ssize_t, r=Py_ssize_t, t=Py_ssize_t,
                   start=Py_ssize_t, drift=cython.double, a=cython.double)
    cdef void _load_cells(self)
    @cython.locals(raw=cython.double[::1], i=Py_ssize_t, j=Py_ssize_t)
    cpdef SensorSample read_sensors(self, double now, SensorSample out=*)
