"""SocketCAN error frames: what a bus tells its listeners about errors and error states.

Error frames to listeners (python-can `Message(is_error_frame=True)`, SocketCAN
layout, so the same code reads them from a real socketcan bus): `arbitration_id`
holds the CAN_ERR_* class bits, data[1] the controller state (CAN_ERR_CRTL_*),
data[2]/data[3] the protocol error type and location, data[6]/data[7] this
node's TEC and REC (with CAN_ERR_CNT set). `error_frame_payload` builds one,
`describe_error_frame` reads one.
"""

from __future__ import annotations

from typing import NamedTuple

from heavylift.virtual_bus.can_controller import PASSIVE_LIMIT, WARNING_LIMIT, Controller, ErrorState
from heavylift.virtual_bus.socketcan_frame import (
    CAN_ERR_ACK,
    CAN_ERR_BUSERROR,
    CAN_ERR_BUSOFF,
    CAN_ERR_CRTL,
    CAN_ERR_PROT,
    CAN_ERR_RESTARTED,
)

# -- SocketCAN error frame constants not in socketcan_frame (linux/can/error.h) ------------
CAN_ERR_CNT = 0x00000200  # data[6] / data[7] hold the TX / RX error counters
CAN_ERR_CRTL_RX_WARNING = 0x04
CAN_ERR_CRTL_TX_WARNING = 0x08
CAN_ERR_CRTL_RX_PASSIVE = 0x10
CAN_ERR_CRTL_TX_PASSIVE = 0x20
CAN_ERR_CRTL_ACTIVE = 0x40
CAN_ERR_PROT_UNSPEC = 0x00
CAN_ERR_PROT_BIT = 0x01
CAN_ERR_PROT_FORM = 0x02
CAN_ERR_PROT_STUFF = 0x04
CAN_ERR_PROT_BIT0 = 0x08  # unable to send a dominant bit
CAN_ERR_PROT_BIT1 = 0x10  # unable to send a recessive bit (stuck dominant)
CAN_ERR_PROT_ACTIVE = 0x40
CAN_ERR_PROT_TX = 0x80  # the error occurred on this node's transmission
CAN_ERR_PROT_LOC_UNSPEC = 0x00
CAN_ERR_PROT_LOC_ACK = 0x19


def crtl_bits(old: ErrorState, new: ErrorState, tec: int, rec: int) -> int:
    """data[1] (CAN_ERR_CRTL_*) for a state change, 0 if none is reported."""
    if new is ErrorState.ERROR_PASSIVE and old is not ErrorState.ERROR_PASSIVE:
        return (CAN_ERR_CRTL_TX_PASSIVE if tec >= PASSIVE_LIMIT else 0) | (CAN_ERR_CRTL_RX_PASSIVE if rec >= PASSIVE_LIMIT else 0)
    if new is ErrorState.ERROR_WARNING and old is ErrorState.ERROR_ACTIVE:
        return (CAN_ERR_CRTL_TX_WARNING if tec >= WARNING_LIMIT else 0) | (CAN_ERR_CRTL_RX_WARNING if rec >= WARNING_LIMIT else 0)
    if new is ErrorState.ERROR_ACTIVE and old is not ErrorState.ERROR_ACTIVE and old is not ErrorState.BUS_OFF:
        return CAN_ERR_CRTL_ACTIVE
    return 0


def error_frame_payload(error_class: int, *, crtl: int = 0, prot_type: int = 0, prot_location: int = 0,
                        tec: int = 0, rec: int = 0) -> tuple[int, bytes]:
    """(can_id error class, 8 data bytes) of a SocketCAN error frame."""
    cls = error_class | CAN_ERR_CNT
    if crtl:
        cls |= CAN_ERR_CRTL
    data = bytes((0, crtl, prot_type, prot_location, 0, 0, min(tec, 255), min(rec, 255)))
    return cls, data


class ErrorFrameInfo(NamedTuple):
    """A decoded SocketCAN error frame (from this bus or a real socketcan one)."""

    bus_error: bool
    protocol: bool
    ack: bool
    bus_off: bool
    restarted: bool
    controller: int  # data[1] CAN_ERR_CRTL_* bits, 0 if no controller-state class
    prot_type: int
    prot_location: int
    tec: int | None  # None unless CAN_ERR_CNT is set
    rec: int | None

    @property
    def error_passive(self) -> bool:
        return bool(self.controller & (CAN_ERR_CRTL_TX_PASSIVE | CAN_ERR_CRTL_RX_PASSIVE))


def describe_error_frame(msg) -> ErrorFrameInfo:
    """Decode a python-can error frame the way SocketCAN defines it."""
    if not msg.is_error_frame:
        raise ValueError("not an error frame (is_error_frame is False)")
    cls = msg.arbitration_id
    data = bytes(msg.data) + bytes(8 - len(msg.data)) if len(msg.data) < 8 else bytes(msg.data)
    counted = bool(cls & CAN_ERR_CNT)
    return ErrorFrameInfo(
        bus_error=bool(cls & CAN_ERR_BUSERROR), protocol=bool(cls & CAN_ERR_PROT), ack=bool(cls & CAN_ERR_ACK),
        bus_off=bool(cls & CAN_ERR_BUSOFF), restarted=bool(cls & CAN_ERR_RESTARTED),
        controller=data[1] if cls & CAN_ERR_CRTL else 0, prot_type=data[2], prot_location=data[3],
        tec=data[6] if counted else None, rec=data[7] if counted else None,
    )


def report_payload(controller: Controller, bus_error: int, prot: tuple, change) -> tuple[int, bytes]:
    """The error frame a port's `controller` reports: the bus-error class `bus_error`
    (0: none) with its protocol (type, location) `prot`, merged with the state change
    `change` ((old, new) or None), and the controller's counters."""
    cls, crtl = bus_error, 0
    if change is not None:
        old, new = change
        crtl = crtl_bits(old, new, controller.tec, controller.rec)
        if new is ErrorState.BUS_OFF:
            cls |= CAN_ERR_BUSOFF
    prot_type, location = prot if bus_error else (0, 0)
    return error_frame_payload(cls, crtl=crtl, prot_type=prot_type, prot_location=location,
                               tec=controller.tec, rec=controller.rec)
