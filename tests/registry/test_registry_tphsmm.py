"""The registry's default validator is the learning library's own model-file reader."""

from __future__ import annotations

import msgpack
import pytest
from registry_testlib import have_tphsmm, real_model, set_array, snapshot, tamper

from fathom.registry.errors import InvalidModelError
from fathom.services.registry.store import Store, sha256_hex
from fathom.services.registry.validate import tphsmm_validator

pytestmark = pytest.mark.skipif(not have_tphsmm(), reason="fathom.tphsmm not available yet")


@pytest.fixture(scope="module")
def models():
    return [real_model(seed=s) for s in (1, 2)]


def test_default_validator_is_the_tphsmm_reader(tmp_path, models):
    with Store(tmp_path / "s") as store:  # no validator given: the real one
        assert store.validator is tphsmm_validator
        r = store.publish(models[0].to_bytes(), by="alice", now=5.0, alias="active")
        info = r.info
        # the registry's id is the library's model id, so the operator and engine agree on it
        assert info.sha256 == models[0].model_id and info.model_id == models[0].short_id
        assert info.task == "valve" and info.dataset_hash == models[0].metadata["dataset_hash"]
        assert info.hyperparameters == models[0].metadata["hyperparameters"]
        assert info.metadata["n_states"] == 3 and info.metadata["frame_names"] == ["frame0", "frame1"]
        _, data = store.read("valve", "active")
        from fathom.tphsmm import TPHSMM

        assert TPHSMM.from_bytes(data) == models[0]


def _nan(doc):
    set_array(doc, "means", (1, 0, 1), float("nan"))


def _non_spd(doc):
    spec = doc["arrays"]["covariances"]
    set_array(doc, "covariances", (0, 0, 0, 1), 5.0)
    set_array(doc, "covariances", (0, 0, 1, 0), 5.0)
    assert spec["shape"][-1] == 2


def _non_canonical(doc):
    doc["metadata"]["note"] = "extra key the writer never produces"


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda good: b"definitely not msgpack \xc1", "not a msgpack document"),
        (lambda good: good[: len(good) // 2], "not a msgpack document"),
        (lambda good: msgpack.packb({"format": "something else"}), "format marker missing"),
        (lambda good: tamper(good, _nan), "NaN or infinite"),
        (lambda good: tamper(good, _non_spd), "not symmetric positive definite"),
        (lambda good: tamper(good, lambda d: d["arrays"].pop("priors")), "array 'priors' is missing"),
        (lambda good: tamper(good, _non_canonical), "canonical"),
    ],
    ids=["wrong-bytes", "truncated", "other-format", "nan", "non-spd", "missing-array", "non-canonical"],
)
def test_bad_model_files_rejected_with_clear_errors_nothing_touched(tmp_path, models, make, words):
    root = tmp_path / "s"
    with Store(root) as store:
        store.publish(models[0].to_bytes(), by="alice", now=1.0, alias="active")
        store.publish(models[1].to_bytes(), by="alice", now=2.0)
        before = snapshot(root)
        bad = make(models[0].to_bytes())
        with pytest.raises(InvalidModelError, match=words) as err:
            store.publish(bad, task="valve", by="mallory", now=3.0, alias="active")
        assert str(err.value).startswith("not a valid TP-HSMM model file:")
        assert snapshot(root) == before
        assert store.resolve("valve", "active").version == 1
        assert sha256_hex(store.read("valve", 2)[1]) == models[1].model_id


def test_model_for_another_task_is_rejected(tmp_path):
    with Store(tmp_path / "s") as store:
        with pytest.raises(InvalidModelError, match="for task 'lever', not 'valve'"):
            store.publish(real_model(task="lever").to_bytes(), task="valve", by="alice", now=1.0)
        assert store.tasks() == []
