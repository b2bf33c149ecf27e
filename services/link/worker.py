"""The link's worker thread: feeds the shaping core what the callbacks queued, puts out on
the far island what is due, re-issues queries there and carries their replies back, sends
the heartbeats and publishes the accounting."""

from __future__ import annotations

import logging
import queue

import zenoh

from fathom.services.link.core import heartbeat_carried, wait_time
from fathom.wire import keys
from fathom.wire.codec import encode
from fathom.wire.messages import Heartbeat, LinkStats

from .ingress import PendingQuery, QueryItem, ReplyItem
from .settings import TARGET

log = logging.getLogger("fathom.link")


class Worker:
    """The worker of :class:`~fathom.services.link.service.LinkService` (one thread; it holds
    the service's lock while it touches the core)."""

    def _run(self) -> None:
        next_hb = self.clock()
        next_stats = self.clock() + 1.0 / self.settings.stats_hz
        first = None
        while not self._stopping.is_set():
            try:
                now = self.clock()
                with self._lock:
                    self._take_ingress(first)
                    first = None
                    self._take_overload(now)
                    if now >= next_hb:
                        self._send_heartbeats(now)
                        next_hb = now + 1.0 / self.core.profile.heartbeat_hz
                    self._deliver(self.core.advance(self.clock()))
                    self._forget_dropped()
                    self._expire_queries(now)
                    if now >= next_stats:
                        self._publish_stats()
                        next_stats = now + 1.0 / self.settings.stats_hz
                    wake_at = self.core.next_event()
                now = self.clock()
                timeout = wait_time(wake_at, now, idle=min(next_hb, next_stats) - now)
                if timeout > 0:
                    try:
                        first = self._ingress.get(timeout=timeout)
                    except queue.Empty:
                        pass
            except Exception:  # never let one bad message kill the link
                log.exception("link worker error (continuing)")

    def _take_ingress(self, first: tuple | None) -> None:
        ingress = self._ingress
        while first is not None or not ingress.empty():
            item, first = (first if first is not None else ingress.get_nowait()), None
            kind, direction, obj, *rest = item
            if kind == "put":
                att = 0 if obj.attachment is None else len(obj.attachment)
                self.core.offer(obj.t_recv, direction, obj.key, len(obj.payload), att, item=("put", obj))
            elif kind == "query":
                self._offer_query(direction, obj, rest[0])
            elif kind == "reply":
                self._offer_reply(direction, obj, rest[0])
            elif kind == "reply_done":
                pending = self._pending.get(obj)
                if pending is not None:  # the end of replies crosses the link too (no payload)
                    key = f"{_query_key(pending)}#end"
                    self.core.offer(rest[0], direction, key, 0, 0, item=("reply_done", obj), key_len=0)
            elif kind == "control":
                self._control(obj)

    def _offer_query(self, direction: str, query: zenoh.Query, t: float) -> None:
        qid = next(self._qids)
        self._pending[qid] = PendingQuery(query, t + 2 * self.settings.query_timeout_s)
        payload = None if query.payload is None else query.payload.to_bytes()
        att = None if query.attachment is None else query.attachment.to_bytes()
        selector = str(query.selector)
        item = QueryItem(qid, selector, payload, att)
        size = len(payload or b"") + len(str(query.parameters))
        key = str(query.key_expr)
        # A query lost on the way leaves the asker to time out; its pending entry expires.
        self.core.offer(t, direction, key + "?", size, len(att or b""), item=("query", item),
                        key_len=len(key.encode()))

    def _offer_reply(self, direction: str, item: ReplyItem, t: float) -> None:
        pending = self._pending.get(item.qid)
        if pending is None:
            return  # the query expired meanwhile
        key = item.key if item.key is not None else f"{_query_key(pending)}#error"
        att = 0 if item.attachment is None else len(item.attachment)
        key_len = len(item.key.encode()) if item.key is not None else 0
        # Counted before offering: a drop, on arrival or later, comes back through
        # core.dropped and is taken off again in _forget_dropped.
        pending.outstanding += 1
        self.core.offer(t, direction, key, len(item.payload), att, item=("reply", item), key_len=key_len)

    def _deliver(self, deliveries) -> None:
        for d in deliveries:
            kind, obj = d.item
            if kind != "heartbeat":
                self._last_delivery[d.direction] = max(self._last_delivery[d.direction], d.t_deliver)
            if kind == "put":
                session = self._sessions[TARGET[d.direction]]
                qos = dict(congestion_control=obj.congestion_control, priority=obj.priority, express=obj.express)
                if obj.delete:
                    session.delete(obj.key, attachment=obj.attachment, **qos)
                else:
                    session.put(obj.key, obj.payload, attachment=obj.attachment, **qos)
            elif kind == "heartbeat":
                self._sessions[TARGET[d.direction]].put(obj[0], obj[1], attachment=obj[2])
            elif kind == "query":
                self._sessions[TARGET[d.direction]].get(
                    obj.selector, self._on_reply(_reverse(d.direction), obj.qid), payload=obj.payload,
                    attachment=obj.attachment, consolidation=zenoh.ConsolidationMode.NONE,
                    timeout=self.settings.query_timeout_s)
            elif kind == "reply":
                pending = self._pending.get(obj.qid)
                if pending is None:
                    continue
                pending.outstanding -= 1
                if obj.key is None:
                    pending.query.reply_err(obj.payload)
                else:
                    pending.query.reply(obj.key, obj.payload, attachment=obj.attachment)
                if pending.done and pending.outstanding == 0:
                    self._finish_query(obj.qid)
            elif kind == "reply_done":
                pending = self._pending.get(obj)
                if pending is not None:
                    pending.done = True
                    if pending.outstanding == 0:
                        self._finish_query(obj)

    def _forget_dropped(self) -> None:
        # A reply the link lost never comes out: stop waiting for it, so the query can finish
        # once its end marker has crossed. A lost query or end marker leaves the asker to time
        # out, as over a real link; the pending entry expires.
        dropped, self.core.dropped = self.core.dropped, []
        for _direction, item, _cause in dropped:
            if item is not None and item[0] == "reply":
                pending = self._pending.get(item[1].qid)
                if pending is not None:
                    pending.outstanding -= 1
                    if pending.done and pending.outstanding == 0:
                        self._finish_query(item[1].qid)

    def _finish_query(self, qid: int) -> None:
        pending = self._pending.pop(qid, None)
        if pending is not None:
            pending.query.drop()

    def _expire_queries(self, now: float) -> None:
        for qid in [q for q, p in self._pending.items() if now > p.deadline]:
            self._finish_query(qid)

    def _send_heartbeats(self, now: float) -> None:
        stamp = self.wall()
        profile = self.core.profile
        for direction, key in (("uplink", keys.LINK_HEARTBEAT_UP), ("downlink", keys.LINK_HEARTBEAT_DOWN)):
            self._hb_seq[direction] += 1
            payload = encode(Heartbeat(seq=self._hb_seq[direction] & 0xFFFFFFFF, stamp=stamp, direction=direction))
            attachment = self._signer.sign(key, payload, stamp)
            if heartbeat_carried(profile, self._last_delivery[direction], now):
                # the path delivered data within the period: the far end says so itself
                self.heartbeats_local[direction] += 1
                self._sessions[TARGET[direction]].put(key, payload, attachment=attachment)
                continue
            self.core.offer(now, direction, key, len(payload), len(attachment),
                            item=("heartbeat", (key, payload, attachment)))

    def _stats_body(self, timeline: bool = False) -> dict:
        body = self.core.stats(self.clock(), timeline=timeline)
        body["pending_queries"] = len(self._pending)
        body["heartbeats_local"] = dict(self.heartbeats_local)
        body["control_rejected"] = {k: v for k, v in self._control_verifier.counts.items() if k != "accepted"}
        body["wall_time"] = self.wall()
        return body

    def _publish_stats(self) -> None:
        body = self._stats_body()
        payload = encode(LinkStats(stamp=self.wall(), body=body))
        self._telemetry.update(body)
        stamp = self.wall()
        for session in self._sessions.values():
            session.put(keys.LINK_STATS, payload, attachment=self._signer.sign(keys.LINK_STATS, payload, stamp))


def _query_key(pending: PendingQuery) -> str:
    return str(pending.query.key_expr)


def _reverse(direction: str) -> str:
    return "downlink" if direction == "uplink" else "uplink"
