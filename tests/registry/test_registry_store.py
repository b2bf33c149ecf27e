"""Store semantics: versions, aliases, idempotency, lineage, rejection, corruption, recovery."""

from __future__ import annotations

import json
import sqlite3
import threading

import pytest
from registry_testlib import debris, snapshot, standin_model, standin_validator

from fathom.registry.errors import (
    BadRequestError,
    CorruptBlobError,
    InvalidModelError,
    NotFoundError,
)
from fathom.services.registry.store import Store, sha256_hex, split_task_ref


def test_versions_are_numbered_per_task_and_keep_lineage(store):
    a, b = standin_model("valve", seed=1), standin_model("valve", seed=2)
    r1 = store.publish(a, by="alice", now=100.0)
    r2 = store.publish(b, by="bob", now=101.5)
    other = store.publish(standin_model("lever", seed=3), by="alice", now=102.0)
    assert (r1.created, r1.info.version, r2.info.version, other.info.version) == (True, 1, 2, 1)
    assert r1.info.sha256 == sha256_hex(a) and r1.info.model_id == sha256_hex(a)[:16]
    assert r1.info.published_at == 100.0 and r2.info.published_at == 101.5
    assert (r1.info.published_by, r2.info.published_by) == ("alice", "bob")
    assert r2.info.dataset_hash == "ds-00000002"
    assert r2.info.hyperparameters == {"n_states": 3, "seed": 2}
    assert store.tasks() == ["lever", "valve"]
    assert [v.version for v in store.versions("valve")] == [1, 2]
    info, data = store.read("valve", 1)
    assert data == a and info.size == len(a)


def test_publishing_the_same_bytes_again_returns_the_existing_version(store, store_dir):
    a = standin_model(seed=1)
    store.publish(a, by="alice", now=1.0)
    store.publish(standin_model(seed=2), by="alice", now=2.0)
    before = snapshot(store_dir)
    again = store.publish(a, by="mallory", now=3.0)
    assert again.created is False and again.info.version == 1
    assert again.info.published_by == "alice" and again.info.published_at == 1.0  # lineage untouched
    assert snapshot(store_dir) == before


def test_versions_are_immutable_in_the_database(store, store_dir):
    store.publish(standin_model(seed=1), by="alice", now=1.0)
    db = sqlite3.connect(store_dir / "registry.db")
    try:
        with pytest.raises(sqlite3.DatabaseError, match="immutable"):
            db.execute("UPDATE versions SET sha256 = ? WHERE version = 1", ("0" * 64,))
        with pytest.raises(sqlite3.DatabaseError, match="immutable"):
            db.execute("DELETE FROM versions")
    finally:
        db.close()
    assert store.read("valve", 1)[0].sha256 == sha256_hex(standin_model(seed=1))


def test_latest_is_implicit_and_aliases_move(store):
    for seed in (1, 2, 3):
        store.publish(standin_model(seed=seed), by="alice", now=float(seed), alias="active" if seed == 1 else None)
    assert store.aliases("valve") == {"active": 1, "latest": 3}
    assert store.resolve("valve").version == 3
    assert store.resolve("valve", "latest").version == 3
    moved = store.promote("valve", 2, "active", by="bob", now=10.0)
    assert moved.version == 2 and moved.aliases == ("active",)
    assert store.resolve("valve", "active").version == 2
    store.promote("valve", "v3", "canary", by="bob", now=11.0)
    assert store.aliases("valve") == {"active": 2, "canary": 3, "latest": 3}
    history = [(c.alias, c.version, c.at, c.by) for c in store.alias_history("valve")]
    assert history == [("active", 1, 1.0, "alice"), ("active", 2, 10.0, "bob"), ("canary", 3, 11.0, "bob")]
    # publishing with an alias moves it as well
    r = store.publish(standin_model(seed=4), by="carol", now=12.0, alias="active")
    assert store.resolve("valve", "active").version == r.info.version == 4


