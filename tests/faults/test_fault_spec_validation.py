"""Regression: FaultRule's range checks sat after a `return` (in `babble_id`) and never ran, so a
campaign spec with p=1.5, a zero delay or a zero-bit corruption was silently accepted."""

import pytest

from heavylift.virtual_bus.fault_injection import parse_fault


@pytest.mark.parametrize("spec, message", [("drop:p=1.5", "probability"), ("delay:ids=0x111", "seconds > 0"),
                                           ("corrupt:bits=0", "at least 1 bit")])
def test_out_of_range_fault_specs_are_refused(spec, message):
    with pytest.raises(ValueError, match=message):
        parse_fault(spec)


def test_the_campaign_specs_are_all_valid():
    assert parse_fault("delay:ids=0x111-0x113:p=0.3:seconds=0.0015").seconds == 0.0015
    assert parse_fault("corrupt:ids=0x115:p=0.2:bits=1").bits == 1
