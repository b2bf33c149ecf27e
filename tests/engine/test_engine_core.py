"""The engine's mode machine on the pure core (no Zenoh)."""

import numpy as np
import pytest

from fathom.services.arm.core import ArmCore
from fathom.services.arm.wire_convert import frames_to_wire, state_to_wire, target_from_wire
from fathom.services.engine.config import EngineConfig
from fathom.services.engine.core import AUTONOMOUS, HOLD, MIXED, EngineCore
from fathom.wire.messages import ArmState, OperatorCommand, OperatorFrames, OperatorState, PerceivedFrames


def _arm_state(pose, stamp, grasped=False, angle=0.0):
    return ArmState(seq=int(stamp * 1000) + 1, stamp=stamp, q=(0.0,) * 6, dq=(0.0,) * 6, tool_pose=tuple(pose),
                    tool_twist=(0.0,) * 6, tau=(0.0,) * 6, grasped=grasped, valve_angle=angle)


def _step(eng, t, pose):
    """The arm's state at ``t`` (a live arm streams it), then the engine's step."""
    eng.on_arm_state(t, _arm_state(pose, t))
    return eng.step(t)


def _setup(model, frame_poses, config=None):
    eng = EngineCore(config or EngineConfig(), model)
    names = ["base", "valve"]
    eng.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=names, poses=[tuple(p) for p in frame_poses[7]]))
    eng.on_operator_frames(0.0, OperatorFrames(seq=1, stamp=0.0, names=names, poses=[tuple(p) for p in frame_poses[6]]))
    return eng


def _op(model, pose, t, seq, h=None, model_id=None):
    return OperatorState(seq=seq, stamp=t, model_id=model_id or model.short_id, pose=tuple(pose), h=tuple(h if h is not None else (0.5, 0.5)))


def test_fresh_operator_gives_mixed_and_maps_onto_robot_frames(valve_model, valve_data):
    demos, frames, poses, _ = valve_data
    eng = _setup(valve_model, poses)
    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    x = demos[6][-1]  # the operator at its own handle
    h = valve_model.frame_importance(x, frames[6])
    eng.on_operator_state(0.0, _op(valve_model, x, 0.0, 1, h))
    out = eng.step(0.01)
    assert eng.mode == MIXED
    assert out.target.mode == "mixed"
    # mapped onto the robot's valve: the tool target lands at the robot's handle
    assert np.linalg.norm(np.asarray(out.target.pose[:3]) - demos[7][-1][:3]) < 0.01
    np.testing.assert_allclose(np.asarray(out.target.stiffness).reshape(6, 6), np.diag(EngineConfig().mixed_stiffness))


def test_silence_beyond_timeout_switches_to_autonomous(valve_model, valve_data):
    demos, frames, poses, _ = valve_data
    eng = _setup(valve_model, poses, EngineConfig(operator_timeout_s=1.0))
    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    eng.on_operator_state(0.0, _op(valve_model, demos[6][0], 0.0, 1))
    _step(eng, 0.5, demos[7][0])
    assert eng.mode == MIXED
    _step(eng, 0.99, demos[7][0])
    assert eng.mode == MIXED  # not yet
    out = _step(eng, 1.01, demos[7][0])
    assert eng.mode == AUTONOMOUS and eng.reason == "link lost"
    assert out.target.mode == "autonomous"
    assert out.prediction is not None and len(out.prediction.poses) > 10
    K = np.asarray(out.target.stiffness).reshape(6, 6)
    assert np.all(np.linalg.eigvalsh(K[:3, :3]) >= EngineConfig().min_stiffness[0] - 1e-9)


def test_outage_reported_by_link_health_switches_at_once(valve_model, valve_data):
    demos, frames, poses, _ = valve_data
    eng = _setup(valve_model, poses)
    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    eng.on_operator_state(0.0, _op(valve_model, demos[6][0], 0.0, 1))
    eng.step(0.1)
    eng.on_link_health(0.2, "outage")
    eng.step(0.2)
    assert eng.mode == AUTONOMOUS


def test_wrong_model_id_holds_and_asks_for_the_model(valve_model, valve_data):
    demos, frames, poses, _ = valve_data
    eng = _setup(valve_model, poses)
    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    eng.on_operator_state(0.0, _op(valve_model, demos[6][0], 0.0, 1, model_id="0123456789abcdef"))
    out = eng.step(0.01)
    assert eng.mode == HOLD and "0123456789abcdef" in eng.reason
    assert out.want_model == "0123456789abcdef"
    assert out.target.mode == "hold"


def test_no_model_holds():
    eng = EngineCore(EngineConfig())
    out = eng.step(0.0)
    assert eng.mode == HOLD and eng.reason == "no model"
    assert out.status.mode == HOLD and out.status.model_id == ""


@pytest.mark.parametrize("policy, expected", [("resume_mixed", MIXED), ("finish_autonomous", AUTONOMOUS)])
def test_restore_policy(valve_model, valve_data, policy, expected):
    demos, frames, poses, _ = valve_data
    eng = _setup(valve_model, poses, EngineConfig(operator_timeout_s=0.5, restore_policy=policy))
    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    eng.on_operator_state(0.0, _op(valve_model, demos[6][0], 0.0, 1))
    _step(eng, 0.1, demos[7][0])
    _step(eng, 0.7, demos[7][0])
    assert eng.mode == AUTONOMOUS
    eng.on_operator_state(1.0, _op(valve_model, demos[6][5], 1.0, 2))  # the link is back
    _step(eng, 1.01, demos[7][0])
    assert eng.mode == expected
    if policy == "finish_autonomous":
        eng.on_command(1.1, OperatorCommand(seq=1, stamp=1.1, command="confirm"))
        eng.on_operator_state(1.1, _op(valve_model, demos[6][6], 1.1, 3))
        _step(eng, 1.12, demos[7][0])
        assert eng.mode == MIXED


