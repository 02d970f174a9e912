"""Drive parameters read from the robot model's `<custom><numeric>` entries.

The robot model holds the drives' transmission numbers: drive configs read them
from it instead of keeping copies.
"""

from __future__ import annotations


def numbers_from_model(model, prefix: str, keys: dict[str, str], overrides: dict) -> dict:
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
            raise KeyError(f"the robot model has no <numeric name=\"{prefix}_{key}\">") from None
    numbers.update(overrides)
    return numbers
