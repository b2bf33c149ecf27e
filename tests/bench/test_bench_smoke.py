"""Every `fathom bench X` runs, as a user types it, at tiny sizes: a strict-JSON last line with
the benchmark's figures, each a finite number, within a bounded time (the pytest timeout; the
figures themselves are not judged here, `fathom bench` is where they are read)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fathom.orchestration.commands.bench import AREAS

FATHOM = [sys.executable, "-m", "fathom"]


def _reject(token: str):
    raise ValueError(f"not strict JSON: {token}")


# area -> (tiny settings, figures that must be finite numbers, timeout s, xdist group)
# the group (tests/conftest.py): what it starts, so it never runs beside a test of its kind
CASES = {
    "core": (["--set", "repeats=2"], ["fit_ms", "product_us", "forward_ms_T200", "lqt_gains_ms", "replan_ms"], 120, None),
    "engine": (["--set", "repeats=20"], ["map_us", "mixed_step_us", "replan_ms", "replan_ms_in_task", "locate_restart_ms"], 120, None),
    "registry": (["--set", "n_publish=3", "--set", "n_get=20"],
                 ["model_bytes", "publish_ms_median", "zenoh_get_ms_median", "zenoh_resolve_ms_median"], 120, None),
    "telemetry": (["--set", "n=1000", "--set", "loop_steps=500"],
                  ["arm_state_logged_us", "rr_log_scalar_us", "loop_off_step_us_p50", "loop_on_step_us_p50"], 120, None),
    "link": (["--set", "n_latency=100", "--set", "burst_s=0.5", "--set", "cpu_s=0.5"],
             ["added_latency_ms_median", "one_way_ms_median_via_link", "max_rate_hz", "cpu_percent_at_1khz",
              "encode_us_per_sample", "decode_us_per_sample", "coded_packet_ratio"], 180, None),
    "arm": (["--set", "seconds=0.5", "--set", "floor_s=0.5", "--set", "loaded_s=2", "--set", "burners=1"],
            ["step_us_median", "realtime_factor_headless", "mj_step_us", "loaded_steps", "loaded_max_late_ms",
             "loaded_targets_accepted"], 240, "stack"),
    "sim": (["--set", "repeats=1", "--set", 'scenarios=["mixed-geo"]'],
            ["mixed-geo_x_realtime", "mixed-geo_wall_s", "min_x_realtime_mixed"], 240, None),
    "generalize": (["--quick"], ["wall_s"], 240, None),
    "console": (["--set", "fps_seconds=2", "--set", "drag_seconds=2"], None, 300, "stack"),
    "console-person": (["--set", "quick=true"], None, 400, "stack"),  # one recorded path, over GEO
    "sweep": (["--set", "cases=2", "--set", "repeats=1", "--set", "workers=[1]"],
              ["direct_s", "w1_startup_s", "w1_loop_s", "w1_cases_per_s", "w1_overhead_pct", "pool_w1_s"], 400, "ray"),
    # two of its four attacks (each a deployment of its own; tests/security runs all four)
    "security": (["--n", "200", "--set", 'attacks=["targets", "rogue_router"]'], None, 400, "stack"),
    "chaos": (["--n", "1", "--set", 'services=["engine"]'], ["engine_hold_speed_max_cm_s"], 400, "stack"),
    "ros2": (["--set", "seconds=1", "--set", "arm_seconds=2", "--set", "arm_rounds=1"],
             ["cpu_percent_100hz", "added_latency_ms_median", "relay_latency_ms_median_100hz", "loop_steps_face_on", "max_late_ms_face_on"], 300, "stack"),
    "memory": (["--set", "duration_s=10", "--set", "warmup_s=0", "--set", "sample_s=2"],
               ["engine_rss_MB", "arm_rss_MB", "link_rss_MB", "duration_s"], 300, "stack"),
}


def test_every_bench_has_a_smoke_case():
    assert set(CASES) == set(AREAS)


def _leaves(value, path=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _leaves(v, f"{path}.{k}" if path else str(k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _leaves(v, f"{path}[{i}]")
    else:
        yield path, value


def _params():
    for area, (args, keys, timeout, group) in CASES.items():
        # each is a `fathom bench` process of its own (seconds at the least): the slow tier
        marks = [pytest.mark.timeout(timeout), pytest.mark.slow]
        if group:
            marks.append(pytest.mark.xdist_group(group))
        yield pytest.param(area, args, keys, id=area, marks=marks)


@pytest.mark.parametrize("area, args, keys", list(_params()))
def test_bench_runs_small_and_prints_json(area, args, keys, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    if area == "generalize":
        # --quick leaves the letters out (their leave-one-out runs in tests/tphsmm): the
        # synthetic, families and valve sets remain
        args = [*args, "--out", str(tmp_path / "plots")]
    proc = subprocess.run([*FATHOM, "bench", area, "--json", *args], cwd=tmp_path, capture_output=True, text=True,
                          env=env)
    assert proc.returncode == 0, proc.stderr[-2000:]
    last = proc.stdout.strip().splitlines()[-1]
    figures = json.loads(last, parse_constant=_reject)  # NaN/Infinity are not JSON
    assert isinstance(figures, dict) and figures
    for name in keys or []:
        value = figures[name]
        assert isinstance(value, (int, float)) and not isinstance(value, bool), (name, value)
    for path, value in _leaves(figures):  # every number it prints is finite
        if isinstance(value, float):
            assert math.isfinite(value), (path, value)
    check = EXTRA.get(area)
    if check:
        check(figures)


def _chaos(f):
    assert f["engine_completed"] == "1/1" and f["engine_restart_recorded"] == "1/1"


def _arm(f):
    assert f["loaded_targets_accepted"] > 0  # signed as the engine signs (an unsigned target is refused)


def _link(f):
    assert f["lost"] == 0 and f["max_rate_hz"] > 0


def _security(f):
    numbers = [v for _, v in _leaves(f) if isinstance(v, (int, float)) and not isinstance(v, bool)]
    assert len(numbers) >= 10
    assert {k.split("_", 1)[0] for k in f} == {"targets", "rogue"}  # the attacks asked for, only


def _console(f):
    numbers = [v for _, v in _leaves(f) if isinstance(v, (int, float)) and not isinstance(v, bool)]
    assert numbers


def _sweep(f):
    assert f["w1_rows_match_direct"] is True  # the sweep's rows are the direct runs' results


def _generalize(f):
    assert f["quick"] is True and {"synthetic", "letters", "valve"} <= set(f)
    assert "quick run" in f["letters"]["skipped"] and f["valve"]["n_demos"] > 0


EXTRA = {"sweep": _sweep, "chaos": _chaos, "arm": _arm, "link": _link, "security": _security, "console": _console,
         "generalize": _generalize}


@pytest.mark.timeout(60)
def test_bench_names_an_unknown_setting_in_one_line():
    proc = subprocess.run([*FATHOM, "bench", "link", "--set", "n_latencyy=5"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip() == "fathom bench link: unknown setting 'n_latencyy' (known: n_latency, burst_s, cpu_s, start_s, max_lost)"
    proc = subprocess.run([*FATHOM, "bench", "core", "--set", "repeats=many"], capture_output=True, text=True)
    assert proc.returncode == 2 and "repeats" in proc.stderr and "Traceback" not in proc.stderr
    proc = subprocess.run([*FATHOM, "bench", "security", "--set", 'attacks=["flod"]'], capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.startswith("fathom bench security: setting attacks=") and "'rogue_router'" in proc.stderr, proc.stderr


@pytest.mark.timeout(60)
def test_bench_link_fails_fast_when_nothing_is_forwarded(monkeypatch):
    """A sender whose key the link does not hold is refused (auth_bad_tag) like an unsigned one:
    the bench says so within its start window instead of waiting out every message."""
    import fathom.orchestration.bench.link as lb
    from fathom.bench import BenchFailed

    monkeypatch.setattr(lb, "load_key", lambda path: b"not-the-run-key-0123456789")
    with pytest.raises(BenchFailed, match=r"nothing was forwarded through the link in 3 s; the link process is running and refuses"):
        lb.bench_link(n_latency=10, burst_s=0.1, cpu_s=0.1, start_s=3.0)


@pytest.mark.timeout(60)
def test_bench_command_turns_a_failed_bench_into_one_line(monkeypatch, capsys):
    import fathom.orchestration.bench.link as lb
    from fathom.orchestration.cli import main

    monkeypatch.setattr(lb, "load_key", lambda path: b"not-the-run-key-0123456789")
    assert main(["bench", "link", "--set", "start_s=2", "--set", "n_latency=10"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("fathom bench link: nothing was forwarded through the link in 2 s;")
