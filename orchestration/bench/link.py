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

Every message is signed as the operator signs its state (the compact envelope, the run's key
file as ``fathom up`` writes it), because the link refuses unauthenticated puts. If nothing
gets through within ``start_s`` seconds, or more than ``max_lost`` messages go missing, the
benchmark stops with :class:`fathom.bench.BenchFailed` saying so.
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

from fathom.bench import BenchFailed
from fathom.bus import free_endpoint, open_session
from fathom.environment import child_env
from fathom.orchestration.bench.coding import bench_coding
from fathom.wire.auth import Signer, load_key, write_key_file

KEY = "fathom/operator/state"
PAYLOAD = bytes(64)


class _Sender:
    """Puts ``PAYLOAD`` on ``KEY`` signed like the operator's state (one tag per message)."""

    def __init__(self, session, key: bytes):
        self.session, self.signer = session, Signer(key)

    def put(self) -> None:
        self.session.put(KEY, PAYLOAD, attachment=self.signer.sign(KEY, PAYLOAD, time.time(), compact=True))


def _delays(send, pub_session, inbox, n: int, rate_hz: float, lost: list, max_lost: int, where: str) -> np.ndarray:
    out = []
    for _ in range(n):
        t0 = time.monotonic()
        send() if send is not None else pub_session.put(KEY, PAYLOAD)
        got = inbox.get(timeout=1.0)
        if got is not None:
            out.append(got.t_recv - t0)
        else:
            lost.append(where)
            if len(lost) > max_lost:
                raise BenchFailed(f"{len(lost)} messages got no answer within 1 s ({where}); the link is not forwarding")
        time.sleep(max(0.0, 1.0 / rate_hz - (time.monotonic() - t0)))
    return np.asarray(out) * 1e3


def _link_failed(proc, log: Path, what: str) -> BenchFailed:
    code = proc.poll()
    if code is None:  # up, so refusing: it counts each refused put by cause (auth_malformed, auth_bad_tag...)
        return BenchFailed(f"{what}; the link process is running and refuses what it cannot authenticate "
                           "(is the sender's key the link's?)")
    tail = [ln for ln in log.read_text(errors="replace").splitlines() if ln.strip()][-1:] if log.exists() else []
    return BenchFailed(f"{what}; the link process exited with {code}" + (f": {tail[0].strip()[:200]}" if tail else ""))


def bench_link(n_latency: int = 1000, burst_s: float = 2.0, cpu_s: float = 3.0, start_s: float = 20.0,
               max_lost: int = 10) -> dict:
    from fathom.bus.subscribe import subscribe

    on, off = free_endpoint(), free_endpoint()
    tmp = Path(tempfile.mkdtemp(prefix="fathom-bench-link-"))
    profile = tmp / "bench.yaml"
    profile.write_text(yaml.safe_dump({"name": "bench", "uplink": {"queue_bytes": 50_000_000}}))
    key_file = write_key_file(tmp / "link.key")  # as `fathom up` gives the run its key
    key = load_key(key_file)
    env = child_env({"FATHOM_AUTH_KEY_FILE": str(key_file)})
    env.pop("FATHOM_AUTH_KEY", None)  # the key file is the run's key
    log = tmp / "link.log"
    with open_session(listen=[on], mode="router"), open_session(listen=[off], mode="router"):
        proc = subprocess.Popen(
            [sys.executable, "-m", "fathom", "link", "--onshore", on, "--offshore", off, "--profile", str(profile),
             "--run-dir", str(tmp)], env=env, stdout=subprocess.DEVNULL, stderr=log.open("wb"))
        lost: list[str] = []
        try:
            with open_session(on) as a, open_session(on) as a2, open_session(off) as b:
                sub_far, far = subscribe(b, KEY)
                sub_near, near = subscribe(a2, KEY)
                send = _Sender(a, key).put
                deadline, through = time.monotonic() + start_s, False
                while time.monotonic() < deadline and proc.poll() is None:  # wait for the link to forward
                    send()
                    if far.get(timeout=0.2) is not None:
                        through = True
                        break
                if not through:
                    raise _link_failed(proc, log, f"nothing was forwarded through the link in {start_s:g} s")
                time.sleep(0.3)
                far.drain(), near.drain()
                sub_far.undeclare()
                direct = _delays(None, a, near, n_latency // 2, 200.0, lost, max_lost, "direct, one router")
                sub_near.undeclare()
                sub_far, far = subscribe(b, KEY)
                time.sleep(0.3)
                via = _delays(send, a, far, n_latency, 200.0, lost, max_lost, "through the link")

                # CPU of the link process at 1 kHz
                link = psutil.Process(proc.pid)
                link.cpu_percent(None)
                t0 = time.monotonic()
                k = 0
                while time.monotonic() - t0 < cpu_s:
                    send()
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
                        send()
                    sent += 100
                n, deadline = -1, time.monotonic() + 20.0
                while len(arrivals) != n and time.monotonic() < deadline:  # until the link has drained
                    n = len(arrivals)
                    time.sleep(0.5)
                stop.set()
                th.join()
                if len(arrivals) < 2:
                    raise _link_failed(proc, log, f"{len(arrivals)} of {sent} messages sent flat out came through the link")
                span = arrivals[-1] - arrivals[0]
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
        "lost": len(lost),
        # the coded operator stream's cost per sample on each side (fathom.linkcode, no transport)
        **bench_coding(),
    }


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_link(), indent=1))
