"""Client of the registry queryables (the engine uses it across the link).

Every call is one plain ``session.get`` with a timeout, so the link can forward it like any
other query. Model bytes are checked against the sha256 the registry sent (and the id asked
for) before they are returned.
"""

from __future__ import annotations

import hashlib

from fathom.services.registry.errors import CorruptBlobError, RegistryUnavailableError, error_from_code
from fathom.wire import registry as wire
from fathom.wire.codec import WireError

DEFAULT_TIMEOUT_S = 10.0  # GEO: ~0.6 s RTT plus tens of kB at a few hundred kbit/s


class RegistryClient:
    """``RegistryClient(session).get("valve", "active") -> bytes``."""

    def __init__(self, session, *, timeout: float = DEFAULT_TIMEOUT_S):
        if not timeout > 0:
            raise ValueError(f"timeout must be positive, got {timeout}")
        self.session = session
        self.timeout = float(timeout)

    def _query(self, key: str, request: wire.RegistryMessage, timeout: float | None):
        """The first reply's sample; the registry's error re-raised as its own type."""
        t = self.timeout if timeout is None else float(timeout)
        replies = self.session.get(key, payload=wire.encode(request), encoding=wire.ENCODING, timeout=t)
        for reply in replies:
            if reply.ok is not None:
                return reply.ok
            raw = reply.err.payload.to_bytes()
            try:
                err = wire.decode(raw, wire.ErrorReply)
            except WireError:
                raise error_from_code("error", f"registry error: {raw[:200].decode('utf-8', 'replace')}") from None
            raise error_from_code(err.code, err.message)
        raise RegistryUnavailableError(f"no registry answered {key} within {t:g} s")

    def list(self, task: str | None = None, *, timeout: float | None = None) -> wire.ListReply:
        sample = self._query(wire.REGISTRY_LIST, wire.ListRequest(task=task), timeout)
        return wire.decode(sample.payload.to_bytes(), wire.ListReply)

    def resolve(self, task: str, ref: str | int = "active", *, timeout: float | None = None) -> wire.ModelRef:
        sample = self._query(wire.REGISTRY_RESOLVE, wire.ResolveRequest(task=task, ref=str(ref)), timeout)
        return wire.decode(sample.payload.to_bytes(), wire.ModelRef)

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
        sample = self._query(wire.REGISTRY_GET, request, timeout)
        if sample.attachment is None:
            raise WireError("registry get reply has no ModelRef attachment")
        ref_msg = wire.decode(sample.attachment.to_bytes(), wire.ModelRef)
        data = sample.payload.to_bytes()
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
        sample = self._query(wire.REGISTRY_PUBLISH, request, timeout)
        return wire.decode(sample.payload.to_bytes(), wire.PublishReply)
