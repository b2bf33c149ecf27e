"""Each state's mean path through its segment, for the plan's reference (Sect. 3.3).

A state's Gaussian (Eqs. 2-5) describes everywhere the demonstrations were while in that
state. Through a segment that travels, its mean is the segment's middle and its covariance is
stretched along the travel, so the paper's step-wise reference (the mean, held for the whole
segment) makes the plan stand near the middle and move late; with few states each segment
travels far and the plan cuts the task's corners. The paper's reference has a velocity part
(mu_q = [mu^x, mu^xdot], Sect. 3.3) that the position-only Gaussians leave at zero.

Here each state also keeps, per frame, the least-squares polynomial of its local samples in
the phase of the segment, s in [-1/2, 1/2] (how far through its run of the state a sample
is):

    x^(j)(s) = a + b s + c s^2

``a`` is where the segment's middle is, ``b`` the travel over the segment (the mean velocity
times the duration), ``c`` its bend; with it, the covariance of the samples about that path
(the travel no longer counts as spread). In new frames each frame's path maps like a mean
(Eq. 4: ``a`` with A and b, the other terms with A alone) and the frames' paths multiply with
those covariances (Eq. 5; for fixed covariances the product is linear in the means, so the
product of paths is a path). The finite-horizon LQT then tracks, at each step, the point of
its state's path at that step's phase with the path's precision.

The covariance about a path changes along it (:func:`spread`): through a segment that goes
from the start frame's neighbourhood to a via point held in the goal frame, the demos agree in
the start frame at the segment's start and in the goal frame at its end, and one covariance
for the whole segment weighs both frames alike everywhere (with three states the plan's
reference began 4 cm from where every demo started). As the covariance of a probabilistic
movement primitive (Paraschos et al., NIPS 2013), each demo's own path through the segment is
fitted too, and at phase s the covariance is

    Sigma(s) = W + sum_b phi(s)^T V_b phi(s) I_b,    phi(s) = [1, s, s^2]

with V_b the spread (C x C) of the demos' own coefficients about the state's path on the
covariance block b (position, orientation), per axis, and W the covariance of the samples
about their own demo's path (floored, then shrunk as before). Mapped into new frames per frame
(Eq. 4) and multiplied at each step (Eq. 5), the frame the demos agree in at that phase leads
there.

The segmentation (the EM) and everything else that uses the states' Gaussians (frame
importance, mapping, the locator) are unchanged.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from fathom.tphsmm.lqt import cholesky_into
from fathom.tphsmm.tpgmm import block_mask, floor_per_axis

# the polynomial's degree: 1 is the paper's mean velocity, 2 adds the bend (chosen on the
# pose-task families' tuning seeds: with three states, 19.9 mm RMSE at degree 0, 16.5 at 1,
# 13.4 at 2, 12.8 at 3; from five states on every degree from 1 is within 0.3 mm)
DEGREE = 2
MAX_DEGREE = 3


def run_phases(states: np.ndarray, lengths: np.ndarray | None = None, offsets: np.ndarray | None = None) -> np.ndarray:
    """(T,) the phase in [-1/2, 1/2] of each step within its run of one state.

    Step i of a run of L steps is at ((offset + i + 1/2) / length) - 1/2, capped at 1/2: by
    default offset 0 and length L (the run is the whole segment); ``lengths`` / ``offsets``
    (one per run) for a run that is only part of its segment (a plan that starts inside one,
    or ends before or after the segment would)."""
    states = np.asarray(states)
    T = len(states)
    bounds = np.concatenate([[0], np.flatnonzero(np.diff(states)) + 1, [T]])
    s = np.empty(T)
    for r, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
        total = float(b - a) if lengths is None else float(lengths[r])
        start = 0.0 if offsets is None else float(offsets[r])
        s[a:b] = np.minimum((start + np.arange(b - a) + 0.5) / max(total, 1.0), 1.0) - 0.5
    return s


def basis(s: np.ndarray, degree: int) -> np.ndarray:
    """(T, degree + 1): 1, s, s^2, ..."""
    return np.asarray(s, dtype=float)[:, None] ** np.arange(degree + 1)[None]


def fit(X: np.ndarray, labels: list[np.ndarray], degree: int, variance_floor: float, blocks,
        means: np.ndarray, covariances: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per state and frame, the path and the covariance about it.

    X (N, P, D) the demos seen from each frame (Eq. 1), ``labels`` each demo's state per step,
    ``means`` (K, P, D) / ``covariances`` (K, P, D, D) the states' Gaussians (a state that no
    step is labelled with keeps its Gaussian as a still path). Returns coefficients
    (K, degree + 1, P, D) and covariances (K, P, D, D), floored as the EM's (the
    variance-floor prior, Eq. 19) and kept to the covariance blocks."""
    N, P, D = X.shape
    K = means.shape[0]
    s = np.concatenate([run_phases(lab) for lab in labels])
    lab = np.concatenate([np.asarray(v) for v in labels])
    floor = floor_per_axis(X, variance_floor, blocks) * (N / K)  # as the EM's prior
    mask = block_mask(D, blocks)
    coefs = np.zeros((K, degree + 1, P, D))
    covs = np.zeros((K, P, D, D))
    flat = X.reshape(N, P * D)
    idx = np.arange(D)
    for k in range(K):
        sel = lab == k
        n = int(sel.sum())
        if n == 0:
            coefs[k, 0], covs[k] = means[k], covariances[k]
            continue
        B = basis(s[sel], degree)
        # fewer distinct phases than terms (a state of one or two steps): the lower terms only
        rank = min(degree + 1, len(np.unique(s[sel])))
        c, *_ = np.linalg.lstsq(B[:, :rank], flat[sel], rcond=None)
        coefs[k, :rank] = c.reshape(rank, P, D)
        res = (flat[sel] - B[:, :rank] @ c).reshape(n, P, D)
        scatter = np.einsum("npi,npj->pij", res, res)
        scatter[:, idx, idx] += floor
        cov = scatter / n
        if mask is not None:
            cov = cov * mask
        covs[k] = 0.5 * (cov + np.swapaxes(cov, -1, -2))
    return coefs, covs


