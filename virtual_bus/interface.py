"""`HeavyliftBus`: the python-can interface (entry point `can.interface: heavylift`).

Two ways to join a bus, chosen by the `network` keyword:

- in process:  `can.Bus(interface="heavylift", channel="base", network=net, node="gateway")`
  (or `net.bus("base", node="gateway")`); lockstep with the network's simulated
  clock, `recv` never blocks.
- across processes: `can.Bus(interface="heavylift", channel="base")` connects to
  `heavylift bus serve --channel base` over a local Unix socket; fails at once with
  how to start one if none runs.

Like SocketCAN: the sender gets its own frames back only with
`receive_own_messages=True` (then with `is_rx=False`); error frames are received
unless `ignore_rx_error_frames=True` and bypass the ID filters. Unlike
python-can's socketcan default, FD frames are on (`fd=True`); with `fd=False` a
node neither sends nor sees FD frames.

Raw frames: besides python-can's `send`/`recv`, `send_raw(arbitration_id, data, flags)`
and `recv_raw(timeout)` -> `(timestamp, arbitration_id, flags, data)` or None carry a
frame as its fields (flags: heavylift.dbc.frame_flags). In process no Message is
made at all; across processes they wrap `send`/`recv`. A program that wants raw
frames from any python-can bus checks for the two methods and adapts the others.

Error confinement (in process; see virtual_bus/confinement.py): `state` is
python-can's BusState: ACTIVE (error-active, also error-warning), PASSIVE
(error-passive, or listen-only set through the setter: python-can uses PASSIVE
for both), ERROR (bus-off: python-can has no bus-off member). `error_state`
(our ErrorState enum), `error_counters` (tec, rec) and `bus_off` say it without
ambiguity; `restart()` is the commanded bus-off recovery. A bus-off node's
`send` raises CanOperationError with error_code ENETDOWN, as SocketCAN does.
"""

from __future__ import annotations

import errno
import logging

import can
from can import BusState, CanProtocol, Message

from heavylift.dbc.frame_flags import FLAG_FD, message_flags, message_of
from heavylift.virtual_bus.can_controller import AUTO, BusOffError, Controller, ErrorCounters, ErrorState
from heavylift.virtual_bus.medium import DEFAULT_RX_LIMIT, DEFAULT_TX_LIMIT, TransmitQueueFull
from heavylift.virtual_bus.socketcan_frame import FrameFormatError
from heavylift.virtual_bus.statistics import BusStatistics

LOG = logging.getLogger(__name__)


