"""The covariance about each state's path along its phase (segment_path.spread, model file
version 6): what it is, that the plan follows the frame the demos agree in at each phase, and
that version 5 files (one covariance per path) load and plan as before."""

import hashlib
import warnings

import msgpack
import numpy as np
import pytest

from fathom.tphsmm import TPHSMM, segment_path
from fathom.tphsmm.families import TUNING_SEEDS, pose_task
from fathom.tphsmm.model_file import ModelFileError


def test_spread_is_how_far_the_demos_own_paths_lie_from_the_states_path():
    """Demos whose samples lie exactly on paths of their own (a + b s + c s^2, coefficients
    drawn per demo): V is the covariance of those coefficients about the state's path, per
    axis, W the floor alone, and at each phase W + phi(s)^T V phi(s) I is the demos' mean
    variance per axis there, plus the floor."""
    rng = np.random.default_rng(0)
    K, C, D, M, L = 2, 3, 2, 8, 40
    labels = [np.repeat(np.arange(K), L) for _ in range(M)]
    s = segment_path.run_phases(labels[0])
    own = rng.normal(size=(M, K, C, D)) * np.array([1.0, 0.5, 0.2])[None, None, :, None]
    X = np.stack([np.concatenate([segment_path.basis(s[lab == k], C - 1) @ own[m, k] for k in range(K)])
                  for m, lab in enumerate(labels)])  # (M, K L, D)
    X = X.reshape(M * K * L, 1, D)
    coefs = own.mean(axis=0)[:, :, None, :]  # (K, C, P = 1, D): the pooled least-squares path
    pooled, _ = segment_path.fit(X, labels, C - 1, 1e-3, None, np.zeros((K, 1, D)), np.zeros((K, 1, D, D)))
    np.testing.assert_allclose(pooled, coefs, atol=1e-12)
    V, W = segment_path.spread(X, labels, coefs, np.zeros((K, 1, D, D)), 1e-3, None)
    assert V.shape == (K, 1, 1, C, C) and W.shape == (K, 1, D, D)
    for k in range(K):
        dev = own[:, k] - own[:, k].mean(axis=0)  # (M, C, D)
        np.testing.assert_allclose(V[k, 0, 0], np.einsum("mci,mei->ce", dev, dev) / (M * D), atol=1e-12)
        # no sample off its own demo's path: W is the floor (the EM's prior, per sample)
        np.testing.assert_allclose(W[k, 0], np.diag(np.diag(W[k, 0])), atol=1e-15)
        assert np.all(np.diag(W[k, 0]) > 0)
    states = np.repeat(np.arange(K), L)
    G = segment_path.spread_axes(np.eye(D)[None], None)[None].repeat(K, axis=0)  # identity frame
    cov = segment_path.covariances_at(V, G, W, states, s)[:, 0]
    for t in (0, L // 2, L - 1, L, 2 * L - 1):
        pts = X.reshape(M, K * L, D)[:, t]
        extra = cov[t] - W[states[t], 0]
        np.testing.assert_allclose(extra, np.eye(D) * np.trace(np.cov(pts.T, bias=True)) / D, atol=1e-12)
    # in a frame turned and scaled, the block's identity maps as a covariance: A A^T
    A = np.array([[[0.0, -2.0], [2.0, 0.0]]])
    np.testing.assert_allclose(segment_path.spread_axes(A, None)[0, 0], A[0] @ A[0].T)


def _fits(seed: int, K: int):
    task = pose_task(seed, n_test=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return (task, TPHSMM(n_states=K).fit(task.demos, task.frames),
                TPHSMM(n_states=K, path_spread=False).fit(task.demos, task.frames))


def test_three_states_plan_from_where_the_demos_start():
    """With three states the first state runs from the start to near the via point: the demos
    agree in the start frame at its start and one covariance for the whole segment let the goal
    frame pull the reference away (tuning seeds 0-4, K = 3: the reference's first 10 steps
    40 mm from the noise-free motion with one covariance, median over seeds 0-24). With the
    spread along the phase the reference starts where the start frame says."""
    near, far = [], []
    for seed in TUNING_SEEDS:
        task, m, m0 = _fits(seed, 3)
        fs, ref = task.test_frames[0], task.test_references[0]
        for model, out in ((m, near), (m0, far)):
            pl = model.planner(fs)
            states = pl._chain_states(len(ref), None, 1.0)
            r, _ = pl.path_reference(states, pl._phases(states, None, 1.0))
            out.append(np.sqrt(np.mean(np.sum((r[:10, :3] - ref[:10, :3]) ** 2, axis=1))))
    assert np.median(near) < 0.5 * np.median(far), (near, far)
    assert np.median(near) < 0.015, near


def test_version_6_files_keep_the_spread_and_version_5_files_plan_as_before():
    task, m, m0 = _fits(TUNING_SEEDS[0], 4)
    fs, x0 = task.test_frames[0], task.test_references[0][0]
    assert m.path_spread and m.path_spread_.shape == (4, 2, 2, 3, 3) and m0.path_spread_ is None
    back = TPHSMM.from_bytes(m.to_bytes())
    np.testing.assert_array_equal(back.path_spread_, m.path_spread_)
    np.testing.assert_array_equal(back.reproduce(fs, x0, 200).x, m.reproduce(fs, x0, 200).x)
    # the spread changes the plan; without it (path_spread=False) the states' paths are planned
    # as version 5 did
    assert np.max(np.abs(m.reproduce(fs, x0, 200).x - m0.reproduce(fs, x0, 200).x)) > 1e-3
    doc = msgpack.unpackb(m0.to_bytes(), raw=False)
    assert doc["version"] == 6 and "path_spread" not in doc["arrays"]
    doc["version"] = 5
    del doc["metadata"]["hyperparameters"]["path_spread"]
    old = msgpack.packb(doc, use_bin_type=True)
    v5 = TPHSMM.from_bytes(old)
    assert v5.path_spread is False and v5.path_spread_ is None
    assert v5.to_bytes() == old and v5.model_id == hashlib.sha256(old).hexdigest()
    np.testing.assert_array_equal(v5.reproduce(fs, x0, 200).x, m0.reproduce(fs, x0, 200).x)
    cont = dict(observed=task.demos[0][:40], warn=False)
    np.testing.assert_array_equal(v5.planner(fs).plan(task.demos[0][40], 100, **cont).x,
                                  m0.planner(fs).plan(task.demos[0][40], 100, **cont).x)


@pytest.mark.parametrize("case, message", [
    ("shape", "must be"),
    ("negative", "not symmetric positive semi-definite"),
    ("asymmetric", "not symmetric positive semi-definite"),
    ("no paths", "without 'path_coefficients'"),
])
def test_a_bad_spread_in_a_file_is_refused(case, message):
    _, m, _ = _fits(TUNING_SEEDS[1], 3)
    doc = msgpack.unpackb(m.to_bytes(), raw=False)
    S = np.array(m.path_spread_)
    if case == "shape":
        S = S[:, :, :1]
    elif case == "negative":
        S[1, 0, 0] -= np.eye(3) * np.abs(S[1, 0, 0]).max()
    elif case == "asymmetric":
        S[0, 1, 1, 0, 2] += 1.0
    if case == "no paths":
        del doc["arrays"]["path_coefficients"], doc["arrays"]["path_covariances"]
    else:
        doc["arrays"]["path_spread"] = {"dtype": "<f8", "shape": list(S.shape),
                                        "data": np.ascontiguousarray(S, dtype="<f8").tobytes()}
    with pytest.raises(ModelFileError, match=message):
        TPHSMM.from_bytes(msgpack.packb(doc, use_bin_type=True))


def test_path_spread_must_be_a_bool():
    with pytest.raises(ValueError, match="path_spread must be True or False"):
        TPHSMM(n_states=3, path_spread=1)