def spread(X: np.ndarray, labels: list[np.ndarray], coefs: np.ndarray, covariances: np.ndarray,
           variance_floor: float, blocks) -> tuple[np.ndarray, np.ndarray]:
    """Per state and frame, the covariance about the path as it changes along the phase:
    (V (K, P, B, C, C), W (K, P, D, D)); at phase s, W plus, on each covariance block b (B of
    them: position and orientation for a pose, else one), phi(s)^T V_b phi(s) times the
    identity (the module's description; C = degree + 1, phi(s) = [1, s, s^2]).

    V_b: how far each demo's own least-squares path through the state (its samples at their
    phases) lies from the state's path ``coefs`` (K, C, P, D), per axis of the block, over
    the demos with more samples in the state than terms: V_b[c, e] = mean over demos and the
    block's axes of dev_c dev_e (a covariance over the coefficients kept to its isotropic
    part: six demos say how far their paths spread along the phase, not in which shape, as
    ``path_shrinkage`` says for W). W: the covariance of the samples about their own demo's
    path, floored as the EM's and as :func:`fit`'s, kept to the blocks. A state that fewer
    than two demos' own paths are fitted in keeps ``covariances`` (:func:`fit`'s, about its
    path) with V = 0."""
    N, P, D = X.shape
    K, C = coefs.shape[:2]
    sizes = tuple(blocks) if blocks else (D,)
    edges = np.concatenate([[0], np.cumsum(sizes)])
    floor = floor_per_axis(X, variance_floor, blocks) * (N / K)
    mask = block_mask(D, blocks)
    V = np.zeros((K, P, len(sizes), C, C))
    W = np.zeros((K, P, D, D))
    idx = np.arange(D)
    starts = np.cumsum([0] + [len(lab) for lab in labels])
    phases = [run_phases(lab) for lab in labels]
    for k in range(K):
        devs, scatter, n = [], np.zeros((P, D, D)), 0
        for m, lab in enumerate(labels):
            sel = np.flatnonzero(np.asarray(lab) == k)
            if len(np.unique(phases[m][sel])) <= C:
                continue
            Y = X[starts[m] + sel].reshape(len(sel), P * D)
            B = basis(phases[m][sel], C - 1)
            c, *_ = np.linalg.lstsq(B, Y, rcond=None)
            res = (Y - B @ c).reshape(len(sel), P, D)
            scatter += np.einsum("npi,npj->pij", res, res)
            n += len(sel)
            devs.append(c.reshape(C, P, D) - coefs[k])
        if len(devs) < 2:
            W[k] = covariances[k]
            continue
        dev = np.stack(devs)  # (M, C, P, D)
        for j, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
            V[k, :, j] = np.einsum("mcpi,mepi->pce", dev[..., lo:hi], dev[..., lo:hi]) / (len(devs) * (hi - lo))
        scatter[:, idx, idx] += floor
        W[k] = scatter / n
    if mask is not None:
        W = W * mask
    return 0.5 * (V + np.swapaxes(V, -1, -2)), 0.5 * (W + np.swapaxes(W, -1, -2))


