"""The temporal part of the TP-HSMM (Sect. 3.1, 3.2, Appendix II).

Durations are per-state Gaussians kept as running statistics; transitions count non-self
transitions only; adding a demonstration updates both incrementally (the paper's online
property). The forward variable is computed with the explicit-duration recursion of Yu &
Kobayashi (2006): the joint state is (state i, remaining duration r), which costs
O(T K (K + d_max)) instead of the naive O(T K^2 d_max) of Eq. 20, and is scaled per step, so
nothing underflows however long the horizon.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Durations shorter than this (in steps) are treated as label noise and merged.
MIN_SEGMENT = 2
# Emission ratios below e^-MIN_LOG_RATIO (vs the best state at that step) are floored.
MIN_LOG_RATIO = 200.0


@dataclass(frozen=True)
class DurationStats:
    """Running duration statistics (Welford): count, mean, M2 per state."""

    count: np.ndarray  # (K,)
    mean: np.ndarray  # (K,)
    m2: np.ndarray  # (K,)

    @classmethod
    def empty(cls, n_states: int) -> "DurationStats":
        z = np.zeros(n_states)
        return cls(z.copy(), z.copy(), z.copy())

    def add(self, state: int, duration: float) -> "DurationStats":
        count, mean, m2 = self.count.copy(), self.mean.copy(), self.m2.copy()
        count[state] += 1
        delta = duration - mean[state]
        mean[state] += delta / count[state]
        m2[state] += delta * (duration - mean[state])
        return DurationStats(count, mean, m2)

    def variance(self, floor: float) -> np.ndarray:
        var = np.where(self.count > 1, self.m2 / np.maximum(self.count - 1, 1), 0.0)
        return np.maximum(var, floor)


def segments(labels: np.ndarray, min_segment: int = MIN_SEGMENT) -> list[tuple[int, int]]:
    """Run-length segments (state, duration) of a label sequence, short runs merged away.

    A run shorter than ``min_segment`` (state-probability flicker at a boundary) is absorbed by
    the previous segment (or the next one at the start), so no spurious 1-step states or
    transitions enter the statistics.
    """
    runs: list[list[int]] = []
    for lab in labels:
        if runs and runs[-1][0] == lab:
            runs[-1][1] += 1
        else:
            runs.append([int(lab), 1])
    changed = True
    while changed and len(runs) > 1:
        changed = False
        for idx, (lab, dur) in enumerate(runs):
            if dur < min_segment:
                target = idx - 1 if idx > 0 else idx + 1
                runs[target][1] += dur
                del runs[idx]
                changed = True
                break
        # merge neighbours that became equal
        merged: list[list[int]] = []
        for lab, dur in runs:
            if merged and merged[-1][0] == lab:
                merged[-1][1] += dur
            else:
                merged.append([lab, dur])
        runs = merged
    return [(lab, dur) for lab, dur in runs]


@dataclass(frozen=True)
class TemporalStats:
    """Sufficient statistics of the temporal model, updated one demonstration at a time."""

    transition_counts: np.ndarray  # (K, K), non-self transitions only
    initial_counts: np.ndarray  # (K,)
    durations: DurationStats

    @classmethod
    def empty(cls, n_states: int) -> "TemporalStats":
        return cls(np.zeros((n_states, n_states)), np.zeros(n_states), DurationStats.empty(n_states))

    def add_demo(self, labels: np.ndarray, min_segment: int = MIN_SEGMENT) -> "TemporalStats":
        segs = segments(labels, min_segment)
        counts = self.transition_counts.copy()
        init = self.initial_counts.copy()
        durations = self.durations
        init[segs[0][0]] += 1
        for (a, _), (b, _) in zip(segs[:-1], segs[1:]):
            counts[a, b] += 1  # c_ij += 1 for i != j (Sect. 3.1)
        for state, dur in segs:
            durations = durations.add(state, float(dur))
        return TemporalStats(counts, init, durations)


def transition_matrix(counts: np.ndarray) -> np.ndarray:
    """a_ij = c_ij / sum_j c_ij. A state never left (the task's end) keeps a_ii = 1 so the
    forward variable stays there instead of losing its mass."""
    rows = counts.sum(axis=1, keepdims=True)
    a = np.divide(counts, rows, out=np.zeros_like(counts), where=rows > 0)
    for i in np.flatnonzero(rows[:, 0] == 0):
        a[i, i] = 1.0
    return a


def duration_pmf(mean: np.ndarray, var: np.ndarray, d_max: int) -> np.ndarray:
    """p_i(d) for d = 1..d_max: the Gaussian N(d | mu_D, Sigma_D), normalised on 1..d_max."""
    d = np.arange(1, d_max + 1, dtype=float)
    logp = -0.5 * (d[None, :] - mean[:, None]) ** 2 / var[:, None]
    logp -= logp.max(axis=1, keepdims=True)
    p = np.exp(logp)
    return p / p.sum(axis=1, keepdims=True)


@dataclass(frozen=True)
class ForwardResult:
    """Filtered forward pass. ``alpha[t, i]`` = P(state i at t | observations up to t);
    ``joint`` = the final (K, d_max) distribution over (state, remaining duration), which seeds a
    continuation; ``log_likelihood`` of the observations."""

    alpha: np.ndarray  # (T, K)
    segment_end: np.ndarray  # (T, K): P(a segment of state i ends at t | obs up to t)
    joint: np.ndarray  # (K, d_max)
    log_likelihood: float

    @property
    def states(self) -> np.ndarray:
        return np.argmax(self.alpha, axis=1)


def start_joint(initial: np.ndarray, pmf: np.ndarray) -> np.ndarray:
    """(state, remaining duration) distribution at the first step: Pi_i p_i(r)."""
    return initial[:, None] * pmf


def forward(
    transitions: np.ndarray,
    pmf: np.ndarray,
    n_steps: int,
    *,
    initial: np.ndarray | None = None,
    joint0: np.ndarray | None = None,
    log_obs: np.ndarray | None = None,
) -> ForwardResult:
    """HSMM forward variable (Eq. 20) by the Yu-Kobayashi recursion, scaled per step.

    transitions (K, K), pmf (K, d_max) duration probabilities; start from ``initial`` (K,)
    (a new task) or from ``joint0`` (K, d_max) (continuing a previous pass). ``log_obs``
    (n_steps, K) are log N(xi_s | mu_i, Sigma_i); None means the generative process
    (N_{s,i} = 1, Sect. 3.2).

    Recursion, with r the remaining duration including the current step:
        joint_1(i, r)   = Pi_i p_i(r) N_1,i
        joint_t(i, r)   = [joint_{t-1}(i, r+1) + (sum_j joint_{t-1}(j, 1) a_ji) p_i(r)] N_t,i
    """
    K, d_max = pmf.shape
    if (initial is None) == (joint0 is None):
        raise ValueError("give exactly one of initial (a new task) or joint0 (a continuation)")
    alpha = np.empty((n_steps, K))
    seg_end = np.empty((n_steps, K))
    loglik = 0.0
    if log_obs is not None:
        m = log_obs.max(axis=1, keepdims=True)
        # Relative to the best state at each step; a floor of e^-MIN_LOG_RATIO keeps an
        # outlying sample (a disturbance, motion the model never saw) from zeroing every path.
        obs = np.exp(np.maximum(log_obs - m, -MIN_LOG_RATIO))
        loglik = float(m.sum())
    else:
        obs = None
    a_t = np.ascontiguousarray(transitions.T)
    first = initial[:, None] * pmf if initial is not None else _advance(joint0, a_t, pmf)
    # The joint at step t, as (remaining duration, state) rows, is rows t .. t + d_max of one
    # zero-padded buffer: shifting the remaining durations is free (the window slides) and the
    # window is contiguous, so the few numpy calls per step work in place.
    buf = np.zeros((n_steps + d_max, K))
    buf[:d_max] = first.T
    pmf_t = np.ascontiguousarray(pmf.T)
    enter_pmf = np.empty((d_max, K))
    scale = np.ones(n_steps)
    for t in range(n_steps):
        joint = buf[t : t + d_max]
        if t:
            # segments that ended at t-1 re-enter: (sum_j joint(j, 1) a_ji) p_i(r)
            np.multiply(buf[t - 1] @ transitions, pmf_t, out=enter_pmf)
            joint += enter_pmf
        if obs is not None:
            joint *= obs[t]
            occupancy = joint.sum(axis=0)
            c = occupancy.sum()
            if not c > 0.0:
                raise ValueError(f"observations at step {t} are impossible under every state")
            joint *= 1.0 / c
            alpha[t] = occupancy / c
            scale[t] = c
        else:
            alpha[t] = joint.sum(axis=0)
        seg_end[t] = joint[0]
    joint = buf[n_steps - 1 : n_steps - 1 + d_max].T.copy()
    if obs is not None:
        loglik += float(np.log(scale).sum())
    else:
        # generative: mass is conserved; renormalise once against rounding
        s = alpha.sum(axis=1, keepdims=True)
        alpha /= s
        seg_end /= s
    return ForwardResult(alpha, seg_end, joint, loglik)


class ForwardFilter:
    """The forward variable online: :func:`forward` continued as observations arrive.

    Per-run state beside an immutable model (the model is the transitions and durations): new
    observations are filtered from where the last ones left off, so a long observed history
    never has to be filtered again. ``start`` continues from a batch :func:`forward` result
    over earlier observations; the result is the same as one batch pass over all of them.
    """

    def __init__(self, transitions: np.ndarray, pmf: np.ndarray, initial: np.ndarray,
                 start: ForwardResult | None = None, n_start: int = 0):
        self._a = transitions
        self._pmf = pmf
        self._initial = initial
        self.joint = self.alpha = self.segment_end = None
        self.log_likelihood = 0.0
        self.n = 0
        if start is not None:
            self._take(start, int(n_start or len(start.alpha)), float(start.log_likelihood))

    def _take(self, res: ForwardResult, n: int, log_likelihood: float) -> None:
        self.joint = res.joint
        self.alpha = res.alpha[-1].copy()
        self.segment_end = res.segment_end[-1].copy()
        self.log_likelihood = log_likelihood
        self.n = n

    def extend(self, log_obs: np.ndarray) -> None:
        """Observations' log N(xi | mu_i, Sigma_i), (T, K): one :func:`forward` pass that
        continues from the current state."""
        log_obs = np.atleast_2d(np.asarray(log_obs, dtype=float))
        if not len(log_obs):
            return
        if self.n == 0:
            res = forward(self._a, self._pmf, len(log_obs), initial=self._initial, log_obs=log_obs)
        else:
            res = forward(self._a, self._pmf, len(log_obs), joint0=self.joint, log_obs=log_obs)
        self._take(res, self.n + len(log_obs), self.log_likelihood + res.log_likelihood)

    def update(self, log_obs: np.ndarray) -> np.ndarray:
        """One observation (K,) in; P(state | all so far) (K,) out."""
        self.extend(np.asarray(log_obs, dtype=float)[None])
        return self.alpha

    def result(self) -> ForwardResult:
        """The filtered state at the last observation, as a one-step :class:`ForwardResult`
        (``alpha[-1]``, ``joint`` to continue from, the log-likelihood of everything seen)."""
        if self.n == 0:
            raise ValueError("the filter has seen no observation yet")
        return ForwardResult(self.alpha[None].copy(), self.segment_end[None].copy(), self.joint.copy(), self.log_likelihood)


def topological_order(transitions: np.ndarray) -> list[int] | None:
    """States ordered so every transition between non-terminal states goes forward, or None
    when the transition graph has a cycle (then only the step recursion applies)."""
    K = transitions.shape[0]
    terminal = np.isclose(np.diag(transitions), 1.0)
    edges = (transitions > 0) & ~np.eye(K, dtype=bool)
    indeg = edges.sum(axis=0)
    order, ready = [], [i for i in range(K) if indeg[i] == 0]
    while ready:
        i = ready.pop(0)
        order.append(i)
        for j in np.flatnonzero(edges[i]):
            indeg[j] -= 1
            if indeg[j] == 0:
                ready.append(j)
    if len(order) < K or np.any(np.diag(transitions)[~terminal] > 0):
        return None
    return order


def generative(
    transitions: np.ndarray,
    pmf: np.ndarray,
    n_steps: int,
    *,
    initial: np.ndarray | None = None,
    joint0: np.ndarray | None = None,
    order: list[int] | None | str = "auto",
) -> ForwardResult:
    """The generative forward variable (N_{s,i} = 1) without a per-step loop.

    Without observations the recursion is linear, and for a task model (transitions without
    cycles, terminal states that keep their mass) it unrolls into convolutions, one state at a
    time in topological order:
        enter_i(t) = sum_j a_ji end_j(t-1),        end_j = end0_j + enter_j * p_j
        alpha_i(t) = occ0_i(t) + (enter_i * S_i)(t),   S_i(k) = P(d_i > k)
    Falls back to :func:`forward` when the graph has a cycle. Equal to it to rounding.
    """
    K, d_max = pmf.shape
    if isinstance(order, str):
        order = topological_order(transitions)
    if order is None:
        return forward(transitions, pmf, n_steps, initial=initial, joint0=joint0)
    if (initial is None) == (joint0 is None):
        raise ValueError("give exactly one of initial (a new task) or joint0 (a continuation)")
    start = initial[:, None] * pmf if initial is not None else _advance(joint0, np.ascontiguousarray(transitions.T), pmf)
    T = n_steps
    # the segment in progress at step 0: it ends at t with probability start(i, t+1)
    end0 = np.zeros((K, T))
    n0 = min(d_max, T)
    end0[:, :n0] = start[:, :n0]
    tail = np.cumsum(start[:, ::-1], axis=1)[:, ::-1]  # tail[i, r-1] = sum_{r' >= r} start(i, r')
    occ0 = np.zeros((K, T))
    occ0[:, :n0] = tail[:, :n0]
    survival = np.concatenate([np.ones((K, 1)), 1.0 - np.cumsum(pmf, axis=1)[:, :-1]], axis=1)  # S(k), k = 0..d_max-1
    terminal = np.isclose(np.diag(transitions), 1.0)
    enter = np.zeros((K, T))
    end = np.zeros((K, T))
    alpha = np.empty((T, K))
    for i in order:
        for j in np.flatnonzero(transitions[:, i] > 0):
            if j != i:
                enter[i, 1:] += transitions[j, i] * end[j, :-1]
        if terminal[i]:
            alpha[:, i] = start[i].sum() + np.cumsum(enter[i])
            continue
        end[i] = end0[i] + np.convolve(enter[i], pmf[i])[:T]
        alpha[:, i] = occ0[i] + np.convolve(enter[i], survival[i])[:T]
    seg_end = end.T.copy()
    seg_end[:, terminal] = 0.0
    total = alpha.sum(axis=1, keepdims=True)
    alpha /= total
    # the (state, remaining) joint at the last step is only needed to continue a pass
    return ForwardResult(alpha, seg_end / total, np.zeros((0, 0)), 0.0)


def _advance(joint: np.ndarray, a_t: np.ndarray, pmf: np.ndarray) -> np.ndarray:
    """One step of the duration clock: shift remaining durations, re-enter after ends."""
    enter = a_t @ joint[:, 0]  # sum_j joint(j, 1) a_ji
    nxt = np.empty_like(joint)
    nxt[:, :-1] = joint[:, 1:]
    nxt[:, -1] = 0.0
    nxt += enter[:, None] * pmf
    return nxt


def forward_naive(transitions, pmf, initial, obs) -> np.ndarray:
    """Eq. 20 literally, in the linear domain (for tests on small cases only).

    Returns alpha_{i,t} = P(xi_1..t, a segment of state i ends at t), (T, K).
    """
    T = obs.shape[0]
    K, d_max = pmf.shape
    alpha = np.zeros((T, K))
    for t in range(T):
        for i in range(K):
            total = 0.0
            if t + 1 <= d_max:
                total += initial[i] * pmf[i, t] * np.prod(obs[: t + 1, i])
            for d in range(1, min(t, d_max) + 1):
                emit = pmf[i, d - 1] * np.prod(obs[t - d + 1 : t + 1, i])
                for j in range(K):
                    total += alpha[t - d, j] * transitions[j, i] * emit
            alpha[t, i] = total
    return alpha
