"""Registry query handling, without Zenoh: request bytes in, reply bytes out.

The service shell hands each query's operation, payload and selector parameters to
:meth:`RegistryHandler.handle` and turns the result (or the raised error) into a Zenoh reply.
Keeping this here makes every reply testable without a network.
"""

from __future__ import annotations

from dataclasses import dataclass

from fathom.services.registry.errors import BadRequestError, RegistryError
from fathom.services.registry.store import LATEST, Store, VersionInfo
from fathom.wire import registry as wire
from fathom.wire.codec import WireError

OPERATIONS = ("list", "resolve", "get", "publish")
DEFAULT_REF = "active"


@dataclass(frozen=True)
class Response:
    payload: bytes
    attachment: bytes | None = None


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
    """Answers registry requests from a :class:`Store`."""

    def __init__(self, store: Store, *, allow_publish: bool = True):
        self.store = store
        self.allow_publish = allow_publish

    def handle(self, op: str, payload: bytes | None, params: dict[str, str], *, now: float) -> Response:
        """Raises RegistryError / WireError (both ValueError) for anything the caller got wrong."""
        kind = {"list": wire.ListRequest, "resolve": wire.ResolveRequest,
                "get": wire.GetRequest, "publish": wire.PublishRequest}.get(op)
        if kind is None:
            raise BadRequestError(f"unknown registry operation {op!r}: use one of {', '.join(OPERATIONS)}")
        if payload:
            if params:
                raise BadRequestError("give the request either as payload or as selector parameters, not both")
            request = wire.decode(payload, kind)
        elif kind is wire.PublishRequest:
            raise BadRequestError("publish needs a PublishRequest payload")
        else:
            request = wire.from_parameters(params, kind)
        return getattr(self, f"_{op}")(request, now)

    def _list(self, req: wire.ListRequest, now: float) -> Response:
        tasks = [req.task] if req.task is not None else self.store.tasks()
        entries = []
        for task in tasks:
            versions = self.store.versions(task)
            if not versions and req.task is not None:
                self.store.resolve(task, LATEST)  # raises the not-found error
            entries.append(wire.TaskEntry(
                task=task, aliases=self.store.aliases(task), versions=[version_entry(v) for v in versions],
            ))
        return Response(wire.encode(wire.ListReply(tasks=entries)))

    def _resolve(self, req: wire.ResolveRequest, now: float) -> Response:
        return Response(wire.encode(model_ref(self.store.resolve(req.task, req.ref))))

    def _get(self, req: wire.GetRequest, now: float) -> Response:
        if req.model_id is not None:
            info, data = self.store.read_id(req.model_id)
        else:
            info, data = self.store.read(req.task, req.ref or DEFAULT_REF)
        return Response(data, attachment=wire.encode(model_ref(info)))

    def _publish(self, req: wire.PublishRequest, now: float) -> Response:
        if not self.allow_publish:
            raise BadRequestError("this registry does not accept remote publishing (registry.allow_remote_publish)")
        result = self.store.publish(req.data, task=req.task, alias=req.alias, by=req.by, note=req.note, now=now)
        return Response(wire.encode(wire.PublishReply(ref=model_ref(result.info), created=result.created)))
