"""Zenoh islands: session config and clean shutdown (:mod:`.session`), copy-and-enqueue
subscribers (:mod:`.subscribe`), liveliness (:mod:`.liveliness`), link health
(:mod:`.health`). Zenoh is imported only
here and in the services' shells."""

from fathom.bus.health import LinkMonitor, classify
from fathom.bus.liveliness import LivelinessWatch, declare_token, token_alive
from fathom.bus.session import StopRequested, free_endpoint, free_port, open_session, session_config, zenoh_error_text
from fathom.bus.subscribe import Inbox, Received, copy_sample, subscribe

__all__ = [
    "open_session", "session_config", "StopRequested", "zenoh_error_text", "free_port", "free_endpoint", "Inbox", "Received",
    "copy_sample", "subscribe", "LivelinessWatch", "declare_token", "token_alive", "LinkMonitor", "classify",
]
