"""The generalization benchmark's parts: the synthetic pose task, the two references, the
data-folder handling and a small run of each set (the reported figures come from
``fathom bench generalize``, not from here)."""

import numpy as np
import pytest

from fathom.tphsmm import TPHSMM, Frame
from fathom.tphsmm import generalize as g
from fathom.tphsmm.references import TimeGMR, per_step_product


def test_pose_task_is_seeded_and_its_test_frames_are_new():
    a = g.pose_task(4, seed=3)
    b = g.pose_task(4, seed=3)
    for x, y in zip(a[0], b[0]):
        np.testing.assert_array_equal(x, y)
    demos, frames, tests, test_frames = a
    assert len(demos) == 4 and len(tests) == g.N_TEST
    assert all(d.shape == (g.T, 7) for d in demos + tests)
    np.testing.assert_allclose(np.linalg.norm(demos[0][:, 3:], axis=1), 1.0, atol=1e-9)
    starts = np.array([f[0].b[:3] for f in frames + test_frames])
    goals = np.array([f[1].b[:3] for f in frames + test_frames])
    # every demo and test case has frames of its own, ~10 cm apart
    d = np.linalg.norm(starts[:, None] - starts[None], axis=-1)
    assert np.all(d[~np.eye(len(d), dtype=bool)] > 1e-3) and 0.05 < np.median(d) < 0.3
    # the motion starts at the start frame and ends at the offset in the goal frame
    for x, fs in zip(demos, frames):
        assert np.linalg.norm(x[0, :3] - fs[0].b[:3]) < 0.005
        assert np.linalg.norm(fs[1].project(x[-1])[:3] - g.END) < 0.005
    assert not np.allclose(g.pose_task(4, seed=4)[0][0], demos[0])


def test_references_reproduce_demos_that_share_their_frames():
    """With the same frames in every demo both references return (nearly) the mean motion."""
    rng = np.random.default_rng(0)
    t = np.linspace(0, 1, 100)[:, None]
    base = np.c_[np.cos(3 * t), np.sin(2 * t)]
    demos = [base + rng.normal(0, 0.01, base.shape) for _ in range(5)]
    frames = [[Frame(np.eye(2), np.zeros(2)), Frame(np.eye(2), np.ones(2))] for _ in demos]
    mean = np.mean(demos, axis=0)
    oracle = per_step_product(demos, frames, frames[0])
    np.testing.assert_allclose(oracle, mean, atol=1e-6)
    gmr = TimeGMR(n_states=8).fit(demos, frames).predict(frames[0])
    assert np.sqrt(np.mean(np.sum((gmr - mean) ** 2, axis=1))) < 0.02


def test_oracle_follows_the_frames_on_the_pose_task():
    demos, frames, tests, test_frames = g.pose_task(6, seed=1)
    x = per_step_product(demos, frames, test_frames[0])
    e = g._errors(x, tests[0])
    assert e["rmse"] < 0.08 and e["final"] < 0.01 and e["rot_rmse"] < 0.2
    np.testing.assert_allclose(np.linalg.norm(x[:, 3:], axis=1), 1.0, atol=1e-12)


def test_small_synthetic_run_has_one_chain_and_beats_nothing_by_luck():
    r = g.synthetic(seeds=(0,), n_demos=(4,))
    n4 = r["by_n"]["N4"]
    assert n4["same_chain_all_seeds"] is True
    held = n4["held_out"]
    assert set(held) == set(g.METHODS)
    # the TP-HSMM within 1.5x of the oracle on held-out frames, its end on the goal offset
    assert held["tphsmm"]["rmse"] <= 1.5 * held["oracle"]["rmse"]
    assert held["tphsmm"]["final"] < 0.02


def test_letters_skip_with_a_reason_when_the_folder_is_absent(tmp_path, monkeypatch):
    monkeypatch.setenv("FATHOM_SHARED_DATA", str(tmp_path / "nowhere"))
    r = g.letters()
    assert "skipped" in r and "nowhere" in r["skipped"] and "FATHOM_SHARED_DATA" in r["skipped"]


def test_letters_leave_one_out_on_a_few_demos(shared_data, monkeypatch):
    monkeypatch.setenv("FATHOM_SHARED_DATA", str(shared_data))
    pos = np.load(shared_data / "2Dletters_C.npz", allow_pickle=False)["pos"][:5]
    demos = [p for p in pos]
    frames = [[Frame(np.eye(2), x[0]), Frame(np.eye(2), x[-1])] for x in demos]
    r = g._leave_one_out(demos, frames, 5, 0.01)
    assert r["n_demos"] == 5
    spread = np.ptp(pos.reshape(-1, 2), axis=0).max()  # the letter is ~19 units tall
    for m in g.METHODS:
        assert 0 < r[m]["rmse"] < 0.25 * spread


def test_bad_input_is_named():
    demos, frames, _, _ = g.pose_task(4, seed=0)
    singular = [[Frame.from_pose(np.r_[0, 0, 0, 1.0, 0, 0, 0]), (np.zeros((7, 7)), np.zeros(7))]] * 4
    with pytest.raises(ValueError, match="singular"):
        TPHSMM().fit(demos, singular)
    nan = [d.copy() for d in demos]
    nan[2][5, 0] = np.nan
    with pytest.raises(ValueError, match="demo 2 contains NaN"):
        TPHSMM().fit(nan, frames)
    with pytest.raises(ValueError, match="demo 1 has dimension 3, demo 0 has 7"):
        TPHSMM().fit([demos[0], demos[1][:, :3]] + demos[2:], frames)
    with pytest.raises(ValueError, match="frame b contains NaN"):
        Frame(np.eye(2), [np.nan, 0.0])
    with pytest.raises(ValueError, match="too few samples for 50 states"):
        TPHSMM(n_states=50).fit([d[:60] for d in demos], frames)
    with pytest.raises(ValueError, match="too few demonstrations"):
        TPHSMM().fit(demos[:1], frames[:1])
