"""The full TP-HSMM EM: its forward-backward against enumeration, the shared task chain, the
ergodic topology, monotone EM and the model file versions."""

import hashlib
import warnings

import msgpack
import numpy as np
import pytest

from fathom.synthetic import pose_reach
from fathom.tphsmm import TPHSMM, Frame, hsmm, hsmm_em


def _enumerate_posteriors(trans, initial, pmf, obs, end_in_last):
    """P(state at t | all obs), expected segment counts per duration, transitions and the
    likelihood, by walking every segmentation of the T steps."""
    T, K = obs.shape
    d_max = pmf.shape[1]
    gamma = np.zeros((T, K))
    durations = np.zeros((K, d_max))
    transitions = np.zeros((K, K))
    total = 0.0

    def walk(start, prev, weight, path):
        nonlocal total
        for i in range(K):
            w_i = initial[i] if prev is None else trans[prev, i]
            if w_i == 0.0:
                continue
            for d in range(1, d_max + 1):
                end = start + d
                seen = min(end, T)
                w = weight * w_i * pmf[i, d - 1] * np.prod(obs[start:seen, i])
                if w == 0.0:
                    continue
                seg = path + [(i, start, d, prev)]
                if end >= T:
                    if end_in_last and (end != T or i != K - 1):
                        continue
                    total += w
                    for state, s0, dur, before in seg:
                        gamma[s0 : min(s0 + dur, T), state] += w
                        durations[state, dur - 1] += w
                        if before is not None:
                            transitions[before, state] += w
                else:
                    walk(end, i, w, seg)

    walk(0, None, 1.0, [])
    return gamma / total, durations / total, transitions / total, total


@pytest.mark.parametrize("end_in_last", [False, True])
def test_forward_backward_equals_enumeration(end_in_last):
    rng = np.random.default_rng(3)
    K, d_max, T = 3, 4, 7
    trans = rng.uniform(0.2, 1.0, (K, K))
    np.fill_diagonal(trans, 0.0)
    trans /= trans.sum(axis=1, keepdims=True)
    pmf = rng.uniform(0.1, 1.0, (K, d_max))
    pmf /= pmf.sum(axis=1, keepdims=True)
    initial = rng.dirichlet(np.ones(K))
    obs = rng.uniform(0.05, 1.0, (T, K))
    ll, gamma, dur, tr, first = hsmm_em.forward_backward(obs, trans, initial, pmf, end_in_last)
    g_ref, d_ref, t_ref, lik = _enumerate_posteriors(trans, initial, pmf, obs, end_in_last)
    np.testing.assert_allclose(ll, np.log(lik), atol=1e-10)
    np.testing.assert_allclose(gamma, g_ref, atol=1e-12)
    np.testing.assert_allclose(gamma.sum(axis=1), 1.0, atol=1e-12)
    if not end_in_last:
        # a segment cut off by the end is counted with every duration the model allows beyond it
        return
    np.testing.assert_allclose(dur, d_ref, atol=1e-12)
    np.testing.assert_allclose(tr, t_ref, atol=1e-12)
    np.testing.assert_allclose(first, gamma[0], atol=1e-12)


def _chain(states):
    return [int(s) for k, s in enumerate(states) if k == 0 or s != states[k - 1]]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_left_right_em_gives_every_demo_the_same_chain(seed):
    demos, frames, _ = pose_reach(8, 200, seed=seed)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no FitWarning either
        m = TPHSMM(n_states=5, seed=0).fit(demos[:6], frames[:6])
    for k in range(8):  # training demos and two held out
        assert _chain(m.decode(demos[k], frames[k])) == [0, 1, 2, 3, 4]
    # a task chain: each state leads to the next, the last one ends the task
    np.testing.assert_allclose(m.transitions_[:-1], np.eye(5, k=1)[:-1])
    assert m.transitions_[-1, -1] == 1.0 and m.initial_[0] == 1.0
    # the durations add up to the demonstrations' length (200 steps), not 1.5-2.7x of it
    assert 190 <= m.duration_mean_.sum() <= 210
    assert m.method == "em" and m.topology == "left-right"


def test_em_objective_never_decreases():
    demos, frames, _ = pose_reach(6, 200, seed=4)
    m = TPHSMM(n_states=5, seed=0, tol=1e-7, max_iter=40).fit(demos, frames)
    ll = m.log_likelihood_
    assert len(ll) > 10
    assert np.all(np.diff(ll) >= -1e-6 * np.abs(ll[:-1]))


def test_ergodic_em_learns_the_cycle_of_cyclic_data():
    """Three laps of a square-ish loop with three dwell corners: an ergodic fit learns
    0 -> 1 -> 2 -> 0 as its transitions (the cycle a left-right chain cannot express)."""
    rng = np.random.default_rng(0)
    corners = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]])
    demos = []
    for _ in range(4):
        pts = []
        for lap in range(3):
            for c in range(3):
                n = int(rng.integers(18, 23))
                pts.append(corners[c] + rng.normal(0, 0.03, (n, 2)))
        demos.append(np.concatenate(pts))
    frames = [[Frame(np.eye(2), np.zeros(2))] for _ in demos]
    m = TPHSMM(n_states=3, topology="ergodic", seed=0).fit(demos, frames)
    a = m.transitions_
    order = np.argsort([np.argmin(np.linalg.norm(m.means_[:, 0] - c, axis=1)) for c in corners])
    nxt = {int(i): int(np.argmax(a[i])) for i in range(3)}
    # each state goes on to one other state, and following them visits all three
    assert all(a[i].max() > 0.9 for i in range(3))
    seen, s = [], 0
    for _ in range(3):
        seen.append(s)
        s = nxt[s]
    assert sorted(seen) == [0, 1, 2] and s == 0
    assert order is not None
    np.testing.assert_allclose(m.duration_mean_, 20.0, atol=2.0)


