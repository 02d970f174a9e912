"""What the paper reports, and the specifications the results are judged against."""

from __future__ import annotations

from heavylift.control.friction.models import TABLE_I_ACTUAL
from heavylift.virtual_bus.rig.report import TRACKING_SPEC_M

TABLE_I_IDENTIFIED = (10.19, 352.29, 0.182, -1.3e-6)
FIT_MAX_PERCENT = 1.99
FIT_MEAN_PERCENT = 0.40
FIT_PARAM_TOLERANCE = 0.02  # a1..a3 within 2 % of the truth
FRICTIONLESS_MARGIN = 0.10  # compensated within 10 % of frictionless
CLEARLY_WORSE = 1.2  # "uncompensated clearly worse": at least 20 % more error, max and RMS
INSERTION_TOLERANCE_M = {"heavy": 0.010, "light": 0.002}
SETTLE_S = 2.0  # figure 9: endpoint measured after 2 s of settling

__all__ = ["FIT_MAX_PERCENT", "FIT_MEAN_PERCENT", "FIT_PARAM_TOLERANCE", "FRICTIONLESS_MARGIN",
           "INSERTION_TOLERANCE_M", "CLEARLY_WORSE", "SETTLE_S", "TABLE_I_ACTUAL", "TABLE_I_IDENTIFIED", "TRACKING_SPEC_M"]
