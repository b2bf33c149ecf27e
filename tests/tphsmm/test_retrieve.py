"""The per-step retrieval (Planner.activations / Planner.retrieve): the mixture of the states'
Gaussians in new frames over their activations, from the demonstrated timings or from the
HSMM's forward variable, as it is or tracked by the finite-horizon LQT."""

import warnings

import numpy as np
import pytest

from fathom.tphsmm import TPHSMM, hsmm
from fathom.tphsmm.references import TimeGMR, per_step_product
from test_expected import _rmse, paced_arcs, paced_arcs_held_out


@pytest.fixture(scope="module")
def arcs():
    demos, frames = paced_arcs(8, seed=5)
    return demos, frames, TPHSMM(n_states=8).fit(demos[:7], frames[:7])


def test_timing_activations_count_the_demos_in_each_state(arcs):
    demos, frames, m = arcs
    h = m.planner(frames[7]).activations(150)
    assert h.shape == (150, 8)
    np.testing.assert_allclose(h.sum(axis=1), 1.0, atol=1e-12)
    np.testing.assert_array_equal(h[0], np.eye(8)[0])  # every demo starts in the first state
    assert h[-1, -1] == 1.0  # and ends in the last
    # each entry a multiple of 1/7 (seven training demos), state k's occupancy = what the
    # demos' entry fractions say
    np.testing.assert_allclose(h * 7, np.round(h * 7), atol=1e-9)
    entries = np.round(m.entry_fractions_ * 150)
    for k in range(7):
        inside = [(np.arange(150) >= e[k]) & (np.arange(150) < e[k + 1]) for e in entries]
        np.testing.assert_allclose(h[:, k], np.mean(inside, axis=0), atol=1e-12)


def test_duration_activations_are_the_generative_forward_variable(arcs):
    demos, frames, m = arcs
    h = m.planner(frames[7]).activations(150, source="durations")
    ref = hsmm.forward(m.transitions_, m.duration_pmf_, 150, initial=m.initial_).alpha
    np.testing.assert_allclose(h, ref, atol=1e-9)
    with pytest.raises(ValueError, match="source"):
        m.planner(frames[7]).activations(150, source="nope")
    with pytest.raises(ValueError, match="n_steps"):
        m.planner(frames[7]).activations(0)


def test_retrieve_is_the_mixture_of_the_states_and_tracking_starts_at_x0(arcs):
    demos, frames, m = arcs
    pl = m.planner(frames[7])
    h = pl.activations(150)
    x, sigma = pl.retrieve(150)
    np.testing.assert_allclose(x, h @ pl.mu, atol=1e-12)
    assert sigma.shape == (150, 2, 2) and np.all(np.linalg.eigvalsh(sigma) > 0)
    # the covariance holds the states' own spread and the spread of their means
    t = 60
    dev = pl.mu - x[t]
    np.testing.assert_allclose(sigma[t], np.einsum("k,kij->ij", h[t], pl.sigma) + np.einsum("k,ki,kj->ij", h[t], dev, dev), atol=1e-12)
    x0 = demos[7][0]
    xt, _ = pl.retrieve(150, x0=x0)
    np.testing.assert_allclose(xt[0], x0, atol=1e-12)
    assert _rmse(xt, x) < 0.1  # tracking follows the mixture it tracks
    np.testing.assert_allclose(m.retrieve(frames[7], 150)[0], x)  # the model's shortcut


def test_retrieve_on_paced_arcs_held_out():
    """Leave-one-out on the ten paced arcs of the expected motion's test (K = 8): the mixture over
    the demonstrated timings is level with GMR (5 components) and within 7 % of the time-aligned
    oracle (measured: 0.222 vs GMR 0.221, oracle 0.208; on these smooth arcs the sharp plan,
    which ends on the demos' end Gaussian and follows the states' paths, 0.195, is better still:
    a mixture of 8 constant states blurs an arc more than it averages paces)."""
    rows = []
    for m, d, f, fk, y in paced_arcs_held_out():
        rows.append([_rmse(m.retrieve(fk, len(y))[0], y), _rmse(TimeGMR(5).fit(d, f).predict(fk, len(y)), y),
                     _rmse(per_step_product(d, f, fk), y), _rmse(m.reproduce(fk, y[0], len(y)).x, y)])
    mix, gmr, oracle, plan = np.median(rows, axis=0)
    assert mix == pytest.approx(0.222, abs=0.005) and plan == pytest.approx(0.195, abs=0.005)
    assert mix <= 1.01 * gmr and mix <= 1.07 * oracle


def test_retrieve_on_poses_keeps_unit_quaternions():
    from fathom.tphsmm.generalize import pose_task

    demos, frames, tests, test_frames = pose_task(4, seed=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = TPHSMM(n_states=5).fit(demos, frames)
    x, sigma = m.retrieve(test_frames[0], 200)
    assert x.shape == (200, 7) and sigma.shape == (200, 7, 7)
    np.testing.assert_allclose(np.linalg.norm(x[:, 3:], axis=1), 1.0, atol=1e-12)
    xt, _ = m.retrieve(test_frames[0], 200, x0=tests[0][0])
    np.testing.assert_allclose(np.linalg.norm(xt[:, 3:], axis=1), 1.0, atol=1e-12)
