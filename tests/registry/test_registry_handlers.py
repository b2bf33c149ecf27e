"""Request handling and the registry wire schemas, without Zenoh."""

from __future__ import annotations

import msgpack
import pytest
from registry_testlib import standin_model

from fathom.registry.errors import BadRequestError, NotFoundError, UnauthorizedError
from fathom.services.registry.handlers import RegistryHandler, error_reply
from fathom.services.registry.store import sha256_hex
from fathom.wire import registry as wire
from fathom.wire.auth import Signer, Verifier
from fathom.wire.codec import WireError


KEY = b"k" * 32


@pytest.fixture
def handler(store):
    """Insecure development mode (no key): unsigned requests and selector parameters work."""
    store.publish(standin_model(seed=1), by="alice", now=1.0, alias="active")
    store.publish(standin_model(seed=2), by="bob", now=2.0)
    return RegistryHandler(store, key=None)


@pytest.fixture
def keyed(store):
    store.publish(standin_model(seed=1), by="alice", now=1.0, alias="active")
    return RegistryHandler(store, key=KEY)


def _got(response) -> wire.GetReply:
    return wire.decode(response.payload, wire.GetReply)


def test_get_by_payload_and_by_parameters_agree(handler):
    by_payload = handler.handle("get", wire.encode(wire.GetRequest(task="valve", ref="latest")), {}, now=3.0)
    by_params = handler.handle("get", None, {"task": "valve", "ref": "latest"}, now=3.0)
    assert by_payload.payload == by_params.payload and by_payload.key == wire.REGISTRY_GET
    got = _got(by_payload)
    assert got.data == standin_model(seed=2)
    assert (got.ref.version, got.ref.sha256, got.ref.size) == (2, sha256_hex(got.data), len(got.data))


def test_get_defaults_to_active_and_list_filters_by_task(handler):
    assert _got(handler.handle("get", None, {"task": "valve"}, now=3.0)).data == standin_model(seed=1)
    listing = wire.decode(handler.handle("list", None, {"task": "valve"}, now=3.0).payload, wire.ListReply)
    assert [v.version for v in listing.tasks[0].versions] == [1, 2]
    with pytest.raises(NotFoundError, match="no task 'pump'"):
        handler.handle("list", None, {"task": "pump"}, now=3.0)


@pytest.mark.parametrize(
    "op, payload, params, error, words",
    [
        ("delete", None, {}, BadRequestError, "unknown registry operation 'delete'"),
        ("get", wire.encode(wire.GetRequest(task="valve")), {"task": "valve"}, BadRequestError, "not both"),
        ("get", None, {"task": "valve", "colour": "red"}, WireError, "unknown parameter"),
        ("get", None, {"ref": "active"}, WireError, "either task"),
        ("get", wire.encode(wire.ResolveRequest(task="valve")), {}, WireError, "expected GetRequest"),
        ("resolve", b"\x93\x02\xaeResolveRequest\x80", {}, WireError, "schema version 2"),
        ("publish", None, {}, BadRequestError, "needs a PublishRequest payload"),
    ],
)
def test_malformed_requests_are_refused_clearly(handler, op, payload, params, error, words):
    with pytest.raises(error, match=words):
        handler.handle(op, payload, params, now=3.0)


def test_remote_publish_can_be_switched_off(store):
    h = RegistryHandler(store, key=None, allow_publish=False)
    req = wire.encode(wire.PublishRequest(data=standin_model(seed=9), by="eve"))
    with pytest.raises(BadRequestError, match="does not accept remote publishing"):
        h.handle("publish", req, {}, now=1.0)
    assert store.tasks() == []


def test_remote_publish_records_the_service_clock(store):
    h = RegistryHandler(store, key=None)
    req = wire.encode(wire.PublishRequest(data=standin_model(seed=9), by="eve", alias="active"))
    reply = wire.decode(h.handle("publish", req, {}, now=42.5).payload, wire.PublishReply)
    assert reply.created and reply.ref.version == 1 and reply.ref.aliases == ["active"]
    assert store.resolve("valve", 1).published_at == 42.5


