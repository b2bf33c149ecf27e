"""The console under compose: `docker compose --profile console up` replaces the scripted
operator (and its judge) with the browser console (and a judge that waits for the person); the
console is on the onshore island, its page published on the host's loopback only, its token
only in its log on the host. The file's shape always; the real run (Chromium loads the page
from the published port) with FATHOM_TEST_COMPOSE=1."""

import json
import os
import re
import shutil
import subprocess
import sys
import time

import pytest

from fathom.orchestration.cli import build_parser

from composetestlib import ROOT


def test_profiles_replace_the_operator_and_its_judge(compose_doc):
    s = compose_doc["services"]
    assert s["operator"]["profiles"] == ["script"] and s["watch"]["profiles"] == ["script"]
    assert s["console"]["profiles"] == ["console"] and s["watch-person"]["profiles"] == ["console"]
    assert s["robot"]["profiles"] == ["ros2"]  # an addition to either (the ROS 2 arm backend, docs/ros2.md)
    assert not any("profiles" in svc for name, svc in s.items() if name not in ("operator", "watch", "console", "watch-person", "robot"))
    env = dict(line.split("=", 1) for line in (ROOT / ".env").read_text().splitlines() if line and not line.startswith("#"))
    assert env["COMPOSE_PROFILES"] == "script"  # what plain `docker compose up` runs (a --profile replaces it)
    judge = s["watch-person"]["command"]
    assert "--person" in judge and "--person" not in s["watch"]["command"]
    assert build_parser().parse_args(judge).person  # the real CLI takes it
    assert s["console"]["depends_on"]["watch-person"] == {"condition": "service_healthy"}


def test_the_console_is_onshore_and_published_on_the_hosts_loopback_only(compose_doc):
    console = compose_doc["services"]["console"]
    assert set(console["networks"]) == {"onshore", "console-host"}
    others = [n for n, svc in compose_doc["services"].items() if n != "console" and "console-host" in svc.get("networks", [])]
    assert others == []  # the publishing network has the console alone on it
    assert not compose_doc["networks"]["console-host"].get("internal")  # (Docker publishes no port from an internal one)
    assert console["ports"] == ["127.0.0.1:${FATHOM_CONSOLE_PORT:-8765}:8765"]
    assert console["environment"]["FATHOM_ZENOH_USER"] == "operator"
    args = build_parser().parse_args([a.replace("${FATHOM_CONSOLE_PORT:-8765}", "8765") for a in console["command"]])
    assert args.allow_remote and args.host == "0.0.0.0" and args.origins == ["http://127.0.0.1:8765", "http://localhost:8765"]
    assert args.token_file is None  # a new token at each start, printed to its log only
    doc = (ROOT / "docs" / "compose.md").read_text()
    assert "docker compose --profile console up" in doc and "logs console" in doc


def _compose() -> list[str]:
    docker = shutil.which("docker")
    if docker and subprocess.run([docker, "compose", "version"], capture_output=True).returncode == 0:
        return [docker, "compose"]
    return ["docker-compose"]


@pytest.mark.docker
@pytest.mark.slow
@pytest.mark.timeout(1800)
@pytest.mark.skipif(os.environ.get("FATHOM_TEST_COMPOSE") != "1", reason="full compose run: set FATHOM_TEST_COMPOSE=1")
def test_the_console_profile_serves_the_page_to_chromium_on_the_host():
    from fathom.bus import free_port
    from fathom.services.console import browser

    if browser.missing():
        pytest.skip(browser.missing())
    docker = shutil.which("docker")
    if docker is None or subprocess.run([docker, "info"], capture_output=True).returncode != 0 or \
            subprocess.run([docker, "image", "inspect", "fathom:latest"], capture_output=True).returncode != 0:
        # the engine, the tools and the image as CI has them (docker/ci-compose.sh), dockerd kept
        ci = subprocess.run(["bash", str(ROOT / "docker" / "ci-compose.sh")], cwd=ROOT, capture_output=True, text=True, timeout=1500,
                            env={**os.environ, "FATHOM_CI_KILL": "none", "FATHOM_CI_KEEP_DOCKERD": "1"})
        assert ci.returncode == 0, ci.stdout[-3000:] + ci.stderr[-3000:]
    compose = _compose()
    port = free_port()
    env = {**os.environ, "COMPOSE_PROJECT_NAME": "fathom-console-test", "FATHOM_CONSOLE_PORT": str(port)}
    run = lambda *a, **kw: subprocess.run([*compose, *a], cwd=ROOT, env=env, capture_output=True, text=True, **kw)  # noqa: E731
    driver = None
    try:
        up = run("--profile", "console", "up", "-d", timeout=900)
        assert up.returncode == 0, up.stdout[-2000:] + up.stderr[-2000:]
        ps = subprocess.run([docker, "ps", "--filter", "label=com.docker.compose.project=fathom-console-test", "--format",
                             '{{.Label "com.docker.compose.service"}}'], capture_output=True, text=True, timeout=60).stdout.split()
        assert "console" in ps and "operator" not in ps and "watch" not in ps, ps  # the stand-in replaced
        url, deadline = None, time.monotonic() + 300
        while url is None and time.monotonic() < deadline:
            logs = run("--profile", "console", "logs", "--no-color", "console", timeout=60).stdout
            m = re.search(r"fathom console ready: (http://127\.0\.0\.1:\d+/\?token=[A-Za-z0-9_-]+)", logs)
            url = m.group(1) if m else None
            time.sleep(2.0)
        assert url is not None and url.startswith(f"http://127.0.0.1:{port}/"), logs[-2000:]
        token = url.rsplit("=", 1)[1]
        for service in ("engine", "registry", "link"):  # the token is in no volume the others mount
            for _ in range(5):  # exit 2 when a file the services are writing is renamed under grep: look again
                seen = run("--profile", "console", "exec", "-T", service, "grep", "-rlF", "-e", token, "/data", timeout=60)  # (-e: a token may begin with "-")
                if seen.returncode != 2:
                    break
            assert seen.returncode == 1 and not seen.stdout.strip(), (service, seen.stdout, seen.stderr)
        driver = browser.open_chromium()
        driver.get(url)
        deadline = time.monotonic() + 120
        view = None
        while time.monotonic() < deadline:
            view = driver.execute_script("return window.fathomConsole && window.fathomConsole.built && window.fathomConsole.view")
            if view and view.get("engine") and view["engine"]["mode"] == "mixed":
                break
            time.sleep(0.5)
        assert view and view["engine"]["mode"] == "mixed", view  # the engine takes the person's stream
        assert driver.execute_script("return window.fathomConsole.role") == "control"
        print(f"\nconsole under compose: {url.split('?')[0]} engine {view['engine']['mode']}, "
              f"uplink {view['link']['up_kbit_s']:.1f} kbit/s")
    finally:
        if driver is not None:
            driver.quit()
        logs = run("--profile", "console", "logs", "--no-color", "--tail=60", timeout=120)
        print(logs.stdout[-4000:], file=sys.stderr)
        run("--profile", "console", "down", "-v", "--remove-orphans", timeout=300)
