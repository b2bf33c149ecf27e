"""Helpers for the link tests (a unique module name: every test folder has a conftest)."""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass



from fathom.services.link.profile import parse_profile
from fathom.services.link.service import LinkService, LinkSettings

TEST_KEY = b"fathom-test-key-0123456789abcdef"


@dataclass
class Islands:
    onshore: str
    offshore: str


def link_settings(islands: Islands, tmp_path, **kw) -> LinkSettings:
    return LinkSettings(onshore=islands.onshore, offshore=islands.offshore, run_dir=tmp_path,
                        stats_file=tmp_path / "link_stats.json", **kw)


@contextlib.contextmanager
def running_link(islands: Islands, tmp_path, profile: dict, key: bytes | None = TEST_KEY, **kw):
    link = LinkService(link_settings(islands, tmp_path, **kw), parse_profile(profile), key)
    with link:
        time.sleep(0.3)  # let subscriptions propagate through both routers
        yield link


def wait_until(predicate, timeout: float = 5.0, step: float = 0.01) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(step)
    return predicate()
