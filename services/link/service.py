"""``fathom link``: the Zenoh shell around :class:`~fathom.services.link.core.LinkCore`.

The only process on both islands: one client session per island's router. Zenoh callbacks
only copy and enqueue; one worker thread feeds the core, asks it what is due, and puts that
out on the far island. Forwarded messages keep their payload and attachment byte for byte
(authentication is end to end), but the link checks every put before it queues it: a sample
over its key's size bound is refused on its length alone, and one whose tag does not verify
(unsigned, forged, stale or replayed: the link keeps a replay window per direction) is refused
too, both counted in the accounting under their cause (``oversize``, ``auth_<cause>``), so
unauthenticated traffic never takes the operator stream's place in the queue. Queries and
replies are size-bounded here and verified by the registry and its client.

Queries: a queryable on the asking island takes the query; the query crosses the link
(shaped), is re-issued as a get on the answering island, and every reply, then the end of
replies, crosses back (shaped) before the original query is answered and finalized.
"""

from __future__ import annotations

import itertools
import math
import queue
import json
import logging
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import zenoh
from pydantic import Field

from fathom.bus import declare_token, open_session
from fathom.bus.subscribe import sample_size
from fathom.config import ServiceSettings, settings_config
from fathom.services.link.control import parse_request, sign_reply
from fathom.services.link.core import LinkCore, heartbeat_carried, wait_time
from fathom.services.link.profile import Profile, load_profile, parse_profile
from fathom.telemetry import Telemetry
from fathom.telemetry.entities import LinkView
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier
from fathom.wire.codec import encode
from fathom.wire.messages import Heartbeat, LinkStats

log = logging.getLogger("fathom.link")

ISLANDS = ("onshore", "offshore")
# A direction leaves one island and arrives on the other.
SOURCE = {"uplink": "onshore", "downlink": "offshore"}
TARGET = {"uplink": "offshore", "downlink": "onshore"}


class LinkSettings(ServiceSettings):
    model_config = settings_config("link")
    section: str = Field(default="link", exclude=True)
    onshore: str = Field(default="tcp/127.0.0.1:7447", description="onshore island's router")
    offshore: str = Field(default="tcp/127.0.0.1:7448", description="offshore island's router")
    profile: str = Field(default="netem/lab.yaml", description="link profile (YAML)")
    uplink_keys: list[str] = Field(default_factory=lambda: list(keys.UPLINK_PUTS))
    downlink_keys: list[str] = Field(default_factory=lambda: list(keys.DOWNLINK_PUTS))
    onshore_queryables: list[str] = Field(default_factory=lambda: list(keys.ONSHORE_QUERYABLES),
                                          description="answered onshore, asked from offshore")
    offshore_queryables: list[str] = Field(default_factory=list, description="answered offshore, asked from onshore")
    query_timeout_s: float = Field(default=10.0, gt=0)
    stats_hz: float = Field(default=1.0, gt=0)
    connect_wait_s: float = Field(default=30.0, ge=0, description="how long to wait for each island's router at start")
    stats_file: Path | None = Field(default=None, description="JSON written at stop; default run_dir/link_stats.json")


@dataclass(slots=True)
class _PendingQuery:
    query: Any  # zenoh.Query, answered on the asking island
    deadline: float
    outstanding: int = 0  # replies offered to the shaper, neither delivered nor dropped yet
    done: bool = False


@dataclass(slots=True)
class _PutItem:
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
class _QueryItem:
    qid: int
    selector: str
    payload: bytes | None
    attachment: bytes | None


@dataclass(slots=True)
class _ReplyItem:
    qid: int
    key: str | None  # None: an error reply
    payload: bytes
    attachment: bytes | None


