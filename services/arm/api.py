"""The arm's public API for other services: its pure core (the MuJoCo arm under impedance
control), which the demonstration recorder and the console's demonstration mode drive on their
own clock. Other services import the arm only through this module."""

from .core import ArmCore, Target

__all__ = ["ArmCore", "Target"]
