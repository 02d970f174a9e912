# Types for the compiled form of controller.py (Cython pure-Python mode; see setup.py).
# Only the Controller is typed; the configuration, the measurements and commands and the
# friction plug-ins stay Python classes.

cimport cython
from libc cimport math

# The component classes under C names: the .py imports the same classes under their own.
from heavylift.control.actuators cimport BaseActuators as CBaseActuators
from heavylift.control.admittance cimport Admittance as CAdmittance
from heavylift.control.admittance cimport contact_wrench_into, rotate_wrench_into, shift_wrench_into
from heavylift.control.feedforward cimport AccelerationEstimate as CAccelerationEstimate
from heavylift.control.gravity cimport GravityCompensation as CGravityCompensation
from heavylift.control.gravity cimport LowPass as CLowPass
from heavylift.control.pid cimport JointPid as CJointPid
from heavylift.control.resolved_rate cimport ResolvedRate as CResolvedRate
from heavylift.control.rigid_model cimport ModelPass as CModelPass
from heavylift.control.vecmath cimport clip, dot, matvec, read_vector, to_numpy


cdef class Controller:
    cdef readonly object config
    cdef readonly object model
    cdef readonly object force_limits
    cdef readonly object torque_limits
    cdef readonly double payload_mass
    cdef readonly CBaseActuators actuators
    cdef readonly object design
    cdef readonly CJointPid pid
    cdef readonly CAccelerationEstimate accel
    cdef readonly CGravityCompensation gravity
    cdef readonly CResolvedRate rate
    cdef readonly CAdmittance admittance
    cdef public object friction
    cdef readonly object payload_inertia
    cdef readonly CAccelerationEstimate joint_accel
    cdef readonly CLowPass contact_tare
    cdef public object mode
    cdef bint _started
    cdef double _last_now
    cdef bint _inertial_feedforward, _handle_lever_moment, _desired_accel_source
    cdef CModelPass _at_q, _at_q_des
    cdef Py_ssize_t _ft, _handle_site, _payload, _boom_a, _boom_b  # offsets of the frames' positions in _at_q
    cdef Py_ssize_t _jac_a, _jac_b
    cdef double[::1] _force_limits, _torque_limits, _ref_gain
    cdef double[::1] _q, _qd, _motor, _load_cells, _ft_wrench, _handle_wrench, _joystick
    cdef double[::1] _contact, _handle, _arms
    cdef double[::1] _tau_pid, _qdd_des, _tau_ff, _v_ref, _tau_other, _tau_fc, _tau_request, _tau
    cdef double[::1] _tau_applied, _forces, _strokes, _measured, _inertia, _joint_error, _tracking
    cdef double[::1] _saturated
    cdef double[::1] _non_friction, _non_friction_prev
    cdef bint _have_non_friction_prev

    cdef void _read(self, object value, double[::1] buf, Py_ssize_t n, str name) except *
    @cython.locals(at_q=CModelPass, c="double[::1]")
    cdef void _contact_at_payload(self, const double[:] g_base) except *
    @cython.locals(at_q=CModelPass, h="double[::1]")
    cdef void _handle_at_payload(self, object handle_wrench) except *
    @cython.locals(q="double[::1]", qd="double[::1]", first=bint, dt=double, g_base="double[::1]", at_q=CModelPass,
                   at_q_des=CModelPass, tau_g="double[::1]", mass="double[::1]", contact="double[::1]",
                   tare=CLowPass, i=Py_ssize_t, j=Py_ssize_t, rate=CResolvedRate, twist="double[::1]",
                   q_des="double[::1]", qd_des="double[::1]", tau_pid="double[::1]", tau_ff="double[::1]",
                   qdd_des="double[::1]", inertia="double[::1]", nf="double[::1]", prev="double[::1]",
                   v_ref="double[::1]", tau_other="double[::1]", x_des="double[::1]", x="double[::1]",
                   e="double[::1]")
    cpdef object step(self, double now, object meas)
    @cython.locals(request="double[::1]", forces="double[::1]", tau="double[::1]", i=Py_ssize_t, d=double, r=double)
    cdef void _limit(self) except *
