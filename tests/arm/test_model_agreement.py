"""Pinocchio (rov_arm.xml) and MuJoCo (valve_scene.xml) describe the same arm."""

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from fathom import scene


def _random_qs(n, seed):
    rng = np.random.default_rng(seed)
    m = scene.build_mujoco()
    lo, hi = m.jnt_range[:6, 0], m.jnt_range[:6, 1]
    return rng.uniform(lo, hi, size=(n, 6))


@pytest.mark.parametrize("buoyancy", [0.0, {"link2": 0.6, "link4": 0.3, "link6": 1.0}])
def test_jacobian_and_gravity_agree(buoyancy):
    sm = scene.build_scene(scene.DEFAULT_VALVE_POSE, buoyancy)
    m, pm = sm.mj_model, sm.pin_model
    d, pd = mujoco.MjData(m), pm.createData()
    sid = m.site(scene.TOOL_SITE).id
    fid = pm.getFrameId(scene.TOOL_SITE)
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    worst_j = worst_g = worst_x = 0.0
    for q in _random_qs(50, seed=1):
        d.qpos[:6] = q
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        mujoco.mj_jacSite(m, d, jacp, jacr, sid)
        j_mj = np.vstack([jacp[:, :6], jacr[:, :6]])
        g_mj = d.qfrc_bias[:6] - d.qfrc_gravcomp[:6]  # gravcomp is a passive force

        pin.computeJointJacobians(pm, pd, q)
        pin.updateFramePlacements(pm, pd)
        j_pin = pin.getFrameJacobian(pm, pd, fid, pin.LOCAL_WORLD_ALIGNED)
        g_pin = pin.computeGeneralizedGravity(pm, pd, q)

        worst_j = max(worst_j, np.abs(j_mj - j_pin).max())
        worst_g = max(worst_g, np.abs(g_mj - g_pin).max())
        worst_x = max(worst_x, np.abs(d.site_xpos[sid] - pd.oMf[fid].translation).max())
        assert np.abs(d.site_xmat[sid].reshape(3, 3) - pd.oMf[fid].rotation).max() < 1e-9
    assert worst_j <= 1e-9
    assert worst_g <= 1e-9
    assert worst_x <= 1e-9


def test_gravity_is_not_trivial():
    """The comparison above means something: gravity torques are tens of N m, and buoyancy
    changes them."""
    q = np.array([0.3, -0.5, 1.0, 0.2, -0.4, 0.1])
    g0 = pin.computeGeneralizedGravity(scene.build_pinocchio(0.0), scene.build_pinocchio(0.0).createData(), q)
    pm = scene.build_pinocchio(0.5)
    g5 = pin.computeGeneralizedGravity(pm, pm.createData(), q)
    assert np.abs(g0[1]) > 10.0
    np.testing.assert_allclose(g5, 0.5 * g0, atol=1e-12)


def test_valve_pose_is_applied_before_compile():
    pose = np.array([1.4, 0.2, -0.3, 0.9, 0.1, -0.4, 0.1])
    m = scene.build_mujoco(pose)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    b = m.body(scene.VALVE_BODY).id
    np.testing.assert_allclose(d.xpos[b], pose[:3], atol=1e-12)
    q = pose[3:] / np.linalg.norm(pose[3:])
    assert abs(abs(float(d.xquat[b] @ q)) - 1.0) < 1e-12


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match="valve_pose"):
        scene.build_mujoco([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="buoyancy"):
        scene.build_mujoco(scene.DEFAULT_VALVE_POSE, {"nolink": 0.5})
    with pytest.raises(ValueError, match="buoyancy"):
        scene.build_pinocchio(3.0)