class HeavyliftBus(can.BusABC):
    """A node's socket on a heavylift virtual CAN bus."""

    def __init__(
        self,
        channel: str | None = None,
        can_filters=None,
        *,
        network=None,
        node: str | None = None,
        receive_own_messages: bool = False,
        reaction_delay: float = 0.0,
        fd: bool = True,
        bitrate: int | None = None,
        data_bitrate: int | None = None,
        ignore_rx_error_frames: bool = False,
        rx_limit: int = DEFAULT_RX_LIMIT,
        tx_limit: int = DEFAULT_TX_LIMIT,
        recovery: str = AUTO,
        bus_error_reporting: bool = True,
        connect_timeout: float = 5.0,
        shutdown_timeout: float = 5.0,
        **kwargs: object,  # python-can passes generic options (single_handle, timing, ...)
    ):
        if channel is None:
            raise can.CanInitializationError("the heavylift interface needs a channel, e.g. channel='base'")
        self.channel = channel
        self.node = node
        self._listen_only = False
        self._fd = fd
        self._shutdown_timeout = shutdown_timeout
        self.tx_discarded: int | None = 0  # after shutdown(): frames sent here that never reached the bus
        if network is not None:
            try:
                self._check_bitrates(network.medium(channel), bitrate, data_bitrate)
                self._link = network.link(
                    channel,
                    node=node or f"{channel}-node{len(network.medium(channel).ports) + 1}",
                    reaction_delay=reaction_delay,
                    receive_own_messages=receive_own_messages,
                    receive_error_frames=not ignore_rx_error_frames,
                    fd=fd,
                    rx_limit=rx_limit,
                    tx_limit=tx_limit,
                    recovery=recovery,
                    bus_error_reporting=bus_error_reporting,
                )
            except ValueError as error:
                raise can.CanInitializationError(str(error)) from error
            # lockstep fast path: recv reads the port's queue directly
            self._local_rx = self._link.rx
            self.channel_info = f"heavylift bus {channel!r} (in process, node {self._link.port.node!r})"
        else:
            from heavylift.virtual_bus.client import RemoteLink  # sockets only when asked for

            if reaction_delay:
                raise can.CanInitializationError("reaction_delay applies only in process (network=...)")
            if recovery != AUTO or not bus_error_reporting:
                raise can.CanInitializationError("recovery= and bus_error_reporting= apply only in process (network=...)")
            self._link = RemoteLink(
                channel,
                node=node,
                receive_own_messages=receive_own_messages,
                receive_error_frames=not ignore_rx_error_frames,
                fd=fd,
                connect_timeout=connect_timeout,
            )
            self._check_bitrates(self._link, bitrate, data_bitrate)
            self._local_rx = None
            self.channel_info = f"heavylift bus {channel!r} (server {self._link.address_text}, clock {self._link.clock})"
        self._can_protocol = CanProtocol.CAN_FD if fd else CanProtocol.CAN_20
        super().__init__(channel, can_filters=can_filters, **kwargs)

    @staticmethod
    def _check_bitrates(medium, bitrate, data_bitrate) -> None:
        # the bus sets the bitrate; a node asking for another would be a wiring error
        for name, asked, actual in (("bitrate", bitrate, medium.bitrate), ("data_bitrate", data_bitrate, medium.data_bitrate)):
            if asked is not None and float(asked) != float(actual):
                raise can.CanInitializationError(
                    f"bus {medium.channel!r} runs at {name}={actual:.0f} bit/s; this node asked for {asked}"
                )

    # -- python-can contract ------------------------------------------------------------

    def _check_open(self) -> None:
        if self._is_shutdown:
            raise can.CanOperationError(f"bus {self.channel!r} is shut down")

    def send(self, msg: Message, timeout: float | None = None) -> None:
        self._check_sending(msg.is_fd)
        try:
            self._link.send(msg, timeout)
        except (FrameFormatError, TransmitQueueFull, BusOffError) as error:
            raise self._send_error(error) from error

    def send_raw(self, arbitration_id: int, data, flags: int) -> None:
        """Send a frame given as its fields (flags: heavylift.dbc.frame_flags); fails as `send` does."""
        self._check_sending(flags & FLAG_FD)
        try:
            if self._local_rx is not None:
                self._link.send_raw(arbitration_id, data, flags)
            else:
                self._link.send(message_of(0.0, arbitration_id, flags, data, is_rx=False), None)
        except (FrameFormatError, TransmitQueueFull, BusOffError) as error:
            raise self._send_error(error) from error

    def _check_sending(self, fd) -> None:
        self._check_open()
        if self._listen_only:
            raise can.CanOperationError(f"bus {self.channel!r} is in listen-only mode (state PASSIVE); cannot send")
        if fd and not self._fd:
            raise can.CanOperationError(f"CAN FD frame on bus {self.channel!r} opened with fd=False; open it with fd=True")

    def _send_error(self, error: Exception) -> can.CanOperationError:
        """The python-can error for what the medium raised."""
        if isinstance(error, FrameFormatError):
            return can.CanOperationError(f"invalid frame for bus {self.channel!r}: {error}")
        if isinstance(error, BusOffError):
            return can.CanOperationError(str(error), error_code=errno.ENETDOWN)
        return can.CanOperationError(str(error))

    def recv(self, timeout: float | None = None) -> Message | None:
        self._check_open()
        rx = self._local_rx
        if rx is not None:
            # in process the port already applied the filters, and waiting is pointless
            return rx.popleft() if rx else None
        return super().recv(timeout)

    def recv_raw(self, timeout: float | None = None) -> tuple | None:
        """The next frame as (timestamp, arbitration_id, flags, data), or None (timeout as for `recv`)."""
        rx = self._local_rx
        if rx is not None and not self._is_shutdown:
            return rx.pop_raw()
        self._check_open()
        msg = self.recv(timeout)
        return None if msg is None else (msg.timestamp, msg.arbitration_id, message_flags(msg), bytes(msg.data))

    def fileno(self) -> int:
        """The server connection's socket, for select() (recv(0) until None first: frames already
        read are buffered in the link). In process there is nothing to wait on: lockstep."""
        if self._local_rx is not None:
            raise NotImplementedError("an in-process heavylift bus runs in lockstep: poll it, there is no file to wait on")
        return self._link.fileno()

    def _recv_internal(self, timeout: float | None) -> tuple[Message | None, bool]:
        rx = self._local_rx
        if rx is not None:
            return (rx.popleft() if rx else None), True
        return self._link.recv(timeout), self._link.filters_applied

    def _matches_filters(self, msg: Message) -> bool:
        # SocketCAN delivers error frames by the error mask (ignore_rx_error_frames), never by the
        # ID filters; BusABC's re-check (served bus only) must not drop what the server let through
        return msg.is_error_frame or super()._matches_filters(msg)

    def _apply_filters(self, filters) -> None:
        self._link.set_filters(filters)

    def flush_tx_buffer(self) -> None:
        """Discard this node's frames still waiting for the bus (in process only)."""
        if self._local_rx is None:
            raise NotImplementedError("flush_tx_buffer works in process only; a served bus owns its queues")
        self._link.port.tx.clear()

    @property
    def state(self) -> BusState:
        """ACTIVE, PASSIVE (error-passive or listen-only) or ERROR (bus-off)."""
        if self._local_rx is not None:
            bus_state = self._link.port.controller.state.bus_state
            if bus_state is not BusState.ACTIVE:
                return bus_state
        return BusState.PASSIVE if self._listen_only else BusState.ACTIVE

    @state.setter
    def state(self, new_state: BusState) -> None:
        if new_state not in (BusState.ACTIVE, BusState.PASSIVE):
            raise ValueError(f"state must be BusState.ACTIVE or BusState.PASSIVE (listen-only), got {new_state!r}")
        self._listen_only = new_state is BusState.PASSIVE

    def shutdown(self) -> None:
        """Leave the bus. A served bus first sends what this node queued (for at most
        `shutdown_timeout` s); frames that never reached the bus are counted in `tx_discarded`
        (None: the server did not say) and logged. In process the bus cannot run on without the
        simulation, so queued frames are discarded and counted (see docs/virtual_bus.md)."""
        if self._is_shutdown:
            return
        super().shutdown()
        if self._local_rx is None:
            self.tx_discarded = self._link.close(self._shutdown_timeout)
        else:
            self.tx_discarded = self._link.close()
        if self.tx_discarded:
            LOG.warning("bus %r, node %s: %d frames sent were never transmitted (discarded at shutdown)",
                        self.channel, self.node or "?", self.tx_discarded)
        elif self.tx_discarded is None:
            LOG.warning("bus %r, node %s: the server did not confirm within %g s that every frame sent was "
                        "transmitted; see tx_discarded in `heavylift bus stats`",
                        self.channel, self.node or "?", self._shutdown_timeout)

    @staticmethod
    def _detect_available_configs() -> list[dict]:
        from heavylift.virtual_bus.server import running_channels

        return [{"interface": "heavylift", "channel": channel} for channel in running_channels()]

    # -- heavylift extras ---------------------------------------------------------------

    @property
    def controller(self) -> Controller:
        """This node's CAN controller (error counters, state, history); in process only."""
        if self._local_rx is None:
            raise NotImplementedError(
                "error counters are kept by the bus server; a served bus reports them in error frames "
                "(data[6] TEC, data[7] REC, see error_frames.describe_error_frame)"
            )
        return self._link.port.controller

    @property
    def error_state(self) -> ErrorState:
        return self.controller.state

    @property
    def error_counters(self) -> ErrorCounters:
        return self.controller.counters

    @property
    def bus_off(self) -> bool:
        return self.controller.bus_off

    def restart(self, *, immediate: bool = False) -> bool:
        """Commanded bus-off recovery: the controller rejoins after 128 x 11 recessive bits
        (immediate=True: at once, like `ip link set canX type can restart`). False if
        the node was not bus-off."""
        medium = self._link.medium
        return medium.confinement.restart(self.controller, medium.now, immediate=immediate)

    @property
    def link(self):
        """In process, the LocalLink this bus talks through (its port, the network's clock): what the
        simulation's own lockstep loop uses (virtual_bus/rig/lockstep.py)."""
        if self._local_rx is None:
            raise NotImplementedError("a served bus has no in-process link")
        return self._link

    @property
    def rx_pending(self) -> int:
        """Frames waiting in this node's receive queue."""
        return self._link.rx_pending if self._local_rx is None else len(self._local_rx)

    def statistics(self) -> BusStatistics:
        """Load, per-ID and per-node statistics of the whole bus this node is on."""
        return self._link.statistics()

    def load(self) -> float:
        """Bus load since the bus started (busy time / elapsed)."""
        return self.statistics().load
