"""Is the link up, in an outage, or gone? Liveliness plus heartbeats, on the receiving island.

The link process holds a liveliness token on each island and sends a signed heartbeat
through its shaped path. Token alive and heartbeats fresh: ``up``. Token alive but no fresh
heartbeat: ``outage`` (the satellite path is cut or lossy). Token gone: ``down`` (the link
process died). :func:`classify` is the pure rule; :class:`LinkMonitor` feeds it from Zenoh.
"""

from __future__ import annotations

import threading
import time

import zenoh

from fathom.bus.liveliness import LivelinessWatch
from fathom.bus.subscribe import sample_size
from fathom.wire import keys
from fathom.wire.auth import Verifier

UP, OUTAGE, DOWN = "up", "outage", "down"


def classify(token_alive: bool, heartbeat_age_s: float | None, timeout_s: float) -> str:
    """``heartbeat_age_s`` is the time since the last authentic heartbeat (None: never)."""
    if not token_alive:
        return DOWN
    if heartbeat_age_s is None or heartbeat_age_s > timeout_s:
        return OUTAGE
    return UP


class LinkMonitor:
    """Watches the link from one island. ``direction`` names the heartbeats that arrive here:
    ``"uplink"`` offshore (the engine's view), ``"downlink"`` onshore."""

    def __init__(self, session: zenoh.Session, key: bytes | None, direction: str = "uplink",
                 timeout_s: float = 1.5, clock=time.monotonic, wall=time.time, not_before: float | None = None):
        self.timeout_s = timeout_s
        self.clock, self.wall = clock, wall
        self.verifier = Verifier(key, not_before=not_before)
        self.last_heartbeat: float | None = None
        self.heartbeats = 0
        self._lock = threading.Lock()
        hb_key = keys.LINK_HEARTBEAT_UP if direction == "uplink" else keys.LINK_HEARTBEAT_DOWN
        self._watch = LivelinessWatch(session, keys.LINK_ALIVE)
        self._sub = session.declare_subscriber(hb_key, self._on_heartbeat)

    def _on_heartbeat(self, sample: zenoh.Sample) -> None:
        att = sample.attachment
        if sample_size(sample) > keys.max_bytes(str(sample.key_expr)):
            return
        with self._lock:  # HMAC of ~60 B: a few microseconds
            if self.verifier.verify(str(sample.key_expr), sample.payload.to_bytes(),
                                    None if att is None else att.to_bytes(), self.wall()):
                self.last_heartbeat = self.clock()
                self.heartbeats += 1

    def state(self) -> str:
        with self._lock:
            age = None if self.last_heartbeat is None else self.clock() - self.last_heartbeat
        return classify(self._watch.is_alive(), age, self.timeout_s)

    def close(self) -> None:
        self._sub.undeclare()
        self._watch.close()

    def __enter__(self) -> "LinkMonitor":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
