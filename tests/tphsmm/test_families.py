"""Properties of the fit and the plan on drawn pose tasks (fathom.tphsmm.families), for every
number of states from 3 to 10: no state under the minimum duration in any demo, each training
demo replayed in its own frames ends within 1.5 cm of where it ended, and a plan for new frames
ends within 1 cm of the noise-free reference's end. Every K, three drawn tasks each,
derandomized: the same draws in every run, small enough for CI."""

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fathom.tphsmm import TPHSMM, PlanWarning
from fathom.tphsmm.families import DIAGNOSTIC_SEEDS, REPORT_SEEDS, TUNING_SEEDS, pose_task

FEW = settings(max_examples=3, derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _fit(task, K):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return TPHSMM(n_states=K, max_iter=60).fit(task.demos, task.frames)


@pytest.mark.parametrize("K", range(3, 11))
@FEW
@given(seed=st.integers(10_000, 20_000))
def test_no_collapsed_state_and_own_replays_end_where_the_demos_ended(K, seed):
    task = pose_task(seed, n_test=1)
    m = _fit(task, K)
    diag = m.diagnostic_
    assert diag.floor == max(2, int(0.25 * 200 / K))
    assert np.all(diag.min_occupancy >= diag.floor), (diag.min_occupancy, diag.floor)
    assert diag.collapsed_states() == []
    assert np.all(diag.own_final_error <= 0.015), diag.own_final_error
    # the plan for new frames ends at the noise-free reference's end
    ref, fs = task.test_references[0], task.test_frames[0]
    plan = m.reproduce(fs, ref[0], len(ref))
    assert np.linalg.norm(plan.x[-1, :3] - ref[-1, :3]) <= 0.01
    assert plan.states[-1] == K - 1


def test_the_family_draws_what_it_says():
    a, b = pose_task(3), pose_task(3)
    np.testing.assert_array_equal(a.demos[0], b.demos[0])  # seeded
    assert {pose_task(s).via_frame for s in range(8)} == {"start", "goal"}
    assert len(a.demos) == 6 and a.demos[0].shape == (200, 7) and a.frame_poses.shape == (6, 2, 7)
    # the reference is the demo without its warp, offset and jitter: a few mm to a few cm away
    gap = [np.max(np.linalg.norm(d[:, :3] - r[:, :3], axis=1)) for d, r in zip(a.demos, a.references)]
    assert 0.002 < min(gap) and max(gap) < 0.08
    np.testing.assert_allclose(np.linalg.norm(a.demos[0][:, 3:], axis=1), 1.0, atol=1e-9)
    assert not (set(TUNING_SEEDS) | set(DIAGNOSTIC_SEEDS)) & set(REPORT_SEEDS)
    assert not set(TUNING_SEEDS) & set(DIAGNOSTIC_SEEDS)


def test_plan_length_from_the_durations_and_a_plan_too_short_says_so():
    task = pose_task(TUNING_SEEDS[0], n_test=1)
    m = _fit(task, 5)
    pl = m.planner(task.test_frames[0])
    need = pl.steps_to_end()
    assert need == int(np.ceil(np.sum(m.duration_mean_)))
    assert len(m.reproduce(task.test_frames[0], task.test_references[0][0]).x) == need
    with pytest.warns(PlanWarning, match=r"ends in state \d, not in the task's last state 4.*about \d+ steps"):
        m.reproduce(task.test_frames[0], task.test_references[0][0], n_steps=need // 2)


@pytest.mark.parametrize("case, message", [
    ("few", "too few samples for 10 states"),
    ("frames", "frame"),
    ("nan", "NaN"),
])
def test_bad_input_keeps_its_clear_errors(case, message):
    task = pose_task(TUNING_SEEDS[1], n_test=0)
    demos, frames = list(task.demos), list(task.frames)
    if case == "few":
        demos, frames = [d[:15] for d in demos[:2]], frames[:2]
    elif case == "frames":
        frames = [fs[:1] for fs in frames[:3]] + frames[3:]
    else:
        demos[2] = demos[2].copy()
        demos[2][17, 1] = np.nan
    with pytest.raises(ValueError, match=message):
        TPHSMM(n_states=10).fit(demos, frames)


@pytest.mark.slow
def test_every_k_from_3_to_10_is_within_1_5x_of_the_best_k_on_held_out_seeds():
    """The plan's position RMSE for new frames, median over three report seeds (never tuned on;
    two held-out frame pairs each), for every K in 3..10: the worst K within 1.5x of the best
    (measured 1.26x: K = 3 13.3 mm, best K = 5 10.5 mm; 1.41x with one covariance per path) and
    every K under 1.2x the time-aligned oracle. Over all eight report seeds (`fathom bench
    generalize`, section (d)) the worst is 1.21x (K = 4, 10.7 mm, against K = 6, 8.9 mm; 1.57x
    with one covariance per path); the paper's step-wise reference was 2.49x there."""
    from fathom.tphsmm.references import per_step_product

    tasks = [pose_task(seed, n_test=2) for seed in REPORT_SEEDS[:3]]
    oracle = np.median([np.median([_pos_rmse(per_step_product(t.demos, t.frames, fs), ref)
                                   for fs, ref in zip(t.test_frames, t.test_references)]) for t in tasks])
    rmse = {}
    for K in range(3, 11):
        per_seed = []
        for t in tasks:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                m = TPHSMM(n_states=K).fit(t.demos, t.frames)
            per_seed.append(np.median([_pos_rmse(m.reproduce(fs, ref[0], len(ref), warn=False).x, ref)
                                       for fs, ref in zip(t.test_frames, t.test_references)]))
        rmse[K] = float(np.median(per_seed))
    assert max(rmse.values()) <= 1.5 * min(rmse.values()), rmse
    assert max(rmse.values()) <= 1.2 * oracle, (rmse, oracle)


def _pos_rmse(x, y) -> float:
    return float(np.sqrt(np.mean(np.sum((x[:, :3] - y[:, :3]) ** 2, axis=1))))
