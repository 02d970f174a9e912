import math

import pytest

from heavylift.drives.direct_drive import MotorModel, MotorModelConfig


def test_first_order_lag_independent_of_step():
    for dt in (1e-4, 5e-4, 1e-3):
        motor = MotorModel(MotorModelConfig(max_torque=8000.0, time_constant_s=1e-3))
        out = None
        for _ in range(round(1e-3 / dt)):
            out = motor.step(dt, 1000.0)
        assert out.measured_torque == pytest.approx(1000.0 * (1 - math.exp(-1)), rel=1e-9)
        for _ in range(round(5e-3 / dt)):
            out = motor.step(dt, 1000.0)
        assert out.measured_torque == pytest.approx(1000.0, rel=3e-3)


def test_torque_limit():
    motor = MotorModel(MotorModelConfig(max_torque=8000.0))
    for _ in range(20):
        out = motor.step(1e-3, -12_000.0)
    assert out.limited and out.measured_torque == pytest.approx(-8000.0, rel=1e-6)
    assert not motor.step(1e-3, 7000.0).limited


def test_ripple_is_delivered_but_not_reported():
    motor = MotorModel(MotorModelConfig(max_torque=8000.0, time_constant_s=0.0, ripple_fraction=0.02, ripple_periods=24))
    out = motor.step(1e-3, 1000.0, rotor_angle=math.pi / 48)  # sin(24 * pi/48) = 1
    assert out.measured_torque == pytest.approx(1000.0)
    assert out.torque == pytest.approx(1020.0)
