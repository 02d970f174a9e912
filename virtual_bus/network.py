"""In-process lockstep: several named buses sharing one simulated clock, no sockets.

A `Network` owns one `Medium` per channel ("base", "end", "tool", ...) and a
`SimulatedClock`. Nodes get ordinary python-can buses from it and call
`bus.send(msg)` / `bus.recv(timeout=0)`; the simulation decides when time moves:

    network = Network(["base", "end", "tool"])
    gateway = network.bus("base", node="gateway")
    drive = network.bus("base", node="drive1", reaction_delay=50e-6)
    while network.now < t_end:
        t = network.next_event_time()           # next delivery on any bus (None: idle)
        t_cycle = min(t, next_tick) if t is not None else next_tick
        network.run_until(t_cycle)              # frames land in receivers' queues
        for node in nodes:                      # nodes react at network.now
            node.poll()                         # bus.recv(timeout=0) ... bus.send(msg)
        if t_cycle == next_tick:
            step_physics(); next_tick += 1e-3

Time rules:
- A frame sent at network time t is submitted at t + that bus's reaction_delay.
- `run_until(t)` starts every transmission due by t and delivers, at their
  end-of-frame times, the frames that end by t, on every bus. Buses never interact
  inside `run_until` (only nodes bridge them, between calls), so playing each bus
  to t in turn is the same as interleaving them in time order.
- `recv` never blocks here: nothing can arrive while a node waits, since time
  moves only in `run_until`.

Besides Messages, a node may send and receive raw frames (`HeavyliftBus.send_raw`,
`recv_raw`: arbitration ID, data, heavylift.dbc.frame_flags bits), which skip the
Message altogether; `play` runs the loop above in one call, a callback per delivery.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping

from can import Message

from heavylift.virtual_bus.clock import SimulatedClock
from heavylift.virtual_bus.fault_injection import FaultInjector
from heavylift.virtual_bus.medium import DEFAULT_BITRATE, DEFAULT_DATA_BITRATE, Medium
from heavylift.virtual_bus.port import Port
from heavylift.virtual_bus.statistics import BusStatistics


class LocalLink:
    """What a HeavyliftBus talks to in process: a port plus the network's clock."""

    def __init__(self, network: Network, port: Port, reaction_delay: float):
        self.network = network
        self.port = port
        self.medium = port.medium
        self.rx = port.rx
        self.reaction_delay = reaction_delay
        self._clock = network.clock

    def send(self, msg: Message, timeout: float | None = None) -> None:
        # timeout is moot: submitting never waits, a full FIFO raises at once
        self.medium.submit(self.port, msg, self._clock.now() + self.reaction_delay)

    def send_raw(self, arbitration_id: int, data, flags: int) -> None:
        self.medium.submit_raw(self.port, arbitration_id, data, flags, self._clock.now() + self.reaction_delay)

    def recv_raw(self):
        """The oldest received frame as (timestamp, arbitration_id, flags, data), or None."""
        return self.rx.pop_raw()

    def set_filters(self, filters) -> None:
        self.port.set_filters(filters)

    def statistics(self) -> BusStatistics:
        return self.medium.statistics()

    def close(self) -> int:
        """Detach; returns how many queued frames were discarded (the medium counts them too)."""
        return self.port.detach()


