"""The arm uses fathom.tphsmm.quaternion throughout; the impedance law's compiled pose error is
the same 2 log(q_hat * conj(q)), and poses compose and invert."""

import numpy as np

from fathom.services.arm.impedance import WrenchLimits, pose_error
from fathom.tphsmm import quaternion as Q


def test_compiled_rotation_error_is_the_library_one():
    rng = np.random.default_rng(0)
    for _ in range(500):
        a, b = Q.normalize(rng.normal(size=4)), Q.normalize(rng.normal(size=4))
        e = pose_error([0, 0, 0], b.tolist(), [0, 0, 0], a.tolist(), WrenchLimits(1, 10, 1, 1))
        np.testing.assert_allclose(e[3:], Q.rotation_error(a, b), atol=1e-12)
        # a sign flip of either quaternion is the same rotation, hence the same error
        e2 = pose_error([0, 0, 0], (-b).tolist(), [0, 0, 0], a.tolist(), WrenchLimits(1, 10, 1, 1))
        np.testing.assert_allclose(e2, e, atol=1e-12)


def test_pose_compose_and_inverse():
    rng = np.random.default_rng(1)
    a = np.concatenate([rng.normal(size=3), Q.normalize(rng.normal(size=4))])
    b = np.concatenate([rng.normal(size=3), Q.normalize(rng.normal(size=4))])
    ab = Q.pose_compose(a, b)
    back = Q.pose_compose(Q.pose_inverse(a), ab)
    np.testing.assert_allclose(back[:3], b[:3], atol=1e-12)
    assert Q.angle_between(back[3:], b[3:]) < 1e-7
    R = Q.to_rotation_matrix(a[3:]) @ Q.to_rotation_matrix(b[3:])
    np.testing.assert_allclose(Q.to_rotation_matrix(ab[3:]), R, atol=1e-12)
    np.testing.assert_allclose(Q.pose_compose(a, Q.pose_inverse(a)), [0, 0, 0, 1, 0, 0, 0], atol=1e-12)
