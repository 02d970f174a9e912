"""A timed virtual CAN bus that python-can programs use as `interface="heavylift"`.

Modules, one job each:
    socketcan_frame  python-can Message <-> SocketCAN can_frame / canfd_frame bytes
    frame            the immutable snapshot of a submitted frame, its arbitration priority
    port             a node's attachment: transmit FIFO, receive queue, filters
    medium           one bus: arbitration, frame times, delivery, load and per-ID statistics
    can_controller   one CAN controller's error counters, thresholds and error state
    confinement      CAN fault confinement on a bus: counting, bus-off, recovery
    error_frames     SocketCAN error frames: building and reading them
    fault_injection  seeded drop / delay / corrupt / error rules and the injector
    window_faults    a stuck-dominant bus, an unplugged node, a babbling node
    clock            simulated and real-time clocks
    network          in-process lockstep: named buses on one simulated clock
    interface        HeavyliftBus, the python-can interface class
    statistics       read-only statistics views, table and dict forms
    wire, client, server
                     `heavylift bus serve`: one bus shared by processes over a Unix socket
"""

from heavylift.dbc.native import select

select()  # compiled modules or their pure-Python sources, decided before any of this package's modules load
