"""The arm's fast scalar quaternion code agrees with fathom.tphsmm.quaternion (one convention)."""

import numpy as np

from fathom.services.arm import quat as A
from fathom.services.arm.impedance import WrenchLimits, pose_error
from fathom.tphsmm import quaternion as Q


def test_same_conventions_as_the_learning_library():
    rng = np.random.default_rng(0)
    for _ in range(500):
        a, b = Q.normalize(rng.normal(size=4)), Q.normalize(rng.normal(size=4))
        np.testing.assert_allclose(A.quat_mul(a, b), Q.mul(a, b), atol=1e-12)
        np.testing.assert_allclose(A.quat_log(a), Q.log(a), atol=1e-12)
        u = rng.normal(size=3)
        np.testing.assert_allclose(A.quat_exp(u), Q.exp(u), atol=1e-12)
        np.testing.assert_allclose(A.quat_to_matrix(a), Q.to_rotation_matrix(a), atol=1e-12)
        np.testing.assert_allclose(A.quat_from_matrix(Q.to_rotation_matrix(a)), Q.from_rotation_matrix(Q.to_rotation_matrix(a)), atol=1e-12)
        np.testing.assert_allclose(A.rotvec_error(a, b), Q.rotation_error(a, b), atol=1e-12)
        assert abs(A.quat_angle(a, b) - float(Q.angle_between(a, b))) < 1e-7
        # the impedance law's inlined error is the same 2 log(q_hat * conj(q))
        e = pose_error([0, 0, 0], b.tolist(), [0, 0, 0], a.tolist(), WrenchLimits(1, 10, 1, 1))
        np.testing.assert_allclose(e[3:], Q.rotation_error(a, b), atol=1e-12)


def test_pose_compose_and_inverse():
    rng = np.random.default_rng(1)
    a = np.concatenate([rng.normal(size=3), Q.normalize(rng.normal(size=4))])
    b = np.concatenate([rng.normal(size=3), Q.normalize(rng.normal(size=4))])
    ab = A.pose_compose(a, b)
    back = A.pose_compose(A.pose_inverse(a), ab)
    np.testing.assert_allclose(back[:3], b[:3], atol=1e-12)
    assert A.quat_angle(back[3:], b[3:]) < 1e-7
    R = Q.to_rotation_matrix(a[3:]) @ Q.to_rotation_matrix(b[3:])
    np.testing.assert_allclose(Q.to_rotation_matrix(ab[3:]), R, atol=1e-12)