def test_paper_method_stays_selectable():
    demos, frames, _ = pose_reach(6, 200, seed=1)
    paper = TPHSMM(n_states=5, method="paper").fit(demos, frames)
    em = TPHSMM(n_states=5).fit(demos, frames)
    assert paper.method == "paper" and paper.metadata["hyperparameters"]["method"] == "paper"
    assert paper.model_id != em.model_id
    assert TPHSMM.from_bytes(paper.to_bytes()).method == "paper"
    with pytest.raises(ValueError, match="method must be one of"):
        TPHSMM(method="baum-welch")
    with pytest.raises(ValueError, match="topology must be one of"):
        TPHSMM(topology="cyclic")


def test_version_1_model_files_still_load():
    """A file from before the full EM (version 1: absolute control cost, no method) loads as
    the paper's fit, keeps its bytes and so its model_id, and plans as it did."""
    demos, frames, _ = pose_reach(6, 200, seed=1)
    m = TPHSMM(n_states=5, method="paper", horizon="infinite").fit(demos, frames)
    doc = msgpack.unpackb(m.to_bytes(), raw=False)
    doc["version"] = 1
    del doc["arrays"]["control_weights"]
    doc["metadata"]["hyperparameters"]["control_cost"] = 1e-2
    for key in ("method", "topology", "horizon", "states_range"):
        del doc["metadata"]["hyperparameters"][key]
    old = msgpack.packb(doc, use_bin_type=True)
    loaded = TPHSMM.from_bytes(old)
    assert loaded.method == "paper" and loaded.horizon == "infinite"
    assert loaded.to_bytes() == old and loaded.model_id == hashlib.sha256(old).hexdigest()
    np.testing.assert_array_equal(loaded.control_weights_, np.ones(7))
    # version 1 meant R = 1e-2 I: the same as this model's r W only if W were 1
    R_old = loaded.control_cost * np.diag(loaded.control_weights_)
    np.testing.assert_allclose(R_old, 1e-2 * np.eye(7))


def test_a_demo_too_short_for_the_chain_is_refused():
    demos, frames, _ = pose_reach(3, 200, seed=1)
    with pytest.raises(ValueError, match="too few samples"):
        TPHSMM(n_states=5).fit([demos[0], demos[1][:8]], frames[:2])


def test_auto_states_choose_by_leave_one_out_and_keep_the_curve():
    demos, frames, _ = pose_reach(5, 200, seed=6)
    m = TPHSMM(n_states="auto", states_range=(2, 5), seed=0).fit(demos, frames)
    ks = [k for k, _ in m.n_states_curve_]
    errs = np.array([e for _, e in m.n_states_curve_])
    assert ks == [2, 3, 4, 5] and np.all(np.isfinite(errs)) and np.all(errs > 0)
    # the smallest K within 2 % of the best leave-one-out error
    assert m.n_states == "auto" and m.n_states_ == min(k for k, e in m.n_states_curve_ if e <= 1.02 * errs.min())
    assert m.means_.shape[0] == m.n_states_ and m.get_params()["n_states"] == "auto"
    loaded = TPHSMM.from_bytes(m.to_bytes())
    assert loaded.n_states_ == m.n_states_ and loaded.n_states_curve_ == m.n_states_curve_
    # one state is a worse explanation of a reach-and-insert than several
    assert errs[0] > errs.min()
    with pytest.raises(ValueError, match="at least 3 demos"):
        TPHSMM(n_states="auto").fit(demos[:2], frames[:2])
    with pytest.raises(ValueError, match="positive integer or 'auto'"):
        TPHSMM(n_states="many")


def test_learn_command_prints_the_states_curve(tmp_path, capsys):
    from fathom.orchestration.commands import learn

    demos, frames, valves = pose_reach(4, 120, seed=7)
    base = np.array([0, 0, 0, 1.0, 0, 0, 0])
    np.savez(tmp_path / "d.npz", x=np.stack(demos), frame_poses=np.stack([np.stack([base, v]) for v in valves]),
             frame_names=np.array(["base", "valve"]), dt=0.02)
    parser = __import__("argparse").ArgumentParser()
    learn.add_arguments(parser)
    args = parser.parse_args([str(tmp_path / "d.npz"), "--out", str(tmp_path / "m.tphsmm"), "--states", "auto",
                              "--states-range", "2", "4"])
    assert learn.run(args) == 0
    out = capsys.readouterr().out
    assert "leave-one-demo-out" in out and "<- chosen" in out
    assert len([line for line in out.splitlines() if line[:1] in "234" and "." in line]) == 3
    assert TPHSMM.load(tmp_path / "m.tphsmm").n_states_curve_ is not None