class LinkService:
    """Start with :meth:`start` (or ``with``), stop with :meth:`stop` (returns final stats)."""

    def __init__(self, settings: LinkSettings, profile: Profile, key: bytes | None,
                 clock=time.monotonic, wall=time.time):
        _check_no_loop(settings)
        self.settings = settings
        self.stop_requested: threading.Event | None = None  # set by serve(): a signal ends the wait for a router
        self.key = key
        self.clock, self.wall = clock, wall
        self.core = LinkCore(profile, clock(), seed=settings.seed, keep_dropped=True)
        self._lock = threading.Lock()  # guards the core between worker and stop()
        # Callbacks put, the worker gets: SimpleQueue is C code, the cheapest wake-up there is.
        self._ingress: queue.SimpleQueue = queue.SimpleQueue()
        # Beyond this backlog the callbacks stop copying and only count (drop cause "overload"),
        # so a flood cannot grow the process without limit.
        self.max_backlog = 100_000
        self._overload: dict[tuple[str, str], list[int]] = {}
        self._overload_lock = threading.Lock()
        self._stopping = threading.Event()
        self._worker: threading.Thread | None = None
        self._sessions: dict[str, zenoh.Session] = {}
        self._declared: list[Any] = []
        self._pending: dict[int, _PendingQuery] = {}
        self._qids = itertools.count(1)
        self._signer = Signer(key)
        self._reply_signer = Signer(key)  # control replies (the worker thread only)
        # not_before: nothing sent before this link started can be replayed through it
        self._control_verifier = Verifier(key, not_before=wall())
        self._verifiers = {d: Verifier(key, not_before=wall()) for d in SOURCE}
        self._verify_locks = {d: threading.Lock() for d in SOURCE}  # callbacks run on several threads
        self._hb_seq = {d: 0 for d in SOURCE}
        self._last_delivery = {d: -math.inf for d in SOURCE}  # link clock: the last message out of each direction
        self.heartbeats_local = {d: 0 for d in SOURCE}  # heartbeats the data stood in for (not on the link)
        self.final_stats: dict | None = None  # the run's accounting, set by "finish" or stop()
        self._stopped = False
        self._telemetry = LinkView(Telemetry.for_service("link", settings))  # no-op outside a recorded run

    # ---------------------------------------------------------------- lifecycle

    def start(self) -> "LinkService":
        s = self.settings
        try:
            for island, endpoint in (("onshore", s.onshore), ("offshore", s.offshore)):
                self._sessions[island] = open_session(connect=[endpoint], retry_s=s.connect_wait_s, stop=self.stop_requested,
                                                      announce=lambda m, i=island: log.info("%s: %s", i, m))
            for direction, key_list in (("uplink", s.uplink_keys), ("downlink", s.downlink_keys)):
                session = self._sessions[SOURCE[direction]]
                for key in key_list:
                    self._declared.append(session.declare_subscriber(key, self._on_put(direction)))
            # A queryable sits on the island that asks; the query travels to the island that answers.
            for answering, key_list in (("onshore", s.onshore_queryables), ("offshore", s.offshore_queryables)):
                asking = "offshore" if answering == "onshore" else "onshore"
                direction = "downlink" if asking == "offshore" else "uplink"
                for key in key_list:
                    self._declared.append(
                        self._sessions[asking].declare_queryable(key, self._on_query(direction)))
            for island in ISLANDS:
                self._declared.append(self._sessions[island].declare_queryable(keys.LINK_CONTROL, self._on_control))
                self._declared.append(declare_token(self._sessions[island], keys.LINK_ALIVE))
        except BaseException:
            self._close_sessions()
            raise
        # Profile time (scheduled outages, handovers) starts when forwarding starts, not when
        # this object was made (opening the sessions may have waited for the routers).
        self.core = LinkCore(self.core.profile, self.clock(), seed=s.seed, keep_dropped=True)
        self._worker = threading.Thread(target=self._run, name="fathom-link", daemon=True)
        self._worker.start()
        log.info("link up: onshore %s, offshore %s, profile %s", s.onshore, s.offshore, self.core.profile.name)
        return self

    def stop(self) -> dict:
        """Stop forwarding, write the final accounting, close both sessions; returns the accounting.

        Quick whatever state the network is in (compose gives a container 10 s after SIGTERM):
        the accounting is written before the sessions close, and closing a session whose router
        is unreachable (an unplugged network) is given a bounded time."""
        if self._stopped:
            return self.final_stats
        self._stopped = True
        self._stopping.set()
        self._ingress.put(("wake", None, None))
        if self._worker is not None:
            self._worker.join(timeout=2.0)
        locked = self._lock.acquire(timeout=2.0)  # a worker stuck in a put must not keep the accounting
        try:
            if self.final_stats is None:  # else the run's end came earlier, with a "finish" request
                self.final_stats = self._final_body()
                self._write_final()
            for pending in self._pending.values():
                pending.query.drop()
            self._pending.clear()
        finally:
            if locked:
                self._lock.release()
        self._telemetry.tel.close()
        closer = threading.Thread(target=self._close_sessions, name="fathom-link-close", daemon=True)
        closer.start()
        closer.join(timeout=3.0)
        if closer.is_alive():
            log.warning("closing the Zenoh sessions took over 3 s (a router unreachable?); leaving them")
        return self.final_stats

    def _final_body(self) -> dict:
        """The accounting with its delivery timeline and profile (caller holds the lock)."""
        self._take_overload(self.clock())
        body = self._stats_body(timeline=True)
        body["profile_config"] = self.core.profile.model_dump(mode="json")
        return body

    def _write_final(self) -> None:
        path = self.settings.stats_file or Path(self.settings.run_dir) / "link_stats.json"
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(path.name + ".tmp")
            tmp.write_text(json.dumps(self.final_stats, indent=1))
            tmp.replace(path)  # whole or not at all: a reader never sees half a file
            log.info("link stats written to %s", path)
        except OSError as exc:
            log.error("cannot write link stats to %s: %s", path, exc)

    def _close_sessions(self) -> None:
        for obj in reversed(self._declared):
            try:
                obj.undeclare()
            except Exception:  # already gone with its session
                pass
        self._declared.clear()
        for session in self._sessions.values():
            session.close()
        self._sessions.clear()

    def stats_now(self) -> dict:
        """The accounting right now (what ``fathom/link/stats`` publishes)."""
        with self._lock:
            return self._stats_body()

    def __enter__(self) -> "LinkService":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    # ---------------------------------------------------------------- Zenoh callbacks (microseconds)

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
            self._enqueue(("put", direction, _PutItem(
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
                item = _ReplyItem(qid, str(s.key_expr), s.payload.to_bytes(), None if att is None else att.to_bytes())
            else:
                item = _ReplyItem(qid, None, reply.err.payload.to_bytes(), None)
            self._enqueue(("reply", direction, item, self.clock()))

        def done() -> None:
            self._enqueue(("reply_done", direction, qid, self.clock()))

        return zenoh.handlers.Callback(callback, done)

    # ---------------------------------------------------------------- worker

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
        self._pending[qid] = _PendingQuery(query, t + 2 * self.settings.query_timeout_s)
        payload = None if query.payload is None else query.payload.to_bytes()
        att = None if query.attachment is None else query.attachment.to_bytes()
        selector = str(query.selector)
        item = _QueryItem(qid, selector, payload, att)
        size = len(payload or b"") + len(str(query.parameters))
        key = str(query.key_expr)
        # A query lost on the way leaves the asker to time out; its pending entry expires.
        self.core.offer(t, direction, key + "?", size, len(att or b""), item=("query", item),
                        key_len=len(key.encode()))

    def _offer_reply(self, direction: str, item: _ReplyItem, t: float) -> None:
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

    # ---------------------------------------------------------------- control

    def _control(self, query: zenoh.Query) -> None:
        """One control request: an authenticated one gets a signed reply bound to it (also a
        refusal: ``ok`` false); an unauthenticated one an unsigned error reply."""
        try:
            payload = None if query.payload is None else query.payload.to_bytes()
            att = None if query.attachment is None else query.attachment.to_bytes()
            if self.key is not None:
                cause = self._control_verifier.check(keys.LINK_CONTROL, payload or b"", att, self.wall())
                if cause is not None:
                    query.reply_err(json.dumps({"ok": False, "error": f"request not authenticated ({cause})"}).encode())
                    return
            try:
                reply = self._apply_control(parse_request(payload, str(query.parameters)))
            except ValueError as exc:  # ControlError, ProfileError: the reply says what was wrong
                reply = {"ok": False, "error": str(exc)}
            body, tag = sign_reply(self._reply_signer, att, reply, self.wall())
            query.reply(keys.LINK_CONTROL, body, attachment=tag)
        finally:
            query.drop()

    def _apply_control(self, request: dict) -> dict:
        op, now = request["op"], self.clock()
        if op == "cut":
            self.core.cut(now, request.get("duration_s"))
            log.warning("link CUT (%s)", f"{request['duration_s']} s" if request.get("duration_s") else "until restore")
        elif op == "restore":
            self.core.restore(now)
            log.warning("link restored")
        elif op == "set_profile":
            spec = request["profile"]
            profile = load_profile(spec) if isinstance(spec, str) else parse_profile(spec)
            self.core.set_profile(now, profile)
            log.warning("link profile set to %s", profile.name)
        elif op == "finish" and self.final_stats is None:
            # the judge ends the run: its accounting ends here, written now, kept at stop
            self.final_stats = self._final_body()
            self._write_final()
            log.info("run finished: accounting of %.1f s final", self.final_stats.get("elapsed_s", 0.0))
        reply = {"ok": True, "op": op, "state": self.core.state(now), "profile": self.core.profile.name}
        if op == "stats":
            reply["stats"] = self._stats_body()
        elif op == "finish":
            reply["stats"] = self.final_stats
        return reply


def _query_key(pending: _PendingQuery) -> str:
    return str(pending.query.key_expr)


def _reverse(direction: str) -> str:
    return "downlink" if direction == "uplink" else "uplink"


def _check_no_loop(settings: LinkSettings) -> None:
    """A key forwarded both ways would bounce between the islands forever."""
    up = settings.uplink_keys + settings.offshore_queryables
    down = settings.downlink_keys + settings.onshore_queryables
    for a in up:
        for b in down:
            if zenoh.KeyExpr(a).intersects(zenoh.KeyExpr(b)):
                raise ValueError(f"key expression {a!r} (uplink) overlaps {b!r} (downlink): it would loop")
    reserved = zenoh.KeyExpr(f"{keys.ROOT}/link/**")
    for k in up + down:
        if zenoh.KeyExpr(k).intersects(reserved):
            raise ValueError(f"{k!r} overlaps the link's own keys ({reserved})")


def serve(settings: LinkSettings, profile: Profile, key: bytes | None, stop: threading.Event) -> dict:
    """Run until ``stop`` is set; returns the final accounting."""
    service = LinkService(settings, profile, key)
    service.stop_requested = stop
    with service as link:
        print(f"fathom link: onshore {settings.onshore} <-> offshore {settings.offshore}, "
              f"profile {profile.name}", flush=True)
        while not stop.wait(0.2):
            pass
    return link.final_stats
