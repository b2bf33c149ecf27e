"""`fathom console` as a real process on a real router: a WebSocket client plays a page that
sends garbage, a NaN pose, an oversized message and then vanishes; the console refuses each
with a reason, keeps publishing the last valid pose while the page is there, stops the stream
when it is gone, and does not crash."""

from __future__ import annotations

import contextlib
import json
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest

from fathom.bus import free_port, open_session
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier, write_key_file
from fathom.wire.codec import decode, encode
from fathom.wire.messages import CameraFrame, OperatorState

from .pages import url_in, ws_connect

ROOT = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(180)]


def _wait_line(proc, text: str, timeout: float = 90.0) -> str:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line and proc.poll() is not None:
            break
        if text in line:
            return line
    raise AssertionError(f"no {text!r} from {proc.args}")


def test_bad_page_input_is_refused_and_a_vanished_page_stops_the_stream(tmp_path):
    rport, wport = free_port(), free_port()
    router = subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", f"tcp/127.0.0.1:{rport}"], cwd=ROOT,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    stats = tmp_path / "console_stats.json"
    key_file = write_key_file(tmp_path / "link.key")
    key = key_file.read_text().strip().encode()
    # raw states, to read every published pose (the coded stream: test_console_core, test_browser)
    console = subprocess.Popen([sys.executable, "-m", "fathom", "console", "--auth-key-file", str(key_file), "--router", f"tcp/127.0.0.1:{rport}",
                                "--codec", "raw", "--model-file", str(ROOT / "models" / "valve.tphsmm"), "--port", str(wport), "--stats-file", str(stats)],
                               cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    got: list[tuple[float, OperatorState]] = []
    unsigned: list[bytes] = []
    try:
        url = url_in(_wait_line(console, "fathom console ready"))
        with open_session(f"tcp/127.0.0.1:{rport}", retry_s=10.0) as session, contextlib.ExitStack() as stack:
            verifier = Verifier(key)

            def on_state(s):  # (a callback: count, the test asserts)
                payload = s.payload.to_bytes()
                att = None if s.attachment is None else s.attachment.to_bytes()
                if not verifier.verify(str(s.key_expr), payload, att, time.time()):
                    unsigned.append(payload)
                got.append((time.monotonic(), decode(payload, OperatorState)))

            session.declare_subscriber(keys.OPERATOR_STATE, on_state)
            ws = stack.enter_context(ws_connect(url))
            scene = json.loads(ws.recv(timeout=10))
            assert scene["type"] == "scene" and scene["geometry"] and len(scene["ellipsoids"]) == 5
            # the wrist camera (direct mode): a signed frame reaches the page, an unsigned one does not
            jpeg, forged = b"\xff\xd8signed-frame", b"\xff\xd8forged-frame"
            for data, sign in ((forged, False), (jpeg, True)):
                payload = encode(CameraFrame(seq=1 if not sign else 2, stamp=time.time(), width=4, height=4, jpeg=data))
                session.put(keys.ARM_CAMERA, payload, attachment=Signer(key).sign(keys.ARM_CAMERA, payload, time.time()) if sign else None)
            frames = []
            t_end = time.monotonic() + 5.0
            while time.monotonic() < t_end and not frames:
                try:
                    msg = ws.recv(timeout=0.2)
                except TimeoutError:
                    continue
                if isinstance(msg, bytes):
                    frames.append(msg)
            assert frames == [jpeg]
            good = [1.3, 0.02, -0.18, 0.0, 0.7071067811865476, 0.0, 0.7071067811865476]
            ws.send(json.dumps({"type": "pose", "pose": good, "t": time.time() * 1000.0}))
            time.sleep(0.2)  # published a few ticks before the bad input comes
            ws.send('{"type": "pose", "pose": [NaN, 0, 0, 1, 0, 0, 0]}')  # what a broken page could send
            ws.send(json.dumps({"type": "pose", "pose": [9.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]}))  # far outside: clamped
            ws.send("not json at all")
            ws.send(json.dumps({"type": "warp"}))
            notices = []
            t_end = time.monotonic() + 2.0
            while time.monotonic() < t_end:  # the page keeps itself present as a real one does
                ws.send(json.dumps({"type": "hb", "fps": 60}))
                try:
                    msg = json.loads(ws.recv(timeout=0.1))
                    if msg.get("type") == "view":
                        notices.append(msg["console"]["notice"])
                except TimeoutError:
                    pass
            with pytest.raises(Exception):  # a message over the bound closes that connection, nothing else
                ws.send(json.dumps({"type": "hb", "pad": "x" * 20_000}))
                ws.recv(timeout=2)
            time.sleep(1.5)
            n_after_gone = len(got)
            gone_at = time.monotonic()
            time.sleep(1.0)
            assert len(got) == n_after_gone, "the stream goes on after the page vanished"
            assert console.poll() is None, "the console died"
            # a new page is served and streams again
            ws2 = stack.enter_context(ws_connect(url))
            ws2.recv(timeout=10)
            for _ in range(10):
                ws2.send(json.dumps({"type": "hb"}))
                time.sleep(0.05)
            time.sleep(0.3)
            ws2.close()
            assert len(got) > n_after_gone
    finally:
        console.terminate()
        rest = console.communicate(timeout=20)[0]  # within its stop_timeout_s (10 s) at the latest
        router.terminate()
        router.wait(20)
    if "still running" in rest:  # a stop that hung: its threads' stacks, in the run's warnings
        warnings.warn(f"the console's stop hung until its deadline:\n{rest[rest.index('still running'):][:4000]}")
    assert not unsigned, "the console published states that do not verify"
    states = [s for t, s in got if t < gone_at]
    assert len(states) > 60
    poses = [s.pose for s in states]
    assert all(all(map(lambda v: v == v, p)) for p in poses)  # never a NaN on the wire
    assert max(p[0] for p in poses) <= 1.75 + 1e-6  # the far pose was clamped into the workspace
    assert any(abs(p[0] - 1.3) < 1e-6 for p in poses)
    summary = json.loads(stats.read_text())
    assert summary["counts"]["refused"] == 1 and summary["counts"]["clamped"] == 1
    assert summary["counts"]["page_errors"] >= 3  # the NaN, the non-JSON, the unknown type
    assert summary["counts"]["rejected_downlink"] >= 1 and summary["counts"]["video_frames"] == 1
    assert any("refused" in n for n in notices)


def test_the_page_cuts_and_restores_the_link_through_its_control_api(tmp_path):
    on, off, wport = free_port(), free_port(), free_port()
    key_file = write_key_file(tmp_path / "link.key")
    procs = [subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", f"tcp/127.0.0.1:{p}"], cwd=ROOT,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for p in (on, off)]
    try:
        link = subprocess.Popen([sys.executable, "-m", "fathom", "link", "--onshore", f"tcp/127.0.0.1:{on}", "--offshore",
                                 f"tcp/127.0.0.1:{off}", "--profile", str(ROOT / "netem" / "lab.yaml"), "--auth-key-file",
                                 str(key_file), "--run-dir", str(tmp_path)], cwd=ROOT, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        procs.append(link)
        _wait_line(link, "fathom link:")
        console = subprocess.Popen([sys.executable, "-m", "fathom", "console", "--auth-key-file", str(key_file), "--router",
                                    f"tcp/127.0.0.1:{on}", "--model-file", str(ROOT / "models" / "valve.tphsmm"),
                                    "--port", str(wport)], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        procs.append(console)
        url = url_in(_wait_line(console, "fathom console ready"))
        with ws_connect(url) as ws:
            ws.recv(timeout=10)

            def notice_after(op: str) -> str:
                ws.send(json.dumps({"type": "link", "op": op}))
                t_end = time.monotonic() + 15.0
                while time.monotonic() < t_end:
                    ws.send(json.dumps({"type": "hb"}))
                    try:
                        msg = json.loads(ws.recv(timeout=0.2))
                    except TimeoutError:
                        continue
                    if isinstance(msg, dict) and msg.get("type") == "view" and msg["console"]["notice"].startswith(f"link {op}"):
                        return msg["console"]["notice"]
                raise AssertionError(f"no answer to link {op}")

            assert notice_after("cut") == "link cut: cut"
            assert notice_after("restore") == "link restore: up"
            ws.send(json.dumps({"type": "link", "op": "set_profile"}))  # the page may not re-profile the link
            time.sleep(0.5)
        assert console.poll() is None
    finally:
        for p in reversed(procs):
            p.terminate()
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()
