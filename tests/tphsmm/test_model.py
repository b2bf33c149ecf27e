import msgpack
import numpy as np
import pytest

from fathom.tphsmm import TPHSMM, Frame, ModelFileError
from fathom.tphsmm import quaternion as quat


def _data02(shared_data):
    d = np.load(shared_data / "pbdlib_matlab_Data02_tpgmm.npz", allow_pickle=False)
    x, A, b = d["x"], d["A"], d["b"]
    demos = [x[m, :, 1:] for m in range(4)]  # drop the time row: HSMM + LQT carry the timing
    frames = [[Frame(A[m, j, 1:, 1:], b[m, j, 1:]) for j in range(2)] for m in range(4)]
    return demos, frames


# k-means starts on 4 demos may leave a state to one demo: EM is still monotone, the fit warns
@pytest.mark.filterwarnings("ignore::fathom.tphsmm.FitWarning")
def test_em_log_likelihood_never_decreases(pose_model, shared_data):
    assert np.all(np.diff(pose_model.log_likelihood_) >= -1e-9 * np.abs(pose_model.log_likelihood_[:-1]))
    demos, frames = _data02(shared_data)
    for init in ("time", "kmeans"):
        m = TPHSMM(n_states=4, seed=3, init=init, method="paper").fit(demos, frames)
        ll = m.log_likelihood_
        assert len(ll) > 3
        assert np.all(np.diff(ll) >= -1e-9 * np.abs(ll[:-1]))


def test_held_out_demo_reproduced_on_non_orthonormal_frames(shared_data):
    """Fit on 3 demos of Data02, reproduce each held-out 4th in its own frames.

    Stated tolerance: median RMSE <= 0.33 over the 200 demonstrated steps (the data spans ~1.4
    units), the settled end within 0.1 on demo 0. Measured with K = 3 (RMSE per held-out
    demo): 0.32, 0.28, 0.19, 0.44 - three demos only interpolate; demo 3's goal lies outside
    the other three."""
    demos, frames = _data02(shared_data)
    rmse = []
    for test in range(4):
        train = [m for m in range(4) if m != test]
        m = TPHSMM(n_states=3, seed=0).fit([demos[i] for i in train], [frames[i] for i in train])
        plan = m.reproduce(frames[test], demos[test][0], n_steps=400)
        rmse.append(np.sqrt(np.mean(np.sum((plan.x[:200] - demos[test]) ** 2, axis=1))))
        if test == 0:
            assert np.linalg.norm(plan.x[-1] - demos[test][-1]) <= 0.1
    assert np.median(rmse) <= 0.33


def test_fit_is_deterministic_and_priors_are_learned(pose_data):
    demos, frames, _ = pose_data
    a = TPHSMM(n_states=5, seed=7).fit(demos[:6], frames[:6])
    b = TPHSMM(n_states=5, seed=7).fit(demos[:6], frames[:6])
    assert a.model_id == b.model_id
    np.testing.assert_allclose(a.priors_.sum(), 1.0, atol=1e-12)
    assert np.ptp(a.priors_) > 0.01  # updated by EM, not left uniform
    # block-diagonal (position | orientation) covariances by default for pose states
    assert np.all(a.covariances_[:, :, :3, 3:] == 0.0)
    assert not a.means_.flags.writeable  # a fitted model is immutable


def test_pose_reproduction_reaches_the_handle(pose_model, pose_data):
    demos, frames, valves = pose_data
    for k in (0, 6, 7):  # a training demo and two held-out valve poses
        plan = pose_model.reproduce(frames[k], demos[k][0], n_steps=300)
        assert np.linalg.norm(plan.x[-1, :3] - valves[k][:3]) < 0.01
        assert np.degrees(quat.angle_between(plan.x[-1, 3:], valves[k][3:])) < 2.0
        np.testing.assert_allclose(np.linalg.norm(plan.x[:, 3:], axis=1), 1.0, atol=1e-12)
        # the plan converges to the last state's mean and carries the gains per step
        np.testing.assert_allclose(plan.x[-1], plan.mu[plan.states[-1]], atol=2e-3)
        assert plan.stiffness.shape == (300, 7, 7) and plan.damping.shape == (300, 7, 7)
        assert np.all(np.linalg.eigvalsh(0.5 * (plan.stiffness[-1] + plan.stiffness[-1].T)) > 0)


