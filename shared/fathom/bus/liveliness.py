"""Liveliness helpers: tokens, and a watcher that tracks which tokens are alive.

Liveliness tokens do not cross an application-level bridge such as the link service, so the
link declares its own token on the far island (a mirror) and sends a heartbeat through the
shaped path: token gone means the link process died, token present but heartbeats missing
means an (emulated) outage.
"""

from __future__ import annotations

import threading
import time

import zenoh


def declare_token(session: zenoh.Session, key_expr: str) -> zenoh.LivelinessToken:
    return session.liveliness().declare_token(key_expr)


class LivelinessWatch:
    """Tracks alive tokens under a key expression (with history, so tokens declared before the
    watch count too). Call :meth:`close` (or use ``with``) before closing the session."""

    def __init__(self, session: zenoh.Session, key_expr: str):
        self._lock = threading.Lock()
        self._alive: set[str] = set()
        self.changed_at = time.monotonic()
        self._sub = session.liveliness().declare_subscriber(key_expr, self._on_sample, history=True)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        with self._lock:
            if sample.kind == zenoh.SampleKind.PUT:
                self._alive.add(key)
            else:
                self._alive.discard(key)
            self.changed_at = time.monotonic()

    @property
    def alive(self) -> set[str]:
        with self._lock:
            return set(self._alive)

    def is_alive(self, key: str | None = None) -> bool:
        with self._lock:
            return bool(self._alive) if key is None else key in self._alive

    def close(self) -> None:
        self._sub.undeclare()

    def __enter__(self) -> "LivelinessWatch":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def token_alive(session: zenoh.Session, key_expr: str, timeout_s: float = 1.0) -> bool:
    """One-shot query: is any token under ``key_expr`` alive right now?"""
    replies = session.liveliness().get(key_expr, timeout=timeout_s)
    return any(r.ok is not None for r in replies)
