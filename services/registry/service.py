"""``fathom registry``: the store behind Zenoh queryables (the shell; logic is in handlers.py).

Queryables, all on the onshore island (keys in :mod:`fathom.wire.registry`):
``fathom/registry/list``, ``.../resolve``, ``.../get``, ``.../publish``. Zenoh callbacks only
enqueue the query; one worker (the main thread) answers them in order, so a slow disk never
stalls the session's other traffic and the SQLite connection has a single user.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable

from fathom.bus import declare_token, open_session
from fathom.registry.errors import RegistryError
from fathom.signals import StopOnSignal
from fathom.services.registry.handlers import REPLY_KEYS, RegistryHandler, error_reply
from fathom.services.registry.seed import seed_store
from fathom.services.registry.settings import RegistrySettings
from fathom.services.registry.store import Store
from fathom.wire import keys
from fathom.wire import registry as wire
from fathom.wire.auth import require_key
from fathom.wire.codec import WireError

log = logging.getLogger("fathom.registry")

QUERYABLES = REPLY_KEYS
READY_LINE = "fathom registry ready"


def open_store(settings: RegistrySettings) -> Store:
    store = Store(settings.store_dir, max_model_bytes=settings.max_model_bytes)
    report = store.last_recovery
    if report is not None:
        for path in report.removed_temp + report.removed_orphans:
            log.warning("recovery: removed %s (left by an interrupted publish)", path)
        for task, version, why in report.bad_versions:
            log.error("recovery: %s v%d is damaged: %s", task, version, why)
    return store


def seed(store: Store, settings: RegistrySettings, now: float) -> None:
    if settings.seed_from is None:
        return
    for outcome in seed_store(store, settings.seed_from, glob=settings.seed_glob, alias=settings.seed_alias,
                              by=settings.publisher, now=now):
        if outcome.result is None:
            log.info("seed: %s already has versions; %s not published", outcome.task, outcome.path)
        else:
            info = outcome.result.info
            log.info("seed: published %s as %s v%d (%s)", outcome.path, info.task, info.version, info.model_id)


def answer(handler: RegistryHandler, op: str, query, now: float) -> None:
    """Reply to one query: ok with the handler's bytes, or a Zenoh error reply."""
    try:
        payload = query.payload.to_bytes() if query.payload is not None else None
        attachment = query.attachment.to_bytes() if query.attachment is not None else None
        params = dict(query.parameters)
        response = handler.handle(op, payload, params, attachment, now=now)
    except (RegistryError, WireError, ValueError) as exc:
        log.info("%s: refused: %s", op, exc)
        query.reply_err(error_reply(exc), encoding=wire.ENCODING)
        return
    except Exception as exc:  # a bug must still answer, or the querier waits for its timeout
        log.exception("%s: internal error", op)
        query.reply_err(error_reply(exc), encoding=wire.ENCODING)
        return
    query.reply(response.key, response.payload, encoding=wire.ENCODING, attachment=response.attachment)


def serve(
    settings: RegistrySettings,
    stop: threading.Event,
    *,
    clock: Callable[[], float] = time.time,
    on_ready: Callable[[], None] | None = None,
) -> None:
    """Run until ``stop`` is set. Refuses to start without a pre-shared key unless the
    settings say insecure_dev (the project's rule for everything that crosses the link)."""
    key = require_key(settings)
    store = open_store(settings)
    try:
        seed(store, settings, clock())
        handler = RegistryHandler(store, key=key, allow_publish=settings.allow_remote_publish,
                                  max_age_s=settings.auth_max_age_s, not_before=clock())
        inbox: queue.Queue = queue.Queue()
        with open_session(connect=[settings.router]) as session:
            queryables = [
                session.declare_queryable(key_expr, lambda q, op=op: inbox.put((op, q)), complete=True)
                for op, key_expr in QUERYABLES.items()
            ]
            # this process's token: a restart shows as a new id under REGISTRY_ALIVE (the judge's)
            alive = declare_token(session, f"{keys.REGISTRY_ALIVE}/{session.zid()}")
            log.info("serving %s from %s", ", ".join(QUERYABLES.values()), settings.store_dir)
            if on_ready is not None:
                on_ready()
            try:
                while not stop.is_set():
                    try:
                        op, query = inbox.get(timeout=0.1)
                    except queue.Empty:
                        continue
                    try:
                        with query:  # drops (finalizes) the query once answered
                            answer(handler, op, query, clock())
                    except Exception:  # e.g. the querier went away: keep serving the others
                        log.exception("%s: could not reply", op)
            finally:
                alive.undeclare()
                for q in queryables:
                    q.undeclare()
    finally:
        store.close()


def main(settings: RegistrySettings) -> int:
    logging.basicConfig(level=settings.log_level.upper(), format="%(asctime)s %(name)s %(levelname)s %(message)s")
    stop = StopOnSignal(exit_within_s=settings.stop_timeout_s, name="fathom registry").event
    try:
        serve(settings, stop, on_ready=lambda: print(READY_LINE, flush=True))
    except ConnectionError as exc:  # no router: not bad input, but nothing to serve on either
        log.error("%s", exc)
        return 1
    return 0
