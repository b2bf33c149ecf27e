"""fathom sim: the cores in one process on a virtual clock."""

import numpy as np
import pytest

from fathom.runner.sim import run_sim
from fathom.scenario import load_scenario

pytestmark = pytest.mark.timeout(300)


def test_sim_is_deterministic_for_a_seed():
    sc = load_scenario("cut-midway")
    a = run_sim(sc, seed=3)
    b = run_sim(sc, seed=3)
    assert a.success and b.success
    assert a.time_to_complete_s == b.time_to_complete_s
    assert a.grasp_pos_error_m == b.grasp_pos_error_m
    assert a.modes == b.modes
    assert a.bandwidth == b.bandwidth
    c = run_sim(sc, seed=4)
    # the seed matters (the operator's performance, perception noise): the runs differ
    assert (c.grasp_pos_error_m, c.modes) != (a.grasp_pos_error_m, a.modes)


@pytest.mark.parametrize("name", ["mixed-geo", "cut-midway", "flapping-leo"])
def test_scenarios_succeed_in_sim(name):
    r = run_sim(load_scenario(name))
    assert r.success, r.reason
    assert r.grasp_pos_error_m < 0.01 and r.grasp_rot_error_deg < 5.0
    assert r.valve_angle_deg >= 89.0
    if name == "cut-midway":
        assert r.autonomous and [m for _, m, _ in r.modes][-2:] == ["autonomous", "hold"]
    # the operator's uplink: pose + h_t at 50 Hz, a few tens of kbit/s at most
    assert r.bandwidth["uplink"]["keys"]["fathom/operator/state"]["messages"] > 100
    assert r.bandwidth["uplink"]["kbit_s_mean"] < 100.0
    assert r.sim_s / r.wall_s > 1.0  # faster than real time even on a loaded 2-core machine
