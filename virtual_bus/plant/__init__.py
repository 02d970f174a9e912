"""Physical plant of the heavy-lift deck manipulator (pure physics, no bus I/O).

Entry point: `Plant` (physics.py). Model files and their numbers: model/README.md.
"""
from .base_motion import BaseMotion, SeaState
from .friction import FrictionConfig
from .friction_drift import DriftConfig
from .physics import Plant, Truth
from .sensors import SensorConfig, SensorSample

__all__ = ["Plant", "Truth", "BaseMotion", "SeaState", "FrictionConfig", "DriftConfig",
           "SensorConfig", "SensorSample"]
