"""Fitting a TP-HSMM: the checks on the demonstrations, the two fits (the paper's Sect. 3.1 and
the full EM) and what they leave, as a :class:`fathom.tphsmm.params.FittedParams`.

The estimator (:class:`fathom.tphsmm.model.TPHSMM`) calls :func:`fit_params` with itself as
the holder of the hyper-parameters; nothing here keeps state.
"""

from __future__ import annotations

import dataclasses
import hashlib
import warnings
from typing import NamedTuple

import numpy as np

from fathom import __version__
from fathom.tphsmm import hsmm, hsmm_em, segment_path
from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.frames import Frame, as_frames
from fathom.tphsmm.params import ORIENTATION, POSITION, FittedParams, default_d_max, readonly
from fathom.tphsmm.tpgmm import _log_component_densities, block_mask, fit_em, initial_responsibilities


# a left-right state whose expected occupancy in some demo is under this many times the
# minimum duration (and under 2 steps) is re-initialised from its longer neighbour; with the
# minimum duration in the forward-backward this only acts when min_duration is ~0
RESEED_BELOW = 1.0


# restarts of a left-right EM: each start runs this many iterations before one is continued
PROBE_ITER = 4
# starts whose log-likelihood is within this many nats per sample of the best are compared by
# how consistently they segment the demos
LL_MARGIN = 0.05


# the end Gaussian's share of the last state's covariance (its regulariser)
END_SHAPE = 0.01


class FitWarning(UserWarning):
    """A fit that succeeded but will generalise poorly."""


class _Fit(NamedTuple):
    priors: np.ndarray
    means: np.ndarray
    covariances: np.ndarray
    stats: hsmm.TemporalStats
    log_likelihood: np.ndarray
    n_iter: int
    converged: bool
    labels: list
    floor_used: float


def demo_hash(demos: list[np.ndarray], frames: list[list[Frame]]) -> str:
    h = hashlib.sha256()
    for x, fs in zip(demos, frames):
        h.update(np.ascontiguousarray(x, dtype="<f8").tobytes())
        for f in fs:
            h.update(np.ascontiguousarray(f.A, dtype="<f8").tobytes())
            h.update(np.ascontiguousarray(f.b, dtype="<f8").tobytes())
    return h.hexdigest()


def check_demos(demos, frames) -> tuple[list[np.ndarray], list[list[Frame]]]:
    if not isinstance(demos, (list, tuple)) or len(demos) == 0:
        raise ValueError("demos must be a non-empty list of (T_m, D) arrays")
    arrays = []
    for m, x in enumerate(demos):
        x = np.asarray(x, dtype=float)
        if x.ndim != 2:
            raise ValueError(f"demo {m} must be a (T, D) array, got shape {x.shape}")
        if not np.all(np.isfinite(x)):
            raise ValueError(f"demo {m} contains NaN or infinite values")
        arrays.append(x)
    D = arrays[0].shape[1]
    for m, x in enumerate(arrays):
        if x.shape[1] != D:
            raise ValueError(f"demo {m} has dimension {x.shape[1]}, demo 0 has {D}")
    if not isinstance(frames, (list, tuple)) or len(frames) != len(arrays):
        raise ValueError(f"frames must be a list with one list of frames per demo ({len(arrays)} demos)")
    checked = []
    P = None
    for m, fs in enumerate(frames):
        fs = as_frames(fs, D)
        if P is None:
            P = len(fs)
        elif len(fs) != P:
            raise ValueError(f"demo {m} has {len(fs)} frames, demo 0 has {P}")
        for j, f in enumerate(fs):
            if f.per_step and f.A.shape[0] != len(arrays[m]):
                raise ValueError(f"demo {m} frame {j}: per-step frame has {f.A.shape[0]} steps, the demo {len(arrays[m])}")
        checked.append(fs)
    return arrays, checked


def resolve_layout(layout: str, demos: list[np.ndarray]) -> str:
    D = demos[0].shape[1]
    if layout == "pose" and D != 7:
        raise ValueError(f"layout 'pose' needs D = 7 ([p, q]), the demos have D = {D}")
    if layout != "auto":
        return layout
    if D == 7 and all(np.allclose(np.linalg.norm(x[:, 3:], axis=1), 1.0, atol=1e-3) for x in demos):
        return "pose"
    return "euclidean"


