"""MCAP captures truncated or garbled anywhere: reading raises NotFinalisedError (or
its CorruptCaptureError) or returns frames; recovery always succeeds; a truncated
file recovers a prefix of what was written. No example may take long (no hang)."""

import time

import pytest
from hypothesis import given
from hypothesis import strategies as st

from _fuzzlib import FILE_SETTINGS, check_capture_bytes, tmp_dir, write_base_capture


@pytest.fixture(scope="module")
def base():
    work = tmp_dir()
    out = {}
    for comp in ("zstd", "none"):
        path = work / f"base-{comp}.mcap"
        frames = write_base_capture(path, comp)
        out[comp] = (path.read_bytes(), frames)
    return out


@FILE_SETTINGS
@given(comp=st.sampled_from(["zstd", "none"]), cut=st.floats(0, 1))
def test_truncated_capture_recovers_a_prefix(base, comp, cut):
    data, frames = base[comp]
    work = WORK
    t0 = time.monotonic()
    check_capture_bytes(data[: int(len(data) * cut)], work, original=frames)
    assert time.monotonic() - t0 < 10


@FILE_SETTINGS
@given(comp=st.sampled_from(["zstd", "none"]), cut=st.floats(0, 1),
       flips=st.lists(st.tuples(st.floats(0, 1), st.integers(0, 255)), min_size=1, max_size=6))
def test_garbled_capture_is_a_clear_error_or_readable(base, comp, cut, flips):
    data = bytearray(base[comp][0])
    for where, value in flips:
        data[min(int(where * len(data)), len(data) - 1)] = value
    data = data[: max(1, int(len(data) * cut))] if cut < 0.5 else data
    work = WORK
    t0 = time.monotonic()
    check_capture_bytes(bytes(data), work)
    assert time.monotonic() - t0 < 10


@FILE_SETTINGS
@given(st.binary(max_size=200).map(lambda b: b"\x89MCAP0\r\n" + b))
def test_random_bytes_after_the_magic(data):
    check_capture_bytes(data, WORK)


WORK = tmp_dir()
