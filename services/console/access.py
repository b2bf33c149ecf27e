"""Who may open the console's page and drive it (pure: no sockets, no clock).

Only the operator's own browser gets in:

- a per-run secret token, printed in the console's URL (``/?token=...``, as Jupyter does). The
  first request that carries it is answered with a redirect that sets an HttpOnly,
  SameSite=Strict cookie, so the token leaves the address bar; the page's WebSocket then
  authenticates with that cookie (a tool that is not a browser may send ``?token=`` on the
  handshake instead). A console started again makes a new token: an old URL is refused.
- the ``Host`` header must name the console itself (no DNS rebinding), and a WebSocket's
  ``Origin`` must be the console's own origin (no cross-site WebSocket hijacking: a page on
  another site open in the same browser cannot reach ``/ws``).

Every header is bounded before it is parsed; every refusal is counted by its reason.
"""

from __future__ import annotations

import hmac
import ipaddress
import secrets
from collections import Counter
from dataclasses import dataclass, field
from http.cookies import CookieError, SimpleCookie
from urllib.parse import parse_qs, urlsplit

MAX_HEADER_CHARS = 4096  # a Cookie, Origin or Host header, or a query string, longer than this is refused unread
TOKEN_BYTES = 32
REASONS = ("host", "origin", "no_token", "wrong_token", "too_many_pages")
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def new_token() -> str:
    return secrets.token_urlsafe(TOKEN_BYTES)


def write_token_file(path) -> str:
    """A new token in ``path``, readable by its owner only; returns it."""
    import os

    token = new_token()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(token + "\n")
    return token


@dataclass
class Verdict:
    ok: bool
    reason: str = ""  # one of REASONS when refused
    message: str = ""  # the one line the refused client gets
    set_cookie: str | None = None  # a Set-Cookie value (the token exchange)


@dataclass
class Access:
    """The console's admission policy. ``origins``: the page's origins as the browser sees them
    (scheme://host:port); by default the bound address's (and, on loopback, localhost's)."""

    port: int
    host: str = "127.0.0.1"
    token: str = field(default_factory=new_token)
    origins: tuple[str, ...] = ()
    refused: Counter = field(default_factory=Counter)

    def __post_init__(self):
        self._cookie_value = secrets.token_urlsafe(TOKEN_BYTES)  # what the cookie carries: never the token itself
        self.bind(self.port)

    def bind(self, port: int) -> None:
        """The port the server got (port 0 is known only once bound)."""
        self.port = int(port)
        if self.origins:
            allowed = set(self.origins)
        else:
            names = LOOPBACK_NAMES if is_loopback(self.host) else (self.host if ":" not in self.host else f"[{self.host}]",)
            allowed = {f"http://{n}:{self.port}" for n in names}
        self.allowed_origins = frozenset(o.rstrip("/").lower() for o in allowed)
        self.allowed_hosts = frozenset(urlsplit(o).netloc for o in self.allowed_origins)

    @property
    def cookie_name(self) -> str:
        return f"fathom-console-{self.port}"  # cookies are not scoped by port: one name per console

    @property
    def origin(self) -> str:
        return sorted(self.allowed_origins, key=lambda o: (not o.startswith("http://127.0.0.1"), o))[0]

    @property
    def url(self) -> str:
        """The URL to open: the console's origin with the token."""
        return f"{self.origin}/?token={self.token}"

    # ------------------------------------------------------------------ checks
    def _refuse(self, reason: str, message: str) -> Verdict:
        self.refused[reason] += 1
        return Verdict(False, reason, message)

    def _host_ok(self, headers) -> bool:
        host = headers.get("Host") or ""
        return len(host) <= MAX_HEADER_CHARS and host.lower() in self.allowed_hosts

    def _token_ok(self, query: str) -> bool | None:
        """None: no token given; else whether it is this run's."""
        if len(query) > MAX_HEADER_CHARS:
            return False
        given = parse_qs(query, max_num_fields=8).get("token")
        if not given:
            return None
        return len(given[0]) <= 128 and hmac.compare_digest(given[0].encode(), self.token.encode())

    def _cookie_ok(self, headers) -> bool:
        raw = headers.get("Cookie") or ""
        if not raw or len(raw) > MAX_HEADER_CHARS:
            return False
        try:
            jar = SimpleCookie()
            jar.load(raw)
        except CookieError:
            return False
        morsel = jar.get(self.cookie_name)
        return morsel is not None and hmac.compare_digest(morsel.value.encode(), self._cookie_value.encode())

    def check_page(self, path: str, query: str, headers) -> Verdict:
        """An HTTP request for the page or its script."""
        if not self._host_ok(headers):
            return self._refuse("host", "this console answers only at its own address")
        token = self._token_ok(query)
        if token is False:
            return self._refuse("wrong_token", "wrong or expired token: open the URL this run's `fathom console` printed")
        if token:
            cookie = (f"{self.cookie_name}={self._cookie_value}; HttpOnly; SameSite=Strict; Path=/")
            return Verdict(True, set_cookie=cookie)
        if self._cookie_ok(headers):
            return Verdict(True)
        return self._refuse("no_token", "no token: open the URL `fathom console` printed (it carries this run's token)")

    def check_socket(self, query: str, headers) -> Verdict:
        """The WebSocket handshake on /ws."""
        if not self._host_ok(headers):
            return self._refuse("host", "this console answers only at its own address")
        origin = (headers.get("Origin") or "").rstrip("/").lower()
        if len(origin) > MAX_HEADER_CHARS or origin not in self.allowed_origins:
            return self._refuse("origin", f"origin {origin[:80] or '(none)'!r} is not this console's")
        token = self._token_ok(query)
        if token is False:
            return self._refuse("wrong_token", "wrong or expired token")
        if token or self._cookie_ok(headers):
            return Verdict(True)
        return self._refuse("no_token", "no token: open the URL `fathom console` printed")
