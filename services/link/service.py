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
import json
import logging
import math
import queue
import threading
import time
from pathlib import Path
from typing import Any

import zenoh

from fathom.bus import declare_token, open_session
from fathom.services.link.core import LinkCore
from fathom.services.link.profile import Profile
from fathom.telemetry import Telemetry
from fathom.telemetry.entities import LinkView
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier

from .control_api import ControlAPI
from .ingress import Ingress, PendingQuery
from .settings import ISLANDS, SOURCE, LinkSettings, check_no_loop
from .worker import Worker

log = logging.getLogger("fathom.link")


class LinkService(Ingress, Worker, ControlAPI):
    """Start with :meth:`start` (or ``with``), stop with :meth:`stop` (returns final stats).

    Its parts: the Zenoh callbacks (:class:`~.ingress.Ingress`), the worker thread
    (:class:`~.worker.Worker`) and the control API (:class:`~.control_api.ControlAPI`);
    the settings are :class:`~.settings.LinkSettings`."""

    def __init__(self, settings: LinkSettings, profile: Profile, key: bytes | None,
                 clock=time.monotonic, wall=time.time):
        check_no_loop(settings)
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
        self._pending: dict[int, PendingQuery] = {}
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
