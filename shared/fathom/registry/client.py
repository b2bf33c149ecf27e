"""Client of the registry queryables (the engine uses it across the link).

Every call is one plain ``session.get`` with a timeout, so the link can forward it like any
other query. Requests are signed and replies verified with the pre-shared key
(:mod:`fathom.wire.auth`, end to end through the link); model bytes are checked against the
sha256 the registry sent (and the id asked for) before they are returned.
"""

from __future__ import annotations

import hashlib
import logging
import threading
import time
from collections.abc import Callable

from fathom.registry.errors import (
    CorruptBlobError,
    NotFoundError,
    RegistryUnavailableError,
    UnauthorizedError,
    error_from_code,
)
from fathom.wire import registry as wire
from fathom.wire.auth import Signer, Verifier
from fathom.wire.codec import WireError

log = logging.getLogger("fathom.registry.client")

DEFAULT_TIMEOUT_S = 10.0  # GEO: ~0.6 s RTT plus tens of kB at a few hundred kbit/s


class RegistryClient:
    """``RegistryClient(session, key=key).get("valve", "active") -> bytes``.

    ``key``: the pre-shared key (``fathom.wire.auth.require_key(settings)``); ``None`` only in
    insecure development mode, where replies' tags are not checked. ``clock`` stamps requests
    and judges replies' freshness (wall clock: both islands' registry and engine share it).
    """

    def __init__(self, session, *, key: bytes | None = None, timeout: float = DEFAULT_TIMEOUT_S,
                 max_age_s: float = 30.0, clock: Callable[[], float] = time.time):
        if not timeout > 0:
            raise ValueError(f"timeout must be positive, got {timeout}")
        self.session = session
        self.timeout = float(timeout)
        self.clock = clock
        self.signer = Signer(key)
        self.verifier = Verifier(key, max_age_s=max_age_s, not_before=clock())  # no replies from before this client
        self._auth_lock = threading.Lock()  # Signer/Verifier keep counters: one thread at a time

    def _query(self, key: str, request: wire.RegistryMessage, timeout: float | None) -> bytes:
        """The first reply's verified payload; the registry's error re-raised as its own type."""
        t = self.timeout if timeout is None else float(timeout)
        payload = wire.encode(request)
        with self._auth_lock:
            envelope = self.signer.sign(key, payload, self.clock())
        replies = self.session.get(key, payload=payload, encoding=wire.ENCODING, attachment=envelope, timeout=t)
        for reply in replies:
            if reply.ok is not None:
                sample = reply.ok
                body = sample.payload.to_bytes()
                att = b"" if sample.attachment is None else sample.attachment.to_bytes()
                with self._auth_lock:
                    cause = self.verifier.check(str(sample.key_expr), body, att, self.clock())
                if cause is not None:
                    raise UnauthorizedError(f"reply on {sample.key_expr} rejected by authentication: {cause}")
                return body
            raw = reply.err.payload.to_bytes()
            try:
                err = wire.decode(raw, wire.ErrorReply)
            except WireError:
                raise error_from_code("error", f"registry error: {raw[:200].decode('utf-8', 'replace')}") from None
            raise error_from_code(err.code, err.message)
        raise RegistryUnavailableError(f"no registry answered {key} within {t:g} s")

    def list(self, task: str | None = None, *, timeout: float | None = None) -> wire.ListReply:
        return wire.decode(self._query(wire.REGISTRY_LIST, wire.ListRequest(task=task), timeout), wire.ListReply)

    def resolve(self, task: str, ref: str | int = "active", *, timeout: float | None = None) -> wire.ModelRef:
        body = self._query(wire.REGISTRY_RESOLVE, wire.ResolveRequest(task=task, ref=str(ref)), timeout)
        return wire.decode(body, wire.ModelRef)

    def fetch(
        self,
        task: str | None = None,
        ref: str | int | None = "active",
        *,
        model_id: str | None = None,
        timeout: float | None = None,
    ) -> tuple[wire.ModelRef, bytes]:
        """A model file and what it is: by task (+ ref) or by model id; sha256 verified."""
        if model_id is not None:
            request = wire.GetRequest(model_id=model_id)
        else:
            request = wire.GetRequest(task=task, ref=None if ref is None else str(ref))
        reply = wire.decode(self._query(wire.REGISTRY_GET, request, timeout), wire.GetReply)
        ref_msg, data = reply.ref, reply.data
        actual = hashlib.sha256(data).hexdigest()
        if actual != ref_msg.sha256 or len(data) != ref_msg.size:
            raise CorruptBlobError(
                f"model {ref_msg.task} v{ref_msg.version} arrived damaged: sha256 {actual[:16]}..., "
                f"{len(data)} B; expected {ref_msg.sha256[:16]}..., {ref_msg.size} B"
            )
        if model_id is not None and not actual.startswith(model_id):
            raise CorruptBlobError(f"asked for model {model_id}, got {actual[:16]}...")
        if task is not None and ref_msg.task != task:
            raise CorruptBlobError(f"asked for a {task!r} model, got one for {ref_msg.task!r}")
        return ref_msg, data

    def get(self, task: str, ref: str | int = "active", *, timeout: float | None = None) -> bytes:
        return self.fetch(task, ref, timeout=timeout)[1]

    def get_by_id(self, model_id: str, *, timeout: float | None = None) -> bytes:
        return self.fetch(model_id=model_id, timeout=timeout)[1]

    def publish(
        self,
        data: bytes,
        *,
        by: str,
        task: str | None = None,
        alias: str | None = None,
        note: str | None = None,
        timeout: float | None = None,
    ) -> wire.PublishReply:
        request = wire.PublishRequest(data=bytes(data), by=by, task=task, alias=alias, note=note)
        return wire.decode(self._query(wire.REGISTRY_PUBLISH, request, timeout), wire.PublishReply)


def fetch_model(session, settings, key: bytes | None, stop: threading.Event):
    """The TP-HSMM a station plans with: ``settings.model_file`` when given, else
    ``settings.task`` at ``settings.model_ref`` from the registry, asked again every second
    until it answers or ``stop`` is set (then None). A registry that has the task but not the
    alias is said at once and gives None (with the aliases it has and the command that adds
    the alias): waiting will not add it. ``settings``: the operator's or the console's settings
    (``model_file``, ``task``, ``model_ref``)."""
    from fathom.tphsmm import TPHSMM

    if settings.model_file is not None:
        return TPHSMM.load(settings.model_file)
    client = RegistryClient(session, key=key, timeout=5.0)
    while not stop.is_set():
        try:
            return TPHSMM.from_bytes(client.get(settings.task, settings.model_ref))
        except (TimeoutError, ValueError) as exc:
            if isinstance(exc, NotFoundError) and "has no alias" in str(exc):
                log.error("model %s@%s: %s", settings.task, settings.model_ref, exc)
                return None
            log.warning("model %s@%s not available yet: %s", settings.task, settings.model_ref, exc)
            stop.wait(1.0)
    return None