def spread_axes(A: np.ndarray, blocks) -> np.ndarray:
    """(P, B, D, D) what the identity on each covariance block of a frame's local axes is in
    the frames' axes (A (P, D, D), Eq. 4 for a covariance: A_b A_b^T, A_b the block's columns)."""
    D = A.shape[-1]
    sizes = tuple(blocks) if blocks else (D,)
    edges = np.concatenate([[0], np.cumsum(sizes)])
    return np.stack([A[:, :, lo:hi] @ np.swapaxes(A[:, :, lo:hi], -1, -2) for lo, hi in zip(edges[:-1], edges[1:])], axis=1)


def covariances_at(V: np.ndarray, G: np.ndarray, W: np.ndarray, states: np.ndarray, phases: np.ndarray) -> np.ndarray:
    """(T, P, D, D) each step's covariance about its state's path, per frame, at its phase:
    W + sum_b phi(s)^T V_b phi(s) G_b, with V (K, P, B, C, C), W (K, P, D, D) and G
    (K, P, B, D, D) each block's identity in these axes (:func:`spread`, :func:`spread_axes`)."""
    states = np.asarray(states)
    B = basis(phases, V.shape[-1] - 1)
    v = np.einsum("tc,tpbce,te->tpb", B, V[states], B)  # (T, P, B) each block's variance there
    return W[states] + np.einsum("tpb,tpbij->tpij", v, G[states])


def products(points: np.ndarray, covariances: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each step's frames' points multiplied (Eq. 5): points (T, P, D) with covariances
    (T, P, D, D) -> the product's mean (T, D) and precision (T, D, D), sum_p Sigma_p^-1."""
    return _products(np.ascontiguousarray(points, dtype=float), np.ascontiguousarray(covariances, dtype=float))


@njit(cache=True)
def _products(points, covs):
    """:func:`products`: per step and frame Sigma^-1 = L^-T L^-1 from the Cholesky factor
    (7 x 7 blocks: a per-matrix LAPACK call would cost more than the arithmetic)."""
    T, P, D = points.shape
    ref = np.empty((T, D))
    prec = np.zeros((T, D, D))
    L = np.empty((D, D))
    Li = np.empty((D, D))
    y = np.empty(D)
    z = np.empty(D)
    for t in range(T):
        y[:] = 0.0
        for p in range(P):
            cholesky_into(covs[t, p], L)
            # Li = L^-1 (lower), column by column
            for j in range(D):
                for i in range(D):
                    if i < j:
                        Li[i, j] = 0.0
                    else:
                        s = 1.0 if i == j else 0.0
                        for m in range(j, i):
                            s -= L[i, m] * Li[m, j]
                        Li[i, j] = s / L[i, i]
            # Sigma^-1 = Li^T Li, and Sigma^-1 x = Li^T (Li x)
            for i in range(D):
                for j in range(i + 1):
                    s = 0.0
                    for m in range(i, D):
                        s += Li[m, i] * Li[m, j]
                    prec[t, i, j] += s
                    if i != j:
                        prec[t, j, i] += s
            for i in range(D):
                s = 0.0
                for m in range(i + 1):
                    s += Li[i, m] * points[t, p, m]
                z[i] = s
            for i in range(D):
                s = 0.0
                for m in range(i, D):
                    s += Li[m, i] * z[m]
                y[i] += s
        # the product's mean: solve prec ref = y (Cholesky, then two triangular solves)
        cholesky_into(prec[t], L)
        for i in range(D):
            s = y[i]
            for m in range(i):
                s -= L[i, m] * z[m]
            z[i] = s / L[i, i]
        for i in range(D - 1, -1, -1):
            s = z[i]
            for m in range(i + 1, D):
                s -= L[m, i] * ref[t, m]
            ref[t, i] = s / L[i, i]
    return ref, prec


def reference(coefs: np.ndarray, states: np.ndarray, phases: np.ndarray) -> np.ndarray:
    """(T, D) each step's point on its state's path: coefs (K, degree + 1, D) in the plan's
    frames."""
    B = basis(phases, coefs.shape[1] - 1)
    return np.einsum("tc,tcd->td", B, coefs[np.asarray(states)])
