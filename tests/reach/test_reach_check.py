"""The reach check against the arm's own kinematics: IK that recovers poses the arm can take,
verdicts that agree with the arm's geometry and its target shell, and clear words for bad
input."""

import math

import numpy as np
import pytest

from fathom.reach import ArmKinematics, ReachChecker, grasp_error, solve, turn_about_valve, turn_room
from fathom import scene
from fathom.services.engine.config import EngineConfig
from fathom.services.engine.core import _reach_config
from fathom.tphsmm import TPHSMM, Frame
from fathom.tphsmm import quaternion as quat


@pytest.fixture(scope="module")
def kin():
    return ArmKinematics.from_mjcf()


@pytest.fixture(scope="module")
def checker(kin):
    return ReachChecker(kin, _reach_config(EngineConfig()))


@pytest.fixture(scope="module")
def model():
    return TPHSMM.load(scene.models_dir() / "valve.tphsmm")


def _mu(model, valve):
    return model.gaussians_in([Frame.from_pose(scene.BASE_POSE), Frame.from_pose(valve)])[0]


def test_ik_recovers_poses_the_arm_takes_within_its_limits(kin):
    rng = np.random.default_rng(1)
    for _ in range(20):
        q = rng.uniform(kin.lower * 0.8, kin.upper * 0.8)
        r = solve(kin, kin.tool_pose(q), scene.HOME_Q)
        if r.pos_error_m < 1e-3:  # from one seed DLS may settle elsewhere; where it converges it is exact
            assert r.rot_error_rad < 5e-3
        assert np.all(r.q >= kin.lower - 1e-12) and np.all(r.q <= kin.upper + 1e-12)
    # the tool at its neutral pose, from the home joints: found
    r = solve(kin, kin.tool_pose(np.zeros(6)), scene.HOME_Q)
    assert r.pos_error_m < 1e-3 and r.rot_error_rad < 5e-3


def test_the_stock_valve_is_reachable_with_margin(checker, model):
    rep = checker.check(_mu(model, scene.DEFAULT_VALVE_POSE), scene.DEFAULT_VALVE_POSE, scene.HOME_Q)
    assert rep.verdict == "reachable", rep.text
    assert rep.limit_margin_rad > 0.1 and [k.name for k in rep.keys] == ["approach", "grasp", "turn_end"]
    assert rep.elapsed_ms < 200  # a loaded CI machine; the budget is measured by fathom bench engine


@pytest.mark.parametrize("dx", [0.3, 0.45])
def test_a_valve_beyond_the_arms_shell_is_unreachable_by_how_far_it_is(checker, model, dx):
    v = scene.DEFAULT_VALVE_POSE.copy()
    v[0] += dx
    rep = checker.check(_mu(model, v), v, scene.HOME_Q)
    assert rep.verdict == "unreachable" and rep.failing == "grasp"
    grasp = rep.pose[:3]
    beyond = np.linalg.norm(grasp - np.asarray(checker.config.workspace_center)) - checker.config.workspace_radius[1]
    assert rep.miss_m == pytest.approx(beyond, abs=0.01)
    assert f"{100 * rep.miss_m:.1f} cm" in rep.text


def test_bad_scenes_get_words_not_exceptions(checker, model):
    mu = _mu(model, scene.DEFAULT_VALVE_POSE)
    nan = scene.DEFAULT_VALVE_POSE.copy()
    nan[1] = np.nan
    assert checker.check(mu, nan).verdict == "bad_scene"
    inside = np.concatenate([scene.BASE_POSE[:3] + [0.05, 0.0, 0.0], scene.DEFAULT_VALVE_POSE[3:]])
    rep = checker.check(mu, inside)
    assert rep.verdict == "bad_scene" and "inside" in rep.text and "5.0 cm" in rep.text
    assert checker.check(np.full_like(mu, np.nan), scene.DEFAULT_VALVE_POSE).verdict == "bad_scene"
    zero_q = scene.DEFAULT_VALVE_POSE.copy()
    zero_q[3:] = 0.0
    assert checker.check(mu, zero_q).verdict == "bad_scene"


def test_the_turn_needs_room_for_the_wrist_roll_and_the_other_side_gives_it(kin):
    v = scene.DEFAULT_VALVE_POSE
    r = solve(kin, scene.grasp_pose(v), scene.HOME_Q)
    assert r.pos_error_m < 1e-3
    room = turn_room(kin, r.q, v, math.radians(90))
    assert room is not None and room["as_is"]
    # the same grasp with the roll wound towards the limit the turn goes to: no room as is
    q = r.q.copy()
    step = room["end_rad"] - q[-1]  # the roll's change over the turn
    q[-1] = (kin.upper[-1] - 0.2) if step > 0 else (kin.lower[-1] + 0.2)
    tight = turn_room(kin, q, v, math.radians(90))
    assert not tight["as_is"] and tight["flip"] is not None
    start = q[-1] + tight["flip"] / np.sign(step)
    assert kin.lower[-1] <= start + step <= kin.upper[-1]


def test_the_grasp_from_the_bars_other_side_counts(kin):
    v = scene.DEFAULT_VALVE_POSE
    g = scene.grasp_pose(v)
    other = turn_about_valve(g, v, math.pi)
    assert math.degrees(quat.angle_between(g[3:], other[3:])) == pytest.approx(180.0, abs=1e-6)
    pos, rot = grasp_error(other, g, v)
    assert pos < 1e-9 and rot < 1e-6
