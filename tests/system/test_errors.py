"""What a newcomer meets on the error paths: one clear line, the right exit code, no traceback,
and nothing started (no run folder) when the input is wrong."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fathom.orchestration.cli import main
from fathom.config import load_settings

ROOT = Path(__file__).resolve().parents[2]
FATHOM = [sys.executable, "-m", "fathom"]
KEY = "k" * 64


def _run(args, cwd, env=None, timeout=240):
    e = {k: v for k, v in os.environ.items() if k not in ("FATHOM_CONFIG", "FATHOM_AUTH_KEY", "FATHOM_AUTH_KEY_FILE")}
    e.update(env or {})
    return subprocess.run(FATHOM + args, cwd=cwd, env=e, capture_output=True, text=True, timeout=timeout)


def test_up_with_a_missing_config_file_stops_before_starting_anything(tmp_path):
    r = _run(["up", "--runs", str(tmp_path / "runs")], tmp_path, {"FATHOM_CONFIG": str(tmp_path / "nonexistent.yaml")})
    assert r.returncode == 2, r.stdout + r.stderr
    assert "fathom up: error: config file not found" in r.stderr and "nonexistent.yaml" in r.stderr
    assert "Traceback" not in r.stderr and "[up] starting" not in r.stdout
    assert not (tmp_path / "runs").exists()  # no partial run folder


def test_up_with_a_missing_link_profile_says_so_at_once(tmp_path):
    sc = tmp_path / "bad-profile.yaml"
    sc.write_text("name: bad-profile\nlink: {profile: netem/no-such-profile.yaml}\n")
    t0 = time.monotonic()
    r = _run(["up", str(sc), "--runs", str(tmp_path / "runs")], tmp_path)
    assert r.returncode == 2 and "link profile not found" in r.stderr and "no-such-profile.yaml" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "runs").exists()
    assert time.monotonic() - t0 < 120  # nothing was started and waited for (a start alone takes ~15 s)


def test_preflight_checks_the_model_file_too(tmp_path):
    from fathom.orchestration.runner.up import preflight
    from fathom.scenario import Scenario

    with pytest.raises(FileNotFoundError, match="model file not found"):
        preflight(Scenario(name="x", model=str(tmp_path / "missing.tphsmm")))


def test_unknown_config_keys_and_sections_are_rejected(tmp_path, monkeypatch):
    from fathom.services.registry.settings import RegistrySettings

    monkeypatch.delenv("FATHOM_CONFIG", raising=False)
    cfg = tmp_path / "fathom.yaml"
    cfg.write_text("registry: {store_dirr: /data/registry}\n")
    with pytest.raises(ValueError, match=r"unknown key 'store_dirr' in section 'registry'; did you mean 'store_dir'"):
        load_settings(RegistrySettings, cfg)
    cfg.write_text("common: {routr: tcp/127.0.0.1:1}\n")
    with pytest.raises(ValueError, match=r"unknown key 'routr' in section 'common'"):
        load_settings(RegistrySettings, cfg)
    cfg.write_text("regsitry: {store_dir: /x}\n")
    with pytest.raises(ValueError, match=r"unknown section\(s\) 'regsitry'"):
        load_settings(RegistrySettings, cfg)
    # another service's section is not checked against this one's fields
    cfg.write_text("registry: {store_dir: /x}\nlink: {profile: netem/leo.yaml}\n")
    assert load_settings(RegistrySettings, cfg).store_dir == Path("/x")
    # the CLI: exit 2, one line
    cfg.write_text("registry: {store_dirr: /x}\n")
    r = _run(["model", "list", "--config", str(cfg)], tmp_path)
    assert r.returncode == 2 and "unknown key 'store_dirr'" in r.stderr and "Traceback" not in r.stderr


def test_report_bandwidth_takes_a_run_folder(tmp_path, capsys):
    from fathom.services.link.core import LinkCore
    from fathom.services.link.profile import parse_profile

    core = LinkCore(parse_profile({"name": "r", "uplink": {"bandwidth_kbps": 8}}), 100.0)
    for i in range(300):
        core.offer(100.0 + i * 0.01, "uplink", "a/b", 90)
        core.advance(100.0 + i * 0.01)
    run = tmp_path / "run"
    run.mkdir()
    (run / "link_stats.json").write_text(json.dumps(core.stats(103.0, timeline=True)))
    assert main(["report", "bandwidth", str(run)]) == 0
    assert "Link bandwidth report" in capsys.readouterr().out
    assert (run / "link_stats-bandwidth.png").is_file()
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["report", "bandwidth", str(empty)]) == 2
    assert "without link_stats.json" in capsys.readouterr().err


def test_sim_help_explains_quiet():
    r = subprocess.run(FATHOM + ["sim", "--help"], capture_output=True, text=True, timeout=60)
    line = next(ln for ln in r.stdout.splitlines() if ln.strip().startswith("--quiet"))
    assert "progress" in line


def test_a_closed_pipe_is_not_a_traceback(tmp_path):
    from fathom.telemetry import Telemetry

    tel = Telemetry.open("engine", tmp_path / "run", "11111111-2222-4333-8444-555555555555", start_time=0.0)
    for i in range(20):
        tel.scalar(f"engine/e{i}", 1.0, t=0.5)
    tel.close()
    proc = subprocess.Popen(FATHOM + ["view", str(tmp_path / "run"), "--summary"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    proc.stdout.close()  # the reader is gone before the summary is written, like `| head -2` after its lines
    err = proc.stderr.read()
    assert proc.wait(timeout=60) == 141
    assert "Traceback" not in err and "BrokenPipeError" not in err


def test_eval_gives_verdicts_only_for_stated_targets():
    from fathom.orchestration.runner.evaluate import TARGETS, checks, verdicts

    r = {"rmse": {"test_pos_m": 0.047, "test_rot_rad": 0.088}, "discrepancy": {"success_rate": 1.0},
         "cut": {"completion_rate": 0.98}, "teleop": {"speedup": 5.8},
         "planar": {"2": {"autonomous_success": 0.9, "mapped_success": 1.0}}}
    rows = {name: (value, op, target, met) for name, value, op, target, met in verdicts(r)}
    # no "planar", and the time-indexed position RMSE is reported without a target
    assert set(rows) == {"test_rmse_rot", "discrepancy", "cut", "speedup"}
    assert rows["test_rmse_rot"] == (0.088, "<=", TARGETS["test_rmse_rot_rad"], True)
    assert rows["cut"][3] is False and rows["speedup"][3] is True and rows["test_rmse_rot"][3] is True
    assert checks(r) == {k: v[3] for k, v in rows.items()}


def test_eval_exit_status_follows_the_targets(monkeypatch, capsys):
    import fathom.orchestration.runner.evaluate as ev

    missed = {"rmse": {"test_pos_m": 0.047, "test_rot_rad": 0.12}, "discrepancy": {"success_rate": 1.0},
              "cut": {"completion_rate": 1.0}, "teleop": {"speedup": 5.8}, "wall_s": 1.0}
    monkeypatch.setattr(ev, "run_eval", lambda **kw: (missed, Path("eval/x")))
    assert main(["eval", "--quick"]) == 1
    out = capsys.readouterr().out
    assert "test_rmse_rot" in out and "NOT met" in out and "planar" not in out and "test_rmse_pos" not in out
    assert main(["eval", "--quick", "--allow-missed"]) == 0
    met = dict(missed, rmse={"test_pos_m": 0.047, "test_rot_rad": 0.05})  # the position RMSE has no target
    monkeypatch.setattr(ev, "run_eval", lambda **kw: (met, Path("eval/x")))
    assert main(["eval", "--quick"]) == 0


def test_output_folders_follow_the_current_directory(tmp_path, monkeypatch):
    """One rule: runs/, eval/ and the registry store are under the current directory, as the
    help says, so `fathom model list` run where `fathom up` ran finds its store."""
    from fathom.orchestration.cli import build_parser

    p = build_parser()
    up = p.parse_args(["up"])
    ev = p.parse_args(["eval"])
    assert up.runs == Path("runs") and up.registry_store == Path("var/registry") and ev.out == Path("eval")
    from fathom.services.registry.settings import RegistrySettings

    monkeypatch.delenv("FATHOM_REGISTRY_STORE_DIR", raising=False)
    monkeypatch.delenv("FATHOM_CONFIG", raising=False)
    assert load_settings(RegistrySettings).store_dir == up.registry_store  # what `fathom model list` opens
    # a store written where `fathom up` puts it is what `fathom model list` finds from that folder
    from fathom.services.registry.seed import seed_store
    from fathom.services.registry.store import Store

    with Store(tmp_path / up.registry_store) as store:
        seed_store(store, ROOT / "models" / "valve.tphsmm", glob="*.tphsmm", alias="active", by="test", now=0.0)
    r = _run(["model", "list"], tmp_path)
    assert r.returncode == 0 and "valve" in r.stdout and "active -> v1" in r.stdout, r.stdout + r.stderr


@pytest.mark.zenoh
@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_arm_waiting_for_a_router_says_so_and_stops_at_once_on_a_signal(tmp_path, sig, code):
    from fathom.bus import free_endpoint

    env = {k: v for k, v in os.environ.items() if k not in ("FATHOM_CONFIG",)}
    env["FATHOM_AUTH_KEY"] = KEY
    proc = subprocess.Popen(FATHOM + ["arm", "--router", free_endpoint(), "--connect-wait", "60"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stderr.readline()  # the first thing it says: what it waits for
    assert "waiting up to 60 s for the Zenoh router" in line and ".rs:" not in line
    t0 = time.monotonic()
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    assert time.monotonic() - t0 < 10.0  # not the 60 s it would wait (generous: a loaded machine exits slowly)
    assert proc.returncode == code and "stopped while waiting" in err and "Traceback" not in err


def test_arm_checks_its_key_before_waiting(tmp_path):
    from fathom.bus import free_endpoint

    t0 = time.monotonic()
    r = _run(["arm", "--router", free_endpoint(), "--connect-wait", "60"], tmp_path, {"FATHOM_AUTH_KEY": "short"})
    assert r.returncode == 2 and "pre-shared key" in r.stderr and "waiting" not in r.stderr
    assert time.monotonic() - t0 < 60 and "Traceback" not in r.stderr  # not after a 60 s wait