@pytest.mark.parametrize(
    "call, error, words",
    [
        (lambda s: s.promote("valve", 9, "active", by="b", now=1.0), NotFoundError, "no version 9"),
        (lambda s: s.promote("valve", 1, "latest", by="b", now=1.0), BadRequestError, "implicit"),
        (lambda s: s.promote("valve", 1, "Bad Alias", by="b", now=1.0), BadRequestError, "bad alias"),
        (lambda s: s.promote("valve", 1, "v2", by="b", now=1.0), BadRequestError, "bad alias"),
        (lambda s: s.resolve("pump", "latest"), NotFoundError, "no task 'pump'"),
        (lambda s: s.resolve("valve", "nightly"), NotFoundError, "no alias 'nightly'"),
        (lambda s: s.resolve("valve", 0), BadRequestError, "versions start at 1"),
        (lambda s: s.resolve("valve", "3.5"), BadRequestError, "bad model reference"),
        (lambda s: s.resolve("../etc", 1), BadRequestError, "bad task name"),
        (lambda s: s.resolve_id("xyz"), BadRequestError, "hex"),
        (lambda s: s.resolve_id("0" * 16), NotFoundError, "no model with id"),
        (lambda s: s.publish(standin_model(seed=5), by="", now=1.0), BadRequestError, "publisher"),
    ],
)
def test_bad_references_get_clear_errors(store, call, error, words):
    store.publish(standin_model(seed=1), by="alice", now=1.0)
    with pytest.raises(error, match=words):
        call(store)
    assert issubclass(error, ValueError)


def test_lookup_by_model_id_prefix(store):
    r = store.publish(standin_model(seed=1), by="alice", now=1.0)
    store.publish(standin_model(seed=2), by="alice", now=2.0)
    info, data = store.read_id(r.info.model_id)
    assert info.version == 1 and sha256_hex(data) == r.info.sha256
    assert store.resolve_id(r.info.sha256).version == 1


def _nan_model() -> bytes:
    doc = json.loads(standin_model(seed=7))
    doc["mu"][1][2] = float("nan")
    return json.dumps(doc).encode()


def _non_spd_model() -> bytes:
    doc = json.loads(standin_model(seed=7))
    doc["sigma"][0] = [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]  # eigenvalue -1
    return json.dumps(doc).encode()


@pytest.mark.parametrize(
    "data, words",
    [
        (b"\x89PNG\r\n\x1a\n not a model", "not a stand-in model file"),
        (standin_model(seed=7)[:-40], "not a stand-in model file"),
        (_nan_model(), "non-finite"),
        (_non_spd_model(), "not symmetric positive definite"),
        (b"", "empty"),
        (standin_model("lever", seed=7), "for task 'lever', not 'valve'"),
    ],
    ids=["wrong-bytes", "truncated", "nan", "non-spd", "empty", "wrong-task"],
)
def test_bad_model_files_are_rejected_and_nothing_stored_changes(store, store_dir, data, words):
    store.publish(standin_model(seed=1), by="alice", now=1.0, alias="active")
    store.publish(standin_model(seed=2), by="alice", now=2.0)
    before = snapshot(store_dir)
    with pytest.raises(InvalidModelError, match=words):
        store.publish(data, task="valve", by="alice", now=3.0, alias="active")
    assert snapshot(store_dir) == before
    assert store.resolve("valve", "active").version == 1
    assert [sha256_hex(store.read("valve", v)[1]) for v in (1, 2)] == [
        sha256_hex(standin_model(seed=1)), sha256_hex(standin_model(seed=2))]


def test_oversized_model_is_rejected(store_dir):
    with Store(store_dir, standin_validator, max_model_bytes=100) as s:
        with pytest.raises(InvalidModelError, match="more than the limit of 100"):
            s.publish(standin_model(seed=1), by="alice", now=1.0)
        assert s.tasks() == []


def test_corrupted_blob_is_detected_on_read_and_repaired_by_republishing(store, store_dir):
    good = standin_model(seed=1)
    r1 = store.publish(good, by="alice", now=1.0)
    store.publish(standin_model(seed=2), by="alice", now=2.0)
    path = store.blob_path(r1.info.sha256)
    raw = bytearray(path.read_bytes())
    raw[10] ^= 0x01  # one flipped bit
    path.write_bytes(bytes(raw))
    with pytest.raises(CorruptBlobError, match=r"valve v1: stored model file is corrupt"):
        store.read("valve", 1)
    assert store.read("valve", 2)[0].version == 2  # other versions unaffected
    assert [(t, v) for t, v, _ in store.verify()] == [("valve", 1)]
    again = store.publish(good, by="alice", now=3.0)
    assert again.created is False and again.info.version == 1
    assert store.read("valve", 1)[1] == good and store.verify() == []


