"""An independent reading of ROS 1 messages from their definition text, as Foxglove reads them
(http://wiki.ros.org/msg, the serialisation of http://wiki.ros.org/ROS/Technical%20Overview):
fields in order, little-endian, no padding; string and T[] as a uint32 count then the elements,
T[N] as N elements. Written apart from gateway/capture so the tests do not check the writer
with its own reader. Also the test harness that feeds python-can messages to a Recorder."""

import struct

SIZES = {"bool": ("<B", 1), "int8": ("<b", 1), "uint8": ("<B", 1), "int16": ("<h", 2), "uint16": ("<H", 2),
         "int32": ("<i", 4), "uint32": ("<I", 4), "int64": ("<q", 8), "uint64": ("<Q", 8),
         "float32": ("<f", 4), "float64": ("<d", 8)}


def parse(definition: str) -> list[tuple[str, str, object]]:
    """(type, name, None | 'var' | N) per field; comments, blank lines and constants skipped."""
    fields = []
    for line in definition.split("\n"):
        code = line.partition("#")[0].strip()
        if not code or "=" in code:
            continue
        type_, name = code.split()
        count = None
        if type_.endswith("]"):
            type_, _, n = type_[:-1].partition("[")
            count = int(n) if n else "var"
        assert type_ in SIZES or type_ == "string", f"a type this reader does not know: {type_}"
        assert name[0].isalpha() and name.replace("_", "a").isalnum(), f"not a ROS 1 field name: {name}"
        fields.append((type_, name, count))
    return fields


def decode(definition: str, payload: bytes) -> dict:
    """The message's fields; asserts that the payload is exactly one message of the definition."""
    out, pos = {}, 0

    def take(n):
        nonlocal pos
        assert pos + n <= len(payload), "payload ends inside a field"
        chunk = payload[pos:pos + n]
        pos += n
        return chunk

    def one(type_):
        if type_ == "string":
            (n,) = struct.unpack("<I", take(4))
            return take(n).decode("utf-8")
        fmt, size = SIZES[type_]
        (value,) = struct.unpack(fmt, take(size))
        if type_ == "bool":
            assert value in (0, 1), f"a bool of {value}"
            return bool(value)
        return value

    for type_, name, count in parse(definition):
        if count is None:
            out[name] = one(type_)
            continue
        n = struct.unpack("<I", take(4))[0] if count == "var" else count
        out[name] = take(n) if type_ == "uint8" else [one(type_) for _ in range(n)]
    assert pos == len(payload), f"{len(payload) - pos} bytes past the last field"
    return out


# ---- feeding a Recorder directly, below the writer thread ------------------------------------------

def recorder(mcap_writer, channel_id: int, *, plans=None, decoded_channel=None):
    """A Recorder writing into `mcap_writer`'s open chunk, every bus on `channel_id`."""
    from heavylift.gateway.capture.recorder import Recorder

    r = Recorder(plans, lambda bus: channel_id, (lambda bus, plan: decoded_channel) if plans else None,
                 lambda item: False)
    r.attach(mcap_writer.chunk, mcap_writer.finish_chunk, mcap_writer.chunk_size)
    return r


def add_frames(rec, msgs, stamps, last: int, bus: str = "x") -> int:
    """python-can messages (log times `stamps` in ns, or None: from their timestamps) numbered after
    `last` (taken modulo 2**32); returns the last sequence number given out. rec.notes says which
    frames were malformed."""
    from heavylift.gateway.capture.inbox import frame_item

    rec.set_sequence(bus, last)
    items = [frame_item(bus, m) for m in msgs] if stamps is None else [
        frame_item(bus, m, ns) for m, ns in zip(msgs, stamps, strict=True)]
    rec.write(items)
    return rec.sequences()[bus]
