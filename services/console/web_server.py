"""The page's transport: one port serving the built page over HTTP and a WebSocket at /ws
(the ``websockets`` library on its own asyncio thread). Messages from the page go into a
thread-safe queue with their arrival time; the service's loop drains it. Everything the page
sends is bounded (8 KiB a message, 4 KiB a header) and decoded by the service, never trusted.

Admission (:mod:`.access`): the run's token, its cookie, the console's own Host and Origin;
a refused request gets 401/403 and one line, and is counted. Of the pages let in, one is in
control (the first, or the one handed control); the others are viewers: they see everything,
and what they send to drive the arm or the link is refused."""

from __future__ import annotations

import asyncio
import json
import queue
import threading
import time
from dataclasses import dataclass
from http import HTTPStatus
from pathlib import Path

from .access import Access

MAX_MESSAGE_BYTES = 8 * 1024
MAX_PAGES = 8  # pages connected at once (the operator's, and a few viewers)
_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8", ".css": "text/css"}


class PageNotBuilt(FileNotFoundError):
    """The bundled page (dist/console.js) is missing: build it from npm first."""


def page_files(web_dir: Path) -> dict[str, Path]:
    """The page's files. The bundle ships with fathom (a checkout, the wheel and the sdist);
    when it is missing, the one command that brings it back."""
    files = {"/": web_dir / "index.html", "/console.js": web_dir / "dist" / "console.js"}
    missing = [str(p) for p in files.values() if not p.exists()]
    if missing:
        raise PageNotBuilt(f"the console page is missing ({', '.join(missing)}): {restore_command(web_dir)}")
    return files


def restore_command(web_dir: Path) -> str:
    """The single command that gives this install its page back."""
    import shutil
    import subprocess

    root = web_dir.resolve().parents[2]  # services/console/web -> the checkout
    if (root / ".git").exists() and shutil.which("git"):
        tracked = subprocess.run(["git", "-C", str(root), "ls-files", "--error-unmatch", "services/console/web/dist/console.js"],
                                 capture_output=True).returncode == 0
        if tracked:
            return f"run `git -C {root} checkout -- services/console/web/dist/console.js`"
        return f"run `npm --prefix {web_dir} ci && npm --prefix {web_dir} run build`"
    return "run `pip install --force-reinstall --no-deps fathom` (the wheel and the sdist carry the page)"


@dataclass
class PageMessage:
    client: int
    t_recv: float  # time.monotonic()
    body: dict | None  # None: the page went away
    error: str = ""
    wall_ms: float = 0.0  # epoch ms at arrival (the page stamps its inputs on the same clock)
    control: bool = True  # from the page in control (False: a viewer)


