"""The codec's errors: what cannot be encoded, named by message and signal, and layouts it refuses.

Shared by the generated codec (generated_codec.py) and MessageCodec (codec.py);
only raised, never on the path of a value that encodes.
"""

from __future__ import annotations

import numbers


class EncodeError(ValueError):
    """A value cannot be encoded: names the message, the signal and what is allowed."""

    def __init__(self, message: str, signal: str | None, detail: str):
        self.message_name = message
        self.signal_name = signal
        where = f"{message}.{signal}" if signal else message
        super().__init__(f"{where}: {detail}")


class LayoutError(ValueError):
    """The DBC uses a signal layout the generated codec does not support."""


def show(value, limit: int = 200) -> str:
    """repr for an error message: bounded, and safe for ints past Python's 4300-digit str limit."""
    try:
        text = repr(value)
    except ValueError:
        return f"<{type(value).__name__} too large to print>"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def out_of_range(message, signal, value, minimum, maximum, unit):
    unit = f" {unit}" if unit else ""
    raise EncodeError(message, signal, f"{show(value)} is outside the allowed range [{minimum}, {maximum}]{unit}")


def not_a_number(message, values, known, exc):
    for name in known:
        v = values[name]
        if not isinstance(v, numbers.Real):
            raise EncodeError(message, name, f"expected a number, got {show(v)} ({type(v).__name__})") from None
    raise EncodeError(message, None, f"cannot encode {show(dict(values))}: {type(exc).__name__}: {exc}") from None


def unknown(message, values, known):
    extra = sorted(set(values) - set(known), key=repr)  # keys need not be strings, nor comparable
    raise EncodeError(message, extra[0] if extra else None, f"unknown signal(s) {show(extra)}; {message} has {list(known)}")


def missing(message, signal, known):
    return EncodeError(message, signal, f"missing; {message} needs all of {list(known)}")


def not_a_mapping(message, values):
    return EncodeError(message, None, f"expected a mapping of signal values, got {type(values).__name__}")
