"""``bench_registry()``: publish/read cost of the store and get/resolve latency over Zenoh.

Runs on loopback: an in-process router, the registry service loop in a thread, a client
session. Figures are medians (and p99 for get) over repeated calls, in milliseconds.
"""

from __future__ import annotations

import tempfile
import threading
import time
from pathlib import Path

import numpy as np


def _example_models(n: int, k: int = 5) -> list[bytes]:
    """Real TP-HSMM files (K states, two 3-D frames) fitted from seeded synthetic reaches."""
    from fathom.tphsmm import TPHSMM, Frame

    out = []
    s = np.linspace(0.0, 1.0, 100)[:, None]
    for seed in range(n):
        rng = np.random.default_rng(seed)
        demos, frames = [], []
        for _ in range(4):
            start, goal = rng.normal(size=3) * 0.2, np.array([0.6, 0.2, -0.3]) + rng.normal(size=3) * 0.1
            demos.append(start + (goal - start) * (3 * s**2 - 2 * s**3) + rng.normal(size=(100, 3)) * 0.003)
            frames.append([Frame(np.eye(3), start), Frame(np.eye(3), goal)])
        out.append(TPHSMM(k, seed=seed, task="valve", n_init=1, max_iter=30).fit(demos, frames).to_bytes())
    return out


def _ms(samples: list[float]) -> tuple[float, float]:
    a = np.asarray(samples) * 1e3
    return float(np.median(a)), float(np.percentile(a, 99))


def bench_registry(n_publish: int = 20, n_get: int = 200) -> dict:
    from fathom.bus import free_endpoint, open_session
    from fathom.registry.client import RegistryClient
    from fathom.services.registry.service import serve
    from fathom.services.registry.settings import RegistrySettings
    from fathom.services.registry.store import Store

    models = _example_models(n_publish)
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / "store"
        publish, read = [], []
        with Store(root) as store:
            for i, data in enumerate(models):
                t0 = time.perf_counter()
                store.publish(data, by="bench", now=float(i), alias="active")
                publish.append(time.perf_counter() - t0)
            for _ in range(n_get):
                t0 = time.perf_counter()
                store.read("valve", "active")
                read.append(time.perf_counter() - t0)

        from fathom.wire.auth import load_key, write_key_file

        key_file = write_key_file(Path(tmp) / "key")  # measured with authentication on
        endpoint = free_endpoint()
        settings = RegistrySettings(router=endpoint, store_dir=root, auth_key_file=key_file)
        stop, ready = threading.Event(), threading.Event()
        with open_session(listen=[endpoint], mode="router"):
            worker = threading.Thread(target=serve, args=(settings, stop), kwargs={"on_ready": ready.set}, daemon=True)
            worker.start()
            if not ready.wait(30):
                raise RuntimeError("registry service did not start")
            try:
                with open_session(connect=[endpoint]) as session:
                    client = RegistryClient(session, key=load_key(key_file), timeout=5.0)
                    client.get("valve")  # warm up routes
                    get, resolve = [], []
                    for _ in range(n_get):
                        t0 = time.perf_counter()
                        client.get("valve", "active")
                        get.append(time.perf_counter() - t0)
                    for _ in range(n_get):
                        t0 = time.perf_counter()
                        client.resolve("valve", "active")
                        resolve.append(time.perf_counter() - t0)
            finally:
                stop.set()
                worker.join(10)

    publish_med, _ = _ms(publish)
    read_med, _ = _ms(read)
    get_med, get_p99 = _ms(get)
    resolve_med, _ = _ms(resolve)
    return {
        "model_bytes": len(models[-1]),
        "publish_ms_median": publish_med,
        "read_verified_ms_median": read_med,
        "zenoh_get_ms_median": get_med,
        "zenoh_get_ms_p99": get_p99,
        "zenoh_resolve_ms_median": resolve_med,
    }


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_registry(), indent=2))
