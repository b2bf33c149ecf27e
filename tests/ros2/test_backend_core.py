"""The ROS 2 backend's core without Zenoh: inverse kinematics on the arm's model, the step bound,
the joint limits, the hold when joint states stop (time injected)."""

import numpy as np
import pytest

from fathom.ros2.inbound import JointReading
from fathom import scene
from fathom.services.arm.core import ArmCore
from fathom.services.ros2.backend import BackendCore
from fathom.wire.messages import ArmTarget


@pytest.fixture(scope="module")
def arm():
    return ArmCore()


def _core(arm, max_step=0.05, timeout=0.5):
    rng = arm.mj_model.jnt_range[:6]
    return BackendCore(lambda q: arm.kinematics(np.asarray(q, dtype=float))[:2], rng[:, 0], rng[:, 1], max_step, timeout)


def _reading(q):
    return JointReading(0.0, np.asarray(q, dtype=float), np.zeros(6), np.zeros(6), {})


def test_commands_walk_the_model_to_the_target_within_the_step_bound(arm):
    core = _core(arm)
    q = np.asarray(arm.config.q0, dtype=float)
    goal = scene.grasp_pose(np.asarray(arm.config.valve_pose))
    core.on_target(ArmTarget(seq=1, stamp=0.0, pose=goal, stiffness=[0.0] * 36, damping=[0.0] * 36, mode="mixed"))
    t = 0.0
    for _ in range(400):  # an ideal position controller: the arm is where it was commanded
        core.on_joint_state(t, _reading(q))
        q_new = core.command(t)
        assert np.max(np.abs(q_new - q)) <= 0.05 + 1e-12
        q = q_new
        t += 0.01
    pose = arm.kinematics(q)[0]
    assert np.linalg.norm(np.asarray(pose[:3]) - goal[:3]) < 1e-4


def test_a_state_with_the_tool_pose_and_twist_of_the_model(arm):
    core = _core(arm)
    q = np.asarray(arm.config.q0, dtype=float)
    st = core.on_joint_state(0.0, JointReading(0.0, q, np.full(6, 0.1), np.ones(6), {"grasp": 1.0, "valve_hinge": 0.3}))
    pose, J, _ = arm.kinematics(q)
    np.testing.assert_allclose(st.tool_pose, pose, atol=1e-12)
    np.testing.assert_allclose(st.tool_twist, J @ np.full(6, 0.1), atol=1e-12)
    assert st.grasped and st.valve_angle == pytest.approx(0.3)


def test_no_command_without_a_fresh_joint_state(arm):
    core = _core(arm, timeout=0.5)
    core.on_target(ArmTarget(seq=1, stamp=0.0, pose=scene.grasp_pose(np.asarray(arm.config.valve_pose)),
                             stiffness=[0.0] * 36, damping=[0.0] * 36, mode="mixed"))
    assert core.command(0.0) is None  # never heard
    core.on_joint_state(1.0, _reading(arm.config.q0))
    assert core.command(1.4) is not None
    assert core.command(1.6) is None  # silent for longer than the timeout: hold
