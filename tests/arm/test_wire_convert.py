"""Core types <-> wire messages, through the real codec."""

import numpy as np
import pytest

from fathom import scene
from fathom.services.arm.core import ArmCore, Target
from fathom.services.arm.wire_convert import frames_to_wire, state_to_wire, target_from_wire, target_to_wire
from fathom.wire import codec
from fathom.wire.messages import ArmState, ArmTarget, PerceivedFrames


def test_target_round_trip_keeps_gains_and_zero_means_default():
    K = np.diag([500.0, 600.0, 700.0, 20.0, 30.0, 40.0])
    K[0, 4] = 3.0  # an off-diagonal LQT coupling survives
    t = Target.make(scene.grasp_pose(scene.DEFAULT_VALVE_POSE), twist=[0.1, 0, 0, 0, 0, 0.2], stiffness=K, damping=np.eye(6) * 50, mode="autonomous")
    back = target_from_wire(codec.decode(codec.encode(target_to_wire(t, 7, 1.5)), ArmTarget))
    np.testing.assert_allclose(back.stiffness, K, rtol=1e-6)  # float32 on the wire
    np.testing.assert_allclose(back.pose, t.pose, atol=1e-6)
    assert back.mode == "autonomous"
    plain = target_from_wire(codec.decode(codec.encode(target_to_wire(Target.make(t.pose), 8, 1.6)), ArmTarget))
    assert plain.stiffness is None and plain.damping is None  # -> the arm's configured compliance


def test_state_and_frames_encode():
    core = ArmCore(frame_noise_pos_std=0.01, seed=2)
    out = core.step(0.0)
    st = codec.decode(codec.encode(state_to_wire(out, 1, 2.0)), ArmState)
    np.testing.assert_allclose(st.q, out.q, atol=1e-6)
    np.testing.assert_allclose(st.tool_pose, out.tool_pose, atol=1e-6)
    assert st.grasped is False and st.valve_angle == pytest.approx(0.0)
    names, poses = core.perceived_frames()
    fr = codec.decode(codec.encode(frames_to_wire(names, poses, 3, 2.0)), PerceivedFrames)
    assert fr.names == ["base", "valve"]
    np.testing.assert_allclose(np.asarray(fr.poses), poses, atol=1e-9)
