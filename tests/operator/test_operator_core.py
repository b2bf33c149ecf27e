"""The operator stand-in's core: the scripted performance, batched or not, and h_t."""

import numpy as np

from fathom.scenario import load_scenario
from fathom.services.operator.core import OperatorCore
from fathom.services.operator.script import TaskScript
from fathom.tphsmm import TPHSMM
from fathom.tphsmm import quaternion as quat


def _core(keep_pose_log=True):
    sc = load_scenario("mixed-geo")
    model = TPHSMM.load(sc.path(sc.model))
    return OperatorCore(sc.operator, model, sc.scene.operator_valve, robot_valve=np.asarray(sc.scene.robot_valve),
                        keep_pose_log=keep_pose_log)


def test_service_core_keeps_no_pose_log():
    """The service's core runs for hours: it must not log every tick (23 kB/s before)."""
    core = _core(keep_pose_log=False)
    for k in range(500):
        core.step(core.t_start + 0.02 * k)
    assert core.pose_log == []


def test_script_batch_equals_one_at_a_time_and_reaches_the_handle():
    valve = load_scenario("mixed-geo").scene.operator_valve
    for seed in (0, 3, 11):
        s = TaskScript(valve, seed=seed)
        ts = np.linspace(-0.5, s.duration_s + 1.0, 701)
        one = np.array([s.pose(t) for t in ts])
        np.testing.assert_allclose(s.poses(ts), one, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(one[:, 3:], axis=1), 1.0, atol=1e-12)
        # at the end of the reach the hand is on the handle (tremor faded out), then turns 95 deg
        at_grasp = s.pose(s.reach_end_s)
        np.testing.assert_allclose(at_grasp[:3], s.grasp_pose[:3], atol=1e-9)
        turned = quat.angle_between(s.pose(s.duration_s)[3:], at_grasp[3:])
        assert abs(np.degrees(turned) - 95.0) < 1e-6


def test_prefetched_ticks_give_the_same_states():
    a, b = _core(), _core()
    ticks = [a.t_start + 0.02 * k for k in range(300)]
    b.prefetch(ticks)
    sent = 0
    for t in ticks:
        sa, sb = a.step(t).state, b.step(t).state
        assert (sa is None) == (sb is None)  # a tick a hair early is skipped by both
        if sa is not None:
            sent += 1
            np.testing.assert_allclose(sb.pose, sa.pose, atol=1e-12)
            np.testing.assert_allclose(sb.h, sa.h, atol=1e-12)
    assert sent > 250
    # on the way in to the handle h_t is the valve frame's (index 1); during the turn, motion a
    # reach model never saw, it is not (the engine's grasped-frame rule covers that)
    near_handle = min(b.pose_log, key=lambda e: abs(e[0] - (b.t_start + b.script.reach_end_s - 0.3)))
    assert near_handle[2][1] > 0.99


def test_frames_go_every_2_s_and_every_10_s_while_the_engine_maps_them():
    from fathom.wire.messages import EngineStatus

    op = _core(keep_pose_log=False)

    def status(mode):
        return EngineStatus(seq=1, stamp=0.0, mode=mode, model_id="", h=(), link_up=True, link_health="ok", phase=0.0,
                            distance_to_goal=0.0)

    sent = []
    for k in range(int(40 / 0.02)):
        now = k * 0.02
        if 10.0 <= now < 30.0 and k % 25 == 0:
            op.on_engine_status(now, status("mixed"))  # mapping: it holds the frames
        elif now >= 30.0 and k % 25 == 0:
            op.on_engine_status(now, status("hold"))  # e.g. a restarted engine, waiting
        if op.step(now).frames is not None:
            sent.append(round(now, 2))
    before = [t for t in sent if t < 10.0]
    during = [t for t in sent if 12.5 <= t < 30.0]
    after = [t for t in sent if t >= 31.0]
    assert np.allclose(np.diff(before), 2.0) and len(before) == 5
    assert len(during) == 2 and np.allclose(np.diff(during), 10.0)
    assert after and np.allclose(np.diff(after), 2.0) and after[0] <= 32.0
