"""Request and reply schemas of the model registry's Zenoh queryables.

Keys (all under ``fathom.wire.keys.REGISTRY_PREFIX``, answered onshore, queried from offshore
across the link with a plain ``session.get``):

===========================  ================  ==========================
key                          query payload     ok reply payload
===========================  ================  ==========================
``fathom/registry/list``     ListRequest       ListReply
``fathom/registry/resolve``  ResolveRequest    ModelRef
``fathom/registry/get``      GetRequest        GetReply (ModelRef + file bytes)
``fathom/registry/publish``  PublishRequest    PublishReply
===========================  ================  ==========================

Authentication is end to end, as for everything that crosses the link
(:mod:`fathom.wire.auth`): the query's attachment is the asker's envelope over (query key,
payload), and every ok reply's attachment is the registry's envelope over (reply key, reply
payload). That is why the model's identity travels inside the GetReply payload rather than in
the attachment. Any failure is a Zenoh error reply (``query.reply_err``) whose payload is an
ErrorReply; error replies carry no envelope (Zenoh error replies have no attachment), which is
safe because they never deliver data: at worst a forged one denies a fetch, as a dropped reply
would. A registry running without a key (insecure development mode) also accepts unsigned
queries with the request as selector parameters (``fathom/registry/get?task=valve;ref=2``).

Encoding: msgpack of ``[SCHEMA_VERSION, type name, {field: value}]``. The compact codec of
:mod:`fathom.wire.codec` is for the fixed set of streamed messages; registry traffic is rare,
small and nested, so it travels as a self-describing map instead. Decoding raises
:class:`fathom.wire.codec.WireError` for anything malformed.
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, TypeVar

import msgpack
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from fathom.wire.codec import WireError
from fathom.wire import keys
from fathom.wire.keys import REGISTRY_GET, REGISTRY_LIST, REGISTRY_PREFIX, REGISTRY_RESOLVE

REGISTRY_PUBLISH = f"{REGISTRY_PREFIX}/publish"
SCHEMA_VERSION = 1
ENCODING = "application/msgpack"
MAX_MODEL_BYTES = keys.MODEL_FILE_MAX_BYTES

Text = Annotated[str, Field(min_length=1, max_length=128)]
Sha256 = Annotated[str, Field(pattern=r"^[0-9a-f]{64}$")]
ModelId = Annotated[str, Field(pattern=r"^[0-9a-f]{16}$")]  # first 8 bytes of the sha256

M = TypeVar("M", bound="RegistryMessage")


class RegistryMessage(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)

    # Fields a query may also give as selector parameters (all plain strings).
    PARAMETERS: ClassVar[tuple[str, ...]] = ()


# --------------------------------------------------------------------------- requests


class ListRequest(RegistryMessage):
    """List every task (or one), with versions and aliases."""

    task: Text | None = None

    PARAMETERS: ClassVar[tuple[str, ...]] = ("task",)


class ResolveRequest(RegistryMessage):
    """Which version does ``ref`` name? ``ref``: a version ('3', 'v3'), 'latest' or an alias."""

    task: Text
    ref: Text = "active"

    PARAMETERS: ClassVar[tuple[str, ...]] = ("task", "ref")


class GetRequest(RegistryMessage):
    """Fetch a model file: by ``task`` (+ ``ref``, default 'active') or by ``model_id`` (16-64
    hex digits of the sha256, e.g. the id an OperatorState announces)."""

    task: Text | None = None
    ref: Text | None = None
    model_id: Annotated[str, Field(pattern=r"^[0-9a-f]{16,64}$")] | None = None

    PARAMETERS: ClassVar[tuple[str, ...]] = ("task", "ref", "model_id")

    @model_validator(mode="after")
    def _one_way(self):
        if (self.task is None) == (self.model_id is None):
            raise ValueError("give either task (and optionally ref) or model_id")
        if self.model_id is not None and self.ref is not None:
            raise ValueError("ref only goes with task, not with model_id")
        return self


class PublishRequest(RegistryMessage):
    """Publish a model file remotely (the service validates it exactly like a local publish)."""

    data: Annotated[bytes, Field(min_length=1, max_length=MAX_MODEL_BYTES)]
    by: Text
    task: Text | None = None
    alias: Text | None = None
    note: Annotated[str, Field(max_length=1024)] | None = None


# --------------------------------------------------------------------------- replies


class ModelRef(RegistryMessage):
    """One version, identified: the resolve reply and the attachment of a get reply."""

    task: Text
    version: Annotated[int, Field(ge=1)]
    sha256: Sha256
    model_id: ModelId
    size: Annotated[int, Field(ge=0)]
    aliases: list[str] = []


class GetReply(RegistryMessage):
    """A model file and what it is (the client checks ``data`` against ``ref.sha256``)."""

    ref: ModelRef
    data: Annotated[bytes, Field(max_length=MAX_MODEL_BYTES)]


class VersionEntry(RegistryMessage):
    """A version and its lineage, as listed."""

    task: Text
    version: Annotated[int, Field(ge=1)]
    sha256: Sha256
    model_id: ModelId
    size: Annotated[int, Field(ge=0)]
    published_at: float
    published_by: Text
    dataset_hash: str | None = None
    hyperparameters: dict[str, Any] = {}
    note: str | None = None
    aliases: list[str] = []


class TaskEntry(RegistryMessage):
    task: Text
    aliases: dict[str, int]  # includes the implicit 'latest'
    versions: list[VersionEntry]


class ListReply(RegistryMessage):
    tasks: list[TaskEntry]


class PublishReply(RegistryMessage):
    ref: ModelRef
    created: bool  # False: these exact bytes were already that version


class ErrorReply(RegistryMessage):
    """Payload of every Zenoh error reply. ``code``: bad_request, not_found, invalid_model,
    corrupt, unauthorized, or error."""

    code: Annotated[str, Field(min_length=1, max_length=32)]
    message: Annotated[str, Field(max_length=4096)]


_TYPES: dict[str, type[RegistryMessage]] = {
    cls.__name__: cls
    for cls in (
        ListRequest, ResolveRequest, GetRequest, PublishRequest,
        ModelRef, GetReply, VersionEntry, TaskEntry, ListReply, PublishReply, ErrorReply,
    )
}


# --------------------------------------------------------------------------- codec


def encode(msg: RegistryMessage) -> bytes:
    if type(msg).__name__ not in _TYPES or _TYPES[type(msg).__name__] is not type(msg):
        raise WireError(f"not a registry message: {type(msg).__name__}")
    return msgpack.packb([SCHEMA_VERSION, type(msg).__name__, msg.model_dump()], use_bin_type=True)


def _problems(exc: ValidationError) -> str:
    return "; ".join(f"{'.'.join(map(str, e['loc'])) or '<root>'}: {e['msg']}" for e in exc.errors()[:3])


def decode(data: bytes | bytearray | memoryview, msg_type: type[M]) -> M:
    """Bytes that must hold a ``msg_type``; WireError naming what is wrong otherwise."""
    try:
        frame = msgpack.unpackb(bytes(data), raw=False, strict_map_key=True)
    except Exception as exc:  # msgpack raises several unrelated types for garbage
        raise WireError(f"{msg_type.__name__}: not valid msgpack ({type(exc).__name__})") from None
    if not isinstance(frame, list) or len(frame) != 3 or not isinstance(frame[2], dict):
        raise WireError(f"{msg_type.__name__}: expected [version, type, fields]")
    version, name, fields = frame
    if version != SCHEMA_VERSION:
        raise WireError(f"registry schema version {version!r} is not supported (this build speaks {SCHEMA_VERSION})")
    if name != msg_type.__name__:
        raise WireError(f"expected {msg_type.__name__}, got {name!r}")
    try:
        return msg_type.model_validate(fields)
    except ValidationError as exc:
        raise WireError(f"invalid {msg_type.__name__}: {_problems(exc)}") from None


def from_parameters(params: dict[str, str], msg_type: type[M]) -> M:
    """Build a request from selector parameters (``?task=valve;ref=active``)."""
    unknown = sorted(set(params) - set(msg_type.PARAMETERS))
    if unknown:
        raise WireError(f"{msg_type.__name__}: unknown parameter(s) {', '.join(unknown)}")
    try:
        return msg_type.model_validate(params)
    except ValidationError as exc:
        raise WireError(f"invalid {msg_type.__name__}: {_problems(exc)}") from None


__all__ = [
    "REGISTRY_PREFIX", "REGISTRY_LIST", "REGISTRY_RESOLVE", "REGISTRY_GET", "REGISTRY_PUBLISH",
    "SCHEMA_VERSION", "ENCODING", "encode", "decode", "from_parameters", *_TYPES,
]
