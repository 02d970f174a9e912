"""Regenerate `generated_codec.py` and its `.pxd` from the packaged DBC: `python -m heavylift.dbc.generate_codec`.

The source itself is written by codegen.py; rebuild the compiled modules afterwards.
"""

from __future__ import annotations

import sys

from heavylift.dbc.codec import signal_spec
from heavylift.dbc.codegen import MODULE, PXD, render
from heavylift.dbc.protocol import load_database


def dbc_messages(db) -> list:
    """(name, frame_id, length, signal specs) of every message of a cantools database."""
    return [(m.name, m.frame_id, m.length, tuple(signal_spec(s) for s in m.signals)) for m in db.messages]


def main() -> int:
    py, pxd = render(dbc_messages(load_database()))
    MODULE.write_text(py, encoding="utf-8")
    PXD.write_text(pxd, encoding="utf-8")
    print(f"wrote {MODULE} and {PXD.name}; rebuild the compiled modules (pip install -e .)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
