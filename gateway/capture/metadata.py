"""The metadata records a capture file carries: who wrote it, with what setup.

MCAP metadata values are strings, so nested configuration is flattened to
dotted keys (JSON for non-string leaves) and the whole dict is kept once more
under the key "json" so it can be loaded back exactly.
"""

from __future__ import annotations

import hashlib
import json
import platform
import time
from importlib import metadata as importlib_metadata

PRODUCT_RECORD = "heavylift"
CONFIG_RECORD = "config"
RUN_RECORD = "run"


def heavylift_version() -> str:
    try:
        return importlib_metadata.version("heavylift")
    except importlib_metadata.PackageNotFoundError:
        return "unknown"


def _leaf(value) -> str:
    return value if isinstance(value, str) else json.dumps(value, default=str, sort_keys=True)


def flatten(record: dict, prefix: str = "") -> dict[str, str]:
    out: dict[str, str] = {}
    for key, value in record.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            out.update(flatten(value, name + "."))
        else:
            out[name] = _leaf(value)
    return out


def as_record(values: dict) -> dict[str, str]:
    """A metadata record: flattened keys plus the exact JSON under "json"."""
    record = flatten(values)
    record["json"] = json.dumps(values, default=str, sort_keys=True)
    return record


def product_record(*, buses, dbc_name: str | None, dbc_bytes: bytes | None, decode: bool, segment: int) -> dict[str, str]:
    record = {
        "version": heavylift_version(),
        "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "host": platform.node(),
        "python": platform.python_version(),
        "buses": json.dumps(list(buses)),
        "decoded_channels": "true" if decode else "false",
        "segment": str(segment),
    }
    if dbc_bytes is not None:
        record["dbc"] = dbc_name or ""
        record["dbc_sha256"] = hashlib.sha256(dbc_bytes).hexdigest()
    return record
