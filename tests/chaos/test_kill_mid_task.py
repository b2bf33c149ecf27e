"""kill -9 of services in the middle of a real task (fathom up's processes): supervision
restarts them and the task still completes; the restarts are in result.json and the recording.
``fathom bench chaos`` runs 20 seeded kills per service and prints the figures."""

import json

import numpy as np
import pytest

from fathom.orchestration.runner.judge import RESTARTS_HEARD
from fathom.orchestration.runner.up import run_up
from fathom.scenario import load_scenario

pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(400)]


# The engine and the arm die in runs of their own: a restarted engine that has not heard the arm
# yet says waiting_arm, not arm_silent, so an arm killed while the engine comes back (as it did
# on a loaded machine, in one run killing both) does not show the arm_silent hold this checks.
@pytest.mark.parametrize("plan", [
    [(1.0, "registry"), (1.8, "router-offshore"), (4.5, "link")],
    [(1.5, "engine")],
    [(2.0, "arm")],
    [(1.2, "router-onshore")],
], ids=["registry-router-link", "engine", "arm", "router-onshore"])
def test_the_task_survives_its_processes_dying(plan, tmp_path):
    rng = np.random.default_rng(len(plan))
    plan = [(t + float(rng.uniform(0, 0.3)), name) for t, name in plan]  # seeded moments
    result, run = run_up(load_scenario("mixed-geo"), runs_dir=tmp_path / "runs", registry_dir=tmp_path / "registry",
                         progress=lambda *_: None, kill_plan=plan)
    assert result.success, result.reason
    restarted = {r["service"] for r in result.restarts}
    assert restarted == {name for _, name in plan}
    assert all(r["exit_code"] == -9 and r["restarted_at"] is not None for r in result.restarts), result.restarts
    doc = json.loads((run / "result.json").read_text())
    assert {r["service"] for r in doc["restarts"]} == restarted
    # the judge heard every one come back as a new process (signed streams' sender ids, the
    # registry's liveliness token, a router's Zenoh id), after the supervisor restarted it
    assert {r["service"] for r in doc["restarts_seen"]} == restarted <= RESTARTS_HEARD
    started = {r["service"]: r["restarted_at"] + result.operator_start_s for r in result.restarts}
    assert all(r["heard_at"] > started[r["service"]] and r["silent_s"] > 0 for r in doc["restarts_seen"])
    assert (run / "rerun" / "supervisor.rrd").exists()
    if result.hold_speed_max_m_s is not None:
        assert result.hold_speed_max_m_s <= 0.05  # holding while a service was down
    if "arm" in restarted:  # the engine heard no arm state while the arm restarted: a short arm_silent hold, then on
        words = [r[2] for r in doc["reasons"]]
        assert "arm_silent" in words and words[-1] != "arm_silent", doc["reasons"]
