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

The segmentation (the EM) and everything else that uses the states' Gaussians (frame
importance, mapping, the locator) are unchanged.
"""

from __future__ import annotations

import numpy as np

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


def reference(coefs: np.ndarray, states: np.ndarray, phases: np.ndarray) -> np.ndarray:
    """(T, D) each step's point on its state's path: coefs (K, degree + 1, D) in the plan's
    frames."""
    B = basis(phases, coefs.shape[1] - 1)
    return np.einsum("tc,tcd->td", B, coefs[np.asarray(states)])