def test_missing_blob_is_reported_at_open_and_on_read(store_dir):
    with Store(store_dir, standin_validator) as s:
        r = s.publish(standin_model(seed=1), by="alice", now=1.0)
        path = s.blob_path(r.info.sha256)
    path.unlink()
    with Store(store_dir, standin_validator) as s:
        assert [(t, v) for t, v, _ in s.last_recovery.bad_versions] == [("valve", 1)]
        with pytest.raises(CorruptBlobError, match="missing"):
            s.read("valve", 1)
        assert s.versions("valve")[0].sha256 == r.info.sha256  # the row is kept, never dropped


def test_recovery_removes_temp_files_and_orphan_blobs_only(store_dir):
    with Store(store_dir, standin_validator) as s:
        r = s.publish(standin_model(seed=1), by="alice", now=1.0)
    orphan_sha = sha256_hex(b"orphan")
    orphan = store_dir / "blobs" / orphan_sha[:2] / orphan_sha
    orphan.parent.mkdir(exist_ok=True)
    orphan.write_bytes(b"orphan")
    temp = store_dir / "blobs" / r.info.sha256[:2] / ".tmp-abc123"
    temp.write_bytes(b"half a model")
    with Store(store_dir, standin_validator) as s:
        report = s.last_recovery
        assert report.removed_temp == [temp] and report.removed_orphans == [orphan] and report.clean
        assert s.read("valve", 1)[1] == standin_model(seed=1)
    assert debris(store_dir) == []


def test_store_persists_across_reopen(store_dir):
    with Store(store_dir, standin_validator) as s:
        s.publish(standin_model(seed=1), by="alice", now=1.0, alias="active")
        s.publish(standin_model(seed=2), by="alice", now=2.0)
    with Store(store_dir, standin_validator) as s:
        assert s.aliases("valve") == {"active": 1, "latest": 2}
        assert s.publish(standin_model(seed=3), by="alice", now=3.0).info.version == 3
        assert s.read("valve", 2)[1] == standin_model(seed=2)


def test_concurrent_publishers_on_one_directory_get_distinct_versions(store_dir):
    stores = [Store(store_dir, standin_validator) for _ in range(2)]
    results: list = []
    lock = threading.Lock()

    def publish(s: Store, seeds: range) -> None:
        for seed in seeds:
            r = s.publish(standin_model(seed=seed), by="worker", now=float(seed))
            with lock:
                results.append((r.info.version, r.info.sha256))

    threads = [threading.Thread(target=publish, args=(s, range(i * 100, i * 100 + 15))) for i, s in enumerate(stores)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in stores:
        s.close()
    with Store(store_dir, standin_validator) as s:
        versions = s.versions("valve")
        assert [v.version for v in versions] == list(range(1, 31))
        assert sorted(results) == sorted((v.version, v.sha256) for v in versions)
        assert s.verify() == []


def test_split_task_ref():
    assert split_task_ref("valve@active") == ("valve", "active")
    assert split_task_ref("valve@v3") == ("valve", 3)
    assert split_task_ref("valve") == ("valve", "latest")
    with pytest.raises(BadRequestError, match="bad task name"):
        split_task_ref("@3")
    with pytest.raises(BadRequestError, match="bad model reference"):
        split_task_ref("valve@not a ref")


def test_a_missing_alias_names_the_aliases_there_are_and_the_fix(store):
    """The services ask for task@alias: a store that has the task but not the alias says what
    it has and the command that adds it, so a run can fail at once instead of waiting."""
    store.publish(standin_model(seed=1), by="alice", now=1.0, alias="production")
    store.publish(standin_model(seed=2), by="alice", now=2.0)
    with pytest.raises(NotFoundError) as err:
        store.resolve("valve", "active")
    text = str(err.value)
    assert "no alias 'active'" in text and "production -> v1" in text and "latest -> v2" in text
    assert text.endswith("fix: fathom model promote valve 2 active")
