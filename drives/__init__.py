"""Drive firmware: state machine, watchdog, E2E reception, force loop, motor model; pure `step(now, ...)`."""

from heavylift.dbc.native import select

select()  # compiled modules or their pure-Python sources, decided before any of this package's modules load
