"""fathom up: the whole system as real processes on loopback (the README's main command)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import psutil
import pytest

from fathom.orchestration.runner.sim import run_sim
from fathom.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(400)]


def _leftovers(runs: Path) -> list[str]:
    """fathom processes still running that belong to these runs."""
    left = []
    for p in psutil.process_iter(["cmdline"]):
        cmd = " ".join(p.info["cmdline"] or [])
        if "fathom" in cmd and str(runs) in cmd:
            left.append(cmd)
    return left


@pytest.fixture(scope="module")
def mixed(fathom_up):
    return fathom_up("mixed-geo")


@pytest.fixture(scope="module")
def cut(fathom_up):
    return fathom_up("cut-midway")  # its recording is read by tests/telemetry/test_up_recording.py


def test_up_mixed_geo_succeeds(mixed):
    rc, result, run_dir, out = mixed
    assert rc == 0, out[-3000:]
    assert result["success"] and result["runner"] == "up"
    assert result["grasp_pos_error_m"] < 0.01 and result["grasp_rot_error_deg"] < 5.0
    assert "mixed" in [m for _, m, _ in result["modes"]]
    for name in ("link_stats.json", "link_stats-bandwidth.md", "link_stats-bandwidth.png", "result.json"):
        assert (run_dir / name).exists(), name
    assert "mode=" in out and "to-handle=" in out  # progress was shown
    # the shipped scenario codes the operator stream: real packets, signed, decoded
    # by the engine, measured against the operator's true stream
    coding = result["link_coding"]
    assert coding["codec"] == "predictive"
    assert 0 < coding["packets"] < 0.3 * coding["samples"] and coding["rejected"] == 0
    assert coding["received"] + coding["missed"] <= coding["packets"]
    rec = coding["reconstruction"]
    assert rec["samples"] > 100 and rec["pos_rms_mm"] < 3.0 and rec["rot_rms_deg"] < 1.5
    assert result["bandwidth"]["uplink"]["keys"]["fathom/operator/state"]["messages_s"] < 0.3 * 50
    # and the arm's tool pose down to the operator's display, against the arm's own samples
    down = coding["downlink"]
    assert down["codec"] == "predictive" and 0 < down["packets"] < 0.1 * down["samples"]
    shown = down["display"]
    assert shown["samples"] > 50 and shown["pos_rms_mm"] < 3.0 and shown["pos_max_mm"] < 10.0
    assert shown["age_max_s"] < 2.0 and "arm display coded:" in out
    assert not _leftovers(run_dir.parent)


def test_up_cut_midway_finishes_autonomously(cut):
    rc, result, run_dir, out = cut
    assert rc == 0, out[-3000:]
    modes = [m for _, m, _ in result["modes"]]
    assert "autonomous" in modes and modes[-1] == "hold"
    assert result["valve_angle_deg"] >= 89.0
    # one clock: run time (seconds since the run started) in result.json, the progress lines and the report
    assert result["time_origin"]["timeline"] == "run_time"
    times = [t for t, _, _ in result["modes"]]
    assert 0.0 < times[0] <= result["wall_s"] and times == sorted(times)  # not a raw monotonic clock value
    assert 0.0 < result["link_start_s"] < result["operator_start_s"] < times[-1]
    t_cut, state = result["link_states"][0]
    assert state == "cut" and result["operator_start_s"] < t_cut
    assert f"t={t_cut:5.1f}s link=cut" in out or f"t={t_cut - 0.1:5.1f}s link=cut" in out  # printed when it happened
    assert "link=outage" not in out  # the link's word, the same as `fathom sim` prints
    assert "run time" in (run_dir / "link_stats-bandwidth.md").read_text()
    assert not _leftovers(run_dir.parent)


def test_sim_and_up_agree_on_cut_midway(cut):
    """Same scenario, same verdict; the times to complete agree within 2.5 s (the real run
    adds process start-up jitter, GEO latency on the cut time and the engine's 200 Hz)."""
    _, up_result, _, _ = cut
    sim_result = run_sim(load_scenario("cut-midway"))
    assert sim_result.success == up_result["success"] == True  # noqa: E712
    assert abs(sim_result.time_to_complete_s - up_result["time_to_complete_s"]) < 2.5


@pytest.fixture(scope="module")
def direct(fathom_up):
    return fathom_up("direct-geo")


def test_bandwidth_mixed_uplink_vs_direct_video(mixed, direct):
    """The comparison table: mixed-mode uplink vs the direct baseline's video.

    The target is <= 1/100. With the raw 50 Hz operator state it was about 1/15 (50 x
    (~50 B payload + 37 B auth envelope + key + 40 B link overhead) ~ 50 kbit/s against
    ~500 kbit/s of 25 fps 320x240 JPEGs); the predictive codec sends ~5 % of the
    samples. Asserted: the video dwarfs the mixed uplink >= 8x.
    """
    from fathom.orchestration.runner.compare import _kbps, compare_markdown

    rc, result, run_dir, out = direct
    assert rc == 0, out[-3000:]
    assert result["success"] and "direct" in [m for _, m, _ in result["modes"]]
    video = _kbps(result, "downlink", "fathom/arm/camera")
    assert video > 200.0  # real JPEG frames went down the link
    mixed_up = _kbps(mixed[1], "uplink")
    assert 0 < mixed_up * 8 < video
    table = compare_markdown([mixed[2], run_dir])
    assert "video kbit/s" in table and "1/" in table
    # per engine mode, from the link's timeline: the video while direct, the operator's stream while mixed
    assert result["bandwidth_by_mode"]["direct"]["downlink_kbit_s"] > 200.0
    by_mode = mixed[1]["bandwidth_by_mode"]["mixed"]
    # the coded operator stream: ~2.4 kbit/s while mixed with the engine playing it
    # 0.25 s behind (~8 extrapolating, the 50 Hz raw one ~55)
    assert by_mode["seconds"] > 2.0 and 0.5 < by_mode["uplink_kbit_s"] < 6.0
    assert not _leftovers(run_dir.parent) and not _leftovers(mixed[2].parent)


def test_a_sigterm_while_the_run_is_judged_still_leaves_its_verdict(tmp_path):
    """SIGTERM every 0.1 s from the moment the task's services begin to stop (the operator's
    last log line) until fathom up exits: the stop, the recording's merge and result.json all
    happen under its signal handlers, so the verdict is written (a caller that stops a run just
    as it ends, like the console benchmark, once found no result.json)."""
    import signal
    import time

    runs = tmp_path / "runs"
    runs.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "fathom", "up", "mixed-geo", "--runs", str(runs)], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 150
        log = None
        while time.monotonic() < deadline and proc.poll() is None:
            logs = list(runs.glob("*/logs/operator.log"))
            if logs and "fathom operator: stopped" in logs[0].read_text(errors="replace"):
                log = logs[0]
                break
            time.sleep(0.05)
        assert log is not None, "the operator never stopped"
        sent = 0
        while proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
            sent += 1
            time.sleep(0.1)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait(30)
    result = json.loads((log.parents[1] / "result.json").read_text())
    assert result["success"], result["reason"]  # judged on what the task did, not on the signals
    assert sent >= 3  # the signals came while the run was still being judged
    assert not _leftovers(runs)


def test_ctrl_c_stops_everything(tmp_path):
    """SIGINT (Ctrl-C) mid-run: the supervisor stops every service and still writes its result."""
    import signal
    import time

    runs = tmp_path / "runs"
    runs.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "fathom", "up", "mixed-geo", "--runs", str(runs)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        lines.append(line)
        if line.startswith("[up] t="):  # every service is up and the operator has started
            break
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, "".join(lines) + out  # the shell's code for Ctrl-C, not a failed task's 1
    assert "interrupted" in out
    run_dir = sorted(p for p in runs.iterdir() if p.is_dir())[-1]
    assert json.loads((run_dir / "result.json").read_text())["reason"] == "interrupted"
    assert not _leftovers(runs)
