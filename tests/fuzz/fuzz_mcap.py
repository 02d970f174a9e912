"""atheris target: CaptureReader and recover_file on truncated / garbled captures.

The input mutates a small valid capture (truncate, overwrite bytes, splice), since
random bytes would almost never get past the MCAP magic. Files live in /dev/shm.

    python tests/fuzz/fuzz_mcap.py -atheris_runs=1000000
"""

import _atheris_main  # noqa: F401

BASES = []
WORK = None


def load():
    global WORK
    from _fuzzlib import tmp_dir, write_base_capture

    import heavylift.gateway.capture.reader  # noqa: F401
    import heavylift.gateway.capture.recover  # noqa: F401

    WORK = tmp_dir()
    for comp in ("zstd", "none", "lz4"):
        frames = write_base_capture(WORK / f"base-{comp}.mcap", comp)
        BASES.append(((WORK / f"base-{comp}.mcap").read_bytes(), frames))


def TestOneInput(data: bytes) -> None:
    import atheris

    from _fuzzlib import check_capture_bytes

    fdp = atheris.FuzzedDataProvider(data)
    base, frames = BASES[fdp.ConsumeIntInRange(0, len(BASES) - 1)]
    mode = fdp.ConsumeIntInRange(0, 2)
    buf = bytearray(base)
    if mode == 0:  # pure truncation: recovery must give a prefix
        check_capture_bytes(bytes(buf[: fdp.ConsumeIntInRange(0, len(buf))]), WORK, original=frames)
        return
    for _ in range(fdp.ConsumeIntInRange(1, 8)):
        at = fdp.ConsumeIntInRange(0, len(buf) - 1)
        chunk = fdp.ConsumeBytes(fdp.ConsumeIntInRange(1, 8))
        buf[at: at + len(chunk)] = chunk
    if mode == 2:
        buf = buf[: fdp.ConsumeIntInRange(1, len(buf))]
    check_capture_bytes(bytes(buf), WORK)


if __name__ == "__main__":
    _atheris_main.run(load, TestOneInput)
