"""The gateway daemon that runs on the vessel: cycle, supervision, frames, configuration, bus I/O, capture."""

from heavylift.dbc.native import select

select()  # compiled modules or their pure-Python sources, decided before any of this package's modules load
