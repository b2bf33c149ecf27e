"""`fathom console` explains itself: on its own it says in one line how to get a deployment
with a person at the controls; pointed at a run folder it joins that deployment with the run's
router, key, credentials and scenario (`fathom up --operator none`), and the engine gets the
person's stream through the link."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from .pages import url_in, ws_connect

ROOT = Path(__file__).resolve().parents[2]
HINT = "`fathom up --operator console`"


def _console(*args, cwd: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("FATHOM_")}
    return subprocess.run([sys.executable, "-m", "fathom", "console", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=60)


def test_on_its_own_or_at_the_wrong_folder_it_says_in_one_line_how_to_start_one(tmp_path):
    alone = _console(cwd=tmp_path)
    assert alone.returncode == 2 and HINT in alone.stderr and len(alone.stderr.strip().splitlines()) == 1, alone.stderr
    nowhere = _console("--run", str(tmp_path), cwd=tmp_path)
    assert nowhere.returncode == 2 and "no deployment.json" in nowhere.stderr and HINT in nowhere.stderr
    (tmp_path / "deployment.json").write_text(json.dumps({"onshore": "tcp/127.0.0.1:1", "operator": "script"}))
    scripted = _console("--run", str(tmp_path), cwd=tmp_path)
    assert scripted.returncode == 2 and "scripted operator" in scripted.stderr
    (tmp_path / "result.json").write_text("{}")
    over = _console("--run", str(tmp_path), cwd=tmp_path)
    assert over.returncode == 2 and "is over" in over.stderr and "Traceback" not in over.stderr


@pytest.mark.zenoh
@pytest.mark.slow
@pytest.mark.timeout(300)
def test_a_console_attaches_to_a_running_deployment_from_its_run_folder(tmp_path):
    lines: list[str] = []
    up = subprocess.Popen([sys.executable, "-m", "fathom", "up", "mixed-geo", "--operator", "none", "--runs", str(tmp_path / "runs")],
                          cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    threading.Thread(target=lambda: lines.extend(ln.rstrip() for ln in up.stdout), daemon=True).start()
    console = None
    try:
        run = None
        deadline = time.monotonic() + 150
        while run is None or not any("[up] starting engine" in ln for ln in lines):
            assert time.monotonic() < deadline and up.poll() is None, "\n".join(lines[-30:])
            for ln in lines:
                m = re.search(r"attach a person with `fathom console --run (.+)`", ln)
                run = Path(m.group(1)) if m else run
            time.sleep(0.3)
        env = {k: v for k, v in os.environ.items() if not k.startswith("FATHOM_")}
        console = subprocess.Popen([sys.executable, "-m", "fathom", "console", "--run", str(run), "--port", "0"], cwd=tmp_path,
                                   env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        line = console.stdout.readline()
        while "fathom console ready" not in line:
            assert line or console.poll() is None, "the console did not join"
            line = console.stdout.readline()
        mode, mixed_until = None, None
        with ws_connect(url_in(line)) as ws:
            t_end = time.monotonic() + 60
            # until the engine is mixed, and 4 s on: the stream's accounting below has that much
            # (200 states at the console's 50 Hz; a loaded CI machine sent 44 in 2 s)
            while time.monotonic() < t_end and (mixed_until is None or time.monotonic() < mixed_until):
                if mode == "mixed" and mixed_until is None:
                    mixed_until = time.monotonic() + 4.0
                ws.send(json.dumps({"type": "hb"}))
                try:
                    msg = json.loads(ws.recv(timeout=0.1))
                except TimeoutError:
                    continue
                if msg.get("type") == "view" and msg.get("engine"):
                    mode = msg["engine"]["mode"]
        assert mode == "mixed", f"the engine did not take the attached console's stream (mode {mode})"
    finally:
        if console is not None:
            console.terminate()
            console.wait(20)
        up.terminate()
        up.wait(120)
    stats = json.loads((run / "console_stats.json").read_text())
    assert stats["counts"]["states"] > 50 and stats["counts"]["rejected_downlink"] == 0, stats
    assert (run / "operator_stream.json").exists()  # the coded stream's accounting, in the run it joined