def test_abort_holds(valve_model, valve_data):
    demos, frames, poses, _ = valve_data
    eng = _setup(valve_model, poses)
    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    eng.on_command(0.0, OperatorCommand(seq=1, stamp=0.0, command="request_autonomous"))
    eng.step(0.01)
    assert eng.mode == AUTONOMOUS
    eng.on_command(0.02, OperatorCommand(seq=2, stamp=0.02, command="abort"))
    out = eng.step(0.03)
    assert eng.mode == HOLD and out.target.mode == "hold"


def test_autonomous_reach_and_turn_in_process(valve_model, valve_data):
    """Engine core + arm core at 1 kHz: reach a valve pose not in the demos, grasp, turn 90 deg.
    Half a second into the turn the arm's state stops reaching the engine for 1 s: it holds the
    arm (arm_silent), then goes on with the turn from where it paused."""
    _, _, poses, _ = valve_data
    valve = np.array(poses[7][1])
    valve[:3] += [0.03, -0.06, 0.05]  # moved beyond every demonstration
    arm = ArmCore(valve_pose=valve.tolist())
    eng = EngineCore(EngineConfig(), valve_model)
    names, fposes = arm.perceived_frames()
    eng.on_perceived_frames(0.0, frames_to_wire(names, fposes, 1, 0.0))
    eng.on_command(0.0, OperatorCommand(seq=1, stamp=0.0, command="request_autonomous"))
    out = arm.step(0.0, None)
    target, grasp_at, best = None, None, (np.inf, np.inf)
    turning, silent = None, (np.inf, np.inf)  # when the turn began; the arm's silence (from, to)
    during = []  # (mode, target mode, valve angle deg) while the engine hears nothing
    for i in range(13000):
        t = i * 0.001
        if i % 5 == 0:
            if not silent[0] <= t < silent[1]:
                eng.on_arm_state(t, state_to_wire(out, i + 1, t))
            eo = eng.step(t)
            if eo.target is not None:
                target = target_from_wire(eo.target)
            if turning is None and any(e.startswith("grasped, plan done") for e in eo.events):
                turning, silent = t, (t + 0.5, t + 1.5)
            if silent[0] + 0.55 <= t < silent[1]:
                during.append((eng.mode, target.mode, float(np.degrees(out.valve_angle))))
            if eng.reason == "task done":
                break
        out = arm.step(t, target)
        if out.grasped and grasp_at is None:
            grasp_at = t
            best = (out.handle_pos_error, np.degrees(out.handle_rot_error))
    assert grasp_at is not None and grasp_at < 6.0
    assert best[0] < 0.01 and best[1] < 5.0  # the grasp criterion: 1 cm, 5 degrees
    assert eng.reason == "task done"
    assert np.degrees(out.valve_angle) >= 89.0
    # the silence: held (the arm latches where it is: the valve stays put), then the turn went on
    assert turning is not None and len(during) >= 80
    assert all(m == HOLD and tm == "hold" for m, tm, _ in during)
    assert max(a for *_, a in during) - min(a for *_, a in during) < 2.0
    words = [r[2] for r in eng.reasons]
    k = words.index("arm_silent")
    assert eng.reasons[k][0] == pytest.approx(silent[0] + 0.5, abs=0.011) and words[k + 1] == "requested"
    assert eng.reasons[k + 1][0] == pytest.approx(silent[1], abs=0.006)


def test_running_forward_variable_matches_a_batch_pass_over_what_it_saw(valve_model, valve_data):
    """The engine advances its forward variable per arm sample; at any time it equals one batch
    pass over the samples since it (re)started, which spans history_s .. 2 history_s."""
    demos, frames, poses, dt = valve_data
    cfg = EngineConfig(history_s=1.0)
    eng = _setup(valve_model, poses, cfg)
    path = np.concatenate([demos[7], demos[7][::-1]])  # 8 s of motion at the model's 50 Hz
    planner = eng._get_planner()
    seen = []
    for k, x in enumerate(path):
        t = k * dt
        eng.on_arm_state(t, _arm_state(x, t))
        seen.append((t, x))
        if k in (10, 60, 149, 260, 399):
            located = eng._located(planner)
            t0 = eng._locator_t0
            span = t - t0
            assert min(cfg.history_s - dt, t) - 1e-9 <= span <= 2 * cfg.history_s + 1e-9
            batch = planner.locate(np.array([p for s, p in seen if s >= t0 - 1e-9]))
            np.testing.assert_allclose(located.joint, batch.joint, atol=1e-12)
            np.testing.assert_allclose(located.alpha[-1], batch.alpha[-1], atol=1e-12)
    # new robot frames: a new planner, and the forward variable restarts on the history
    moved = [tuple(p) for p in poses[5]]
    eng.on_perceived_frames(9.0, PerceivedFrames(seq=2, stamp=9.0, names=["base", "valve"], poses=moved))
    new_planner = eng._get_planner()
    assert new_planner is not planner
    eng._located(new_planner)
    assert eng._locator.planner is new_planner