def test_error_reply_codes():
    assert wire.decode(error_reply(NotFoundError("gone")), wire.ErrorReply) == wire.ErrorReply(code="not_found", message="gone")
    assert wire.decode(error_reply(WireError("bad")), wire.ErrorReply).code == "bad_request"
    assert wire.decode(error_reply(RuntimeError("boom")), wire.ErrorReply).code == "error"


def test_schema_round_trip_and_rejections():
    ref = wire.ModelRef(task="valve", version=3, sha256="a" * 64, model_id="a" * 16, size=10, aliases=["active"])
    assert wire.decode(wire.encode(ref), wire.ModelRef) == ref
    with pytest.raises(WireError, match="not valid msgpack"):
        wire.decode(b"\xc1", wire.ModelRef)
    with pytest.raises(WireError, match="expected \\[version, type, fields\\]"):
        wire.decode(msgpack.packb({"task": "valve"}), wire.ModelRef)
    with pytest.raises(WireError, match="invalid ModelRef: sha256"):
        wire.decode(msgpack.packb([1, "ModelRef", {**ref.model_dump(), "sha256": "xyz"}]), wire.ModelRef)
    with pytest.raises(ValueError, match="either task"):
        wire.GetRequest(task="valve", model_id="a" * 16)


def _signed(op_key: str, payload: bytes, now: float, key: bytes = KEY, signer: Signer | None = None) -> bytes:
    return (signer or Signer(key)).sign(op_key, payload, now)


def test_signed_request_is_answered_with_a_signed_reply(keyed):
    req = wire.encode(wire.ResolveRequest(task="valve", ref="active"))
    resp = keyed.handle("resolve", req, {}, _signed(wire.REGISTRY_RESOLVE, req, 100.0), now=100.5)
    assert wire.decode(resp.payload, wire.ModelRef).version == 1
    check = Verifier(KEY)
    assert check.check(wire.REGISTRY_RESOLVE, resp.payload, resp.attachment, 100.6) is None
    # the reply's tag binds key and payload: a changed byte is caught
    tampered = resp.payload[:-1] + bytes([resp.payload[-1] ^ 1])
    assert Verifier(KEY).check(wire.REGISTRY_RESOLVE, tampered, resp.attachment, 100.6) == "bad_tag"


@pytest.mark.parametrize(
    "make, cause",
    [
        (lambda req: None, "malformed"),  # unsigned
        (lambda req: _signed(wire.REGISTRY_GET, req, 100.0, key=b"x" * 32), "bad_tag"),  # wrong key
        (lambda req: _signed(wire.REGISTRY_RESOLVE, req, 100.0), "bad_tag"),  # signed for another key expr
        (lambda req: _signed(wire.REGISTRY_GET, req, 10.0), "stale"),  # 90 s old
    ],
)
def test_unauthenticated_requests_are_refused(keyed, make, cause):
    req = wire.encode(wire.GetRequest(task="valve"))
    with pytest.raises(UnauthorizedError, match=f"rejected by authentication: {cause}"):
        keyed.handle("get", req, {}, make(req), now=100.0)


def test_replayed_request_is_refused(keyed):
    req = wire.encode(wire.GetRequest(task="valve"))
    envelope = _signed(wire.REGISTRY_GET, req, 100.0)
    keyed.handle("get", req, {}, envelope, now=100.1)
    with pytest.raises(UnauthorizedError, match="replay"):
        keyed.handle("get", req, {}, envelope, now=100.2)


def test_selector_parameters_are_refused_when_a_key_is_set(keyed):
    with pytest.raises(UnauthorizedError, match="selector parameters are not authenticated"):
        keyed.handle("get", None, {"task": "valve"}, _signed(wire.REGISTRY_GET, b"", 100.0), now=100.0)