class PageServer:
    def __init__(self, web_dir: Path, host: str = "127.0.0.1", port: int = 0, *, token: str | None = None,
                 origins: tuple[str, ...] = ()):
        self.files = page_files(Path(web_dir))
        self.host, self.port = host, port
        self.access = Access(port, host, origins=tuple(origins)) if token is None else Access(port, host, token, tuple(origins))
        self.controller: int | None = None  # the page in control
        self.inbox: queue.Queue[PageMessage] = queue.Queue(10_000)
        self.on_connect = None  # called (in the server thread) with a client id: returns the first message to send
        self._clients: dict[int, object] = {}
        self._loop: asyncio.AbstractEventLoop | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()
        self._stop: asyncio.Event | None = None
        self._error: BaseException | None = None
        self._next_id = 0

    @property
    def url(self) -> str:
        """The page's URL with this run's token (what the operator opens)."""
        return self.access.url

    @property
    def refused(self) -> dict[str, int]:
        """Refused requests and handshakes by reason (host, origin, no_token, wrong_token, too_many_pages)."""
        return dict(self.access.refused)

    @property
    def clients(self) -> int:
        return len(self._clients)

    def start(self) -> "PageServer":
        self._thread = threading.Thread(target=self._run, name="console-web", daemon=True)
        self._thread.start()
        self._ready.wait(10.0)
        if self._error is not None:
            raise OSError(f"console page server on {self.host}:{self.port}: {self._error}")
        return self

    def close(self) -> None:
        if self._loop is not None and self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
        if self._thread is not None:
            self._thread.join(5.0)

    def broadcast(self, message: dict | bytes) -> None:
        """Send to every page (from any thread); a slow page drops messages, never the loop."""
        if self._loop is None or not self._clients:
            return
        data = message if isinstance(message, bytes) else json.dumps(message, separators=(",", ":"))
        self._loop.call_soon_threadsafe(self._send_all, data)

    def _send_all(self, data) -> None:
        for ws in list(self._clients.values()):
            transport = getattr(ws, "transport", None)
            if transport is not None and transport.get_write_buffer_size() > 4 * 1024 * 1024:
                continue  # that page is not reading: skip it rather than queue without bound
            asyncio.ensure_future(self._send(ws, data))

    @staticmethod
    async def _send(ws, data) -> None:
        try:
            await ws.send(data)
        except Exception:  # a page that closed meanwhile: its handler cleans up
            pass

    # ------------------------------------------------------------------ the server thread
    def _run(self) -> None:
        try:
            asyncio.run(self._main())
        except BaseException as exc:  # reported by start()
            self._error = exc
            self._ready.set()

    async def _main(self) -> None:
        from websockets.asyncio.server import serve

        self._loop = asyncio.get_running_loop()
        self._stop = asyncio.Event()
        async with serve(self._handler, self.host, self.port, process_request=self._http, max_size=MAX_MESSAGE_BYTES,
                         ping_interval=None, compression=None) as server:
            self.port = server.sockets[0].getsockname()[1]
            self.access.bind(self.port)
            self._ready.set()
            await self._stop.wait()

    def _http(self, connection, request):
        from websockets.datastructures import Headers
        from websockets.http11 import Response

        path, _, query = request.path.partition("?")
        if path == "/ws":
            verdict = self.access.check_socket(query, request.headers)
            if not verdict.ok:
                return connection.respond(HTTPStatus.FORBIDDEN, verdict.message + "\n")
            if len(self._clients) >= MAX_PAGES:
                self.access.refused["too_many_pages"] += 1
                return connection.respond(HTTPStatus.SERVICE_UNAVAILABLE, f"{MAX_PAGES} pages are open already\n")
            return None  # the WebSocket handshake goes on
        f = self.files.get(path)
        if f is None:
            return connection.respond(HTTPStatus.NOT_FOUND, "no such page\n")
        verdict = self.access.check_page(path, query, request.headers)
        if not verdict.ok:
            status = HTTPStatus.UNAUTHORIZED if verdict.reason == "no_token" else HTTPStatus.FORBIDDEN
            return connection.respond(status, verdict.message + "\n")
        common = [("Cache-Control", "no-store"), ("Connection", "close"), ("X-Frame-Options", "DENY"),
                  ("Referrer-Policy", "no-referrer"), ("X-Content-Type-Options", "nosniff")]
        if verdict.set_cookie is not None:  # the token's exchange: the cookie, and the token out of the address bar
            headers = Headers([("Location", path), ("Set-Cookie", verdict.set_cookie), ("Content-Length", "0"), *common])
            return Response(303, "See Other", headers, b"")
        body = f.read_bytes()
        headers = Headers([("Content-Type", _TYPES.get(f.suffix, "application/octet-stream")),
                           ("Content-Length", str(len(body))), *common])
        return Response(200, "OK", headers, body)

    # ------------------------------------------------------------------ control: one page at a time
    def _role(self, cid: int) -> str:
        return "control" if cid == self.controller else "viewer"

    async def _tell_roles(self) -> None:
        for cid, ws in list(self._clients.items()):
            await self._send(ws, json.dumps({"type": "role", "role": self._role(cid), "pages": len(self._clients),
                                             "free": self.controller is None}))

    async def _control(self, cid: int, op) -> str:
        """A page asks to take control (granted when no page has it) or hands it to the next page."""
        if op == "take":
            if self.controller is None:
                self.controller = cid
                note = "control taken"
            elif self.controller == cid:
                note = "in control"
            else:
                note = "refused: another page is in control (it can hand control over)"
        elif op == "hand":
            others = [c for c in self._clients if c != cid]
            if self.controller != cid:
                note = "refused: only the page in control can hand it over"
            elif not others:
                note = "no other page to hand control to"
            else:
                self.controller = others[0]
                note = f"control handed to page {others[0]}"
        else:
            note = f"refused: control op {str(op)[:32]!r}: take or hand"
        await self._tell_roles()
        return note

    async def _handler(self, ws) -> None:
        self._next_id += 1
        cid = self._next_id
        self._clients[cid] = ws
        if self.controller is None:
            self.controller = cid  # the first page (or the first after the one in control left) drives
        try:
            if self.on_connect is not None:
                await ws.send(json.dumps(self.on_connect(cid), separators=(",", ":")))
            await self._tell_roles()
            async for raw in ws:
                now, wall_ms = time.monotonic(), time.time() * 1000.0
                if isinstance(raw, bytes):
                    self._put(PageMessage(cid, now, {}, "binary messages are not accepted"))
                    continue
                try:
                    body = json.loads(raw)
                    if not isinstance(body, dict):
                        raise ValueError("a message must be a JSON object")
                except ValueError as exc:
                    self._put(PageMessage(cid, now, {}, f"bad message from the page: {exc}", control=cid == self.controller))
                    continue
                if body.get("type") == "control":
                    body = {"type": "control", "note": await self._control(cid, body.get("op"))}
                self._put(PageMessage(cid, now, body, wall_ms=wall_ms, control=cid == self.controller))
        except Exception:  # a page that vanished mid-message (closed tab, killed browser)
            pass
        finally:
            self._clients.pop(cid, None)
            was_control = self.controller == cid
            if was_control:
                self.controller = None
            self._put(PageMessage(cid, time.monotonic(), None, control=was_control))
            try:
                await self._tell_roles()
            except Exception:  # the server is closing
                pass

    def _put(self, msg: PageMessage) -> None:
        try:
            self.inbox.put_nowait(msg)
        except queue.Full:
            pass
