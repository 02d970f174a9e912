"""Generate `enums.py`, one IntEnum per value table of heavylift.dbc.

A value table belongs to a signal name; every message that carries that signal
must give it the same table (one meaning per name), else generation fails.
Run after editing the DBC: `python -m heavylift.dbc.generate_enums`; a test
fails while the file and the DBC disagree.
"""

from __future__ import annotations

import sys
from pathlib import Path

from heavylift.dbc.protocol import load_protocol

ENUMS_FILE = Path(__file__).with_name("enums.py")

HEADER = '''"""Enums of the DBC's value tables. Generated from heavylift.dbc by
`python -m heavylift.dbc.generate_enums`: do not edit by hand."""

import enum
'''


def value_tables(protocol) -> dict[str, tuple[dict[int, str], list[str]]]:
    """{signal name: ({value: label}, [messages carrying it])}, checked for one meaning per name."""
    tables: dict[str, tuple[dict[int, str], list[str]]] = {}
    for message in protocol.db.messages:
        for signal in message.signals:
            if not signal.choices:
                continue
            table = {int(v): str(label) for v, label in signal.choices.items()}
            if signal.name in tables:
                known, carriers = tables[signal.name]
                if known != table:
                    raise ValueError(f"{signal.name} has different value tables in {carriers[0]} and {message.name}")
                carriers.append(message.name)
            else:
                tables[signal.name] = (table, [message.name])
    return tables


def _carriers(names: list[str]) -> str:
    """DRIVE_CMD_LA_A, DRIVE_CMD_LA_B, ... -> 'DRIVE_CMD_*' where they share leading words."""
    if len(names) == 1:
        return names[0]
    common = []
    for words in zip(*(n.split("_") for n in names)):
        if len(set(words)) > 1:
            break
        common.append(words[0])
    return "_".join(common) + "_*" if common else ", ".join(names)


def render(protocol) -> str:
    out = [HEADER]
    for name, (table, carriers) in sorted(value_tables(protocol).items()):
        out.append(f"\n\nclass {name}(enum.IntEnum):\n    \"\"\"{_carriers(carriers)} {name}.\"\"\"\n\n")
        out += [f"    {label} = {value}\n" for value, label in sorted(table.items())]
    return "".join(out)


def main() -> int:
    text = render(load_protocol())
    ENUMS_FILE.write_text(text, encoding="utf-8")
    print(f"wrote {ENUMS_FILE}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
