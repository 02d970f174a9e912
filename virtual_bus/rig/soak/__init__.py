"""Soaks: the bus at full load for a simulated hour, and the vessel's process layout in real time."""
