"""The operator's public API for other services: the uplink frames a station sends (the
console is a second operator station) and the scripted valve task (the engine's benchmark).
Other services import the operator only through this module."""

from .core import OperatorOutputs, coded_state, frames_due, frames_message, state_encoder
from .script import TaskScript
from .uplink import publish, write_stream

__all__ = ["OperatorOutputs", "TaskScript", "coded_state", "frames_due", "frames_message", "publish", "state_encoder",
           "write_stream"]
