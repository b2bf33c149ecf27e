"""Helpers for the registry tests.

``standin_validator`` is a small stand-in model format used ONLY by store-level tests that
must not depend on the learning library (e.g. the kill -9 loop, which wants thousands of
distinct files cheaply). The registry's default validator is the real one
(``fathom.tphsmm.TPHSMM.from_bytes``) and has its own tests.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading

import numpy as np

from fathom.registry.errors import InvalidModelError
from fathom.services.registry.service import READY_LINE
from fathom.services.registry.validate import CheckedModel

STANDIN_FORMAT = "standin-model/1"


def standin_model(task: str = "valve", seed: int = 0, k: int = 3, dim: int = 3, **extra) -> bytes:
    """A stand-in model file: K Gaussians with SPD covariances, plus lineage metadata."""
    rng = np.random.default_rng(seed)
    mu = rng.normal(size=(k, dim))
    sigma = []
    for _ in range(k):
        a = rng.normal(size=(dim, dim))
        sigma.append((a @ a.T + 0.1 * np.eye(dim)).tolist())
    doc = {
        "format": STANDIN_FORMAT,
        "task": task,
        "mu": mu.tolist(),
        "sigma": sigma,
        "dataset_hash": f"ds-{seed:08d}",
        "hyperparameters": {"n_states": k, "seed": seed},
        **extra,
    }
    return json.dumps(doc, sort_keys=True).encode()


def standin_validator(data: bytes) -> CheckedModel:
    try:
        doc = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InvalidModelError(f"not a stand-in model file: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != STANDIN_FORMAT:
        raise InvalidModelError("not a stand-in model file: wrong format tag")
    mu = np.asarray(doc["mu"], dtype=float)
    sigma = np.asarray(doc["sigma"], dtype=float)
    if not (np.all(np.isfinite(mu)) and np.all(np.isfinite(sigma))):
        raise InvalidModelError("stand-in model has non-finite values")
    for i, s in enumerate(sigma):
        try:
            np.linalg.cholesky(s)
        except np.linalg.LinAlgError:
            raise InvalidModelError(f"stand-in model covariance {i} is not symmetric positive definite") from None
    meta = {k: doc[k] for k in ("task", "dataset_hash", "hyperparameters") if k in doc}
    return CheckedModel(data=bytes(data), metadata=meta)


class Clock:
    """An injected clock for the store: advances 1 s per reading."""

    def __init__(self, start: float = 1_000.0):
        self.t = start

    def __call__(self) -> float:
        self.t += 1.0
        return self.t


def snapshot(root) -> dict:
    """Everything a store holds: all rows of its tables and every blob file's bytes hash."""
    import hashlib
    import sqlite3
    from pathlib import Path

    root = Path(root)
    db = sqlite3.connect(root / "registry.db")
    try:
        rows = {t: db.execute(f"SELECT * FROM {t} ORDER BY rowid").fetchall() for t in ("versions", "aliases", "alias_log")}
    finally:
        db.close()
    blobs = {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted((root / "blobs").rglob("*"))
        if p.is_file()
    }
    return {"rows": rows, "blobs": blobs}


def debris(root) -> list:
    """Temp files and blobs without a version row (what recovery must have removed)."""
    import sqlite3
    from pathlib import Path

    root = Path(root)
    db = sqlite3.connect(root / "registry.db")
    try:
        committed = {r[0] for r in db.execute("SELECT sha256 FROM versions")}
    finally:
        db.close()
    return [p for p in (root / "blobs").rglob("*") if p.is_file() and (p.name.startswith(".tmp-") or p.name not in committed)]


def have_tphsmm() -> bool:
    try:
        from fathom.tphsmm import TPHSMM  # noqa: F401
    except ImportError:
        return False
    return True


def real_model(task: str = "valve", seed: int = 0, n_demos: int = 3, steps: int = 60):
    """A small real TP-HSMM (K=3, two planar frames, 2-D reach) fitted from seeded demos."""
    from fathom.tphsmm import TPHSMM, Frame

    # A few random 3-demo sets are degenerate for K=3 (EM's collapse guard refuses them): draw
    # the next set then, deterministically, so every seed still gives one valid model.
    for attempt in range(20):
        rng = np.random.default_rng((seed, attempt))
        demos, frames = [], []
        s = np.linspace(0.0, 1.0, steps)[:, None]
        for _ in range(n_demos):
            start = rng.normal(size=2) * 0.2
            goal = np.array([1.0, 0.5]) + rng.normal(size=2) * 0.2
            x = start + (goal - start) * (3 * s**2 - 2 * s**3) + rng.normal(size=(steps, 2)) * 0.005
            demos.append(x)
            frames.append([Frame.planar(start, 0.0), Frame.planar(goal, rng.uniform(-0.5, 0.5))])
        try:
            return TPHSMM(3, seed=seed, task=task, n_init=1, max_iter=20).fit(demos, frames)
        except ValueError:
            continue
    raise RuntimeError(f"no valid test model for seed {seed}")


def tamper(model_bytes: bytes, edit) -> bytes:
    """Decode a model file's msgpack, let ``edit(doc)`` change it, re-encode (keys sorted)."""
    import msgpack

    doc = msgpack.unpackb(model_bytes, raw=False)
    edit(doc)

    def ordered(obj):
        if isinstance(obj, dict):
            return {k: ordered(obj[k]) for k in sorted(obj)}
        if isinstance(obj, list):
            return [ordered(v) for v in obj]
        return obj

    return msgpack.packb(ordered(doc), use_bin_type=True)


def set_array(doc: dict, name: str, index: tuple, value: float) -> None:
    spec = doc["arrays"][name]
    a = np.frombuffer(spec["data"], dtype="<f8").reshape(spec["shape"]).copy()
    a[index] = value
    spec["data"] = a.tobytes()


KEY = "registry-test-key-0123456789abcdef"  # pre-shared key of the Zenoh tests


class RegistryProcess:
    """`python -m fathom registry ...` with its stdout watched for the ready line."""

    def __init__(self, *args: str, key: str | None = KEY):
        env = {**os.environ, "FATHOM_LOG_LEVEL": "INFO"}
        for name in ("FATHOM_CONFIG", "FATHOM_AUTH_KEY", "FATHOM_AUTH_KEY_FILE", "FATHOM_INSECURE_DEV"):
            env.pop(name, None)
        if key is not None:
            env["FATHOM_AUTH_KEY"] = key
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "fathom", "registry", *args],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
        )
        self.lines: list[str] = []
        self.ready = threading.Event()
        threading.Thread(target=self._pump, daemon=True).start()

    def _pump(self) -> None:
        for line in self.proc.stdout:
            self.lines.append(line.rstrip())
            if line.strip() == READY_LINE:
                self.ready.set()

    def wait_ready(self, timeout: float = 30.0) -> None:
        if not self.ready.wait(timeout):
            self.stop()
            raise AssertionError("registry did not become ready:\n" + "\n".join(self.lines))

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return self.proc.returncode


