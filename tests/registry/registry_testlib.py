"""Helpers for the registry tests.

``standin_validator`` is a small stand-in model format used ONLY by store-level tests that
must not depend on the learning library (e.g. the kill -9 loop, which wants thousands of
distinct files cheaply). The registry's default validator is the real one
(``fathom.tphsmm.TPHSMM.from_bytes``) and has its own tests.
"""

from __future__ import annotations

import json

import numpy as np

from fathom.services.registry.errors import InvalidModelError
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
