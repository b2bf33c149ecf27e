"""The arm's public API for other services: its pure core (the MuJoCo arm under impedance
control) and the core's configuration, which the demonstration recorder, the console's
demonstration mode and the ROS 2 arm node drive on their own clock. Other services import the
arm only through this module."""

from .config import ArmConfig
from .core import ArmCore, Target

__all__ = ["ArmConfig", "ArmCore", "Target"]
