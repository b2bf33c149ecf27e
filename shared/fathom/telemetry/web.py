"""Rerun's web viewer for a run, served on loopback, and a screenshot of it from headless Chromium.

``serve(rrd)`` starts the viewer that rerun-sdk bundles (``rerun --serve-web``: an HTTP server
for the viewer's page and a gRPC server holding the recording and its layout), bound to
127.0.0.1 and on free ports: nothing is fetched from the internet (the page links a web font,
which simply falls back offline). ``screenshot(rrd, png)`` opens that page in headless Chromium
(software WebGL through SwiftShader, so no GPU is needed), waits for the viewer to load and
draw, and saves what it shows (Chrome DevTools protocol over the ``websockets`` package).
"""

from __future__ import annotations

import base64
import contextlib
import json
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

from fathom.environment import child_env

CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_port(port: int, timeout_s: float, proc: subprocess.Popen | None = None) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the process serving port {port} exited with code {proc.returncode}")
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.2)
    raise TimeoutError(f"nothing listens on 127.0.0.1:{port} after {timeout_s:g} s")


def viewer_url(web_port: int, grpc_port: int) -> str:
    return f"http://127.0.0.1:{web_port}/?url=rerun%2Bhttp://127.0.0.1:{grpc_port}/proxy"


@contextlib.contextmanager
def serve(rrd: Path, web_port: int | None = None, grpc_port: int | None = None, quiet: bool = True):
    """Serve ``rrd`` (and its ``.rbl`` layout beside it) in Rerun's web viewer; yields the URL."""
    rrd = Path(rrd)
    layout = rrd.with_suffix(".rbl")
    web_port, grpc_port = web_port or _free_port(), grpc_port or _free_port()
    cmd = [sys.executable, "-m", "rerun", "--serve-web", "--bind", "127.0.0.1", "--web-viewer-port", str(web_port),
           "--port", str(grpc_port), str(rrd)] + ([str(layout)] if layout.exists() else [])
    env = child_env({"RERUN_ANALYTICS": "0"})
    out = subprocess.DEVNULL if quiet else None
    proc = subprocess.Popen(cmd, stdout=out, stderr=out, env=env)
    try:
        _wait_port(web_port, 60.0, proc)
        _wait_port(grpc_port, 60.0, proc)
        yield viewer_url(web_port, grpc_port)
    finally:
        _stop(proc)


def _stop(proc: subprocess.Popen) -> None:
    """SIGTERM, then SIGKILL after 10 s; reaped either way."""
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def find_chromium() -> str:
    for name in CHROMIUM_NAMES:
        path = shutil.which(name)
        if path:
            return path
    raise FileNotFoundError("no Chromium found (Debian: apt-get install chromium)")


def screenshot(rrd: Path, png: Path, wait_s: float = 40.0, size: tuple[int, int] = (1600, 1000), console=None) -> Path:
    """Render the run's recording in headless Chromium and save it as ``png``. ``console``: a
    list that receives the page's console warnings and errors (what the viewer complained of)."""
    import asyncio

    browser = find_chromium()
    png = Path(png)
    png.parent.mkdir(parents=True, exist_ok=True)
    with serve(rrd) as url, tempfile.TemporaryDirectory() as profile:
        cdp_port = _free_port()
        proc = subprocess.Popen([browser, "--headless=new", "--no-sandbox", "--no-first-run", "--disable-extensions",
                                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
                                 f"--window-size={size[0]},{size[1]}", f"--remote-debugging-port={cdp_port}",
                                 "--remote-allow-origins=*", f"--user-data-dir={profile}", url],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            _wait_port(cdp_port, 60.0, proc)
            data, messages = asyncio.run(_capture(cdp_port, wait_s, size))
            if console is not None:
                console.extend(messages)
        finally:
            _stop(proc)
    png.write_bytes(data)
    return png


async def _capture(cdp_port: int, wait_s: float, size: tuple[int, int]) -> tuple[bytes, list[str]]:
    import asyncio

    import websockets

    deadline = time.monotonic() + 30.0
    while True:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{cdp_port}/json", timeout=5) as r:
                pages = [p for p in json.load(r) if p.get("type") == "page"]
            if pages:
                break
        except OSError:
            pass
        if time.monotonic() > deadline:
            raise TimeoutError("headless Chromium shows no page")
        await asyncio.sleep(0.5)
    # no keepalive pings: a browser busy drawing in software may not answer them for a while
    async with websockets.connect(pages[0]["webSocketDebuggerUrl"], max_size=64 * 1024 * 1024, ping_interval=None,
                                  max_queue=None) as ws:
        ids = iter(range(1, 1_000_000))
        messages: list[str] = []

        def note(msg: dict) -> None:
            p = msg.get("params", {})
            if msg.get("method") == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning"):
                messages.append(f"{p['type']}: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
            elif msg.get("method") == "Log.entryAdded" and p.get("entry", {}).get("level") in ("error", "warning"):
                messages.append(f"{p['entry']['level']}: {p['entry'].get('text', '')}")
            elif msg.get("method") == "Runtime.exceptionThrown":
                messages.append("exception: " + str(p.get("exceptionDetails", {}).get("text", "")))

        async def call(method: str, **params):
            i = next(ids)
            await ws.send(json.dumps({"id": i, "method": method, "params": params}))
            while True:
                msg = json.loads(await ws.recv())
                note(msg)
                if msg.get("id") == i:
                    if "error" in msg:
                        raise RuntimeError(f"{method}: {msg['error']}")
                    return msg.get("result", {})

        await call("Runtime.enable")
        await call("Log.enable")
        await call("Emulation.setDeviceMetricsOverride", width=size[0], height=size[1], deviceScaleFactor=1, mobile=False)
        await asyncio.sleep(wait_s)  # the viewer's WebAssembly loads, fetches the recording and draws (software GL: slow)
        shot = await call("Page.captureScreenshot", format="png")
    return base64.b64decode(shot["data"]), messages
