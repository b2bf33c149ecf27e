"""The arm core's float fast path against plain numpy re-derivations of the same formulas."""

import math

import numpy as np
import pinocchio as pin
import pytest

from fathom import scene
from fathom.services.arm.core import ArmCore, Target
from fathom.tphsmm.quaternion import conj as quat_conj
from fathom.tphsmm.quaternion import from_axis_angle as quat_about_axis
from fathom.tphsmm.quaternion import log as quat_log
from fathom.tphsmm.quaternion import mul as quat_mul


def test_handle_pose_is_valve_times_turn_times_grasp():
    core = ArmCore()
    V = core.valve_pose
    for angle in np.linspace(-0.3, 2.0, 17):
        expected_q = quat_mul(quat_mul(V[3:], quat_about_axis([0, 0, 1], angle)), scene.GRASP_IN_VALVE[3:])
        p, q = core._handle_lists_at(float(angle))
        np.testing.assert_allclose(p, V[:3], atol=0.0)
        np.testing.assert_allclose(q, expected_q, atol=1e-15)


def test_step_measures_the_handle_error_at_the_valve_angle():
    core = ArmCore(grasp="off")
    core.mj_data.qpos[core._valve_qadr] = 0.5  # the valve turned; the tool still at the closed-valve grasp
    tgt = Target.make(scene.grasp_pose(core.valve_pose, -0.6), mode="autonomous")  # turn the tool the other way
    rot_errors = []
    for k in range(400):
        out = core.step(k * core.dt, tgt)
        expected = scene.grasp_pose(core.valve_pose, out.valve_angle)
        assert out.handle_pos_error == pytest.approx(np.linalg.norm(expected[:3] - out.tool_pose[:3]), abs=1e-14)
        cos_half = min(1.0, abs(float(expected[3:] @ out.tool_pose[3:])))
        assert out.handle_rot_error == pytest.approx(2.0 * math.acos(cos_half), abs=1e-7)
        rot_errors.append(out.handle_rot_error)
    assert rot_errors[0] == pytest.approx(0.5, abs=0.01) and rot_errors[-1] > 0.7  # the check saw the tool turn away


def _clamp_reference(p, lo, hi, c, r):
    p = np.minimum(np.maximum(p, lo), hi)
    d = p - c
    n = np.linalg.norm(d)
    if n > r[1]:
        return c + d * (r[1] / n)
    if r[0] > n > 1e-9:
        return c + d * (r[0] / n)
    return p


def test_workspace_clamp_matches_box_then_shell():
    core = ArmCore()
    c = core.config
    lo, hi, ctr, rad = (np.asarray(v, float) for v in (c.workspace_min, c.workspace_max, c.workspace_center, c.workspace_radius))
    rng = np.random.default_rng(7)
    points = np.vstack([rng.uniform(-3, 3, size=(200, 3)), ctr + rng.normal(scale=0.1, size=(50, 3))])
    for p in points:
        np.testing.assert_allclose(core._clamp_workspace(p.tolist()), _clamp_reference(p, lo, hi, ctr, rad), atol=1e-14)


def _expected_tau(core, out, ref_p, ref_q, ref_tw, K, D):
    """Eqs. 8-10 with numpy on the state the step measured (out.q, out.dq)."""
    c = core.config
    pm, pd = core.pin_model, core.pin_data
    g = pin.computeGeneralizedGravity(pm, pd, out.q)
    J = pin.computeFrameJacobian(pm, pd, out.q, core._fid, pin.LOCAL_WORLD_ALIGNED)
    x = out.tool_pose
    e_p = ref_p - x[:3]
    e_p *= min(1.0, c.max_pos_error / max(np.linalg.norm(e_p), 1e-300))
    dq_rel = quat_mul(ref_q, quat_conj(x[3:]))
    e_o = 2.0 * quat_log(dq_rel if dq_rel[0] >= 0 else -dq_rel)
    e_o *= min(1.0, c.max_rot_error / max(np.linalg.norm(e_o), 1e-300))
    f = K @ np.concatenate([e_p, e_o]) + D @ (ref_tw - J @ out.dq)
    f[:3] *= min(1.0, c.max_force / max(np.linalg.norm(f[:3]), 1e-300))
    f[3:] *= min(1.0, c.max_moment / max(np.linalg.norm(f[3:]), 1e-300))
    tau = J.T @ f + g
    qd_max = np.asarray(c.joint_velocity_limit)
    tau -= c.velocity_limit_gain * (out.dq - np.clip(out.dq, -qd_max, qd_max))
    tau_max = np.minimum(c.torque_limit, core.mj_model.actuator_ctrlrange[:6, 1])
    return np.clip(tau, -tau_max, tau_max), J @ out.dq


def test_step_applies_the_impedance_torque_with_its_limits():
    core = ArmCore()
    rng = np.random.default_rng(11)
    A, B = rng.normal(size=(6, 6)), rng.normal(size=(6, 6))
    K, D = A @ A.T * 40 + np.eye(6) * 200, B @ B.T * 4 + np.eye(6) * 20
    start = core.kinematics(core.mj_data.qpos[:6].copy())[0]
    goal = scene.grasp_pose(core.valve_pose)
    twist = np.array([0.05, -0.02, 0.01, 0.0, 0.1, -0.05])
    clamped_steps = braked_steps = 0
    for k in range(600):
        s = min(1.0, k / 300)
        pose = np.concatenate([(1 - s) * np.asarray(start[:3]) + s * goal[:3], goal[3:]])
        tgt = Target.make(pose, twist=twist, stiffness=K * (1 + 20 * (k > 450)), damping=D, mode="autonomous")
        out = core.step(k * core.dt, tgt)
        ref_p = core._ref[0][:3].copy()  # the workspace-clamped target position (clamp tested above)
        expected, tw = _expected_tau(core, out, ref_p, pose[3:], twist, tgt.stiffness, D)
        np.testing.assert_allclose(out.tau, expected, rtol=1e-11, atol=1e-9)
        np.testing.assert_allclose(out.tool_twist, tw, atol=1e-12)
        tau_max = np.minimum(core.config.torque_limit, core.mj_model.actuator_ctrlrange[:6, 1])
        clamped_steps += bool(np.any(np.abs(out.tau) >= tau_max - 1e-12))
        braked_steps += bool(np.any(np.abs(out.dq) > np.asarray(core.config.joint_velocity_limit)))
    assert clamped_steps > 0, "the run never reached a torque limit: the clamp went untested"
    assert braked_steps > 0, "the run never exceeded a speed limit: the brake went untested"


def test_step_outputs_are_fresh_arrays():
    core = ArmCore()
    tgt = Target.make(scene.grasp_pose(core.valve_pose), mode="autonomous")
    a = core.step(0.0, tgt)
    kept = {name: getattr(a, name).copy() for name in ("q", "dq", "tool_pose", "tool_twist", "tau")}
    b = core.step(core.dt, None)
    for name, value in kept.items():
        np.testing.assert_array_equal(getattr(a, name), value, err_msg=f"{name} changed under the caller")
        assert not np.shares_memory(getattr(a, name), getattr(b, name)), name
    assert not np.shares_memory(a.q, core.mj_data.qpos) and not np.shares_memory(a.tau, core.mj_data.ctrl)
    assert math.isclose(float(np.linalg.norm(a.tool_pose[3:])), 1.0, abs_tol=1e-12) and a.tool_pose[3] >= 0.0


if __name__ == "__main__":  # pragma: no cover
    pytest.main([__file__, "-q"])
