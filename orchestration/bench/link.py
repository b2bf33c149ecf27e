"""``bench_link()``: what the link costs, measured on real Zenoh over loopback.

Two routers run in this process, the link runs as its own process (``fathom link``, lab
profile: 0 ms configured latency, no bandwidth cap), a publisher on the onshore island and a
subscriber on the offshore island live in this process.

- ``added_latency_ms_median`` / ``_p99``: one-way delay through the link minus the delay of
  the same put through one router (client -> router -> client), medians/p99 of 64 B messages
  sent at 200 Hz.
- ``max_rate_hz``: 64 B messages forwarded per second when the publisher sends as fast as it
  can for ``burst_s`` seconds: messages counted at the offshore subscriber over the time from
  the first to the last arrival (measured last, so its backlog cannot load the CPU figure).
- ``cpu_percent_at_1khz``: CPU of the link process (percent of one core) while forwarding
  1000 messages/s.
- ``encode_us_per_sample`` / ``decode_us_per_sample`` (and mean, max): what coding the operator
  stream costs each side per sample (``fathom.orchestration.bench.coding``).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import psutil
import yaml

from fathom.bus import free_endpoint, open_session
from fathom.environment import child_env
from fathom.orchestration.bench.coding import bench_coding

KEY = "fathom/operator/state"
PAYLOAD = bytes(64)


def _delays(pub_session, inbox, n: int, rate_hz: float) -> np.ndarray:
    out = []
    for _ in range(n):
        t0 = time.monotonic()
        pub_session.put(KEY, PAYLOAD)
        got = inbox.get(timeout=2.0)
        if got is not None:
            out.append(got.t_recv - t0)
        time.sleep(max(0.0, 1.0 / rate_hz - (time.monotonic() - t0)))
    return np.asarray(out) * 1e3


def bench_link(n_latency: int = 1000, burst_s: float = 2.0, cpu_s: float = 3.0) -> dict:
    from fathom.bus.subscribe import subscribe

    on, off = free_endpoint(), free_endpoint()
    tmp = Path(tempfile.mkdtemp(prefix="fathom-bench-link-"))
    profile = tmp / "bench.yaml"
    profile.write_text(yaml.safe_dump({"name": "bench", "uplink": {"queue_bytes": 50_000_000}}))
    env = child_env({"FATHOM_AUTH_KEY": "bench-key-0123456789abcdef"})
    with open_session(listen=[on], mode="router"), open_session(listen=[off], mode="router"):
        proc = subprocess.Popen(
            [sys.executable, "-m", "fathom", "link", "--onshore", on, "--offshore", off, "--profile", str(profile),
             "--run-dir", str(tmp)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            with open_session(on) as a, open_session(on) as a2, open_session(off) as b:
                sub_far, far = subscribe(b, KEY)
                sub_near, near = subscribe(a2, KEY)
                deadline = time.monotonic() + 20
                while time.monotonic() < deadline:  # wait for the link to forward
                    a.put(KEY, PAYLOAD)
                    if far.get(timeout=0.2) is not None:
                        break
                time.sleep(0.3)
                far.drain(), near.drain()
                sub_far.undeclare()
                direct = _delays(a, near, n_latency // 2, 200.0)
                sub_near.undeclare()
                sub_far, far = subscribe(b, KEY)
                time.sleep(0.3)
                via = _delays(a, far, n_latency, 200.0)

                # CPU of the link process at 1 kHz
                link = psutil.Process(proc.pid)
                link.cpu_percent(None)
                t0 = time.monotonic()
                k = 0
                while time.monotonic() - t0 < cpu_s:
                    a.put(KEY, PAYLOAD)
                    k += 1
                    time.sleep(max(0.0, t0 + k / 1000.0 - time.monotonic()))
                cpu = link.cpu_percent(None)
                rate_1k = k / (time.monotonic() - t0)
                # max rate: send flat out for burst_s, count what arrives and over how long
                far.drain()
                arrivals: list[float] = []
                stop = threading.Event()

                def counter():
                    while not stop.is_set():
                        got = far.get(timeout=0.1)
                        if got is not None:
                            arrivals.append(got.t_recv)

                th = threading.Thread(target=counter)
                th.start()
                sent, t0 = 0, time.monotonic()
                while time.monotonic() - t0 < burst_s:
                    for _ in range(100):
                        a.put(KEY, PAYLOAD)
                    sent += 100
                n, deadline = -1, time.monotonic() + 20.0
                while len(arrivals) != n and time.monotonic() < deadline:  # until the link has drained
                    n = len(arrivals)
                    time.sleep(0.5)
                stop.set()
                th.join()
                span = arrivals[-1] - arrivals[0] if len(arrivals) > 1 else float("inf")
                max_rate = len(arrivals) / span
                far.drain()
                sub_far.undeclare()
        finally:
            proc.terminate()
            proc.wait(timeout=10)
    return {
        "added_latency_ms_median": float(np.median(via) - np.median(direct)),
        "added_latency_ms_p99": float(np.percentile(via, 99) - np.percentile(direct, 99)),
        "one_way_ms_median_via_link": float(np.median(via)),
        "one_way_ms_median_direct": float(np.median(direct)),
        "max_rate_hz": float(max_rate),
        "max_rate_sent_hz": float(sent / burst_s),
        "cpu_percent_at_1khz": float(cpu),
        "rate_hz_for_cpu": float(rate_1k),
        "cpu_count": psutil.cpu_count(),
        # the coded operator stream's cost per sample on each side (fathom.linkcode, no transport)
        **bench_coding(),
    }


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_link(), indent=1))
