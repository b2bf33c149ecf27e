import numpy as np
import pytest

from fathom.tphsmm import hsmm


def _small_model(K=2, d_max=4, seed=0):
    rng = np.random.default_rng(seed)
    a = rng.uniform(0.2, 1.0, (K, K))
    np.fill_diagonal(a, 0.0)
    a /= a.sum(axis=1, keepdims=True)
    pmf = rng.uniform(0.1, 1.0, (K, d_max))
    pmf /= pmf.sum(axis=1, keepdims=True)
    init = rng.uniform(0.1, 1.0, K)
    init /= init.sum()
    return a, pmf, init


def _brute_force_filter(a, pmf, init, obs, t):
    """P(state at step t | obs 1..t) and P(obs 1..t) by enumerating every segmentation."""
    K, d_max = pmf.shape
    occupancy = np.zeros(K)
    total = 0.0

    def walk(start, prev, weight):
        nonlocal total
        for i in range(K):
            w_i = init[i] if prev is None else a[prev, i]
            for d in range(1, d_max + 1):
                end = start + d  # exclusive
                w = weight * w_i * pmf[i, d - 1] * np.prod(obs[start : min(end, t + 1), i])
                if w == 0.0:
                    continue
                if end > t:  # this segment covers step t
                    occupancy[i] += w
                    total += w
                else:
                    walk(end, i, w)

    walk(0, None, 1.0)
    return occupancy / total, total


def test_forward_equals_brute_force_on_a_small_case():
    a, pmf, init = _small_model()
    rng = np.random.default_rng(5)
    T = 7
    obs = rng.uniform(0.05, 1.0, (T, 2))
    res = hsmm.forward(a, pmf, T, initial=init, log_obs=np.log(obs))
    for t in range(T):
        occ, lik_t = _brute_force_filter(a, pmf, init, obs, t)
        np.testing.assert_allclose(res.alpha[t], occ, atol=1e-12)
    _, lik = _brute_force_filter(a, pmf, init, obs, T - 1)
    np.testing.assert_allclose(res.log_likelihood, np.log(lik), atol=1e-10)


def test_segment_end_variable_matches_eq20_naive():
    a, pmf, init = _small_model(K=3, d_max=5, seed=2)
    rng = np.random.default_rng(6)
    obs = rng.uniform(0.05, 1.0, (12, 3))
    naive = hsmm.forward_naive(a, pmf, init, obs)  # Eq. 20 literally
    res = hsmm.forward(a, pmf, 12, initial=init, log_obs=np.log(obs))
    # same quantity up to the per-step normalisation
    for t in range(12):
        np.testing.assert_allclose(res.segment_end[t] / res.segment_end[t].sum(), naive[t] / naive[t].sum(), atol=1e-12)


def test_forward_is_normalised_and_does_not_underflow_at_T2000():
    K, d_max, T = 5, 300, 2000
    counts = np.diag(np.ones(K - 1), 1) * 3
    a = hsmm.transition_matrix(counts)
    pmf = hsmm.duration_pmf(np.full(K, 120.0), np.full(K, 400.0), d_max)
    init = np.eye(K)[0]
    rng = np.random.default_rng(0)
    log_obs = rng.normal(-40.0, 10.0, (T, K))  # raw densities as small as e^-80
    res = hsmm.forward(a, pmf, T, initial=init, log_obs=log_obs)
    assert np.all(np.isfinite(res.alpha))
    np.testing.assert_allclose(res.alpha.sum(axis=1), 1.0, atol=1e-12)
    assert np.isfinite(res.log_likelihood) and res.log_likelihood < -1e4
    gen = hsmm.forward(a, pmf, T, initial=init)
    np.testing.assert_allclose(gen.alpha.sum(axis=1), 1.0, atol=1e-12)
    assert gen.states[0] == 0 and gen.states[-1] == K - 1  # the terminal state keeps the mass


def test_generative_states_follow_the_durations():
    counts = np.array([[0, 4, 0], [0, 0, 4], [0, 0, 0]], dtype=float)
    a = hsmm.transition_matrix(counts)
    np.testing.assert_allclose(a[2], [0, 0, 1])  # task end: stays
    pmf = hsmm.duration_pmf(np.array([30.0, 50.0, 20.0]), np.array([4.0, 4.0, 4.0]), 100)
    res = hsmm.forward(a, pmf, 150, initial=np.array([1.0, 0, 0]))
    switches = np.flatnonzero(np.diff(res.states)) + 1
    np.testing.assert_allclose(switches, [30, 80], atol=1)


def test_segments_merge_flicker_and_stats_are_incremental():
    labels = np.array([0] * 10 + [1] + [0] * 5 + [1] * 20 + [2] * 15)
    assert hsmm.segments(labels) == [(0, 16), (1, 20), (2, 15)]
    stats = hsmm.TemporalStats.empty(3)
    stats = stats.add_demo(labels)
    stats = stats.add_demo(np.array([0] * 12 + [2] * 30))
    np.testing.assert_allclose(stats.transition_counts, [[0, 1, 1], [0, 0, 1], [0, 0, 0]])
    np.testing.assert_allclose(stats.initial_counts, [2, 0, 0])
    np.testing.assert_allclose(stats.durations.mean, [14.0, 20.0, 22.5])
    np.testing.assert_allclose(stats.durations.variance(1e-9), [8.0, 1e-9, 112.5])


def test_forward_filter_online_equals_the_batch_pass_across_buffer_reuse():
    a, pmf, init = _small_model(K=3, d_max=6, seed=4)
    rng = np.random.default_rng(9)
    T = 700  # beyond the filter's spare buffer, so the window is moved back several times
    log_obs = np.log(rng.uniform(1e-3, 1.0, (T, 3)))
    batch = hsmm.forward(a, pmf, T, initial=init, log_obs=log_obs)
    f = hsmm.ForwardFilter(a, pmf, init)
    for t in range(T):
        alpha = f.update(log_obs[t])
        if t in (0, 1, 5, 300, T - 1):
            np.testing.assert_allclose(alpha, batch.alpha[t], atol=1e-13)
            np.testing.assert_allclose(f.segment_end, batch.segment_end[t], atol=1e-13)
    res = f.result()
    np.testing.assert_allclose(res.joint, batch.joint, atol=1e-13)
    assert res.log_likelihood == pytest.approx(batch.log_likelihood, rel=1e-12)
    assert f.n == T
    # continuing a batch pass over the first 250 steps gives the same end state
    g = hsmm.ForwardFilter(a, pmf, init, start=hsmm.forward(a, pmf, 250, initial=init, log_obs=log_obs[:250]))
    for t in range(250, T):
        g.update(log_obs[t])
    np.testing.assert_allclose(g.result().joint, batch.joint, atol=1e-13)
    assert g.result().log_likelihood == pytest.approx(batch.log_likelihood, rel=1e-12)


def test_forward_filter_refuses_what_it_cannot_use():
    a, pmf, init = _small_model()
    f = hsmm.ForwardFilter(a, pmf, init)
    with pytest.raises(ValueError, match="no observation"):
        f.result()
    with pytest.raises(ValueError, match="impossible"):
        f.update(np.array([np.nan, np.nan]))
