"""The control law and estimation, no I/O: rigid model, PID, resolved rate, admittance, gravity, friction."""

from heavylift.dbc.native import select

select()  # compiled modules or their pure-Python sources, decided before any of this package's modules load
