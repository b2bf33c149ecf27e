"""Fixtures: two Zenoh islands (one router each, on free loopback ports) and a link between."""

from __future__ import annotations

import pytest
from linktestlib import Islands

from fathom.bus import free_endpoint, open_session


@pytest.fixture
def islands():
    on, off = free_endpoint(), free_endpoint()
    with open_session(listen=[on], mode="router"), open_session(listen=[off], mode="router"):
        yield Islands(on, off)
