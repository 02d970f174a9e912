"""The enums of heavylift.dbc.enums are the DBC's value tables, and the file is what the generator writes."""

import enum

from heavylift.dbc import enums, load_protocol
from heavylift.dbc.generate_enums import ENUMS_FILE, render


def test_the_enums_file_is_generated_from_the_dbc():
    assert ENUMS_FILE.read_text(encoding="utf-8") == render(load_protocol()), \
        "dbc/enums.py is stale: run python -m heavylift.dbc.generate_enums"


def test_every_value_table_has_its_enum_with_the_same_members():
    protocol = load_protocol()
    seen = set()
    for message in protocol.db.messages:
        for signal in message.signals:
            if not signal.choices:
                continue
            cls = getattr(enums, signal.name)
            assert {m.name: m.value for m in cls} == {str(label): int(v) for v, label in signal.choices.items()}, \
                (message.name, signal.name)
            seen.add(signal.name)
    generated = {n for n, v in vars(enums).items() if isinstance(v, type) and issubclass(v, enum.IntEnum)
                 and v is not enum.IntEnum}
    assert generated == seen  # no enum without its table
