"""Request handling and the registry wire schemas, without Zenoh."""

from __future__ import annotations

import msgpack
import pytest
from registry_testlib import standin_model

from fathom.services.registry.errors import BadRequestError, NotFoundError
from fathom.services.registry.handlers import RegistryHandler, error_reply
from fathom.services.registry.store import sha256_hex
from fathom.wire import registry as wire
from fathom.wire.codec import WireError


@pytest.fixture
def handler(store):
    store.publish(standin_model(seed=1), by="alice", now=1.0, alias="active")
    store.publish(standin_model(seed=2), by="bob", now=2.0)
    return RegistryHandler(store)


def test_get_by_payload_and_by_parameters_agree(handler):
    by_payload = handler.handle("get", wire.encode(wire.GetRequest(task="valve", ref="latest")), {}, now=3.0)
    by_params = handler.handle("get", None, {"task": "valve", "ref": "latest"}, now=3.0)
    assert by_payload == by_params
    assert by_payload.payload == standin_model(seed=2)
    ref = wire.decode(by_payload.attachment, wire.ModelRef)
    assert (ref.version, ref.sha256, ref.size) == (2, sha256_hex(standin_model(seed=2)), len(standin_model(seed=2)))


def test_get_defaults_to_active_and_list_filters_by_task(handler):
    assert handler.handle("get", None, {"task": "valve"}, now=3.0).payload == standin_model(seed=1)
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
    h = RegistryHandler(store, allow_publish=False)
    req = wire.encode(wire.PublishRequest(data=standin_model(seed=9), by="eve"))
    with pytest.raises(BadRequestError, match="does not accept remote publishing"):
        h.handle("publish", req, {}, now=1.0)
    assert store.tasks() == []


def test_remote_publish_records_the_service_clock(store):
    h = RegistryHandler(store)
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
