"""The engine says why it is in its mode (EngineStatus.reason / reason_text), checks the
task's key poses against the arm's reach when it locates the valve, and holds the arm, with
the miss in numbers, where the task is out of reach."""

import numpy as np
import pytest

from fathom import scene
from fathom.services.engine.config import EngineConfig
from fathom.services.engine.core import AUTONOMOUS, HOLD, MIXED, EngineCore
from fathom.tphsmm import quaternion as quat
from fathom.wire.messages import ArmState, OperatorFrames, OperatorState, PerceivedFrames
from fathom.wire.reasons import REASONS

NAMES = ["base", "valve"]


def _arm(pose, t):
    return ArmState(seq=int(t * 1000) + 1, stamp=t, q=tuple(scene.HOME_Q), dq=(0.0,) * 6, tool_pose=tuple(pose),
                    tool_twist=(0.0,) * 6, tau=(0.0,) * 6, grasped=False, valve_angle=0.0)


def _step(eng, t, pose):
    """The arm's state at ``t`` (a live arm streams it), then the engine's step."""
    eng.on_arm_state(t, _arm(pose, t))
    return eng.step(t)


def _engine(model, robot_valve, config=None):
    eng = EngineCore(config or EngineConfig(), model)
    eng.on_operator_frames(0.0, OperatorFrames(seq=1, stamp=0.0, names=NAMES, poses=[tuple(scene.BASE_POSE), tuple(scene.DEFAULT_VALVE_POSE)]))
    eng.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=NAMES, poses=[tuple(scene.BASE_POSE), tuple(robot_valve)]))
    return eng


def _op(model, t, seq):
    pose = scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.2)
    return OperatorState(seq=seq, stamp=t, model_id=model.short_id, pose=tuple(pose), h=(0.5, 0.5))


def test_a_valve_out_of_reach_holds_the_arm_where_it_is_and_says_by_how_much(valve_model):
    far = scene.DEFAULT_VALVE_POSE.copy()
    far[0] += 0.35
    eng = _engine(valve_model, far)
    tool = scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3)
    eng.on_arm_state(0.0, _arm(tool, 0.0))
    for i in range(1, 40):  # the operator drives: the engine must not follow it to the limits
        t = 0.02 * i
        eng.on_operator_state(t, _op(valve_model, t, i))
        out = _step(eng, t, tool)
        assert eng.mode == HOLD and out.target.mode == "hold"
        np.testing.assert_allclose(out.target.pose, tool, atol=1e-9)
    st = eng.status(0.8)
    assert st.reason == "unreachable" and st.reach == "unreachable"
    # the handle 1.12 m from the shoulder, whose targets the arm keeps within 0.98 m
    beyond = np.linalg.norm(far[:3] - np.array([0.73, 0.0, -0.2])) - 0.98
    assert abs(st.reach_miss_m - beyond) < 0.01
    assert "cm" in st.reason_text and len(st.reason_text) <= 200
    # the pose that fails is the grasp, in the arm's base frame
    grasp_in_base = quat.pose_compose(quat.pose_inverse(scene.BASE_POSE), eng.reach_report.pose)
    np.testing.assert_allclose(st.reach_pose, grasp_in_base, atol=1e-6)
    # the valve located again within reach: the operator drives again
    eng.on_perceived_frames(1.0, PerceivedFrames(seq=2, stamp=1.0, names=NAMES, poses=[tuple(scene.BASE_POSE), tuple(scene.DEFAULT_VALVE_POSE)]))
    eng.on_operator_state(1.0, _op(valve_model, 1.0, 100))
    _step(eng, 1.0, tool)
    assert eng.mode == MIXED and eng.status(1.0).reach == "reachable" and eng.status(1.0).reason == "operator_in_control"


def test_the_verdict_goes_out_in_the_same_step_it_is_made(valve_model):
    far = scene.DEFAULT_VALVE_POSE.copy()
    far[0] += 0.35
    eng = _engine(valve_model, far, EngineConfig(status_hz=0.2))
    eng.step(0.0)  # a first status
    eng.on_perceived_frames(0.1, PerceivedFrames(seq=2, stamp=0.1, names=NAMES, poses=[tuple(scene.BASE_POSE), tuple(scene.DEFAULT_VALVE_POSE)]))
    out = eng.step(0.1)  # 5 s before the next periodic status
    assert out.status is not None and out.status.reach == "reachable"


def test_a_valve_inside_the_arms_base_is_a_bad_scene_not_a_crash(valve_model):
    inside = np.concatenate([scene.BASE_POSE[:3] + [0.02, 0.0, 0.0], scene.DEFAULT_VALVE_POSE[3:]])
    eng = _engine(valve_model, inside)
    eng.on_arm_state(0.0, _arm(scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3), 0.0))
    eng.on_operator_state(0.02, _op(valve_model, 0.02, 1))
    out = eng.step(0.02)
    assert eng.mode == HOLD and out.target.mode == "hold"
    st = eng.status(0.02)
    assert st.reason == "bad_scene" and "inside" in st.reason_text and st.reach == "unknown"


