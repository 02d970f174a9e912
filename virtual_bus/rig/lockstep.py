"""The nodes of `heavylift sim` on the in-process network, as its lockstep loop drives them.

After every delivery the nodes react at that instant, always in one order: the taps
(a listen-only node per bus, like candump on the ship: what the capture records), the
plant side bus by bus (its drives and sensor nodes, through the plant host), then the
gateway. The taps and the plant side are the simulation's own: they read and write
their ports' raw frames directly, no python-can Message in between. The gateway is
the vessel's daemon on its python-can buses: its `poll()` runs whenever one of them
holds a frame (it would find nothing otherwise).
"""

from __future__ import annotations

from collections.abc import Callable

from heavylift.dbc.frame_flags import FLAG_BRS, FLAG_ERROR, FLAG_FD
from heavylift.virtual_bus.can_controller import BusOffError
from heavylift.virtual_bus.medium import TransmitQueueFull
from heavylift.virtual_bus.network import Network
from heavylift.virtual_bus.socketcan_frame import FrameFormatError

PLANT_FLAGS = FLAG_FD | FLAG_BRS  # every plant-side frame: a standard-ID CAN FD frame with BRS (drives.io.Frame)

RawSink = Callable[[str, float, int, bytes, int, bool], None]  # (bus, timestamp, frame_id, data, flags, rx)


class Lockstep:
    """The taps, the plant side and the gateway on `network`.

    host: the plant host (`on_frame(now, bus, frame_id, data, is_fd)` -> [(bus, drives.io.Frame)]);
    plant_buses, tap_buses: {bus: in-process HeavyliftBus}; the taps' frames go to `raw_sink`
    (bus, timestamp, frame_id, data, flags, rx) or, as python-can Messages, to `frame_sink`
    (bus, msg). `transmit_filters`: the plant side's frames on their way out (plant/seams.py).
    """

    def __init__(self, network: Network, host, plant_buses: dict, *, tap_buses: dict | None = None,
                 raw_sink: RawSink | None = None, frame_sink: Callable | None = None):
        if raw_sink is not None and frame_sink is not None:
            raise ValueError("give the taps one sink: raw_sink (raw frames) or frame_sink (Messages)")
        if tap_buses and raw_sink is None and frame_sink is None:
            raise ValueError("tap buses need a sink (raw_sink or frame_sink)")
        self.network = network
        self.host = host
        self.raw_sink = raw_sink
        self.frame_sink = frame_sink
        self._plant = tuple((name, bus.link) for name, bus in plant_buses.items())
        self._plant_links = dict(self._plant)
        self._taps = tuple((name, bus.link.rx) for name, bus in (tap_buses or {}).items())
        self.transmit_filters: list = []
        self.send_errors = 0  # plant-side frames the bus refused (bus-off, a full queue): lost, as on the wire
        self.gateway = None
        self._gateway_rx: tuple | None = ()  # the gateway's receive queues; None: poll it after every delivery

    def attach_gateway(self, gateway) -> None:
        """The gateway node: an object with `poll()` and `buses` ({name: python-can bus})."""
        self.gateway = gateway
        queues = []
        try:
            for bus in gateway.buses.values():
                queues.append(bus.link.rx)
        except (AttributeError, NotImplementedError):  # not all in-process heavylift buses: always poll
            self._gateway_rx = None
        else:
            self._gateway_rx = tuple(queues)

    def play(self, before: float) -> int:
        """Every delivery due before `before`, each followed by `poll()`; returns how many stops."""
        return self.network.play(before, self.poll)

    def poll(self) -> None:
        """Every node handles what it received by now (the order in the module docstring)."""
        now = self.network.now
        if self._taps:
            self._poll_taps()
        host = self.host
        for name, link in self._plant:
            rx = link.rx
            while (frame := rx.pop_raw()) is not None:
                flags = frame[2]
                if flags & FLAG_ERROR:
                    continue
                self.send(host.on_frame(now, name, frame[1], frame[3], bool(flags & FLAG_FD)))
        gateway_rx = self._gateway_rx
        if gateway_rx is None:
            self.gateway.poll()
            return
        for rx in gateway_rx:
            if rx:
                self.gateway.poll()
                return

    def _poll_taps(self) -> None:
        sink = self.raw_sink
        if sink is not None:
            for name, rx in self._taps:
                while (frame := rx.pop_raw()) is not None:
                    sink(name, frame[0], frame[1], frame[3], frame[2], True)
        else:
            sink = self.frame_sink
            for name, rx in self._taps:
                while rx:
                    sink(name, rx.popleft())

    def send(self, frames: list) -> None:
        """The plant side's frames [(bus, drives.io.Frame)] to their buses, through the transmit filters."""
        if self.transmit_filters:
            now = self.network.now
            for transmit_filter in self.transmit_filters:
                frames = transmit_filter(now, frames)
        links = self._plant_links
        for bus, frame in frames:
            link = links[bus]
            try:
                link.send_raw(frame.frame_id, frame.data, PLANT_FLAGS)
            except (FrameFormatError, TransmitQueueFull, BusOffError):
                self.send_errors += 1
