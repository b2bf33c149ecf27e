"""Only the operator's page drives the console, against real processes (router, link on the
lab profile, `fathom console`): a WebSocket with a foreign Origin, with no token, with a wrong
token, and with the token of the console's previous start are refused at the handshake and
counted; nothing is published on the operator's keys and the link stays up. Of two pages let
in, the second is a viewer: its link cut and abort are refused until control is handed to it."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from fathom.bus import free_port, open_session
from fathom.wire import keys
from fathom.wire.auth import write_key_file

from .pages import origin_of, token_of, url_in, ws_connect
from .test_console_service import _wait_line

ROOT = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(240)]


class Deployment:
    """Two routers, the link between them and a console on the onshore one."""

    def __init__(self, tmp: Path):
        self.tmp, self.on, self.off, self.wport = tmp, free_port(), free_port(), free_port()
        self.key_file = write_key_file(tmp / "link.key")
        self.key = self.key_file.read_text().strip().encode()
        self.procs = [subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", f"tcp/127.0.0.1:{p}"], cwd=ROOT,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for p in (self.on, self.off)]
        link = subprocess.Popen([sys.executable, "-m", "fathom", "link", "--onshore", f"tcp/127.0.0.1:{self.on}", "--offshore",
                                 f"tcp/127.0.0.1:{self.off}", "--profile", str(ROOT / "netem" / "lab.yaml"), "--auth-key-file",
                                 str(self.key_file), "--run-dir", str(tmp)], cwd=ROOT, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        self.procs.append(link)
        _wait_line(link, "fathom link:")
        self.console = None

    def start_console(self, stats: Path) -> str:
        self.console = subprocess.Popen(
            [sys.executable, "-m", "fathom", "console", "--auth-key-file", str(self.key_file), "--router", f"tcp/127.0.0.1:{self.on}",
             "--model-file", str(ROOT / "models" / "valve.tphsmm"), "--port", str(self.wport), "--stats-file", str(stats)],
            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        url = url_in(_wait_line(self.console, "fathom console ready"))
        # the rest of its output is read as it comes (a pipe nobody reads blocks its writer)
        # and kept for the message below
        self.output: list[str] = []
        threading.Thread(target=lambda out=self.output, p=self.console: out.extend(p.stdout), daemon=True).start()
        return url

    def stop_console(self) -> None:
        self.console.terminate()
        try:
            self.console.wait(60)
        except subprocess.TimeoutExpired:
            self.console.kill()
            raise AssertionError("the console did not stop within 60 s of SIGTERM; its output after ready:\n"
                                 + "".join(self.output[-40:])) from None

    def close(self) -> None:
        for p in [self.console, *reversed(self.procs)]:
            if p is not None and p.poll() is None:
                p.terminate()
                try:
                    p.wait(20)
                except subprocess.TimeoutExpired:
                    p.kill()


def _refused(url: str, **kw) -> int:
    """The HTTP status that refused the handshake (fails if it was let in)."""
    from websockets.exceptions import InvalidStatus

    with pytest.raises(InvalidStatus) as err:
        ws_connect(url, **kw).close()
    return err.value.response.status_code


def _http_status(url: str, cookie: str | None = None) -> int:
    req = urllib.request.Request(url, headers={"Cookie": cookie} if cookie else {})
    opener = urllib.request.build_opener(_NoRedirect)
    try:
        with opener.open(req, timeout=5) as r:
            return r.status
    except urllib.error.HTTPError as exc:
        return exc.code


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kwargs):
        return None


def test_foreign_origin_missing_wrong_and_replayed_tokens_are_refused_and_the_link_is_untouched(tmp_path):
    from fathom.services.link.control import request_link

    dep = Deployment(tmp_path)
    published: list[str] = []
    try:
        with open_session(f"tcp/127.0.0.1:{dep.on}", retry_s=10.0) as session:
            # (the operator's frames go every few seconds whoever is at the page: not what a page drives)
            for k in (keys.OPERATOR_STATE, keys.OPERATOR_COMMAND):
                session.declare_subscriber(k, lambda s: published.append(str(s.key_expr)))
            first = dep.start_console(tmp_path / "first.json")
            own = origin_of(first)
            assert _refused(first, origin="http://evil.example") == 403  # cross-site WebSocket hijacking
            assert _refused(first, origin=None) == 403
            assert _refused(first, token=None) == 403  # no token, no cookie
            assert _refused(first, token="A" * 43) == 403
            assert _http_status(own + "/") == 401
            assert _http_status(own + "/?token=" + "B" * 43) == 403
            dep.stop_console()
            second = dep.start_console(tmp_path / "second.json")
            assert token_of(second) != token_of(first)
            assert _refused(first) == 403  # the first start's token, replayed after the restart
            assert _http_status(first) == 403
            assert _http_status(second) == 303  # this start's: exchanged for the cookie
            time.sleep(1.5)  # a page let in would have streamed by now
            state = request_link(session, "state", key=dep.key, timeout_s=5.0)
            dep.stop_console()
        assert state["state"] == "up", state
        assert published == [], published  # no state and no command was published
        first_stats = json.loads((tmp_path / "first.json").read_text())
        second_stats = json.loads((tmp_path / "second.json").read_text())
        assert first_stats["refused_pages"] == {"origin": 2, "no_token": 2, "wrong_token": 2}
        assert second_stats["refused_pages"] == {"wrong_token": 2}
        assert first_stats["counts"]["states"] == 0 and first_stats["counts"]["commands"] == 0
    finally:
        dep.close()


def test_a_second_page_is_a_viewer_until_it_is_handed_control(tmp_path):
    from fathom.services.link.control import request_link

    dep = Deployment(tmp_path)
    commands: list[str] = []
    try:
        with open_session(f"tcp/127.0.0.1:{dep.on}", retry_s=10.0) as session:
            session.declare_subscriber(keys.OPERATOR_COMMAND, lambda s: commands.append(str(s.key_expr)))
            url = dep.start_console(tmp_path / "stats.json")
            with ws_connect(url) as driver, ws_connect(url) as viewer:

                def role(ws, want: str) -> str:
                    """The page's role: the last one told within 5 s, or once ``want`` is told,
                    the last one told in the 0.5 s after (the console streams all along, so
                    there is no quiet moment to wait for)."""
                    t_end = time.monotonic() + 5.0
                    last = None
                    while time.monotonic() < t_end:
                        try:
                            msg = json.loads(ws.recv(timeout=0.3))
                        except TimeoutError:
                            continue
                        if msg.get("type") == "role":
                            if msg["role"] == want and last != want:
                                t_end = min(t_end, time.monotonic() + 0.5)
                            last = msg["role"]
                    return last

                assert role(driver, "control") == "control" and role(viewer, "viewer") == "viewer"
                for _ in range(5):
                    viewer.send(json.dumps({"type": "link", "op": "cut"}))
                    viewer.send(json.dumps({"type": "button", "name": "abort"}))
                    viewer.send(json.dumps({"type": "control", "op": "take"}))  # refused: another page drives
                    time.sleep(0.1)
                time.sleep(1.0)
                assert request_link(session, "state", key=dep.key, timeout_s=5.0)["state"] == "up"
                assert commands == []
                driver.send(json.dumps({"type": "control", "op": "hand"}))
                assert role(viewer, "control") == "control" and role(driver, "viewer") == "viewer"
                viewer.send(json.dumps({"type": "button", "name": "abort"}))
                t_end = time.monotonic() + 5.0
                while not commands and time.monotonic() < t_end:
                    time.sleep(0.1)
            dep.stop_console()
        assert commands == [keys.OPERATOR_COMMAND]  # the abort of the page handed control, once
        stats = json.loads((tmp_path / "stats.json").read_text())
        assert stats["counts"]["viewer_refused"] == 10 and stats["counts"]["commands"] == 1
    finally:
        dep.close()