def test_a_silent_operator_on_a_live_link_is_not_a_lost_link(valve_model):
    tool = scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3)
    eng = _engine(valve_model, scene.DEFAULT_VALVE_POSE, EngineConfig(operator_timeout_s=1.0))
    eng.on_arm_state(0.0, _arm(tool, 0.0))
    eng.on_link_health(0.0, "up")
    eng.on_operator_state(0.0, _op(valve_model, 0.0, 1))
    _step(eng, 0.1, tool)
    assert eng.mode == MIXED
    _step(eng, 1.2, tool)
    st = eng.status(1.2)
    assert eng.mode == AUTONOMOUS and st.reason == "operator_silent" and "1.2 s" in st.reason_text
    # the same silence with the link's heartbeat gone: the link is lost
    eng2 = _engine(valve_model, scene.DEFAULT_VALVE_POSE, EngineConfig(operator_timeout_s=1.0))
    eng2.on_arm_state(0.0, _arm(scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3), 0.0))
    eng2.on_operator_state(0.0, _op(valve_model, 0.0, 1))
    _step(eng2, 0.1, tool)
    eng2.on_link_health(1.0, "outage")
    _step(eng2, 1.2, tool)
    assert eng2.status(1.2).reason == "link_lost"


def test_every_reason_the_engine_gives_is_a_documented_word(valve_model):
    eng = EngineCore(EngineConfig(), None)
    eng.step(0.0)
    assert eng.status(0.0).reason == "no_model"
    eng = _engine(valve_model, scene.DEFAULT_VALVE_POSE)
    for i in range(60):
        t = 0.05 * i
        if i > 5:
            eng.on_operator_state(t, _op(valve_model, t, i))
        if i < 45:  # the arm's state stops for the last 0.75 s: arm_silent, also a documented word
            eng.on_arm_state(t, _arm(scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3), t))
        eng.step(t)
    assert {r[2] for r in eng.reasons} <= REASONS and {"waiting_operator", "operator_in_control", "arm_silent"} <= {r[2] for r in eng.reasons}


def test_no_arm_state_yet_waits_and_a_silent_arm_holds_until_it_is_back(valve_model):
    """Before the arm is ever heard the engine drives nothing; once heard, arm_state_timeout_s
    without its state holds the arm where it was last seen, with the seconds; the state back,
    the operator drives again."""
    eng = _engine(valve_model, scene.DEFAULT_VALVE_POSE, EngineConfig(arm_state_timeout_s=0.5))
    tool = scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3)
    eng.on_operator_state(0.0, _op(valve_model, 0.0, 1))
    out = eng.step(0.0)
    st = eng.status(0.0)
    assert eng.mode == HOLD and out.target is None and st.reason == "waiting_arm" and "no arm state yet" in st.reason_text
    for i in range(1, 61):  # the arm streams until t = 0.5 (i = 25), then stops
        t = 0.02 * i
        eng.on_operator_state(t, _op(valve_model, t, i + 1))
        out = _step(eng, t, tool) if i <= 25 else eng.step(t)
        if i <= 49:  # less than 0.5 s after the last state: not yet
            assert eng.mode == MIXED and out.target.mode == "mixed", t
        elif i >= 51:
            st = eng.status(t)
            assert eng.mode == HOLD and st.reason == "arm_silent" and out.target.mode == "hold"
            np.testing.assert_allclose(out.target.pose, tool, atol=1e-9)  # where it was last seen
            assert f"no arm state for {t - 0.5:.1f} s" in st.reason_text and len(st.reason_text) <= 200
    entered = [r for r in eng.reasons if r[2] == "arm_silent"]
    assert len(entered) == 1 and 1.0 <= entered[0][0] <= 1.02  # said once, not at every step
    eng.on_operator_state(1.22, _op(valve_model, 1.22, 100))
    out = _step(eng, 1.22, tool)
    assert eng.mode == MIXED and out.target.mode == "mixed" and eng.status(1.22).reason == "operator_in_control"
    assert any(e.startswith("arm state back after") for e in out.events)
    # the engine's own stall (a starved process: 2 s between two steps) is not the arm's silence
    eng.on_operator_state(3.22, _op(valve_model, 3.22, 101))
    out = eng.step(3.22)
    assert eng.mode == MIXED and out.target.mode == "mixed"


def test_a_silent_arm_holds_the_autonomy_and_it_goes_on_when_the_arm_is_back(valve_model):
    """Autonomy on a lost link, the arm's state stops: held, the link's loss still known; back:
    the same autonomy (link_lost), planned again from where the arm is."""
    eng = _engine(valve_model, scene.DEFAULT_VALVE_POSE, EngineConfig(operator_timeout_s=0.5))
    tool = scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3)
    eng.on_operator_state(0.0, _op(valve_model, 0.0, 1))
    _step(eng, 0.05, tool)
    assert eng.mode == MIXED
    _step(eng, 0.6, tool)
    assert eng.mode == AUTONOMOUS and eng.status(0.6).reason == "link_lost"
    for i in range(1, 31):  # 0.6 s without the arm's state
        out = eng.step(0.6 + 0.02 * i)
    assert eng.mode == HOLD and out.target.mode == "hold" and eng.status(1.2).reason == "arm_silent"
    moved = np.concatenate([np.asarray(tool[:3]) + [0.0, 0.0, 0.05], tool[3:]])  # the arm sagged while unheard
    out = _step(eng, 2.0, moved)
    assert eng.mode == AUTONOMOUS and eng.status(2.0).reason == "link_lost" and out.target.mode == "autonomous"
    assert np.linalg.norm(np.asarray(out.target.pose[:3]) - moved[:3]) < 0.02  # planned from where it is now
    assert [r[2] for r in eng.reasons][-2:] == ["arm_silent", "link_lost"]


def test_every_reason_word_is_in_both_tables():
    """The module's table and docs/failures.md's list every word (a console meeting one it does
    not know shows its reason_text)."""
    from pathlib import Path

    import fathom.wire.reasons as reasons

    doc = (Path(__file__).resolve().parents[2] / "docs" / "failures.md").read_text()
    for word in REASONS:
        assert f"| `{word}` |" in doc, word
        assert f"``{word}``" in reasons.__doc__, word
