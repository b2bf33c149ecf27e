"""End to end on loopback: a Zenoh router, `fathom registry` as its own process, a client."""

from __future__ import annotations

import time

import pytest
from registry_testlib import KEY, RegistryProcess, have_tphsmm, real_model, standin_model, standin_validator

from fathom.bus import free_endpoint, open_session
from fathom.registry.client import RegistryClient
from fathom.registry.errors import (
    BadRequestError,
    CorruptBlobError,
    InvalidModelError,
    NotFoundError,
    RegistryUnavailableError,
    UnauthorizedError,
)
from fathom.services.registry.store import Store, sha256_hex
from fathom.wire import registry as wire
from fathom.wire.auth import Signer

pytestmark = pytest.mark.zenoh
needs_tphsmm = pytest.mark.skipif(not have_tphsmm(), reason="fathom.tphsmm not available yet")


@pytest.fixture
def router():
    endpoint = free_endpoint()
    with open_session(listen=[endpoint], mode="router"):
        yield endpoint


@pytest.fixture
def populated(tmp_path):
    """A store holding valve v1 (active) and v2, written before the service starts."""
    root = tmp_path / "store"
    models = [standin_model(seed=1), standin_model(seed=2)]
    with Store(root, standin_validator) as s:
        s.publish(models[0], by="alice", now=10.0, alias="active")
        s.publish(models[1], by="bob", now=20.0)
    return root, models


@pytest.fixture
def service(router, populated):
    root, models = populated
    reg = RegistryProcess("--router", router, "--store", str(root))
    reg.wait_ready()
    with open_session(connect=[router]) as session:
        yield RegistryClient(session, key=KEY.encode(), timeout=5.0), session, root, models
    assert reg.stop() == 0, "\n".join(reg.lines)


def test_list_resolve_get_across_zenoh(service):
    client, _, _, models = service
    listing = client.list()
    assert [t.task for t in listing.tasks] == ["valve"]
    valve = listing.tasks[0]
    assert valve.aliases == {"active": 1, "latest": 2}
    assert [(v.version, v.sha256, v.published_by, v.published_at) for v in valve.versions] == [
        (1, sha256_hex(models[0]), "alice", 10.0), (2, sha256_hex(models[1]), "bob", 20.0)]
    assert valve.versions[1].dataset_hash == "ds-00000002"

    active = client.resolve("valve", "active")
    assert (active.version, active.sha256, active.model_id) == (1, sha256_hex(models[0]), sha256_hex(models[0])[:16])
    assert client.resolve("valve", "latest").version == 2
    assert client.resolve("valve", "v2").version == 2

    assert client.get("valve") == models[0]  # default ref: active
    ref, data = client.fetch("valve", 2)
    assert data == models[1] and ref.version == 2 and ref.size == len(models[1])
    assert client.get_by_id(sha256_hex(models[1])[:16]) == models[1]


def test_wrong_key_is_refused(service):
    _, session, _, _ = service
    with pytest.raises(UnauthorizedError, match="rejected by authentication: bad_tag"):
        RegistryClient(session, key=b"not-the-registry-key-0123456789", timeout=5.0).get("valve")


def test_unsigned_selector_query_is_refused_when_the_registry_has_a_key(service):
    _, session, _, _ = service
    replies = list(session.get(f"{wire.REGISTRY_GET}?task=valve;ref=2", timeout=5.0))
    assert len(replies) == 1 and replies[0].err is not None
    err = wire.decode(replies[0].err.payload.to_bytes(), wire.ErrorReply)
    assert err.code == "unauthorized"


def test_insecure_dev_registry(router, populated):
    """Without a key (explicit --insecure-dev) selector queries work, and a client holding a
    key rejects the registry's untagged replies."""
    root, models = populated
    reg = RegistryProcess("--router", router, "--store", str(root), "--insecure-dev", key=None)
    reg.wait_ready()
    try:
        with open_session(connect=[router]) as session:
            replies = list(session.get(f"{wire.REGISTRY_GET}?task=valve;ref=2", timeout=5.0))
            assert len(replies) == 1 and replies[0].ok is not None
            got = wire.decode(replies[0].ok.payload.to_bytes(), wire.GetReply)
            assert got.data == models[1] and (got.ref.task, got.ref.version) == ("valve", 2)
            assert RegistryClient(session, key=None, timeout=5.0).get("valve") == models[0]
            with pytest.raises(UnauthorizedError, match="reply on fathom/registry/get rejected by authentication: bad_tag"):
                RegistryClient(session, key=KEY.encode(), timeout=5.0).get("valve")
    finally:
        assert reg.stop() == 0, "\n".join(reg.lines)


