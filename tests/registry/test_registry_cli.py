"""`fathom model publish|list|show|promote|verify` on a local store directory."""

from __future__ import annotations

import json

import pytest
from registry_testlib import have_tphsmm, real_model, snapshot

from fathom.orchestration.cli import main

pytestmark = pytest.mark.skipif(not have_tphsmm(), reason="fathom.tphsmm not available yet")


@pytest.fixture
def files(tmp_path):
    paths = []
    for seed in (1, 2):
        m = real_model(seed=seed)
        paths.append((m.save(tmp_path / f"valve-{seed}.tphsmm"), m))
    return paths


def fathom(capsys, *argv: str) -> tuple[int, str, str]:
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_publish_list_show_promote(tmp_path, files, capsys, monkeypatch):
    store = str(tmp_path / "store")
    (f1, m1), (f2, m2) = files
    monkeypatch.setenv("FATHOM_USER", "dana")
    rc, out, _ = fathom(capsys, "model", "publish", str(f1), "--task", "valve", "--alias", "active", "--store", store)
    assert rc == 0 and out.startswith("published valve v1") and m1.model_id in out
    rc, out, _ = fathom(capsys, "model", "publish", str(f1), "--store", store, "--by", "erin")
    assert rc == 0 and out.startswith("already stored as valve v1")
    rc, out, _ = fathom(capsys, "model", "publish", str(f2), "--store", store, "--by", "erin", "--json")
    assert rc == 0
    published = json.loads(out)
    assert (published["version"], published["created"], published["published_by"]) == (2, True, "erin")

    rc, out, _ = fathom(capsys, "model", "list", "--store", store, "--json")
    tasks = json.loads(out)
    assert rc == 0 and tasks[0]["aliases"] == {"active": 1, "latest": 2}
    assert [(v["version"], v["published_by"]) for v in tasks[0]["versions"]] == [(1, "dana"), (2, "erin")]

    rc, out, _ = fathom(capsys, "model", "show", "valve@active", "--store", store, "--json")
    shown = json.loads(out)
    assert rc == 0 and shown["version"] == 1 and shown["sha256"] == m1.model_id
    assert shown["metadata"]["dataset_hash"] == m1.metadata["dataset_hash"]

    rc, out, _ = fathom(capsys, "model", "promote", "valve", "2", "active", "--store", store)
    assert rc == 0 and out.startswith("active -> valve v2")
    rc, out, _ = fathom(capsys, "model", "show", "valve@active", "--store", store)
    assert rc == 0 and out.startswith("valve v2 [active]  id ")

    rc, out, _ = fathom(capsys, "model", "verify", "--store", store)
    assert rc == 0 and "2 of 2 versions intact" in out

    exported = tmp_path / "exported.tphsmm"
    rc, out, _ = fathom(capsys, "model", "get", "valve", "-o", str(exported), "--store", store)
    assert rc == 0 and out.startswith("wrote valve v2") and exported.read_bytes() == f2.read_bytes()
    rc, _, _ = fathom(capsys, "model", "get", m1.short_id, "-o", str(exported), "--store", store)
    assert rc == 0 and exported.read_bytes() == f1.read_bytes()


@pytest.mark.parametrize(
    "argv, words",
    [
        (["model", "publish", "{garbage}"], "not a valid TP-HSMM model file"),
        (["model", "publish", "{missing}"], "does not exist"),
        (["model", "publish", "{f1}", "--task", "lever"], "for task 'valve', not 'lever'"),
        (["model", "publish", "{f1}", "--alias", "latest"], "implicit"),
        (["model", "promote", "valve", "9", "active"], "no version 9"),
        (["model", "show", "valve@nightly"], "no alias 'nightly'"),
        (["model", "show", "pump"], "no task 'pump'"),
        (["model", "list", "pump"], "no task 'pump'"),
    ],
)
def test_bad_input_exits_2_with_one_line_and_changes_nothing(tmp_path, files, capsys, argv, words):
    store = tmp_path / "store"
    (f1, _), _ = files
    assert main(["model", "publish", str(f1), "--alias", "active", "--store", str(store), "--by", "a"]) == 0
    capsys.readouterr()
    garbage = tmp_path / "garbage.tphsmm"
    garbage.write_bytes(f1.read_bytes()[:-7])
    before = snapshot(store)
    subst = {"{garbage}": str(garbage), "{missing}": str(tmp_path / "nope.tphsmm"), "{f1}": str(f1)}
    rc, out, err = fathom(capsys, *[subst.get(a, a) for a in argv], "--store", str(store))
    assert rc == 2
    assert err.startswith("fathom model: error: ") and words in err and err.count("\n") == 1
    assert snapshot(store) == before


def test_reading_a_store_that_does_not_exist_is_an_error_not_a_new_store(tmp_path, capsys):
    rc, _, err = fathom(capsys, "model", "list", "--store", str(tmp_path / "none"))
    assert rc == 2 and "no registry store at" in err
    assert not (tmp_path / "none").exists()


def test_verify_reports_damage_with_status_1(tmp_path, files, capsys):
    store = tmp_path / "store"
    (f1, m1), _ = files
    assert main(["model", "publish", str(f1), "--store", str(store), "--by", "a"]) == 0
    blob = store / "blobs" / m1.model_id[:2] / m1.model_id
    blob.write_bytes(b"\x00" + blob.read_bytes()[1:])
    capsys.readouterr()
    rc, out, _ = fathom(capsys, "model", "verify", "--store", str(store))
    assert rc == 1 and "DAMAGED valve v1" in out and "0 of 1 versions intact" in out


def test_store_dir_from_environment(tmp_path, files, capsys, monkeypatch):
    monkeypatch.setenv("FATHOM_REGISTRY_STORE_DIR", str(tmp_path / "envstore"))
    (f1, _), _ = files
    rc, _, _ = fathom(capsys, "model", "publish", str(f1), "--by", "a")
    assert rc == 0 and (tmp_path / "envstore" / "registry.db").exists()
