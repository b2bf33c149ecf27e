"""How the console's tests open the page and its WebSocket: with the token from the URL the
console printed, and the console's own Origin (as the operator's browser does)."""

from __future__ import annotations

import re
from urllib.parse import parse_qs, urlsplit

URL = re.compile(r"(http://[^\s]+/\?token=[A-Za-z0-9_-]+)")


def url_in(line: str) -> str:
    m = URL.search(line)
    assert m, f"no console URL with a token in {line!r}"
    return m.group(1)


def token_of(url: str) -> str:
    return parse_qs(urlsplit(url).query)["token"][0]


def origin_of(url: str) -> str:
    u = urlsplit(url)
    return f"{u.scheme}://{u.netloc}"


def ws_connect(url: str, *, token: str | None = "from-url", origin: str | None = "own", **kw):
    """The page's WebSocket: ``token`` "from-url" (the URL's), None (no token) or a given one;
    ``origin`` "own" (the console's), None (no Origin header) or a given one."""
    from websockets.sync.client import connect

    u = urlsplit(url)
    tok = token_of(url) if token == "from-url" else token
    query = "" if tok is None else f"?token={tok}"
    org = origin_of(url) if origin == "own" else origin
    # max_queue=None: a test that stops reading mid-stream must not stall the socket's reader
    # (with a full queue it stops reading, never sees the console's close frame, and each close
    # waited out its 10 s timeout)
    return connect(f"ws://{u.netloc}/ws{query}", origin=org, max_size=None, **{"max_queue": None, **kw})
