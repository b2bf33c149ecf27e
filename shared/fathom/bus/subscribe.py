"""Subscribers whose Zenoh callbacks only copy and enqueue.

A slow callback stalls the session's other subscribers, so the callback does the minimum
(copy key, payload, attachment and a receive time into a plain tuple, append to a queue) and
the service drains the queue in its own thread.
"""

from __future__ import annotations

import queue
import time
from collections.abc import Callable
from dataclasses import dataclass

import zenoh

from fathom.wire import keys


@dataclass(frozen=True, slots=True)
class Received:
    """One sample, copied out of Zenoh's buffers."""

    key: str
    payload: bytes
    attachment: bytes | None
    t_recv: float  # time.monotonic() when the callback ran
    kind: str = "put"  # "put" or "delete"


def copy_sample(sample: zenoh.Sample, now: Callable[[], float] = time.monotonic) -> Received:
    att = sample.attachment
    return Received(
        key=str(sample.key_expr),
        payload=sample.payload.to_bytes(),
        attachment=None if att is None else att.to_bytes(),
        t_recv=now(),
        kind="delete" if sample.kind == zenoh.SampleKind.DELETE else "put",
    )


class Inbox:
    """A thread-safe queue fed by Zenoh callbacks; bounded so a stalled reader loses the
    newest samples (counted in ``overflow``) instead of growing without limit.

    ``max_bytes`` bounds a sample (payload + attachment) before anything is copied: a larger
    one is only counted (``oversize``), so a 10 MB message costs the callback a length check.
    Unset, each key's own bound applies (``fathom.wire.keys.max_bytes``).
    """

    def __init__(self, maxsize: int = 100_000, max_bytes: int | None = None):
        self.queue: queue.Queue[Received] = queue.Queue(maxsize)
        self.overflow = 0
        self.oversize = 0
        self.max_bytes = max_bytes

    def put(self, item: Received) -> None:
        try:
            self.queue.put_nowait(item)
        except queue.Full:
            self.overflow += 1

    def get(self, timeout: float | None = None) -> Received | None:
        try:
            return self.queue.get(timeout=timeout)
        except queue.Empty:
            return None

    def drain(self) -> list[Received]:
        out = []
        while True:
            try:
                out.append(self.queue.get_nowait())
            except queue.Empty:
                return out

    def callback(self, sample: zenoh.Sample) -> None:
        limit = self.max_bytes if self.max_bytes is not None else keys.max_bytes(str(sample.key_expr))
        if sample_size(sample) > limit:
            self.oversize += 1
            return
        self.put(copy_sample(sample))


def sample_size(sample: zenoh.Sample) -> int:
    """Payload plus attachment bytes, without copying either."""
    att = sample.attachment
    return len(sample.payload) + (0 if att is None else len(att))


def subscribe(session: zenoh.Session, key_expr: str, inbox: Inbox | None = None,
              max_bytes: int | None = None) -> tuple[zenoh.Subscriber, Inbox]:
    """Declare a subscriber on ``key_expr`` whose callback copies each sample into ``inbox``
    (samples over ``max_bytes`` are counted and dropped unread)."""
    inbox = inbox if inbox is not None else Inbox(max_bytes=max_bytes)
    sub = session.declare_subscriber(key_expr, inbox.callback)
    return sub, inbox
