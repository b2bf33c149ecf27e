"""kill -9 during publish: no partial version, every committed version intact after restart."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from registry_testlib import debris, have_tphsmm, standin_model, standin_validator

from fathom.services.registry.store import Store, sha256_hex
from fathom.services.registry.validate import tphsmm_validator

CHILD = Path(__file__).with_name("registry_publisher.py")
# kills per kind: the stand-in files cover random moments (their publishes take a few ms); the
# real fitted models check the default validator on what survives (each check reads them all)
KILLS = {"standin": 20, "tphsmm": 10}


def _start(root: Path, first_seed: int, crash: str | None = None) -> subprocess.Popen:
    args = [sys.executable, str(CHILD), str(root), str(first_seed)] + ([crash] if crash else [])
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if line.strip() != "ready":
        proc.kill()
        raise AssertionError(f"publisher did not start: {line!r} {proc.stderr.read()}")
    return proc


def _committed(proc: subprocess.Popen) -> list[tuple[int, str]]:
    out = []
    for line in proc.stdout.read().splitlines():
        word, version, sha = line.split()
        assert word == "committed"
        out.append((int(version), sha))
    return out


def _check_store(root: Path, reported: dict[int, str], validator=standin_validator) -> int:
    """Reopen (recovery runs), then check everything; returns the number of versions."""
    with Store(root, validator) as store:
        versions = store.versions("valve") if store.tasks() else []
        numbers = [v.version for v in versions]
        assert numbers == list(range(1, len(numbers) + 1)), "versions must be 1..N with no gap"
        by_number = {v.version: v.sha256 for v in versions}
        for version, sha in reported.items():  # everything a publish returned is there, unchanged
            assert by_number.get(version) == sha
        for v in versions:  # ...and every committed row has its complete, valid file
            info, data = store.read("valve", v.version)
            assert sha256_hex(data) == v.sha256 and len(data) == v.size
            validator(data)
        assert store.verify() == []
        if "active" in store.aliases("valve"):
            store.resolve("valve", "active")
    assert debris(root) == [], "recovery must remove temp files and blobs without a row"
    return len(versions)


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["standin", "tphsmm"])
def test_sigkill_at_random_moments_never_loses_or_half_writes_a_version(tmp_path, kind):
    if kind == "tphsmm" and not have_tphsmm():
        pytest.skip("fathom.tphsmm not available yet")
    validator = standin_validator if kind == "standin" else tphsmm_validator
    rng = np.random.default_rng(20261213)
    root = tmp_path / "store"
    reported: dict[int, str] = {}
    killed_with_progress = 0
    mid_publish = 0  # kills that left a temp file or an uncommitted blob behind
    seed = 0
    kills = KILLS[kind]
    for _ in range(kills):
        proc = _start(root, seed, "tphsmm" if kind == "tphsmm" else None)
        # After "ready" the child publishes back to back (a few ms each), so a random delay
        # lands the kill at a random point inside some publish.
        try:
            proc.wait(timeout=float(rng.uniform(0.005, 0.25)))
        except subprocess.TimeoutExpired:
            proc.kill()
        proc.wait()
        assert proc.returncode == -9, proc.stderr.read()
        got = _committed(proc)
        for version, sha in got:
            assert reported.setdefault(version, sha) == sha, "a version number was reused"
        killed_with_progress += bool(got)
        mid_publish += bool(debris(root))
        n = _check_store(root, reported, validator)
        assert n >= len(reported)
        seed += 10_000  # fresh, distinct model files for the next run
    # not vacuous: many runs got publishes through before their kill (kept loose for busy CI)
    assert killed_with_progress >= kills // 4
    assert len(reported) >= kills
    print(f"{kind}: {kills} kills, {len(reported)} versions reported committed, {mid_publish} kills left debris")


@pytest.mark.parametrize("point", ["before-rename", "after-rename", "before-commit"])
def test_kill_at_each_step_of_a_publish_leaves_no_partial_version(tmp_path, point):
    root = tmp_path / "store"
    with Store(root, standin_validator) as store:
        store.publish(standin_model(seed=1), by="alice", now=1.0, alias="active")
        keep = store.resolve("valve", 1).sha256
    proc = _start(root, first_seed=100, crash=point)
    proc.wait(timeout=30)
    assert proc.returncode == -9
    assert _committed(proc) == []
    left = debris(root)  # what the dead publish left: a temp file, or a blob without a row
    assert len(left) == 1
    assert left[0].name.startswith(".tmp-") == (point == "before-rename")
    assert left[0].name == sha256_hex(standin_model(seed=100)) or point == "before-rename"
    assert _check_store(root, {1: keep}) == 1  # recovery removed it; v1 intact; no v2
    with Store(root, standin_validator) as store:
        r = store.publish(standin_model(seed=100), by="alice", now=2.0)  # the retry just works
        assert (r.created, r.info.version) == (True, 2)