def continuous(demos: list[np.ndarray], layout: str) -> list[np.ndarray]:
    """Pose demos with unit, sign-continuous quaternions (Euclidean demos as they are)."""
    if layout != "pose":
        return demos
    return [np.concatenate([x[:, :3], quat.make_continuous(quat.normalize(x[:, 3:]))], axis=1) for x in demos]


def fit_params(est, demos, frames, K: int) -> tuple[FittedParams, list[np.ndarray]]:
    """Learn K states from checked demos (list of (T_m, D)) seen in frames (per demo, P Frames):
    (the parameters, each demo's state labels)."""
    M = len(demos)
    D = demos[0].shape[1]
    P = len(frames[0])
    if M < 2:
        raise ValueError(f"too few demonstrations: a task model needs at least 2, got {M}")
    N = sum(len(x) for x in demos)
    if N < K * (D + 1) or min(len(x) for x in demos) < K * est.min_segment:
        raise ValueError(
            f"too few samples for {K} states: {N} samples over {M} demos "
            f"(need at least {K * (D + 1)} in all and {K * est.min_segment} per demo)"
        )
    layout = resolve_layout(est.layout, demos)
    demos = continuous(demos, layout)
    blocks = (3, 4) if layout == "pose" and est.block_diagonal in (None, True) else None
    if est.frame_names is not None and len(est.frame_names) != P:
        raise ValueError(f"frame_names has {len(est.frame_names)} names for {P} frames")

    # Eq. 1: every demo seen from every frame, (N, P, D)
    X = np.concatenate(
        [np.stack([f.project(x) for f in fs], axis=1) for x, fs in zip(demos, frames)], axis=0
    )
    quat_refs = None
    if layout == "pose":
        X, quat_refs = align_local_quaternions(X)
    lengths = [len(x) for x in demos]

    fit = (fit_paper if est.method == "paper" else fit_em_hsmm)(est, K, X, lengths, blocks, M)
    covs = _shrink(fit.covariances, blocks or (D,), est.shrinkage)
    d_max = default_d_max(fit.stats, est.duration_floor) if est.d_max is None else int(est.d_max)
    end_means, end_covs = end_gaussians(X, lengths, covs[-1], blocks)
    path_coefs = path_covs = path_spread = None
    if est.path_degree_ > 0:
        path_coefs, path_covs = segment_path.fit(X, fit.labels, est.path_degree_, fit.floor_used, blocks,
                                                 fit.means, fit.covariances)
        if est.path_spread:
            # the covariance about the path along its phase: W + phi(s)^T V_b phi(s) I_b (the
            # spread is isotropic per block, so the shrinkage leaves it as it is)
            path_spread, path_covs = segment_path.spread(X, fit.labels, path_coefs, path_covs, fit.floor_used, blocks)
        path_covs = _shrink(path_covs, blocks or (D,), est.path_shrinkage)
    params = FittedParams(
        task=est.task,
        frame_names=tuple(est.frame_names or [f"frame{j}" for j in range(P)]),
        layout=layout,
        blocks=blocks,
        n_states=K,
        n_frames=P,
        dim=D,
        n_demos=M,
        dataset_hash=demo_hash(demos, frames),
        hyperparameters=est.get_params(),
        library_version=__version__,
        priors=readonly(fit.priors),
        means=readonly(fit.means),
        covariances=readonly(covs),
        temporal=fit.stats,
        log_likelihood=readonly(fit.log_likelihood),
        control_weights=readonly(_control_weights(demos, layout)),
        d_max=d_max,
        n_iter=int(fit.n_iter),
        converged=bool(fit.converged),
        quat_refs=None if quat_refs is None else readonly(quat_refs),
        # when each demo entered each state of the chain: the demonstrated timings that
        # Planner.expected averages over (none for an ergodic model: it has no one chain)
        entry_fractions=readonly(entry_fractions(fit.labels, K)) if est.topology == "left-right" else None,
        variance_floor_used=float(fit.floor_used),
        end_means=readonly(end_means),
        end_covariances=readonly(end_covs),
        path_coefficients=None if path_coefs is None else readonly(path_coefs),
        path_covariances=None if path_covs is None else readonly(path_covs),
        path_spread=None if path_spread is None else readonly(path_spread),
    )
    return params, fit.labels


