"""The engine says why it is in its mode (EngineStatus.reason / reason_text), checks the
task's key poses against the arm's reach when it locates the valve, and holds the arm, with
the miss in numbers, where the task is out of reach."""

import numpy as np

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
        out = eng.step(t)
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
    eng.step(1.0)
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
    eng = _engine(valve_model, scene.DEFAULT_VALVE_POSE, EngineConfig(operator_timeout_s=1.0))
    eng.on_arm_state(0.0, _arm(scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3), 0.0))
    eng.on_link_health(0.0, "up")
    eng.on_operator_state(0.0, _op(valve_model, 0.0, 1))
    eng.step(0.1)
    assert eng.mode == MIXED
    eng.step(1.2)
    st = eng.status(1.2)
    assert eng.mode == AUTONOMOUS and st.reason == "operator_silent" and "1.2 s" in st.reason_text
    # the same silence with the link's heartbeat gone: the link is lost
    eng2 = _engine(valve_model, scene.DEFAULT_VALVE_POSE, EngineConfig(operator_timeout_s=1.0))
    eng2.on_arm_state(0.0, _arm(scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3), 0.0))
    eng2.on_operator_state(0.0, _op(valve_model, 0.0, 1))
    eng2.step(0.1)
    eng2.on_link_health(1.0, "outage")
    eng2.step(1.2)
    assert eng2.status(1.2).reason == "link_lost"


def test_every_reason_the_engine_gives_is_a_documented_word(valve_model):
    eng = EngineCore(EngineConfig(), None)
    eng.step(0.0)
    assert eng.status(0.0).reason == "no_model"
    eng = _engine(valve_model, scene.DEFAULT_VALVE_POSE)
    eng.on_arm_state(0.0, _arm(scene.pregrasp_pose(scene.DEFAULT_VALVE_POSE, 0.3), 0.0))
    for i in range(60):
        t = 0.05 * i
        if i > 5:
            eng.on_operator_state(t, _op(valve_model, t, i))
        eng.step(t)
    assert {r[2] for r in eng.reasons} <= REASONS and {"waiting_operator", "operator_in_control"} <= {r[2] for r in eng.reasons}