def test_reproduction_rmse_on_held_out_pose_demos(pose_model, pose_data):
    demos, frames, _ = pose_data
    for k in (6, 7):
        plan = pose_model.reproduce(frames[k], demos[k][0], n_steps=200)
        pos = np.sqrt(np.mean(np.sum((plan.x[:, :3] - demos[k][:, :3]) ** 2, axis=1)))
        ang = np.sqrt(np.mean(quat.angle_between(plan.x[:, 3:], demos[k][:, 3:]) ** 2))
        assert pos < 0.1 and ang < 0.1  # measured 0.073 / 0.050 m, 0.032 / 0.061 rad: timing differs


def test_observation_conditioned_forward_knows_the_phase(pose_model, pose_data):
    demos, frames, _ = pose_data
    x = demos[7]
    early = pose_model.locate(x[:15], frames[7]).states[-1]
    late = pose_model.locate(x[:185], frames[7]).states[-1]
    assert early == 0 and late == pose_model.n_states - 1
    # continuing from the middle reaches the handle in fewer steps than from the start
    plan = pose_model.reproduce(frames[7], x[120], n_steps=150, observed=x[:121])
    assert plan.states[0] >= 2
    assert np.linalg.norm(plan.x[-1, :3] - x[-1, :3]) < 0.01


def test_frame_importance_goes_to_the_tight_frame(pose_model, pose_data):
    demos, frames, _ = pose_data
    h = pose_model.frame_importance(demos[6], frames[6])
    np.testing.assert_allclose(h.sum(axis=1), 1.0, atol=1e-12)
    assert h[0, 0] > 0.99  # at the start the arm-base frame explains the pose
    assert h[-1, 1] > 0.99  # at the handle the valve frame does


def test_map_state_identity_with_identical_frames(pose_model, pose_data):
    demos, frames, _ = pose_data
    x = demos[6][::20]
    mapped = pose_model.map_state(x, frames[6], frames[6])
    np.testing.assert_allclose(mapped, x, atol=1e-12)
    np.testing.assert_allclose(pose_model.map_state(x[3], frames[6], frames[6]), x[3], atol=1e-12)


def test_map_state_follows_the_moved_valve(pose_model, pose_data):
    demos, frames, valves = pose_data
    moved = valves[6].copy()
    moved[:3] += [0.05, -0.12, 0.08]
    moved[3:] = quat.mul(quat.from_axis_angle([0, 0, 1], 0.4), moved[3:])
    robot_frames = [frames[6][0], Frame.from_pose(moved)]
    end = pose_model.map_state(demos[6][-1], frames[6], robot_frames)
    assert np.linalg.norm(end[:3] - moved[:3]) < 0.01
    assert np.degrees(quat.angle_between(end[3:], moved[3:])) < 2.0


def test_add_demo_updates_durations_incrementally(pose_model, pose_data):
    demos, frames, _ = pose_data
    bigger = pose_model.add_demo(demos[6], frames[6])
    assert bigger.n_demos_ == pose_model.n_demos_ + 1
    assert bigger.temporal_stats_.durations.count.sum() > pose_model.temporal_stats_.durations.count.sum()
    np.testing.assert_array_equal(bigger.means_, pose_model.means_)  # spatial part unchanged
    assert bigger.model_id != pose_model.model_id
    assert pose_model.temporal_stats_.initial_counts.sum() == 6  # the original is untouched


def test_save_load_round_trip_is_bit_exact(pose_model, tmp_path, pose_data):
    path = pose_model.save(tmp_path / "valve.tphsmm")
    loaded = TPHSMM.load(path)
    assert path.read_bytes() == loaded.to_bytes()
    assert loaded.model_id == pose_model.model_id
    assert loaded.metadata["frame_names"] == ["base", "valve"]
    demos, frames, _ = pose_data
    a = pose_model.reproduce(frames[7], demos[7][0], 100)
    b = loaded.reproduce(frames[7], demos[7][0], 100)
    np.testing.assert_array_equal(a.x, b.x)


