import numpy as np
import pytest

from fathom.tphsmm import Frame
from fathom.tphsmm import quaternion as quat


def test_quaternion_matrix_is_the_product():
    rng = np.random.default_rng(0)
    for _ in range(20):
        q1, q2 = quat.normalize(rng.normal(size=4)), quat.normalize(rng.normal(size=4))
        np.testing.assert_allclose(quat.matrix(q1) @ q2, quat.mul(q1, q2), atol=1e-15)
        np.testing.assert_allclose(quat.matrix(q1).T @ quat.matrix(q1), np.eye(4), atol=1e-14)


def test_log_exp_round_trip_and_hemisphere():
    rng = np.random.default_rng(1)
    r = rng.normal(size=(50, 3))
    r *= (rng.uniform(0, 1.5, 50) / np.linalg.norm(r, axis=1))[:, None]  # |r| < pi/2: shortest arc
    np.testing.assert_allclose(quat.log(quat.exp(r)), r, atol=1e-12)
    q = quat.exp(r)
    np.testing.assert_allclose(quat.log(-q), quat.log(q), atol=1e-12)  # q and -q: one rotation
    assert np.all(quat.angle_between(q, -q) < 1e-6)


def test_rotation_error_is_axis_angle():
    q = quat.from_axis_angle([0, 0, 1], 0.3)
    err = quat.rotation_error(q, np.array([1.0, 0, 0, 0]))
    np.testing.assert_allclose(err, [0, 0, 0.3], atol=1e-12)


def test_rotation_matrix_round_trip():
    rng = np.random.default_rng(2)
    for _ in range(50):
        q = quat.normalize(rng.normal(size=4))
        back = quat.from_rotation_matrix(quat.to_rotation_matrix(q))
        assert quat.angle_between(q, back) < 1e-7


def test_projection_matches_reference_data_with_non_orthonormal_A(shared_data):
    d = np.load(shared_data / "pbdlib_matlab_Data02_tpgmm.npz", allow_pickle=False)
    x, A, b, xf = d["x"], d["A"], d["b"], d["x_frames"]
    for m in range(x.shape[0]):
        for j in range(A.shape[1]):
            f = Frame(A[m, j], b[m, j])
            np.testing.assert_allclose(f.project(x[m]), xf[m, :, j], rtol=0, atol=1e-12)
            np.testing.assert_allclose(f.to_global(f.project(x[m])), x[m], atol=1e-12)
    # A^T instead of A^-1 would be wrong here: these A are scaled reflections
    assert abs(np.linalg.det(A[0, 1])) < 0.5


def test_per_step_frames_project_each_row():
    rng = np.random.default_rng(3)
    A = np.stack([Frame.planar([0, 0], a).A for a in np.linspace(0, 1, 5)])
    b = rng.normal(size=(5, 2))
    f = Frame(A, b)
    x = rng.normal(size=(5, 2))
    for t in range(5):
        np.testing.assert_allclose(f.project(x)[t], np.linalg.solve(A[t], x[t] - b[t]), atol=1e-14)


def test_pose_frame_gives_relative_orientation():
    q_frame = quat.from_axis_angle([0, 0, 1], 0.5)
    f = Frame.from_pose(np.concatenate([[1.0, 2.0, 3.0], q_frame]))
    q = quat.from_axis_angle([1, 0, 0], 0.2)
    local = f.project(np.concatenate([[1.0, 2.0, 4.0], q]))
    np.testing.assert_allclose(local[3:], quat.mul(quat.conj(q_frame), q), atol=1e-14)
    np.testing.assert_allclose(local[:3], quat.to_rotation_matrix(q_frame).T @ [0, 0, 1.0], atol=1e-14)


@pytest.mark.parametrize(
    "A, b, message",
    [
        (np.zeros((2, 2)), np.zeros(2), "singular"),
        (np.eye(2), np.zeros(3), "frame b"),
        (np.eye(3)[:2], np.zeros(2), "frame A"),
        (np.array([[1.0, np.nan], [0, 1]]), np.zeros(2), "NaN"),
    ],
)
def test_bad_frames_raise_clear_errors(A, b, message):
    with pytest.raises(ValueError, match=message):
        Frame(A, b)
