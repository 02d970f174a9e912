"""atheris target: the DBC codec (decode_frame, decode, encode, encode_e2e).

    python tests/fuzz/fuzz_codec.py -atheris_runs=1000000
"""

import _atheris_main  # noqa: F401  (sys.path)

P = None


def load():
    global P
    from _fuzzlib import protocol

    P = protocol()


def _value(fdp, s):
    kind = fdp.ConsumeIntInRange(0, 9)
    if kind <= 4:
        return fdp.ConsumeFloatInRange(s.minimum - 1, s.maximum + 1)
    if kind == 5:
        return fdp.ConsumeRegularFloat() if fdp.ConsumeBool() else fdp.ConsumeFloat()  # nan, inf included
    if kind == 6:
        return fdp.ConsumeInt(fdp.ConsumeIntInRange(1, 80))
    if kind == 7:
        return fdp.ConsumeUnicodeNoSurrogates(3)
    if kind == 8:
        return [None, True, b"\x01", 1j, [1.0], {}][fdp.ConsumeIntInRange(0, 5)]
    return fdp.ConsumeIntInRange(-(1 << 33), 1 << 33)


def TestOneInput(data: bytes) -> None:
    import atheris

    from _fuzzlib import check_decode, check_decode_frame, check_encode

    fdp = atheris.FuzzedDataProvider(data)
    codecs = P.messages
    codec = codecs[fdp.ConsumeIntInRange(0, len(codecs) - 1)]
    mode = fdp.ConsumeIntInRange(0, 3)
    if mode == 0:
        frame_id = codec.frame_id if fdp.ConsumeBool() else fdp.ConsumeInt(4)
        extended = fdp.ConsumeBool()
        is_fd = (None, True, False)[fdp.ConsumeIntInRange(0, 2)]
        n = codec.length if fdp.ConsumeBool() else fdp.ConsumeIntInRange(0, 72)
        payload = fdp.ConsumeBytes(n)
        if codec.e2e and len(payload) == codec.length and fdp.ConsumeBool():
            payload = payload[:-2] + codec.crc(payload).to_bytes(2, "little")  # get past the CRC
        check_decode_frame(frame_id, payload, extended, is_fd)
    elif mode == 1:
        check_decode(codec, fdp.ConsumeBytes(fdp.ConsumeIntInRange(0, 72)))
    else:
        values = {s.name: _value(fdp, s) for s in codec.signals if fdp.ConsumeIntInRange(0, 15)}
        if fdp.ConsumeIntInRange(0, 15) == 0:
            values[fdp.ConsumeUnicodeNoSurrogates(4)] = 0
        check_encode(codec, values)


if __name__ == "__main__":
    _atheris_main.run(load, TestOneInput)
