"""The operator's public API for other services: the uplink frames a station sends (the
console is a second operator station) and the scripted valve task (the engine's benchmark).
Other services import the operator only through this module."""

from .core import OperatorOutputs, frames_due, frames_message
from .script import TaskScript

__all__ = ["OperatorOutputs", "TaskScript", "frames_due", "frames_message"]
