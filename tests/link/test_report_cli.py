"""`fathom report bandwidth` and the link/router commands as processes."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from fathom.bus import free_endpoint, open_session
from fathom.orchestration.cli import main
from fathom.services.link.core import LinkCore
from fathom.services.link.profile import parse_profile
from fathom.services.link.report import ReportError, bandwidth_report

FATHOM = [sys.executable, "-m", "fathom"]


def _stats_file(tmp_path):
    profile = parse_profile({"name": "r", "overhead_bytes": 10, "uplink": {"bandwidth_kbps": 8, "queue_bytes": 3000},
                             "outages": {"scheduled": [{"start_s": 2, "duration_s": 1}]}})
    core = LinkCore(profile, 0.0)
    for i in range(600):
        core.offer(i * 0.01, "uplink", "a/b", 90)
        core.offer(i * 0.01, "downlink", "c/d", 40)
        core.advance(i * 0.01)
    core.advance(6.0)
    body = core.stats(6.0, timeline=True)
    body["profile_config"] = profile.model_dump(mode="json")
    path = tmp_path / "link_stats.json"
    path.write_text(json.dumps(body))
    return path, body


def test_bandwidth_report_markdown_and_png(tmp_path, capsys):
    path, body = _stats_file(tmp_path)
    md, png = bandwidth_report(path)
    text = md.read_text()
    up = body["directions"]["uplink"]["totals"]
    assert f"| uplink | {up['offered']['messages']} | {up['delivered']['messages']} |" in text
    assert "| `a/b` |" in text and "outage:" in text and "cap kbit/s" in text
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert main(["report", "bandwidth", str(path), "--out", str(tmp_path / "out")]) == 0
    assert "Link bandwidth report" in capsys.readouterr().out
    assert (tmp_path / "out" / "link_stats-bandwidth.png").exists()


def test_bandwidth_report_refuses_other_files(tmp_path, capsys):
    (tmp_path / "x.json").write_text('{"hello": 1}')
    with pytest.raises(ReportError, match="not link accounting"):
        bandwidth_report(tmp_path / "x.json")
    (tmp_path / "y.json").write_text("not json")
    assert main(["report", "bandwidth", str(tmp_path / "y.json")]) == 2
    assert "is not JSON" in capsys.readouterr().err


def _env(**extra):
    env = {k: v for k, v in os.environ.items() if k != "FATHOM_AUTH_KEY"}
    env.update(extra)
    return env


def test_link_refuses_to_start_without_a_key(tmp_path):
    r = subprocess.run(FATHOM + ["link", "--run-dir", str(tmp_path)], env=_env(), capture_output=True, text=True,
                       timeout=30)
    assert r.returncode == 2 and "no pre-shared key" in r.stderr and "insecure" in r.stderr
    r = subprocess.run(FATHOM + ["link", "--profile", str(tmp_path / "missing.yaml"), "--insecure-dev"],
                       env=_env(), capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "link profile not found" in r.stderr


@pytest.mark.zenoh
def test_router_and_link_processes_exit_cleanly_on_sigterm(tmp_path):
    on, off = free_endpoint(), free_endpoint()
    routers = [subprocess.Popen(FATHOM + ["router", "--listen", ep], stdout=subprocess.PIPE, text=True) for ep in (on, off)]
    try:
        for r in routers:
            assert "listening on" in r.stdout.readline()
        link = subprocess.Popen(FATHOM + ["link", "--onshore", on, "--offshore", off, "--insecure-dev",
                                          "--run-dir", str(tmp_path)], stdout=subprocess.PIPE, text=True, env=_env())
        assert "fathom link:" in link.stdout.readline()
        with open_session(off) as s:
            from fathom.services.link.control import request_link
            assert request_link(s, "state")["state"] == "up"  # insecure: unsigned control accepted
        time.sleep(0.3)
        link.send_signal(signal.SIGTERM)
        assert link.wait(timeout=10) == 0
        assert json.loads((tmp_path / "link_stats.json").read_text())["profile"] == "lab"
    finally:
        for r in routers:
            r.send_signal(signal.SIGTERM)
        assert [r.wait(timeout=10) for r in routers] == [0, 0]


def test_link_settings_from_yaml_env_and_flags(tmp_path, monkeypatch):
    from fathom.config import load_settings
    from fathom.services.link.service import LinkService, LinkSettings

    cfg = tmp_path / "fathom.yaml"
    cfg.write_text("common: {seed: 7}\nlink:\n  profile: netem/leo.yaml\n  uplink_keys: [fathom/operator/state]\n")
    s = load_settings(LinkSettings, cfg)
    assert (s.profile, s.uplink_keys, s.seed) == ("netem/leo.yaml", ["fathom/operator/state"], 7)
    monkeypatch.setenv("FATHOM_LINK_PROFILE", "netem/l-band.yaml")
    assert load_settings(LinkSettings, cfg).profile == "netem/l-band.yaml"
    assert load_settings(LinkSettings, cfg, profile="netem/lab.yaml").profile == "netem/lab.yaml"
    with pytest.raises(ValueError, match="stats_hz"):
        load_settings(LinkSettings, None, stats_hz=0)
    looped = LinkSettings(uplink_keys=["fathom/engine/**"])  # also a downlink key
    with pytest.raises(ValueError, match="would loop"):
        LinkService(looped, parse_profile({"name": "x"}), None)
    with pytest.raises(ValueError, match="link's own keys"):
        LinkService(LinkSettings(uplink_keys=["fathom/link/**"]), parse_profile({"name": "x"}), None)


@pytest.mark.zenoh
def test_link_control_from_the_command_line(islands, tmp_path, capsys):
    from linktestlib import TEST_KEY, running_link

    key_file = tmp_path / "k"
    key_file.write_bytes(TEST_KEY)
    with running_link(islands, tmp_path, {"name": "lab"}) as link:
        base = ["link", "--onshore", islands.onshore, "--auth-key-file", str(key_file)]
        assert main(base + ["--control", "cut", "--duration-s", "30"]) == 0
        assert json.loads(capsys.readouterr().out)["state"] == "cut"
        assert link.core.state(time.monotonic()) == "cut"
        assert main(base + ["--control", "restore", "--via", islands.offshore]) == 0
        assert json.loads(capsys.readouterr().out)["state"] == "up"
        assert main(base + ["--control", "set_profile", "--profile", "netem/geo-vsat.yaml"]) == 0
        assert json.loads(capsys.readouterr().out)["profile"] == "geo-vsat"
        assert main(base + ["--control", "set_profile"]) == 2
        assert "needs --profile" in capsys.readouterr().err