def fit_paper(est, K, X, lengths, blocks, M):
    """Sect. 3.1: TP-GMM EM, then durations and transitions counted on its labels."""
    rng = np.random.default_rng(est.seed)
    best = None
    # The configured initialisation first, then seeded k-means restarts: keep the best fit
    # whose states are all shared by several demos and last more than a step or two.
    # If every start collapses, the floor is raised tenfold (up to twice): few demos make
    # tight per-demo clusters too attractive, a broader prior removes that optimum.
    attempts = []
    plan = [(init, est.variance_floor * 10.0**esc) for esc in range(3) for init in [est.init] + ["kmeans"] * est.n_init]
    for init, floor in plan:
        if best is not None:
            break
        res = fit_em(
            X, lengths, K, init=init, variance_floor=floor, blocks=blocks,
            max_iter=est.max_iter, tol=est.tol_, rng=rng,
        )
        labels = _split(np.argmax(res.responsibilities, axis=1), lengths)
        collapsed = _collapse_reason(labels, K, M, est.min_segment)
        attempts.append(f"{init} floor {floor:g}: {collapsed}")
        if collapsed is None:
            best = (res, labels)
            floor_used = floor
    if best is None:
        raise ValueError(
            f"EM collapsed for K={K} in every attempt ({'; '.join(attempts)}): "
            "use fewer states or more demonstrations"
        )
    res, labels = best
    order = _temporal_order(labels, K)
    perm = np.argsort(order)  # new index -> old index
    inv = np.empty(K, dtype=int)
    inv[perm] = np.arange(K)
    labels = [inv[lab] for lab in labels]
    lonely = _single_demo_states(labels, K, est.min_segment) if M > 1 else []
    if lonely:
        # kept (rejecting such fits made others worse), but said: such a state's Gaussian in
        # each frame comes from one sample of the frames, so it cannot tell which frame matters
        warnings.warn(
            f"TPHSMM.fit: state(s) {lonely} are visited by one demonstration only: with new frames "
            f"their products land between the frames' guesses; use fewer than {K} states or more "
            "demonstrations", FitWarning, stacklevel=3)
    stats = hsmm.TemporalStats.empty(K)
    for lab in labels:
        stats = stats.add_demo(lab, est.min_segment)
    return _Fit(res.priors[perm], res.means[perm], res.covariances[perm], stats, res.log_likelihood, res.n_iter, res.converged, labels, floor_used)


def min_duration_steps(est, lengths, K: int) -> int:
    """The shortest segment the EM allows (steps): ``min_duration`` of the shortest demo's
    length per state, at least 1."""
    return max(1, int(np.floor(est.min_duration * min(lengths) / K)))


def _time_slices(lengths: list[int], K: int, bounds: np.ndarray) -> np.ndarray:
    """Hard assignments (N, K): state k from bounds[k] to bounds[k + 1] of each demo's time."""
    resp = np.zeros((sum(lengths), K))
    start = 0
    for T in lengths:
        labels = np.clip(np.searchsorted(bounds[1:-1], (np.arange(T) + 0.5) / T, side="right"), 0, K - 1)
        resp[start + np.arange(T), labels] = 1.0
        start += T
    return resp


def _starts(lengths: list[int], K: int, n_init: int, rng) -> list[np.ndarray]:
    """Left-right starts: equal time slices, then slices with jittered boundaries (the same
    in every demo's normalised time, so each start is a chain every demo shares)."""
    equal = np.linspace(0.0, 1.0, K + 1)
    out = [equal]
    for _ in range(n_init - 1):
        inner = equal[1:-1] + rng.uniform(-0.35, 0.35, K - 1) / K
        out.append(np.concatenate([[0.0], np.sort(np.clip(inner, 0.0, 1.0)), [1.0]]))
    return [_time_slices(lengths, K, b) for b in out]


def inconsistency(posteriors: np.ndarray, lengths: list[int], K: int) -> float:
    """How differently the demos are segmented: the spread (sd over demos) of the normalised
    time at which each state is entered, averaged over the states after the first."""
    fractions = entry_fractions(_split(np.argmax(posteriors, axis=1), lengths), K)
    return float(np.mean(fractions[:, 1:].std(axis=0))) if K > 1 else 0.0