class Network:
    """Named media on one simulated clock. See the module docstring for the loop."""

    def __init__(
        self,
        channels: Iterable[str] = (),
        *,
        bitrate: float = DEFAULT_BITRATE,
        data_bitrate: float = DEFAULT_DATA_BITRATE,
        stuffing: bool = True,
        faults: Mapping[str, FaultInjector] | None = None,
        start_time: float = 0.0,
    ):
        self.clock = SimulatedClock(start_time)
        self._defaults = {"bitrate": bitrate, "data_bitrate": data_bitrate, "stuffing": stuffing}
        self._media: dict[str, Medium] = {}
        self._playing: list[Medium] = []  # the media in channel order, for the loop
        self._buses: list = []  # the buses made by bus(), for close()
        faults = dict(faults or {})
        for channel in channels:
            self.add_channel(channel, faults=faults.pop(channel, None))
        if faults:
            raise ValueError(f"faults given for unknown channels {sorted(faults)}; channels: {', '.join(self._media)}")

    def add_channel(
        self,
        channel: str,
        *,
        bitrate: float | None = None,
        data_bitrate: float | None = None,
        stuffing: bool | None = None,
        faults: FaultInjector | None = None,
    ) -> Medium:
        """A new bus on this network (bitrates default to the network's)."""
        if channel in self._media:
            raise ValueError(f"channel {channel!r} already exists; channels: {', '.join(self._media)}")
        medium = Medium(
            channel,
            bitrate=bitrate or self._defaults["bitrate"],
            data_bitrate=data_bitrate or self._defaults["data_bitrate"],
            stuffing=self._defaults["stuffing"] if stuffing is None else stuffing,
            faults=faults,
            start_time=self.clock.now(),
        )
        self._media[channel] = medium
        self._playing.append(medium)
        return medium

    @property
    def channels(self) -> tuple[str, ...]:
        return tuple(self._media)

    def medium(self, channel: str) -> Medium:
        try:
            return self._media[channel]
        except KeyError:
            raise ValueError(
                f"no channel {channel!r} on this network; channels: {', '.join(self._media) or '(none)'} "
                "(add one with network.add_channel(name))"
            ) from None

    def bus(
        self,
        channel: str,
        *,
        node: str,
        receive_own_messages: bool = False,
        reaction_delay: float = 0.0,
        **options,
    ):
        """A python-can bus for `node` on `channel`. Options as for HeavyliftBus
        (can_filters, fd, rx_limit, tx_limit, ignore_rx_error_frames)."""
        from heavylift.virtual_bus.interface import HeavyliftBus  # the interface imports this module

        bus = HeavyliftBus(
            channel,
            network=self,
            node=node,
            receive_own_messages=receive_own_messages,
            reaction_delay=reaction_delay,
            **options,
        )
        self._buses.append(bus)
        return bus

    def close(self) -> None:
        """Shut down every bus made by `bus()` (python-can warns about buses left open)."""
        for bus in self._buses:
            bus.shutdown()
        self._buses.clear()

    def __enter__(self) -> Network:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def link(self, channel: str, *, node: str, reaction_delay: float, **port_options) -> LocalLink:
        """Attach a port (used by HeavyliftBus; node code uses `bus`)."""
        if reaction_delay < 0:
            raise ValueError(f"reaction_delay must be >= 0 s, got {reaction_delay!r}")
        port = self.medium(channel).attach(node, **port_options)
        return LocalLink(self, port, reaction_delay)

    @property
    def now(self) -> float:
        return self.clock.now()

    def next_event_time(self) -> float | None:
        """Earliest next delivery on any bus, given what is queued now; None when all are idle."""
        earliest = None
        for medium in self._playing:
            t = medium.next_event_time()
            if t is not None and (earliest is None or t < earliest):
                earliest = t
        return earliest

    def run_until(self, t: float) -> int:
        """Play every bus forward to `t` and set the clock to `t`; returns frames delivered."""
        if t < self.clock.now():
            raise ValueError(f"the network is at t={self.clock.now()!r} s; run_until({t!r}) would go back in time")
        delivered = 0
        for medium in self._playing:
            delivered += medium.run_until(t)
        self.clock.advance_to(t)
        return delivered

    def play(self, before: float, after_delivery: Callable[[], None]) -> int:
        """The lockstep loop: while the next delivery on any bus is due before `before`, run
        to it and call `after_delivery()` (the nodes react; what they send counts from then
        on). Returns the deliveries it stopped at."""
        stops = 0
        while True:
            t = self.next_event_time()
            if t is None or not t < before:
                return stops
            self.run_until(t)
            after_delivery()
            stops += 1

    def statistics(self) -> dict[str, BusStatistics]:
        return {channel: medium.statistics() for channel, medium in self._media.items()}