def _tamper(model, edit):
    doc = msgpack.unpackb(model.to_bytes(), raw=False)
    edit(doc)
    return msgpack.packb(doc, use_bin_type=True)


def _set_array(doc, name, a):
    doc["arrays"][name] = {"dtype": "<f8", "shape": list(a.shape), "data": np.ascontiguousarray(a, "<f8").tobytes()}


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda d: d.update(version=99), "unknown model file version"),
        (lambda d: d["arrays"].pop("means"), "'means' is missing"),
        (lambda d: _set_array(d, "means", np.zeros((5, 2, 6))), "shape"),
        (lambda d: _set_array(d, "priors", np.array([np.nan, 0.5, 0.5, 0, 0])), "NaN"),
        (lambda d: _set_array(d, "covariances", -np.ones((5, 2, 7, 7))), "not symmetric positive definite"),
        (lambda d: d["metadata"].update(n_states="five"), "wrong type"),
        (lambda d: d.update(format="something"), "not a fathom"),
    ],
)
def test_bad_model_files_are_rejected_clearly(pose_model, edit, message):
    with pytest.raises(ModelFileError, match=message):
        TPHSMM.from_bytes(_tamper(pose_model, edit))


def test_garbage_and_truncated_files(pose_model):
    with pytest.raises(ModelFileError):
        TPHSMM.from_bytes(b"\x00\x01garbage")
    with pytest.raises(ModelFileError):
        TPHSMM.from_bytes(pose_model.to_bytes()[:-10])
    assert isinstance(ModelFileError("x"), ValueError)


def test_bad_fit_input_raises_clear_errors(pose_data):
    demos, frames, _ = pose_data
    with pytest.raises(ValueError, match="too few demonstrations"):
        TPHSMM(n_states=5).fit(demos[:1], frames[:1])
    with pytest.raises(ValueError, match="too few samples"):
        TPHSMM(n_states=50).fit([d[:60] for d in demos[:2]], frames[:2])
    bad = [d.copy() for d in demos[:3]]
    bad[1][10, 2] = np.nan
    with pytest.raises(ValueError, match="demo 1 contains NaN"):
        TPHSMM(n_states=3).fit(bad, frames[:3])
    with pytest.raises(ValueError, match="demo 1 has dimension"):
        TPHSMM(n_states=3).fit([demos[0], demos[1][:, :3]], frames[:2])
    with pytest.raises(ValueError, match="one list of frames per demo"):
        TPHSMM(n_states=3).fit(demos[:3], frames[:2])
    with pytest.raises(ValueError, match="singular"):
        TPHSMM(n_states=3).fit(demos[:2], [[(np.zeros((7, 7)), np.zeros(7))] * 2] * 2)
    with pytest.raises(ValueError, match="n_states"):
        TPHSMM(n_states=0)


def test_bad_query_input_raises_clear_errors(pose_model, pose_data):
    demos, frames, _ = pose_data
    with pytest.raises(ValueError, match="not fitted"):
        TPHSMM().reproduce(frames[0], demos[0][0])
    with pytest.raises(ValueError, match="2 frames"):
        pose_model.reproduce(frames[0][:1], demos[0][0])
    with pytest.raises(ValueError, match="x0 must be"):
        pose_model.reproduce(frames[0], demos[0][0][:3])
    with pytest.raises(ValueError, match="NaN"):
        pose_model.frame_importance(np.full(7, np.nan), frames[0])