def test_registry_without_a_key_refuses_to_start(router, populated):
    root, _ = populated
    reg = RegistryProcess("--router", router, "--store", str(root), key=None)
    assert reg.proc.wait(timeout=30) == 2
    time.sleep(0.2)
    assert any("no pre-shared key" in line for line in reg.lines), reg.lines


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda c: c.resolve("pump"), NotFoundError, "no task 'pump'"),
        (lambda c: c.get("valve", "nightly"), NotFoundError, "no alias 'nightly'"),
        (lambda c: c.get("valve", 7), NotFoundError, "no version 7"),
        (lambda c: c.get("valve", "not a ref"), BadRequestError, "bad model reference"),
        (lambda c: c.get_by_id("f" * 16), NotFoundError, "no model with id"),
        (lambda c: c.publish(b"garbage", by="mallory", task="valve"), InvalidModelError, "not a valid TP-HSMM"),
    ],
)
def test_errors_come_back_as_zenoh_error_replies(service, call, error, words):
    client, _, _, _ = service
    with pytest.raises(error, match=words):
        call(client)


def test_raw_error_reply_carries_code_and_message(service):
    _, session, _, _ = service
    garbage = b"\x00 not msgpack"
    envelope = Signer(KEY.encode()).sign(wire.REGISTRY_RESOLVE, garbage, time.time())
    replies = list(session.get(wire.REGISTRY_RESOLVE, payload=garbage, attachment=envelope, timeout=5.0))
    assert len(replies) == 1 and replies[0].err is not None
    err = wire.decode(replies[0].err.payload.to_bytes(), wire.ErrorReply)
    assert err.code == "bad_request" and "not valid msgpack" in err.message


def test_corrupted_blob_is_reported_to_the_client(service):
    client, _, root, models = service
    sha = sha256_hex(models[1])
    path = root / "blobs" / sha[:2] / sha
    path.write_bytes(path.read_bytes()[:-1] + b"X")
    with pytest.raises(CorruptBlobError, match="valve v2: stored model file is corrupt"):
        client.get("valve", 2)
    assert client.get("valve", 1) == models[0]  # the rest still served


def test_no_registry_means_a_timeout_error(router):
    with open_session(connect=[router]) as session:
        t0 = time.monotonic()
        with pytest.raises(RegistryUnavailableError, match="no registry answered"):
            RegistryClient(session, key=KEY.encode(), timeout=1.0).get("valve")
        assert time.monotonic() - t0 < 3.0


@needs_tphsmm
def test_remote_publish_and_seed_with_real_models(router, tmp_path):
    seed_dir = tmp_path / "models"
    seed_dir.mkdir()
    seeded = real_model(seed=3)
    seeded.save(seed_dir / "valve.tphsmm")
    root = tmp_path / "store"
    reg = RegistryProcess("--router", router, "--store", str(root), "--seed-from", str(seed_dir))
    reg.wait_ready()
    try:
        with open_session(connect=[router]) as session:
            client = RegistryClient(session, key=KEY.encode(), timeout=5.0)
            ref = client.resolve("valve", "active")
            assert (ref.version, ref.sha256) == (1, seeded.model_id)
            newer = real_model(seed=4)
            reply = client.publish(newer.to_bytes(), by="carol", alias="active", note="retrained")
            assert reply.created and reply.ref.version == 2 and reply.ref.sha256 == newer.model_id
            again = client.publish(newer.to_bytes(), by="carol")
            assert not again.created and again.ref.version == 2
            from fathom.tphsmm import TPHSMM

            assert TPHSMM.from_bytes(client.get("valve", "active")) == newer
            entry = client.list("valve").tasks[0].versions[1]
            assert (entry.published_by, entry.note, entry.dataset_hash) == ("carol", "retrained", newer.metadata["dataset_hash"])
    finally:
        assert reg.stop() == 0, "\n".join(reg.lines)
    # restarting with the same seed does not publish again: the task already has versions
    reg = RegistryProcess("--router", router, "--store", str(root), "--seed-from", str(seed_dir))
    reg.wait_ready()
    assert reg.stop() == 0
    with Store(root) as s:
        assert [v.version for v in s.versions("valve")] == [1, 2] and s.resolve("valve", "active").version == 2


def test_model_cli_remote_list_show_get(service, router, capsys, monkeypatch, tmp_path):
    import json

    from fathom.orchestration.cli import main

    _, _, _, models = service
    monkeypatch.setenv("FATHOM_AUTH_KEY", KEY)
    assert main(["model", "list", "--remote", "--router", router, "--json"]) == 0
    tasks = json.loads(capsys.readouterr().out)
    assert tasks[0]["aliases"] == {"active": 1, "latest": 2}
    assert main(["model", "show", "valve@active", "--remote", "--router", router, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["sha256"] == sha256_hex(models[0])
    out_file = tmp_path / "fetched.tphsmm"
    assert main(["model", "get", "valve@2", "-o", str(out_file), "--remote", "--router", router]) == 0
    assert out_file.read_bytes() == models[1]
    capsys.readouterr()
    assert main(["model", "show", "valve@nightly", "--remote", "--router", router]) == 2
    assert "no alias 'nightly'" in capsys.readouterr().err
