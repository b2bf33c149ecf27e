"""The link's public API for other services: its control queryable's client (cut, restore,
state), which the console offers its operator. Other services import the link only through
this module."""

from .control import ControlError, request_link

__all__ = ["ControlError", "request_link"]
