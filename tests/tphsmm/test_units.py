"""Units-free defaults: the same demonstrations in metres and in millimetres give the same
plan up to the scale (control cost, variance floors and tolerances are relative to the data)."""

import numpy as np

from fathom.synthetic import pose_reach
from fathom.tphsmm import TPHSMM, Frame


def _scaled_pose_frames(frames, s):
    out = []
    for fs in frames:
        out.append([Frame(f.A, f.b * np.r_[np.full(3, s), np.zeros(4)]) for f in fs])
    return out


def test_pose_demos_in_metres_and_millimetres_give_the_same_plan():
    demos, frames, _ = pose_reach(8, 200, seed=5)
    s = 1000.0
    demos_mm = [np.c_[d[:, :3] * s, d[:, 3:]] for d in demos]
    frames_mm = _scaled_pose_frames(frames, s)
    m = TPHSMM(n_states=5, seed=0).fit(demos[:6], frames[:6])
    mm = TPHSMM(n_states=5, seed=0).fit(demos_mm[:6], frames_mm[:6])
    for k in (0, 7):
        a = m.reproduce(frames[k], demos[k][0], 200)
        b = mm.reproduce(frames_mm[k], demos_mm[k][0], 200)
        np.testing.assert_array_equal(a.states, b.states)
        np.testing.assert_allclose(b.x[:, :3] / s, a.x[:, :3], atol=1e-6)  # metres: 1 um
        np.testing.assert_allclose(b.x[:, 3:], a.x[:, 3:], atol=1e-6)
        # the feedback gains on position are the same: they act on errors in either unit
        np.testing.assert_allclose(b.stiffness[:, :3, :3], a.stiffness[:, :3, :3], rtol=1e-5)


def test_planar_demos_in_metres_and_millimetres_give_the_same_plan():
    rng = np.random.default_rng(2)
    t = np.clip(np.linspace(0, 1.25, 150), 0, 1)[:, None]  # the last 20 % hold at the goal
    demos, frames = [], []
    for _ in range(5):
        start, goal = rng.normal(0, 0.05, 2), np.array([0.3, 0.1]) + rng.normal(0, 0.05, 2)
        x = start + (goal - start) * (3 * t**2 - 2 * t**3) + np.sin(np.pi * t) * [0.0, 0.08]
        demos.append(x + rng.normal(0, 1e-3, x.shape))
        frames.append([Frame(np.eye(2), start), Frame(np.eye(2), goal)])
    s = 1000.0
    fit = lambda ds, fs: TPHSMM(n_states=4, seed=0).fit(ds[:4], fs[:4])  # noqa: E731
    m = fit(demos, frames)
    mm = fit([d * s for d in demos], [[Frame(f.A, f.b * s) for f in fs] for fs in frames])
    a = m.reproduce(frames[4], demos[4][0], 150)
    b = mm.reproduce([Frame(f.A, f.b * s) for f in frames[4]], demos[4][0] * s, 150)
    np.testing.assert_allclose(b.x / s, a.x, atol=1e-7)
    # and the plan follows the held-out demo in either unit (measured 2.5 cm on this 35 cm
    # motion from 4 demos; a 100x larger r lags: 8 cm)
    assert np.sqrt(np.mean(np.sum((a.x - demos[4]) ** 2, axis=1))) < 0.03