def fit_em_hsmm(est, K, X, lengths, blocks, M):
    """The full TP-HSMM EM (:mod:`fathom.tphsmm.hsmm_em`), no segment under the minimum
    duration. A left-right fit runs ``n_init`` starts for PROBE_ITER iterations each and
    continues the one chosen by likelihood and consistency (:func:`choose_start`)."""
    trans0 = init0 = None
    d_min = min_duration_steps(est, lengths, K)
    kw = dict(
        topology=est.topology, variance_floor=est.variance_floor, blocks=blocks, duration_floor=est.duration_floor,
        tol=est.tol_, d_min=d_min, reseed_below=max(RESEED_BELOW * d_min, 2.0),
        max_reseeds=K if est.topology == "left-right" else 0,
    )
    if est.topology == "left-right":
        # time slices: the chain's order is the task's, from the first pass on
        starts = _starts(lengths, K, max(1, est.n_init), np.random.default_rng(est.seed))
        if len(starts) == 1 or est.max_iter <= PROBE_ITER:
            res = hsmm_em.fit_hsmm_em(X, lengths, K, starts[0], max_iter=est.max_iter, **kw)
        else:
            probes = [hsmm_em.fit_hsmm_em(X, lengths, K, r, max_iter=PROBE_ITER, **kw) for r in starts]
            best = probes[choose_start(probes, lengths, K)]
            res = best
            if not best.converged:
                more = hsmm_em.fit_hsmm_em(X, lengths, K, best.posteriors, max_iter=est.max_iter - best.n_iter,
                                           durations0=(best.duration_mean, best.duration_var), **kw)
                res = dataclasses.replace(more, n_iter=best.n_iter + more.n_iter,
                                          log_likelihood=np.concatenate([best.log_likelihood, more.log_likelihood]))
    else:
        # a cycle has no time order: start from the paper's fit (TP-GMM labels, counts)
        paper = fit_paper(est, K, X, lengths, blocks, M)
        priors, means, covs, stats = paper.priors, paper.means, paper.covariances, paper.stats
        logp = np.log(priors)[None] + _log_component_densities(X, means, covs)[0]
        resp0 = np.eye(K)[np.argmax(logp, axis=1)]
        trans0, init0 = stats.transition_counts, stats.initial_counts
        res = hsmm_em.fit_hsmm_em(X, lengths, K, resp0, transition_counts0=trans0, initial_counts0=init0,
                                  max_iter=est.max_iter, **kw)
    count = res.duration_count
    m2 = res.duration_var * np.maximum(count - 1.0, 0.0)  # so DurationStats.variance gives it back
    stats = hsmm.TemporalStats(res.transition_counts, res.initial_counts, hsmm.DurationStats(count, res.duration_mean, m2))
    labels = _split(np.argmax(res.posteriors, axis=1), lengths)
    return _Fit(res.priors, res.means, res.covariances, stats, res.log_likelihood, res.n_iter, res.converged, labels, est.variance_floor)


def choose_start(results, lengths: list[int], K: int) -> int:
    """Among EM runs from different starts: the most consistent segmentation across demos
    (:func:`inconsistency`) among those whose log-likelihood is within LL_MARGIN nats per
    sample of the best."""
    N = sum(lengths)
    ll = np.array([r.log_likelihood[-1] / N if len(r.log_likelihood) else -np.inf for r in results])
    near = np.flatnonzero(ll >= ll.max() - LL_MARGIN)
    spread = [inconsistency(results[i].posteriors, lengths, K) for i in near]
    return int(near[int(np.argmin(spread))])


def end_gaussians(X: np.ndarray, lengths: list[int], last_covs: np.ndarray, blocks) -> tuple[np.ndarray, np.ndarray]:
    """Per frame, the Gaussian of where the demos ended: the mean of their last samples and
    their covariance (kept to the covariance blocks), plus END_SHAPE of the last state's
    covariance in that frame so that it is never singular. (P, D), (P, D, D)."""
    ends = X[np.cumsum(lengths) - 1]  # (M, P, D)
    mean = ends.mean(axis=0)
    dev = ends - mean[None]
    cov = np.einsum("mpi,mpj->pij", dev, dev) / max(len(lengths) - 1, 1)
    mask = block_mask(X.shape[2], blocks)
    if mask is not None:
        cov = cov * mask[None]
    return mean, cov + END_SHAPE * last_covs


