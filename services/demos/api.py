"""The demonstration recorder's public API for other services: the dataset format and the
expert's gains and valve sampling, which the console's demonstration mode records with.
Other services import the recorder only through this module."""

from .recorder import (EXPERT_DAMPING, EXPERT_STIFFNESS, FORMAT, FRAME_NAMES, TARGET_PERIOD_STEPS, ValveRange,
                       sample_valve_pose, save_dataset)

__all__ = ["EXPERT_DAMPING", "EXPERT_STIFFNESS", "FORMAT", "FRAME_NAMES", "TARGET_PERIOD_STEPS", "ValveRange",
           "sample_valve_pose", "save_dataset"]
