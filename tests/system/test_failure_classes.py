"""Failure classes provoked for real in ``fathom sim``: each run fails the way its scene makes
it fail, and its result's ``failure`` says so from what happened (the engine's reasons and
reach checks, the arm's samples, the link's states)."""

import pytest

from fathom.orchestration.runner.sim import run_sim
from fathom.orchestration.runner.sweep.spec import load_spec
from fathom.scenario import load_scenario


def _scenario(name="mixed-geo", **updates):
    sc = load_scenario(name)
    doc = sc.model_dump()
    for dotted, value in updates.items():
        node = doc
        *path, last = dotted.split(".")
        for k in path:
            node = node[k]
        node[last] = value
    return type(sc).model_validate(doc)


def test_a_valve_out_of_reach_is_said_within_two_seconds_and_classed_unreachable():
    sc = load_scenario("mixed-geo")
    valve = list(sc.scene.robot_valve)
    valve[0] += 0.3
    r = run_sim(_scenario(**{"scene.robot_valve": valve, "time_limit_s": 8.0}))
    assert not r.success and r.failure["class"] == "unreachable"
    assert r.failure["evidence"]["miss_m"] > 0.05
    assert r.reach["heard_after_located_s"] <= 2.0  # the operator's side heard it, over GEO
    assert r.reasons[-1][2] == "unreachable" and r.grasp_time_s is None


def test_a_link_cut_before_the_engine_has_its_model_is_link_lost_with_no_model():
    r = run_sim(_scenario(**{"engine.preloaded_model": False, "operator.start_delay_s": 0.0, "link.outages": [{"start_s": 0.0, "duration_s": 30.0}],
                             "time_limit_s": 8.0}))
    assert not r.success and r.failure["class"] == "link_lost_no_model", r.failure
    assert {m[2] for m in r.reasons} == {"no_model"}


def test_the_same_model_fetched_across_a_live_link_does_the_task():
    r = run_sim(_scenario(**{"engine.preloaded_model": False}))
    assert r.success and r.failure["class"] == "none" and r.reasons[0][2] == "no_model"


def test_a_run_cut_short_while_the_tool_closes_in_is_time_limit_while_progressing():
    r = run_sim(_scenario(**{"time_limit_s": 3.0}))
    assert not r.success and r.failure["class"] == "time_limit_progressing", r.failure
    assert r.failure["evidence"]["distance_m"] > 0.03


@pytest.mark.parametrize("reach_check, cls", [(False, "joint_limit"), (True, "none")])
def test_a_turn_into_the_wrist_limit_fails_at_the_limit_unless_the_engine_grasps_from_the_other_side(reach_check, cls):
    spec = load_spec("sweeps/valve-discrepancy.yaml")
    case = spec.case(90)  # the valve moved 15 cm and turned 90 deg: the wrist roll runs out in the turn
    sc = case.scenario.model_copy(update={"engine": case.scenario.engine.model_copy(update={"reach_check": reach_check})})
    r = run_sim(sc, seed=case.run_seed)
    assert r.failure["class"] == cls, r.failure
    if not reach_check:
        assert r.failure["evidence"]["joint"] == 6 and r.grasp_time_s is not None


def test_an_arm_that_went_silent_for_good_is_classed_arm_silent_from_when_the_engine_held():
    from fathom.failure import RunTrace, classify

    reasons = [(1.0, "mixed", "operator_in_control", "operator in control"),
               (4.6, "hold", "arm_silent", "arm silent: no arm state for 0.5 s: holding the arm where it is until it is back"),
               (5.0, "hold", "arm_silent", "arm silent: no arm state for 1.0 s: holding the arm where it is until it is back")]
    arm = [(t, 0.2 - 0.03 * t, False, 0.0, 0.5, 2) for t in (1.0, 2.0, 3.0, 4.0)]
    f = classify(RunTrace(success=False, ended="time limit 5 s", end_s=4.0, turn_deg=90.0, reasons=reasons, arm=arm, located_s=0.5))
    assert f["class"] == "arm_silent" and f["at_s"] == 4.6 and "1.0 s" in f["text"] and f["evidence"]["last_arm_state_s"] == 4.0
    # silent for a while, then back: the run is judged on what came after
    back = [*reasons, (5.2, "mixed", "operator_in_control", "operator in control")]
    assert classify(RunTrace(success=False, ended="time limit 5 s", end_s=4.0, turn_deg=90.0, reasons=back, arm=arm,
                             located_s=0.5))["class"] != "arm_silent"
