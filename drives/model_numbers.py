"""Drive parameters read from the plant model's `<custom><numeric>` entries.

The MJCF is the one description of the machine: drive configs read their
transmission numbers from it instead of keeping copies.
"""

from __future__ import annotations


def numbers_from_model(model, prefix: str, keys: dict[str, str], overrides: dict, drive: str) -> dict:
    """{argument: value} for each `<prefix>_<key>` numeric; keyword overrides win.

    keys maps the numeric's suffix to the config argument it fills. A missing
    numeric raises KeyError naming it.
    """
    numbers = {}
    for key, arg in keys.items():
        if arg in overrides:
            continue
        try:
            numbers[arg] = float(model.numeric(f"{prefix}_{key}").data[0])
        except KeyError:
            raise KeyError(f"MJCF has no <numeric name=\"{prefix}_{key}\"> for drive {drive}") from None
    numbers.update(overrides)
    return numbers
