"""The engine's path: a model fetched from offshore through `fathom link` to the onshore registry."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest
from fathom.services.link.profile import load_profile
from registry_testlib import KEY, RegistryProcess, standin_model, standin_validator

from fathom.bus import free_endpoint, open_session
from fathom.registry.client import RegistryClient
from fathom.registry.errors import NotFoundError
from fathom.services.registry.store import Store, sha256_hex

pytestmark = [pytest.mark.zenoh, pytest.mark.slow]

# A GEO-like link without loss, so the test is deterministic: 295 ms each way, 256 kbit/s up.
GEO_NO_LOSS = """
name: geo-no-loss
description: GEO latency and uplink rate, no loss (test)
overhead_bytes: 40
uplink: {latency_ms: 295, bandwidth_kbps: 256}
downlink: {latency_ms: 295, bandwidth_kbps: 1024}
"""


def _start_link(onshore: str, offshore: str, profile: str, tmp_path) -> subprocess.Popen:
    env = {**os.environ, "FATHOM_AUTH_KEY": KEY}
    env.pop("FATHOM_CONFIG", None)
    return subprocess.Popen(
        [sys.executable, "-m", "fathom", "link", "--onshore", onshore, "--offshore", offshore,
         "--profile", profile, "--run-dir", str(tmp_path / "run")],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env,
    )


def _fetch_when_up(client: RegistryClient, deadline_s: float = 30.0):
    """The link needs a moment to connect both islands; retry until it forwards."""
    t_end = time.monotonic() + deadline_s
    while True:
        try:
            return client.fetch("valve", "active")
        except TimeoutError:
            if time.monotonic() > t_end:
                raise
            time.sleep(0.2)


@pytest.mark.parametrize("profile", ["lab", "geo"])
def test_engine_side_fetch_crosses_the_link(tmp_path, profile):
    root = tmp_path / "store"
    model = standin_model(seed=11, k=8, dim=7)  # a few kB, like a real valve model
    with Store(root, standin_validator) as s:
        s.publish(model, by="alice", now=1.0, alias="active")
    if profile == "geo":
        path = tmp_path / "geo.yaml"
        path.write_text(GEO_NO_LOSS)
        profile_path = str(path)
    else:
        profile_path = "netem/lab.yaml"
    onshore, offshore = free_endpoint(), free_endpoint()
    with open_session(listen=[onshore], mode="router"), open_session(listen=[offshore], mode="router"):
        reg = RegistryProcess("--router", onshore, "--store", str(root))
        link = _start_link(onshore, offshore, profile_path, tmp_path)
        try:
            reg.wait_ready()
            with open_session(connect=[offshore]) as session:  # the engine's island
                client = RegistryClient(session, key=KEY.encode(), timeout=10.0)
                ref, data = _fetch_when_up(client)
                assert data == model and ref.sha256 == sha256_hex(model) and ref.version == 1
                t0 = time.monotonic()
                data = client.get("valve", "active")
                elapsed = time.monotonic() - t0
                assert data == model
                if profile == "geo":
                    # one round trip (2 x 295 ms) plus the model at 256 kbit/s (~8 ms per 256 B),
                    # less what the uplink's token bucket lets through at once: while data flows no
                    # heartbeat crosses to drain it, so it is full when the reply comes
                    bucket = load_profile(profile_path).uplink.bucket()
                    assert elapsed >= 0.59 + 0.9 * 8 * (len(model) - bucket) / 256_000
                with pytest.raises(NotFoundError, match="no alias 'nightly'"):  # error replies cross too
                    client.get("valve", "nightly")
        finally:
            link.send_signal(signal.SIGTERM)
            try:
                link.wait(timeout=15)
            except subprocess.TimeoutExpired:
                link.kill()
                link.wait()
            assert reg.stop() == 0
