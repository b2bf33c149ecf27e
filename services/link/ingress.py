"""The link's ingress: the Zenoh callbacks, which only bound, verify, copy and enqueue
(microseconds each), and what they enqueue.

A put over its key's size bound is refused on its length alone, one whose tag does not verify
(unsigned, forged, stale or replayed: a replay window per direction) is refused too; both are
counted under their cause (``oversize``, ``auth_<cause>``) and never reach the shaper's queue.
Beyond ``max_backlog`` queued items the callbacks only count (cause ``overload``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import zenoh

from fathom.bus.subscribe import sample_size
from fathom.wire import keys


@dataclass(slots=True)
class PendingQuery:
    query: Any  # zenoh.Query, answered on the asking island
    deadline: float
    outstanding: int = 0  # replies offered to the shaper, neither delivered nor dropped yet
    done: bool = False


@dataclass(slots=True)
class PutItem:
    """A put (or delete) copied out of Zenoh, with its QoS so it leaves as it came."""

    key: str
    payload: bytes
    attachment: bytes | None
    t_recv: float
    delete: bool
    congestion_control: Any
    priority: Any
    express: bool


@dataclass(slots=True)
class QueryItem:
    qid: int
    selector: str
    payload: bytes | None
    attachment: bytes | None


@dataclass(slots=True)
class ReplyItem:
    qid: int
    key: str | None  # None: an error reply
    payload: bytes
    attachment: bytes | None


class Ingress:
    """The callbacks of :class:`~fathom.services.link.service.LinkService` (its state: the
    ingress queue, the verifiers, the overload counts)."""

    def _enqueue(self, item: tuple) -> None:
        self._ingress.put(item)

    def _on_put(self, direction: str):
        verifier, lock = self._verifiers[direction], self._verify_locks[direction]

        def callback(sample: zenoh.Sample) -> None:
            key = str(sample.key_expr)
            if sample_size(sample) > keys.max_bytes(key):
                self._count_overload(direction, sample, "oversize")  # never copied
                return
            if self._ingress.qsize() > self.max_backlog:
                self._count_overload(direction, sample)
                return
            att = sample.attachment
            payload, attachment = sample.payload.to_bytes(), None if att is None else att.to_bytes()
            with lock:  # HMAC of a small message: microseconds
                cause = verifier.check(key, payload, attachment, self.wall())
            if cause is not None:
                self._count_overload(direction, sample, f"auth_{cause}")
                return
            self._enqueue(("put", direction, PutItem(
                key, payload, attachment, self.clock(), sample.kind == zenoh.SampleKind.DELETE,
                sample.congestion_control, sample.priority, sample.express)))
        return callback

    def _count_overload(self, direction: str, sample: zenoh.Sample, cause: str = "overload") -> None:
        att = sample.attachment
        with self._overload_lock:
            c = self._overload.setdefault((direction, str(sample.key_expr), cause), [0, 0, 0])
            c[0] += 1
            c[1] += len(sample.payload)
            c[2] += 0 if att is None else len(att)

    def _take_overload(self, now: float) -> None:
        if not self._overload:
            return
        with self._overload_lock:
            counts, self._overload = self._overload, {}
        for (direction, key, cause), (n, payload, att) in counts.items():
            self.core.refuse(now, direction, key, n, payload, att, cause=cause)

    def _on_query(self, direction: str):
        def callback(query: zenoh.Query) -> None:
            size = (0 if query.payload is None else len(query.payload)) + (0 if query.attachment is None else len(query.attachment))
            if size > keys.MAX_BYTES_DEFAULT:
                query.drop()  # the asker times out, as for a lost query
                return
            self._enqueue(("query", direction, query, self.clock()))
        return callback

    def _on_control(self, query: zenoh.Query) -> None:
        self._enqueue(("control", None, query, self.clock()))

    def _on_reply(self, direction: str, qid: int):
        def callback(reply: zenoh.Reply) -> None:
            if reply.ok is not None:
                s = reply.ok
                if sample_size(s) > keys.max_bytes(str(s.key_expr)):
                    return  # counted by the asker's timeout; never copied
                att = s.attachment
                item = ReplyItem(qid, str(s.key_expr), s.payload.to_bytes(), None if att is None else att.to_bytes())
            else:
                item = ReplyItem(qid, None, reply.err.payload.to_bytes(), None)
            self._enqueue(("reply", direction, item, self.clock()))

        def done() -> None:
            self._enqueue(("reply_done", direction, qid, self.clock()))

        return zenoh.handlers.Callback(callback, done)
