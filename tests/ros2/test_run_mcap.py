"""``fathom up`` writes run.mcap: its counts and rates agree with the run's own figures, and
Rerun (``fathom view RUN --mcap``) opens it. Real processes, a whole mixed-geo run."""

import json
import subprocess
import sys

import numpy as np
import pytest

from fathom.orchestration.runner.up import run_up
from fathom.scenario import load_scenario

pytestmark = [pytest.mark.zenoh, pytest.mark.slow]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    base = tmp_path_factory.mktemp("runs")
    result, folder = run_up(load_scenario("mixed-geo").with_ros2(face=True), runs_dir=base,
                            registry_dir=base / "registry", progress=lambda m: None)
    return result, folder


def test_the_run_turns_the_valve_with_the_face_on_and_writes_run_mcap(run):
    result, folder = run
    assert result.success, result.reason
    assert (folder / "run.mcap").stat().st_size > 10_000
    assert "fathom ros2 face ready" in (folder / "logs" / "ros2-face.log").read_text()


def test_run_mcap_agrees_with_the_runs_own_figures(run, read_mcap):
    result, folder = run
    got = read_mcap(folder / "run.mcap")
    # the mode changes are the result's, in order
    assert [m.data for _, _, m, _ in got["/fathom/mode"]] == [m for _, m, _ in result.modes]
    # joint states at the arm's state rate (200 Hz), every one in the span recorded
    t = np.array([x[0] for x in got["/joint_states"]])
    assert np.median(np.diff(t)) == pytest.approx(1 / 200, rel=0.05)
    assert len(t) == pytest.approx(200 * (t[-1] - t[0]), rel=0.05)
    assert len(got["/tf"]) == len(got["/fathom/tool_pose"]) == len(t)
    # the link's bytes: the last period's tally is at most the final one, and close to it
    final = json.loads((folder / "link_stats.json").read_text())["directions"]
    last = {s.name: {kv.key: kv.value for kv in s.values} for s in got["/fathom/link"][-1][2].status}
    for d in ("uplink", "downlink"):
        total = final[d]["totals"]["delivered"]["bytes"]
        assert 0.7 * total <= int(last[d]["delivered_bytes"]) <= total
    # the link's stats are once a second
    tl = np.array([x[0] for x in got["/fathom/link"]])
    assert np.median(np.diff(tl)) == pytest.approx(1.0, rel=0.1)
    assert got["/fathom/operator/pose"] and len(got["/fathom/operator/h"]) == len(got["/fathom/operator/pose"])


def test_fathom_view_mcap_opens_it_in_rerun(run):
    _, folder = run
    r = subprocess.run([sys.executable, "-m", "fathom", "view", str(folder), "--mcap", "--summary"], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-400:]
    for entity in ("joint_states", "tf", "fathom/tool_pose", "fathom/operator/pose", "fathom/link", "fathom/mode"):
        assert f"  {entity} " in r.stdout, r.stdout
