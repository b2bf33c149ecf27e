"""The expected motion over the demonstrated timings (Planner.expected) and the timings in the
model file (version 3; version 2 files load as before)."""

import functools
import hashlib
import warnings

import msgpack
import numpy as np
import pytest

from fathom.tphsmm import TPHSMM, Frame, lqt, segment_path
from fathom.tphsmm.model_file import ModelFileError
from fathom.tphsmm.references import TimeGMR, per_step_product


def paced_arcs(n: int, seed: int, T: int = 150):
    """2-D arcs from a start to an end frame, each demo at a pace of its own (a monotone warp
    of its phase), so a held-out demo's timing is what the frames do not tell."""
    rng = np.random.default_rng(seed)
    demos = []
    u = np.linspace(0.0, 1.0, T)
    for _ in range(n):
        a, c = rng.uniform(0.6, 1.6, 2)
        s = u**a / (u**a + c * (1.0 - u) ** a)
        ang = np.pi * (0.5 + 1.4 * s)
        demos.append(np.c_[np.cos(ang), np.sin(ang)] * (1.0 + 0.05 * rng.normal(size=2)) + rng.normal(0, 0.005, (T, 2)))
    frames = [[Frame(np.eye(2), x[0]), Frame(np.eye(2), x[-1])] for x in demos]
    return demos, frames


def held_out(demos, frames):
    """Leave-one-out: (training demos, their frames, the held-out demo's frames, the demo)."""
    for k in range(len(demos)):
        tr = [i for i in range(len(demos)) if i != k]
        yield [demos[i] for i in tr], [frames[i] for i in tr], frames[k], demos[k]


@functools.lru_cache(maxsize=1)
def paced_arcs_held_out():
    """The ten paced arcs' leave-one-out fits (K = 8), shared by the expected motion's and the
    retrieval's tests: (model, training demos, their frames, held-out frames, held-out demo)."""
    demos, frames = paced_arcs(10, seed=0)
    return [(TPHSMM(n_states=8).fit(d, f), d, f, fk, y) for d, f, fk, y in held_out(demos, frames)]


def _rmse(x, y):
    return float(np.sqrt(np.mean(np.sum((x - y) ** 2, axis=1))))


def test_entry_fractions_are_each_demos_chain_timing():
    demos, frames = paced_arcs(6, seed=0)
    m = TPHSMM(n_states=6).fit(demos, frames)
    F = m.entry_fractions_
    assert F.shape == (6, 6)
    np.testing.assert_array_equal(F[:, 0], 0.0)
    assert np.all(np.diff(F, axis=1) > 0) and np.all(F < 1)
    # the entries are where decode's chain moves on, to a step or two (posteriors vs. argmax of
    # the refit model)
    for x, fs, row in zip(demos, frames, F):
        s = m.decode(x, fs)
        entries = np.searchsorted(s, np.arange(6)) / len(x)
        assert np.max(np.abs(entries - row)) <= 3 / len(x)
    # demos that start slowly enter the second half of the chain late
    slow = np.argmax(F[:, 3])
    assert F[slow, 3] - np.median(F[:, 3]) > 0.03
    assert TPHSMM(n_states=3, topology="ergodic").fit(demos, frames).entry_fractions_ is None


def test_expected_is_the_mean_of_the_plans_along_each_demonstrated_timing():
    demos, frames = paced_arcs(6, seed=1)
    m = TPHSMM(n_states=6).fit(demos, frames)
    pl = m.planner(frames[0])
    x0 = demos[0][0]
    x, dx = pl.expected(x0, 120)
    plans = []
    for row in m.entry_fractions_:
        entries = np.round(row * 120)
        states = np.array([np.flatnonzero(entries <= t)[-1] for t in range(120)])
        # each step on its state's path at its phase in that demo's segment, with the path's spread
        ref, precision = pl.path_reference(states, segment_path.run_phases(states))
        xi, *_ = lqt.finite_horizon_rollout(np.arange(120), ref, None, np.r_[x0, 0, 0], m.dt, pl._R, precision)
        plans.append(xi)
    np.testing.assert_allclose(x, np.mean(plans, axis=0)[:, :2], atol=1e-9)
    np.testing.assert_allclose(dx, np.mean(plans, axis=0)[:, 2:], atol=1e-9)
    np.testing.assert_allclose(x[0], x0)
    np.testing.assert_allclose(m.expected(frames[0], x0, 120)[0], x)
    with pytest.raises(ValueError, match="n_steps must be a positive integer"):
        pl.expected(x0, 0)
    with pytest.raises(ValueError, match="x0 must be"):
        pl.expected(np.zeros(3), 10)


