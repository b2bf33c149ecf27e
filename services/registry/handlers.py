"""Registry query handling, without Zenoh: request bytes in, reply bytes out.

The service shell hands each query's operation, payload, selector parameters and attachment
to :meth:`RegistryHandler.handle` and turns the result (or the raised error) into a Zenoh
reply. Authentication happens here too (pure, time passed in): the request's envelope is
checked with a :class:`~fathom.wire.auth.Verifier` and every ok reply is signed, so all of it
is testable without a network.
"""

from __future__ import annotations

from dataclasses import dataclass

from fathom.registry.errors import BadRequestError, RegistryError, UnauthorizedError
from fathom.services.registry.store import LATEST, Store, VersionInfo
from fathom.wire import registry as wire
from fathom.wire.auth import Signer, Verifier
from fathom.wire.codec import WireError

REPLY_KEYS = {
    "list": wire.REGISTRY_LIST,
    "resolve": wire.REGISTRY_RESOLVE,
    "get": wire.REGISTRY_GET,
    "publish": wire.REGISTRY_PUBLISH,
}
OPERATIONS = tuple(REPLY_KEYS)
DEFAULT_REF = "active"


@dataclass(frozen=True)
class Response:
    key: str  # the key expression to reply on
    payload: bytes
    attachment: bytes  # the registry's authentication envelope over (key, payload)


def model_ref(info: VersionInfo) -> wire.ModelRef:
    return wire.ModelRef(
        task=info.task, version=info.version, sha256=info.sha256, model_id=info.model_id,
        size=info.size, aliases=list(info.aliases),
    )


def version_entry(info: VersionInfo) -> wire.VersionEntry:
    return wire.VersionEntry(
        task=info.task, version=info.version, sha256=info.sha256, model_id=info.model_id,
        size=info.size, published_at=info.published_at, published_by=info.published_by,
        dataset_hash=info.dataset_hash, hyperparameters=dict(info.hyperparameters),
        note=info.note, aliases=list(info.aliases),
    )


def error_reply(exc: BaseException) -> bytes:
    """The ErrorReply payload for a failure (codes from the registry's error types)."""
    if isinstance(exc, RegistryError):
        code = exc.code
    elif isinstance(exc, (WireError, ValueError)):
        code = BadRequestError.code
    else:
        code = "error"
    message = str(exc) or type(exc).__name__
    return wire.encode(wire.ErrorReply(code=code, message=message[:4096]))


class RegistryHandler:
    """Answers registry requests from a :class:`Store`.

    ``key``: the pre-shared key; requests must carry a valid envelope and replies are signed
    with it. ``None`` is insecure development mode: replies carry all-zero tags, unsigned
    requests (and selector parameters) are accepted.
    """

    def __init__(self, store: Store, *, key: bytes | None, allow_publish: bool = True,
                 max_age_s: float = 30.0, max_future_s: float = 5.0, not_before: float | None = None):
        self.store = store
        self.key = key
        self.allow_publish = allow_publish
        self.signer = Signer(key)
        # not_before (the service's start): requests sent before it cannot be replayed into it
        self.verifier = Verifier(key, max_age_s=max_age_s, max_future_s=max_future_s, not_before=not_before)

    def handle(self, op: str, payload: bytes | None, params: dict[str, str], attachment: bytes | None = None,
               *, now: float) -> Response:
        """Raises RegistryError / WireError (both ValueError) for anything the caller got wrong."""
        kind = {"list": wire.ListRequest, "resolve": wire.ResolveRequest,
                "get": wire.GetRequest, "publish": wire.PublishRequest}.get(op)
        if kind is None:
            raise BadRequestError(f"unknown registry operation {op!r}: use one of {', '.join(OPERATIONS)}")
        self._authenticate(op, payload, params, attachment, now)
        request = self._parse(kind, payload, params)
        body = getattr(self, f"_{op}")(request, now)
        key = REPLY_KEYS[op]
        return Response(key, body, self.signer.sign(key, body, now))

    def _authenticate(self, op: str, payload: bytes | None, params: dict[str, str],
                      attachment: bytes | None, now: float) -> None:
        if self.key is None and attachment is None:
            return  # insecure development mode: unsigned requests are accepted
        if self.key is not None and params:
            raise UnauthorizedError("selector parameters are not authenticated: send the request as the query payload")
        cause = self.verifier.check(REPLY_KEYS[op], payload or b"", attachment, now)
        if cause is not None:
            raise UnauthorizedError(f"request rejected by authentication: {cause}")

    @staticmethod
    def _parse(kind, payload: bytes | None, params: dict[str, str]):
        if payload:
            if params:
                raise BadRequestError("give the request either as payload or as selector parameters, not both")
            return wire.decode(payload, kind)
        if kind is wire.PublishRequest:
            raise BadRequestError("publish needs a PublishRequest payload")
        return wire.from_parameters(params, kind)

    def _list(self, req: wire.ListRequest, now: float) -> bytes:
        tasks = [req.task] if req.task is not None else self.store.tasks()
        entries = []
        for task in tasks:
            versions = self.store.versions(task)
            if not versions and req.task is not None:
                self.store.resolve(task, LATEST)  # raises the not-found error
            entries.append(wire.TaskEntry(
                task=task, aliases=self.store.aliases(task), versions=[version_entry(v) for v in versions],
            ))
        return wire.encode(wire.ListReply(tasks=entries))

    def _resolve(self, req: wire.ResolveRequest, now: float) -> bytes:
        return wire.encode(model_ref(self.store.resolve(req.task, req.ref)))

    def _get(self, req: wire.GetRequest, now: float) -> bytes:
        if req.model_id is not None:
            info, data = self.store.read_id(req.model_id)
        else:
            info, data = self.store.read(req.task, req.ref or DEFAULT_REF)
        return wire.encode(wire.GetReply(ref=model_ref(info), data=data))

    def _publish(self, req: wire.PublishRequest, now: float) -> bytes:
        if not self.allow_publish:
            raise BadRequestError("this registry does not accept remote publishing (registry.allow_remote_publish)")
        result = self.store.publish(req.data, task=req.task, alias=req.alias, by=req.by, note=req.note, now=now)
        return wire.encode(wire.PublishReply(ref=model_ref(result.info), created=result.created))
