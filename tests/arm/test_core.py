"""Behaviour of the arm core: impedance law, reach, grasp + turn, hold, limits, perception."""

import math

import numpy as np
import pytest

from fathom import scene
from fathom.services.arm.config import ArmConfig
from fathom.services.arm.core import ArmCore, Target
from fathom.services.arm.headless import run_headless
from fathom.services.arm.impedance import WrenchLimits, impedance_wrench
from fathom.tphsmm.quaternion import angle_between as quat_angle
from fathom.tphsmm.quaternion import from_axis_angle as quat_about_axis
from fathom.tphsmm.quaternion import mul as quat_mul

LOOSE = WrenchLimits(10.0, 10.0, 1e9, 1e9)


def test_impedance_law_matches_eqs_9_and_10():
    Kp, Kv, Ko, Kw = 300.0, 40.0, 20.0, 2.0
    K = np.diag([Kp] * 3 + [Ko] * 3)
    D = np.diag([Kv] * 3 + [Kw] * 3)
    pos, quat = np.array([0.1, 0.2, 0.3]), np.array([1.0, 0.0, 0.0, 0.0])
    twist = np.array([0.1, -0.2, 0.05, 0.3, 0.0, -0.1])
    ref_p = pos + np.array([0.01, -0.02, 0.03])
    ref_q = quat_about_axis([0, 0, 1], 0.2)  # 0.2 rad about z
    f = impedance_wrench(pos, quat, twist, ref_p, ref_q, np.zeros(6), np.hstack([K, D]), LOOSE)
    np.testing.assert_allclose(f[:3], Kp * (ref_p - pos) - Kv * twist[:3], atol=1e-12)
    np.testing.assert_allclose(f[3:], Ko * np.array([0, 0, 0.2]) - Kw * twist[3:], atol=1e-12)


def test_orientation_error_takes_the_short_way_for_either_sign():
    quat = quat_about_axis([1, 0, 0], 0.3)
    ref = quat_about_axis([1, 0, 0], 0.5)
    KD = np.hstack([np.eye(6), np.zeros((6, 6))])
    a = impedance_wrench([0, 0, 0], quat, np.zeros(6), [0, 0, 0], ref, np.zeros(6), KD, LOOSE)
    b = impedance_wrench([0, 0, 0], quat, np.zeros(6), [0, 0, 0], -ref, np.zeros(6), KD, LOOSE)
    np.testing.assert_allclose(a, b, atol=1e-12)
    np.testing.assert_allclose(a[3:], [0.2, 0, 0], atol=1e-12)


def test_full_stiffness_matrix_couples_position_and_orientation():
    rng = np.random.default_rng(3)
    K = rng.normal(size=(6, 6)) * 50
    ref_q = quat_about_axis([0.3, -0.2, 0.9], 0.1)
    f = impedance_wrench([0, 0, 0], [1, 0, 0, 0], np.zeros(6), [0.01, 0, 0], ref_q, np.zeros(6), np.hstack([K, np.zeros((6, 6))]), LOOSE)
    e = np.concatenate([[0.01, 0, 0], 0.1 * np.array([0.3, -0.2, 0.9]) / np.linalg.norm([0.3, -0.2, 0.9])])
    np.testing.assert_allclose(f, K @ e, atol=1e-10)


def test_wrench_is_clamped():
    limits = WrenchLimits(0.05, 0.3, 50.0, 5.0)
    KD = np.hstack([np.diag([1e4] * 6), np.zeros((6, 6))])
    f = impedance_wrench([0, 0, 0], [1, 0, 0, 0], np.zeros(6), [1, 0, 0], quat_about_axis([0, 1, 0], 2.0), np.zeros(6), KD, limits)
    assert np.linalg.norm(f[:3]) == pytest.approx(50.0)
    assert np.linalg.norm(f[3:]) == pytest.approx(5.0)


def _reach_and_turn(core, t_reach=2.5, t_turn=3.0):
    V = core.valve_pose
    reach = Target.make(scene.grasp_pose(V), mode="autonomous")
    turns = {}

    def target(t, out):
        if t < t_reach:
            return reach
        # rotate the grasp about the valve axis to 95 deg over t_turn seconds
        a = min(1.0, (t - t_reach) / t_turn) * math.radians(95)
        key = round(a, 3)
        if key not in turns:
            turns[key] = Target.make(scene.grasp_pose(V, key), mode="autonomous")
        return turns[key]

    return run_headless(core, target, t_reach + t_turn + 1.0, record_every=10)