def test_expected_motion_on_paced_arcs_held_out():
    """Leave-one-out on ten paced arcs: the expected motion at most GMR's error and within 5 %
    of the time-aligned oracle's (measured: 0.205 vs GMR 0.221, oracle 0.208, plan 0.195)."""
    rows = []
    for m, d, f, fk, y in paced_arcs_held_out():
        rows.append([_rmse(m.expected(fk, y[0], len(y))[0], y),
                     _rmse(TimeGMR(5).fit(d, f).predict(fk, len(y)), y),
                     _rmse(per_step_product(d, f, fk), y)])
    expected, gmr, oracle = np.median(rows, axis=0)
    assert expected == pytest.approx(0.205, abs=0.01)
    assert expected <= gmr and expected <= 1.05 * oracle


def test_timings_survive_the_file_and_version_2_files_load_as_before():
    demos, frames = paced_arcs(6, seed=2)
    m = TPHSMM(n_states=5).fit(demos, frames)
    back = TPHSMM.from_bytes(m.to_bytes())
    np.testing.assert_array_equal(back.entry_fractions_, m.entry_fractions_)
    assert back.model_id == m.model_id
    np.testing.assert_array_equal(back.expected(frames[1], demos[1][0], 100)[0], m.expected(frames[1], demos[1][0], 100)[0])
    # a version 2 file (no timings, no end Gaussian, no terminal cost) plans as a model without
    # a terminal cost does
    m0 = TPHSMM(n_states=5, terminal_cost=0.0, path_degree=0, timing="forward").fit(demos, frames)
    doc = msgpack.unpackb(m0.to_bytes(), raw=False)
    assert doc["version"] == 6
    doc["version"] = 2
    for name in ("entry_fractions", "end_means", "end_covariances"):
        del doc["arrays"][name]
    for name in ("terminal_cost", "path_degree", "path_shrinkage", "path_spread", "timing"):
        del doc["metadata"]["hyperparameters"][name]
    old = msgpack.packb(doc, use_bin_type=True)
    v2 = TPHSMM.from_bytes(old)
    assert v2.entry_fractions_ is None
    assert v2.to_bytes() == old and v2.model_id == hashlib.sha256(old).hexdigest()
    np.testing.assert_array_equal(v2.reproduce(frames[1], demos[1][0], 100).x, m0.reproduce(frames[1], demos[1][0], 100).x)
    with pytest.raises(ValueError, match="needs a left-right model"):
        v2.expected(frames[1], demos[1][0], 100)
    bad = msgpack.unpackb(m.to_bytes(), raw=False)
    F = m.entry_fractions_[:, ::-1].copy()
    bad["arrays"]["entry_fractions"]["data"] = np.ascontiguousarray(F, dtype="<f8").tobytes()
    with pytest.raises(ModelFileError, match="entry_fractions"):
        TPHSMM.from_bytes(msgpack.packb(bad, use_bin_type=True))


def test_add_demo_adds_its_timing():
    demos, frames = paced_arcs(6, seed=3)
    m = TPHSMM(n_states=5).fit(demos[:5], frames[:5])
    m2 = m.add_demo(demos[5], frames[5])
    assert m2.entry_fractions_.shape == (6, 5)
    np.testing.assert_array_equal(m2.entry_fractions_[:5], m.entry_fractions_)
    assert m2.entry_fractions_[5, 0] == 0 and np.all(np.diff(m2.entry_fractions_[5]) >= 0)


@pytest.mark.slow
def test_letters_leave_one_out_no_worse_than_time_driven_gmr(shared_data):
    """2Dletters S, held out from tuning: the TP-HSMM's per-step mixture over the demonstrated
    timings (the retrieval and its K = 30 chosen on C) against time-driven GMR with its own
    number of components chosen on C by the same rule (30), median leave-one-out RMSE
    (measured 1.368 vs 1.386; the plan 1.446, GMR with the benchmark's 5 components 1.458)."""
    from fathom.tphsmm.generalize import LETTER_K

    assert LETTER_K["tphsmm_mix"] == 30 and LETTER_K["gmr"] == 30
    pos = np.load(shared_data / "2Dletters_S.npz", allow_pickle=False)["pos"]
    demos = [p for p in pos]
    frames = [[Frame(np.eye(2), x[0]), Frame(np.eye(2), x[-1])] for x in demos]
    rows = []
    for d, f, fk, y in held_out(demos, frames):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            m = TPHSMM(n_states=LETTER_K["tphsmm_mix"]).fit(d, f)
        rows.append([_rmse(m.retrieve(fk, len(y))[0], y), _rmse(TimeGMR(LETTER_K["gmr"]).fit(d, f).predict(fk, len(y)), y)])
    mix, gmr = np.median(rows, axis=0)
    assert mix == pytest.approx(1.368, abs=0.01) and gmr == pytest.approx(1.386, abs=0.01)
    assert mix <= gmr, (mix, gmr)
