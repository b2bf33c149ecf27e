"""Full TP-HSMM EM: forward-backward over the explicit-duration model (Yu & Kobayashi 2006).

The paper (Sect. 3.1) fits the spatial TP-GMM and then counts transitions, calling batch HSMM
training too expensive. Here the per-frame Gaussians (Eqs. 16-19, with the HSMM's state
posteriors in place of the GMM's responsibilities), the Gaussian durations, the transitions
and the initial state are re-estimated together from one forward-backward pass per demo.

The joint state is (state i, remaining duration r, counting the current step), as in
:func:`fathom.tphsmm.hsmm.forward`; each step is scaled by its total so nothing underflows,
and the kernel is compiled (Numba): O(T K (K + d_max)) per demo and iteration.

Topologies: ``left-right`` is the strict chain 0 -> 1 -> ... -> K-1 that every demo traverses
once, starting in state 0 and ending in state K-1 at its last step (one task sequence shared
by every demonstration); ``ergodic`` learns the transitions (no self-transitions: durations
are explicit) and the initial state, and the last segment of a demo may be cut off.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from fathom.tphsmm.hsmm import MIN_LOG_RATIO, duration_pmf
from fathom.tphsmm.tpgmm import (
    _log_component_densities,
    _m_step,
    _trace_weighted_inverse,
    block_mask,
    floor_per_axis,
    outer_products,
)

TOPOLOGIES = ("left-right", "ergodic")
# Duration support kept in the pass: mean + this many standard deviations (all of T at first).
SUPPORT_SD = 5.0


def duration_support(mean: np.ndarray, var: np.ndarray, d_max: int) -> np.ndarray:
    """Per state, how many durations (1..n) the pass keeps: up to mean + SUPPORT_SD sd."""
    return np.clip(np.ceil(mean + SUPPORT_SD * np.sqrt(var)), 1, d_max).astype(np.int64)


@dataclass(frozen=True)
class HSMMResult:
    priors: np.ndarray  # (K,) occupancy fractions
    means: np.ndarray  # (K, P, D)
    covariances: np.ndarray  # (K, P, D, D)
    transition_counts: np.ndarray  # (K, K) expected transitions i -> j, zero diagonal
    initial_counts: np.ndarray  # (K,) expected first states
    duration_count: np.ndarray  # (K,) expected segments per state
    duration_mean: np.ndarray  # (K,) steps
    duration_var: np.ndarray  # (K,) steps^2
    log_likelihood: np.ndarray  # per iteration, penalised by the variance-floor prior
    posteriors: np.ndarray  # (N, K) P(state at n | the demo)
    n_iter: int
    converged: bool


def forward_backward(obs, trans, initial, pmf, end_in_last: bool, support=None):
    """:func:`_forward_backward` with its arguments always of the same types, so it is compiled
    once (on first use, not at import: services that only need quaternions do not pay for it)
    and then loaded from the on-disk cache."""
    c = lambda a: np.require(a, np.float64, ["C", "W"])  # noqa: E731  (a read-only model array: copied)
    if support is None:
        support = np.full(pmf.shape[0], pmf.shape[1])
    return _forward_backward(c(obs), c(trans), c(initial), c(pmf), bool(end_in_last),
                             np.ascontiguousarray(support, dtype=np.int64))


@njit(cache=True)
def _forward_backward(obs, trans, initial, pmf, end_in_last, support):
    """One demo. obs (T, K) emission likelihoods scaled per step (max 1); trans (K, K) with a
    zero diagonal; pmf (K, d_max) durations 1..d_max, zero beyond ``support[i]`` (K,) for state
    i, where the loops stop (a state with a narrow duration costs less).

    Returns (log P(obs) - the scaling's share, gamma (T, K), durations (K, d_max) expected
    segment counts per duration, transitions (K, K) expected counts, first state (K,)); a
    log-likelihood of -inf when no segmentation explains the demo."""
    T, K = obs.shape
    d_max = pmf.shape[1]
    fw = np.zeros((T, K, d_max))
    scale = np.empty(T)
    enter = np.empty((T, K))  # mass entering state i at t (before its duration and emission)
    for t in range(T):
        total = 0.0
        for i in range(K):
            if t == 0:
                e = initial[i]
            else:
                e = 0.0
                for j in range(K):
                    e += fw[t - 1, j, 0] * trans[j, i]
            enter[t, i] = e
            o = obs[t, i]
            n = support[i]
            for r in range(n):
                v = e * pmf[i, r]
                if t > 0 and r + 1 < n:
                    v += fw[t - 1, i, r + 1]  # one step further into the same segment
                v *= o
                fw[t, i, r] = v
                total += v
        if not total > 0.0:
            return -np.inf, np.zeros((T, K)), np.zeros((K, d_max)), np.zeros((K, K)), np.zeros(K)
        scale[t] = total
        inv = 1.0 / total
        for i in range(K):
            for r in range(support[i]):
                fw[t, i, r] *= inv
    bw = np.zeros((T, K, d_max))
    if end_in_last:
        bw[T - 1, K - 1, 0] = 1.0  # the demo ends exactly where the last state's segment ends
    else:
        bw[T - 1] = 1.0
    z = 0.0
    for i in range(K):
        for r in range(d_max):
            z += fw[T - 1, i, r] * bw[T - 1, i, r]
    if not z > 0.0:
        return -np.inf, np.zeros((T, K)), np.zeros((K, d_max)), np.zeros((K, K)), np.zeros(K)
    start_w = np.empty(K)  # sum_r p_j(r) N_{t+1,j} beta_{t+1}(j, r) / c_{t+1}
    for t in range(T - 2, -1, -1):
        inv = 1.0 / scale[t + 1]
        for j in range(K):
            s = 0.0
            for r in range(support[j]):
                s += pmf[j, r] * bw[t + 1, j, r]
            start_w[j] = s * obs[t + 1, j] * inv
        for i in range(K):
            s = 0.0
            for j in range(K):
                s += trans[i, j] * start_w[j]
            bw[t, i, 0] = s
            o = obs[t + 1, i] * inv
            for r in range(1, support[i]):
                bw[t, i, r] = o * bw[t + 1, i, r - 1]
    gamma = np.zeros((T, K))
    durations = np.zeros((K, d_max))
    transitions = np.zeros((K, K))
    first = np.zeros(K)
    iz = 1.0 / z
    for t in range(T):
        inv = 1.0 / scale[t]
        for i in range(K):
            g = 0.0
            for r in range(support[i]):
                g += fw[t, i, r] * bw[t, i, r]
            gamma[t, i] = g * iz
            # segments of state i that start at t with duration r + 1
            e = enter[t, i] * obs[t, i] * inv * iz
            if e == 0.0:
                continue
            s = 0.0
            for r in range(support[i]):
                w = pmf[i, r] * bw[t, i, r]
                durations[i, r] += e * w
                s += w
            if t == 0:
                first[i] += e * s
            else:
                # split the entering mass by the state it came from
                for j in range(K):
                    transitions[j, i] += fw[t - 1, j, 0] * trans[j, i] * obs[t, i] * inv * iz * s
    loglik = np.log(z)
    for t in range(T):
        loglik += np.log(scale[t])
    return loglik, gamma, durations, transitions, first


def _truncated_pmf(mean, var, support, d_min: int = 1):
    """Gaussian durations on d_min..support[i], zero elsewhere, each row normalised."""
    pmf = duration_pmf(mean, var, int(support.max()))
    pmf[np.arange(pmf.shape[1])[None, :] >= support[:, None]] = 0.0
    return _at_least(pmf, d_min)


def _at_least(pmf: np.ndarray, d_min: int) -> np.ndarray:
    """Durations shorter than d_min steps made impossible (rows renormalised; a row with no mass
    left at d_min or beyond gets it all at the shortest allowed duration)."""
    pmf = pmf.copy()
    if d_min > 1:
        pmf[:, : d_min - 1] = 0.0
    total = pmf.sum(axis=1, keepdims=True)
    empty = total[:, 0] <= 0.0
    if np.any(empty):
        pmf[empty, min(d_min, pmf.shape[1]) - 1] = 1.0
        total = pmf.sum(axis=1, keepdims=True)
    return pmf / total


def _scaled_obs(log_dens: np.ndarray) -> tuple[np.ndarray, float]:
    """Emission likelihoods relative to the best state per step, floored (as in the forward)."""
    m = log_dens.max(axis=1, keepdims=True)
    return np.exp(np.maximum(log_dens - m, -MIN_LOG_RATIO)), float(m.sum())


def _durations_m_step(counts: np.ndarray, floor: float):
    """Gaussian durations from the expected segment counts per duration (K, d_max)."""
    d = np.arange(1, counts.shape[1] + 1, dtype=float)
    n = counts.sum(axis=1)
    safe = np.maximum(n, 1e-300)
    mean = counts @ d / safe
    var = counts @ (d**2) / safe - mean**2
    return n, np.where(n > 0, mean, 1.0), np.maximum(var, floor)


def _reseed(gamma: np.ndarray, starts: np.ndarray, k: int) -> np.ndarray:
    """Hard assignments in which state k takes the half of its longer neighbour's segment
    next to it, in every demo (a left-right chain keeps its order)."""
    N, K = gamma.shape
    out = np.zeros_like(gamma)
    for a, b in zip(starts[:-1], starts[1:]):
        lab = np.maximum.accumulate(np.argmax(gamma[a:b], axis=1))
        segs = [np.flatnonzero(lab == j) for j in range(K)]
        left = len(segs[k - 1]) if k > 0 else -1
        right = len(segs[k + 1]) if k + 1 < K else -1
        if right >= left and right >= 2:
            idx = segs[k + 1]
            lab[idx[: len(idx) // 2]] = k
        elif left >= 2:
            idx = segs[k - 1]
            lab[idx[len(idx) - len(idx) // 2:]] = k
        out[a + np.arange(b - a), lab] = 1.0
    return out


def fit_hsmm_em(
    X: np.ndarray,
    lengths: list[int],
    n_states: int,
    resp0: np.ndarray,
    *,
    topology: str = "left-right",
    transition_counts0: np.ndarray | None = None,
    initial_counts0: np.ndarray | None = None,
    variance_floor: float = 1e-3,
    blocks: tuple[int, ...] | None = None,
    duration_floor: float = 1.0,
    max_iter: int = 100,
    tol: float = 1e-4,
    d_min: int = 1,
    durations0: tuple[np.ndarray, np.ndarray] | None = None,
    reseed_below: float = 0.0,
    max_reseeds: int = 0,
) -> HSMMResult:
    """EM for the TP-HSMM. X (N, P, D) data seen from each frame; ``resp0`` (N, K) the state
    assignments to start from (time slices for a left-right task, a TP-GMM fit otherwise).

    ``d_min``: no segment lasts fewer steps (the forward-backward gives shorter durations no
    mass), so no state can be entered and left in one step. ``durations0``: (mean, var) to
    start the durations from (a continued fit) instead of the broad guess from ``resp0``.
    ``reseed_below``: a left-right state whose expected occupancy in some demo is under this
    many steps is re-initialised (up to ``max_reseeds`` times in all) by giving it half of its
    longer neighbour's segment in every demo; the log-likelihood history restarts there.
    """
    if topology not in TOPOLOGIES:
        raise ValueError(f"topology must be one of {TOPOLOGIES}, got {topology!r}")
    N, P, D = X.shape
    K = n_states
    mask = block_mask(D, blocks)
    floor_lambda = floor_per_axis(X, variance_floor, blocks) * (N / K)
    outer = outer_products(X)
    starts = np.concatenate([[0], np.cumsum(lengths)])
    T_max = int(max(lengths))
    priors, means, covs = _m_step(X, resp0, floor_lambda, mask, outer)

    # temporal start: segment lengths of the initial assignments, with a broad variance so the
    # first pass can move the boundaries anywhere
    occupancy = np.array([[resp0[a:b, k].sum() for k in range(K)] for a, b in zip(starts[:-1], starts[1:])])
    dur_mean = np.maximum(occupancy.mean(axis=0), 1.0)
    dur_var = np.maximum((0.5 * dur_mean) ** 2, duration_floor)
    if durations0 is not None:
        dur_mean, dur_var = (np.array(a, dtype=float) for a in durations0)
    if topology == "left-right":
        trans = np.eye(K, k=1)
        initial = np.eye(K)[0]
    else:
        counts = np.array(transition_counts0, dtype=float) if transition_counts0 is not None else np.ones((K, K))
        np.fill_diagonal(counts, 0.0)
        counts += 1e-3 * (1.0 - np.eye(K))  # every transition stays possible
        trans = counts / counts.sum(axis=1, keepdims=True)
        ic = np.array(initial_counts0, dtype=float) if initial_counts0 is not None else np.ones(K)
        initial = (ic + 1e-3) / (ic + 1e-3).sum()
    end_in_last = topology == "left-right"

    history: list[float] = []
    converged = False
    gamma = resp0
    stats = None
    reseeds = 0
    it = 0
    for it in range(1, max_iter + 1):
        log_dens, lam = _log_component_densities(X, means, covs, outer)
        support = np.maximum(duration_support(dur_mean, dur_var, T_max), min(d_min, T_max))
        d_max = int(support.max())
        pmf = _truncated_pmf(dur_mean, dur_var, support, d_min)
        total = 0.0
        gamma = np.empty((N, K))
        dur_counts = np.zeros((K, pmf.shape[1]))
        trans_counts = np.zeros((K, K))
        first = np.zeros(K)
        for m in range(len(lengths)):
            a, b = starts[m], starts[m + 1]
            obs, offset = _scaled_obs(log_dens[a:b])
            ll, g, dc, tc, fs = forward_backward(obs, trans, initial, pmf, end_in_last, support)
            if not np.isfinite(ll) and d_max < T_max:
                # the truncated support cannot place this demo's segments: use all of it
                pmf_full = _at_least(duration_pmf(dur_mean, dur_var, T_max), d_min)
                full = np.full(K, T_max, dtype=np.int64)
                ll, g, dc_full, tc, fs = forward_backward(obs, trans, initial, pmf_full, end_in_last, full)
                if np.isfinite(ll):
                    grown = np.zeros((K, T_max))
                    grown[:, : dur_counts.shape[1]] = dur_counts
                    dur_counts = grown
                    pmf = pmf_full
                    dc = dc_full
            if not np.isfinite(ll):
                raise ValueError(
                    f"demo {m} ({b - a} steps) cannot be segmented into the {K} states of a {topology} "
                    "model: use fewer states"
                )
            total += ll + offset
            gamma[a:b] = g
            width = dc.shape[1]
            if width > dur_counts.shape[1]:
                grown = np.zeros((K, width))
                grown[:, : dur_counts.shape[1]] = dur_counts
                dur_counts = grown
            dur_counts[:, :width] += dc
            trans_counts += tc
            first += fs
        objective = total - 0.5 * float(np.sum(_trace_weighted_inverse(lam, floor_lambda)))
        history.append(objective)
        stats = (trans_counts, first, dur_counts)
        if reseeds < max_reseeds and topology == "left-right" and it < max_iter:
            occ = np.add.reduceat(gamma, starts[:-1], axis=0)  # (M, K) expected steps per demo
            thin = np.flatnonzero(occ.min(axis=0) < reseed_below)
            if len(thin):
                reseeds += 1
                gamma = _reseed(gamma, starts, int(thin[0]))
                history = []  # a new start: the objective before it is not comparable
                priors, means, covs = _m_step(X, gamma, floor_lambda, mask, outer)
                occupancy = np.add.reduceat(gamma, starts[:-1], axis=0)
                dur_mean = np.maximum(occupancy.mean(axis=0), float(d_min))
                dur_var = np.maximum((0.5 * dur_mean) ** 2, duration_floor)
                continue
        if len(history) > 1 and abs(history[-1] - history[-2]) <= tol * N:  # nats per sample
            converged = True
            break
        # M-step: spatial part from the HSMM posteriors (Eqs. 17-19), then durations and
        # transitions from the expected counts
        priors, means, covs = _m_step(X, gamma, floor_lambda, mask, outer)
        _, dur_mean, dur_var = _durations_m_step(dur_counts, duration_floor)
        if topology == "ergodic":
            rows = trans_counts + 1e-3 * (1.0 - np.eye(K))
            trans = rows / rows.sum(axis=1, keepdims=True)
            initial = (first + 1e-3) / (first + 1e-3).sum()
    # end on an M-step, so the parameters are those the last posteriors call for
    trans_counts, first, dur_counts = stats
    priors, means, covs = _m_step(X, gamma, floor_lambda, mask, outer)
    n_seg, mean, var = _durations_m_step(dur_counts, duration_floor)
    if topology == "left-right":
        M = len(lengths)
        trans_counts = np.eye(K, k=1) * M  # every demo makes every chain step exactly once
        first = np.eye(K)[0] * M
    return HSMMResult(
        priors=priors, means=means, covariances=covs,
        transition_counts=trans_counts, initial_counts=first,
        duration_count=n_seg, duration_mean=mean, duration_var=var,
        log_likelihood=np.asarray(history), posteriors=gamma, n_iter=it, converged=converged,
    )