def test_reach_grasp_and_turn_the_valve_90_degrees():
    core = ArmCore()
    tr = _reach_and_turn(core)
    i_grasp = int(np.argmax(tr.grasped))
    assert tr.grasped[i_grasp], "the weld never engaged"
    assert tr.t[i_grasp] < 2.5
    assert tr.handle_pos_error[i_grasp] <= 0.01
    assert tr.handle_rot_error[i_grasp] <= math.radians(5)
    assert tr.grasped[i_grasp:].all(), "the grasp let go"
    assert tr.valve_angle[: i_grasp + 1].max() < 1e-3  # the valve only turns once held
    assert math.degrees(tr.valve_angle[-1]) == pytest.approx(90.0, abs=1.5)
    assert tr.handle_pos_error[-1] < 0.01  # still at the (turned) handle


def test_grasp_engages_without_a_jump():
    core = ArmCore()
    V = core.valve_pose
    reach = Target.make(scene.grasp_pose(V))
    tr = run_headless(core, lambda t, o: reach, 2.5)
    i = int(np.argmax(tr.grasped))
    assert tr.grasped[i]
    moved = np.abs(tr.tool_pose[i : i + 20, :3] - tr.tool_pose[i, :3]).max()
    assert moved < 5e-4
    assert np.abs(tr.tool_twist[i : i + 20, :3]).max() < 0.03


def test_manual_grasp_needs_a_request_and_off_never_grasps():
    for mode, request, expect in (("manual", None, False), ("manual", True, True), ("off", True, False)):
        core = ArmCore(grasp=mode)
        reach = Target.make(scene.grasp_pose(core.valve_pose))
        tr = run_headless(core, lambda t, o: reach, 2.0, record_every=50, grasp_fn=lambda t, o: request)
        assert bool(tr.grasped[-1]) is expect, (mode, request)
        assert tr.handle_pos_error[-1] < 0.01


def test_release_drops_the_weld():
    core = ArmCore()
    reach = Target.make(scene.grasp_pose(core.valve_pose))
    run_headless(core, lambda t, o: reach, 2.0, record_every=100)
    assert core.grasped
    out = core.step(2.0, reach, grasp=False)
    assert not out.grasped or not core.grasped
    assert not core.grasped


def test_no_target_holds_the_start_pose():
    core = ArmCore(buoyancy=0.4)
    tr = run_headless(core, lambda t, o: None, 2.0, record_every=10)
    assert tr.holding.all()
    drift = np.linalg.norm(tr.tool_pose[:, :3] - tr.tool_pose[0, :3], axis=1).max()
    assert drift < 1e-3


def test_stale_target_latches_a_hold_pose_and_never_jumps():
    core = ArmCore(target_timeout_s=0.2, grasp="off")
    start = core.kinematics(core.mj_data.qpos[:6].copy())[0]
    goal = np.array(start)
    goal[:3] += [0.15, 0.05, -0.05]
    # a target that moves for 0.6 s, then the sender goes silent
    def target(t, out):
        if t > 0.6:
            return None
        s = t / 0.6
        p = np.array(start)
        p[:3] = np.array(start[:3]) + s * (goal[:3] - np.array(start[:3]))
        return Target.make(p, twist=np.r_[(goal[:3] - np.array(start[:3])) / 0.6, 0, 0, 0])

    tr = run_headless(core, target, 3.0)
    stale = tr.t > 0.6 + 0.2 + 0.0015
    assert tr.holding[stale].all() and not tr.holding[tr.t < 0.79].any()
    i = int(np.argmax(stale))
    latched = tr.tool_pose[i, :3]
    # after latching the tool stays near the latched pose (the arm was still moving, so it
    # brakes over a few mm) and comes to rest there
    dev = np.linalg.norm(tr.tool_pose[i:, :3] - latched, axis=1)
    assert dev.max() < 0.02
    assert np.linalg.norm(tr.tool_twist[-1, :3]) < 1e-3
    assert dev[-1] < 0.02
    # no step in commanded torque at the switch
    assert np.abs(np.diff(tr.tau[i - 5 : i + 5], axis=0)).max() < 5.0


def test_hold_mode_target_holds():
    core = ArmCore()
    start = core.kinematics(core.mj_data.qpos[:6].copy())[0]
    far = scene.grasp_pose(core.valve_pose)
    tr = run_headless(core, lambda t, o: Target.make(far, mode="hold") if t == 0 else None, 1.0, record_every=10)
    assert tr.holding.all()
    assert np.linalg.norm(tr.tool_pose[-1, :3] - np.array(start[:3])) < 1e-3