def entry_fractions(labels: list[np.ndarray], K: int) -> np.ndarray:
    """(M, K): for each demo, the fraction of its length at which it reached each state of the
    chain (the first step labelled k or later; 0 for the first state, 1 for a state it skipped
    at its end)."""
    out = np.empty((len(labels), K))
    for m, lab in enumerate(labels):
        lab = np.maximum.accumulate(np.asarray(lab))  # a left-right chain only moves on
        out[m] = np.searchsorted(lab, np.arange(K), side="left") / len(lab)
    out[:, 0] = 0.0
    return out


def _shrink(covs: np.ndarray, blocks: tuple[int, ...], beta: float) -> np.ndarray:
    """(1 - beta) Sigma + beta (tr Sigma / n) I per diagonal block of each covariance."""
    if beta == 0.0:
        return covs
    out = covs * (1.0 - beta)
    start = 0
    for n in blocks:
        blk = slice(start, start + n)
        iso = np.trace(covs[..., blk, blk], axis1=-2, axis2=-1) / n
        out[..., blk, blk] += beta * iso[..., None, None] * np.eye(n)
        start += n
    return out


def _control_weights(demos: list[np.ndarray], layout: str) -> np.ndarray:
    """W (D,) in R = r W: 1 / the demos' mean variance per block (position | orientation for
    poses, all axes otherwise), so r is relative to the data's spread, not to its units."""
    X = np.concatenate(demos, axis=0)
    var = X.var(axis=0)
    blocks = [POSITION, ORIENTATION] if layout == "pose" else [slice(0, X.shape[1])]
    w = np.empty(X.shape[1])
    for blk in blocks:
        spread = float(var[blk].mean())
        # a block that never moves (a constant orientation) has no spread to be relative to
        w[blk] = 1.0 / spread if spread > 1e-12 else 1.0
    return w


def align_local_quaternions(X: np.ndarray, refs: np.ndarray | None = None):
    """Put each frame's local quaternions on one hemisphere (that of their average rotation)."""
    X = X.copy()
    P = X.shape[1]
    out_refs = np.empty((P, 4))
    for j in range(P):
        q = X[:, j, ORIENTATION]
        if refs is None:
            # principal eigenvector of sum q q^T: the sign-free average rotation
            w, v = np.linalg.eigh(q.T @ q)
            ref = v[:, -1]
            ref = ref if ref[0] >= 0 else -ref
        else:
            ref = refs[j]
        s = np.sign(q @ ref)
        s[s == 0] = 1.0
        X[:, j, ORIENTATION] = q * s[:, None]
        out_refs[j] = ref
    return X, out_refs


def _split(labels: np.ndarray, lengths: list[int]) -> list[np.ndarray]:
    return np.split(labels, np.cumsum(lengths)[:-1])


def _collapse_reason(labels: list[np.ndarray], K: int, M: int, min_segment: int) -> str | None:
    """Why a fit is degenerate: one state swallowing a whole demo (states per demo instead of
    per task phase), a state that never lasts ``min_segment`` steps, or a dead state."""
    longest = np.zeros(K, dtype=int)
    for m, lab in enumerate(labels):
        counts = np.bincount(lab, minlength=K)
        if K > 1 and counts.max() >= 0.9 * len(lab):
            return f"state {int(np.argmax(counts))} takes {counts.max()} of the {len(lab)} steps of demo {m}"
        for state, dur in hsmm.segments(lab, min_segment):
            longest[state] = max(longest[state], dur)
    for k in range(K):
        if longest[k] == 0:
            return f"state {k} explains no step of any demo"
        if longest[k] < min_segment:
            return f"state {k} never lasts {min_segment} steps"
    return None


def _single_demo_states(labels: list[np.ndarray], K: int, min_segment: int) -> list[int]:
    """States that only one demo visits for at least ``min_segment`` steps."""
    visitors = np.zeros(K, dtype=int)
    for lab in labels:
        seen = {state for state, dur in hsmm.segments(lab, min_segment) if dur >= min_segment}
        visitors[sorted(seen)] += 1
    return [int(k) for k in np.flatnonzero(visitors < 2)]


def _temporal_order(labels: list[np.ndarray], K: int) -> np.ndarray:
    """Mean normalised time of each state: states are renumbered in the order the task visits them."""
    total = np.zeros(K)
    count = np.zeros(K)
    for lab in labels:
        t = np.linspace(0.0, 1.0, len(lab))
        np.add.at(total, lab, t)
        np.add.at(count, lab, 1)
    return np.where(count > 0, total / np.maximum(count, 1), 2.0)