def test_locator_online_equals_locate_and_plans_the_same(pose_model, pose_data):
    demos, frames = pose_data[0], pose_data[1]
    planner = pose_model.planner(frames[0])
    x = np.array(demos[0], dtype=float)
    x[20:30, 3:] *= -1.0  # the same rotations on the other hemisphere
    batch = planner.locate(x)
    loc = planner.locator(x[:40])
    loc.extend(x[40:70])  # a batch, then one by one
    for s in x[70:]:
        loc.update(s)
    assert loc.n_observed == len(x)
    np.testing.assert_allclose(loc.located.joint, batch.joint, atol=1e-12)
    assert loc.located.log_likelihood == pytest.approx(batch.log_likelihood, rel=1e-10)
    p1 = planner.plan(x[-1], 50, located=batch).x
    p2 = planner.plan(x[-1], 50, located=loc.located).x
    np.testing.assert_allclose(p1, p2, atol=1e-12)
    for bad, what in (([1.0, 2.0], "7 finite"), ([np.nan] * 7, "7 finite"), ([1, 0, 0, 0, 0, 0, 0], "zero quaternion")):
        with pytest.raises(ValueError, match=what):
            loc.update(bad)
    assert loc.n_observed == len(x)  # refused samples leave the state as it was
    assert planner.locator().located is None


def test_one_sample_mapper_step_equals_the_batch_path(pose_model, pose_data):
    """The compiled one-sample step (the mixed-mode hot path) against the batch einsum path,
    on demonstrated poses, the same poses with -q (one rotation, the other sign) and with the
    operator's h given; both the fast case and the explicit-hemisphere fallback are covered."""
    demos, frames, valves = pose_data
    moved = valves[6].copy()
    moved[:3] += [0.08, 0.1, -0.05]
    moved[3:] = quat.mul(quat.from_axis_angle([0, 1, 0], 0.6), moved[3:])
    mapper = pose_model.mapper(frames[6], [frames[6][0], Frame.from_pose(moved)])
    xs = np.concatenate([demos[6][::7], demos[2][::11]])
    flipped = xs.copy()
    flipped[:, 3:] *= -1.0
    rng = np.random.default_rng(4)
    turned = xs.copy()  # orientations no demo had: some local quaternions off their hemisphere
    turned[:, 3:] = rng.normal(size=(len(xs), 4))
    turned[:, 3:] /= np.linalg.norm(turned[:, 3:], axis=1, keepdims=True)
    explicit = 0
    general = mapper._step_general

    def counted(*args):
        nonlocal explicit
        explicit += 1
        return general(*args)

    mapper._step_general = counted
    for batch in (xs, flipped, turned):
        h_b, out_b = mapper.map(batch)
        h_given = rng.dirichlet([1.0, 1.0], size=len(batch))
        _, out_g = mapper.map(batch, h_given)
        for i, x in enumerate(batch):
            h1, out1 = mapper.map(x)
            np.testing.assert_allclose(h1, h_b[i], atol=1e-9)
            # the same rotation: compare up to the quaternion's sign
            s = np.sign(out1[3:] @ out_b[i, 3:])
            np.testing.assert_allclose(out1[:3], out_b[i, :3], atol=1e-9)
            np.testing.assert_allclose(s * out1[3:], out_b[i, 3:], atol=1e-9)
            _, outg = mapper.map(x, h_given[i])
            np.testing.assert_allclose(outg[:3], out_g[i, :3], atol=1e-9)
            assert abs(abs(outg[3:] @ out_g[i, 3:]) - 1.0) < 1e-9
            assert abs(np.linalg.norm(out1[3:]) - 1.0) < 1e-12
    assert 0 < explicit < 3 * len(xs)  # both paths ran
    np.testing.assert_allclose(mapper.importance(xs[5]), mapper.importance(xs[5:6])[0], atol=1e-9)


def test_fit_warns_when_states_outnumber_what_the_demos_share(shared_data):
    """The paper's fit with too many states for the demonstrations: some are learned from one
    demo only, whose Gaussians cannot tell the frames apart. The fit says so and names them.
    (The full EM's left-right chain has every demo visit every state.)"""
    import warnings

    from fathom.tphsmm import FitWarning

    demos, frames = _data02(shared_data)
    with warnings.catch_warnings():
        warnings.simplefilter("error", FitWarning)
        TPHSMM(n_states=3, seed=0, method="paper").fit(demos, frames)  # 4 demos, 3 states: every state shared
    with pytest.warns(FitWarning, match=r"state\(s\) \[.*\] are visited by one demonstration only"):
        m = TPHSMM(n_states=12, seed=0, method="paper").fit(demos[:2], frames[:2])
    assert m.n_states == 12  # still a model: the warning is advice