def test_torque_and_workspace_limits():
    core = ArmCore(grasp="off")
    cfg = core.config
    outside = np.array([3.0, 2.0, 2.0, 1.0, 0.0, 0.0, 0.0])
    stiff = np.diag([5e4] * 3 + [5e3] * 3)
    tgt = Target.make(outside, stiffness=stiff, damping=np.diag([10.0] * 6))
    tr = run_headless(core, lambda t, o: tgt, 3.0, record_every=5)
    assert (np.abs(tr.tau) <= np.asarray(cfg.torque_limit) + 1e-9).all()
    p = tr.tool_pose[-1, :3]
    assert (p <= np.asarray(cfg.workspace_max) + 0.02).all()
    assert np.linalg.norm(p - np.asarray(cfg.workspace_center)) <= cfg.workspace_radius[1] + 0.02


def test_joint_speed_is_braked_beyond_the_limit():
    slow = ArmCore(grasp="off", joint_velocity_limit=[0.3] * 6, velocity_limit_gain=200.0)
    fast = ArmCore(grasp="off", joint_velocity_limit=[50.0] * 6)
    goal = scene.grasp_pose(slow.valve_pose)
    tgt = Target.make(goal, stiffness=np.diag([2000.0] * 3 + [100.0] * 3), damping=np.diag([30.0] * 3 + [1.0] * 3))
    a = run_headless(slow, lambda t, o: tgt, 0.5)
    b = run_headless(fast, lambda t, o: tgt, 0.5)
    va = np.abs(np.diff(a.q, axis=0) / 0.001).max()
    vb = np.abs(np.diff(b.q, axis=0) / 0.001).max()
    # a soft limit: braking grows with the excess, so the speed settles a little above it
    assert va < 0.8
    assert vb > 2.0 * va


def test_perceived_frames_noise_is_seeded_and_biased():
    clean = ArmCore()
    names, poses = clean.perceived_frames()
    assert names == ["base", "valve"]
    np.testing.assert_allclose(poses[0], scene.BASE_POSE, atol=1e-12)
    np.testing.assert_allclose(poses[1], clean.valve_pose, atol=1e-12)

    kw = dict(frame_noise_pos_std=0.004, frame_noise_rot_std=0.01, frame_bias_pos=[0.02, 0, 0], frame_bias_rot=[0, 0, 0.05], seed=7)
    a, b = ArmCore(**kw), ArmCore(**kw)
    sa = np.array([a.perceived_frames()[1][1] for _ in range(400)])
    sb = np.array([b.perceived_frames()[1][1] for _ in range(400)])
    np.testing.assert_array_equal(sa, sb)
    mean_shift = sa[:, :3].mean(axis=0) - clean.valve_pose[:3]
    np.testing.assert_allclose(mean_shift, [0.02, 0, 0], atol=0.001)
    assert sa[:, 0].std() == pytest.approx(0.004, rel=0.15)
    # the orientation bias: 0.05 rad about world z on average
    ang = [quat_angle(q, quat_mul(quat_about_axis([0, 0, 1], 0.05), clean.valve_pose[3:])) for q in sa[:, 3:]]
    assert np.mean(ang) < 0.03
    assert (sa[:, 3] >= 0).all()


def test_bad_inputs_raise_clear_errors():
    with pytest.raises(ValueError, match="target pose"):
        Target.make([0, 0, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="stiffness"):
        Target.make(scene.DEFAULT_VALVE_POSE, stiffness=np.eye(5))
    with pytest.raises(ValueError, match="positive semi-definite"):
        Target.make(scene.DEFAULT_VALVE_POSE, stiffness=np.diag([100.0, 100.0, -5.0, 10.0, 10.0, 10.0]))
    skew = np.diag([300.0] * 6)
    skew[0, 1], skew[1, 0] = 50.0, -50.0  # non-symmetric but passive: accepted
    assert Target.make(scene.DEFAULT_VALVE_POSE, stiffness=skew).stiffness is not None
    with pytest.raises(ValueError, match="mode"):
        Target.make(scene.DEFAULT_VALVE_POSE, mode="fly")
    with pytest.raises(ValueError, match="q0"):
        ArmConfig(q0=[0, 1])
    with pytest.raises(ValueError, match="valve_pose"):
        ArmCore(valve_pose=[1, 2, 3])
    core = ArmCore()
    with pytest.raises(ValueError, match="Target"):
        core.step(0.0, {"pose": [0] * 7})
