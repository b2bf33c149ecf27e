"""Liveliness tokens on a router with the deployment's users and access control: only the link
may say the link is alive (the engine's link health reads it), only the registry may declare its
boot token (the judge's registry restarts read it). Real routers, real Zenoh sessions."""

import time

import pytest

from fathom.bus import declare_token, free_endpoint, open_session
from fathom.bus.access import write_credentials
from fathom.bus.liveliness import token_alive
from fathom.wire import keys

pytestmark = pytest.mark.zenoh


def _alive_after(router, creds, user, key, watcher_user="watch"):
    with open_session(router, credentials=creds, user=user) as s, open_session(router, credentials=creds, user=watcher_user) as w:
        token = declare_token(s, key)
        try:
            deadline = time.monotonic() + 2.0
            while time.monotonic() < deadline:  # a refused token never shows; an allowed one within ms
                if token_alive(w, key, timeout_s=0.3):
                    return True
                time.sleep(0.1)
            return False
        finally:
            token.undeclare()


@pytest.mark.parametrize("island", ["onshore", "offshore"])
def test_only_the_link_declares_the_link_alive(island, tmp_path):
    creds = write_credentials(tmp_path / "users.txt")
    endpoint = free_endpoint()
    intruder = "engine" if island == "offshore" else "operator"
    with open_session(listen=[endpoint], mode="router", credentials=creds, island=island):
        assert _alive_after(endpoint, creds, "link", keys.LINK_ALIVE)
        assert not _alive_after(endpoint, creds, intruder, keys.LINK_ALIVE)


@pytest.mark.slow
def test_only_the_registry_declares_its_boot_token(tmp_path):
    creds = write_credentials(tmp_path / "users.txt")
    endpoint = free_endpoint()
    boot = f"{keys.REGISTRY_ALIVE}/0123abcd"
    with open_session(listen=[endpoint], mode="router", credentials=creds, island="onshore"):
        assert _alive_after(endpoint, creds, "registry", boot)
        assert not _alive_after(endpoint, creds, "operator", boot)
        assert not _alive_after(endpoint, creds, "link", boot)
