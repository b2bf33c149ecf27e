"""TP-GMM parameter estimation by EM over P frames jointly (Appendix I, Eqs. 16-19).

Works in the log domain. The covariance update is the MAP estimate under a prior
-0.5 * lambda * tr(Sigma^{-1}), i.e. ``Sigma = (S + lambda I) / N_k``, where ``lambda`` is the
documented *variance floor* times the average state mass N/K: a state holding its fair share of
the data gets at least ``variance_floor`` on every axis, and EM stays monotone in the penalised
log-likelihood it reports.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fathom.tphsmm.gaussian import whitening


@dataclass(frozen=True)
class EMResult:
    priors: np.ndarray  # (K,)
    means: np.ndarray  # (K, P, D)
    covariances: np.ndarray  # (K, P, D, D)
    log_likelihood: np.ndarray  # per iteration, penalised, increasing
    responsibilities: np.ndarray  # (N, K)
    n_iter: int
    converged: bool


def block_mask(dim: int, blocks: tuple[int, ...] | None) -> np.ndarray | None:
    """Boolean (D, D) mask keeping the diagonal blocks (e.g. (3, 4) for position | quaternion)."""
    if blocks is None:
        return None
    if sum(blocks) != dim:
        raise ValueError(f"covariance blocks {blocks} do not add up to the dimension {dim}")
    mask = np.zeros((dim, dim), dtype=bool)
    start = 0
    for size in blocks:
        mask[start : start + size, start : start + size] = True
        start += size
    return mask


def floor_per_axis(X: np.ndarray, variance_floor: float, blocks: tuple[int, ...] | None) -> np.ndarray:
    """Per-frame, per-axis floor: ``variance_floor`` x the mean data variance of each block.

    Relative to the data so the same setting works in metres, radians or canvas units.
    X: (N, P, D) local data -> (P, D).
    """
    var = X.var(axis=0)  # (P, D)
    D = X.shape[-1]
    out = np.empty_like(var)
    start = 0
    for size in blocks or (D,):
        block = var[:, start : start + size].mean(axis=1, keepdims=True)
        out[:, start : start + size] = np.maximum(block, 1e-12) * variance_floor
        start += size
    return out


def _log_component_densities(X: np.ndarray, means: np.ndarray, covs: np.ndarray, outer: np.ndarray | None = None):
    """(sum_j log N(X^(j) | mu_i^(j), Sigma_i^(j)) (N, K) - the product over frames in Eq. 16 -,
    the precisions (K, P, D, D)).

    With the samples' outer products (computed once per fit) the Mahalanobis terms come from the
    quadratic form x'Lx - 2 mu'Lx + mu'L mu: three small products, no (N, K, D) temporaries.
    """
    K, P, D = means.shape
    L_inv, lognorm = whitening(covs)  # (K, P, D, D), (K, P)
    lam = np.swapaxes(L_inv, -1, -2) @ L_inv  # precisions Sigma^{-1}
    Xt = X.transpose(1, 0, 2)  # (P, N, D)
    if outer is None:
        outer = outer_products(X)
    quad = outer @ lam.reshape(K, P, D * D).transpose(1, 2, 0)  # (P, N, K): x' L x
    lam_mu = np.einsum("kpij,kpj->pik", lam, means)  # (P, D, K)
    cross = Xt @ lam_mu  # (P, N, K): mu' L x
    const = np.einsum("kpi,pik->pk", means, lam_mu)  # (P, K): mu' L mu
    maha = (quad - 2.0 * cross + const[:, None, :]).sum(axis=0)  # (N, K)
    return lognorm.sum(axis=1)[None, :] - 0.5 * maha, lam


def outer_products(X: np.ndarray) -> np.ndarray:
    """x x^T of every sample in every frame, flattened: (P, N, D*D). Computed once per fit."""
    N, P, D = X.shape
    Xt = X.transpose(1, 0, 2)
    return (Xt[:, :, :, None] * Xt[:, :, None, :]).reshape(P, N, D * D)


def _m_step(X, resp, floor_lambda, mask, outer=None):
    N, P, D = X.shape
    K = resp.shape[1]
    if outer is None:
        outer = outer_products(X)
    nk = resp.sum(axis=0) + 1e-300  # (K,)
    priors = nk / N  # Eq. 17
    Xt = X.transpose(1, 0, 2)  # (P, N, D)
    means = (resp.T[None] @ Xt).transpose(1, 0, 2) / nk[:, None, None]  # Eq. 18, (K, P, D)
    # Eq. 19 from weighted second moments: S = sum_n h x x^T - N_k mu mu^T
    second = (resp.T[None] @ outer).reshape(P, K, D, D).transpose(1, 0, 2, 3)
    scatter = second - nk[:, None, None, None] * (means[..., :, None] * means[..., None, :])
    # with the variance-floor prior: Sigma = (S + lambda I) / N_k
    idx = np.arange(D)
    scatter[..., idx, idx] += floor_lambda[None]
    covs = scatter / nk[:, None, None, None]
    if mask is not None:
        covs = covs * mask
    covs = 0.5 * (covs + np.swapaxes(covs, -1, -2))
    return priors, means, covs


def _trace_weighted_inverse(lam, floor_lambda):
    """sum over axes of lambda_d * (Sigma^{-1})_dd for each (k, p), from the precisions."""
    diag = np.diagonal(lam, axis1=-2, axis2=-1)  # (K, P, D)
    return np.sum(diag * floor_lambda[None], axis=-1)


def initial_responsibilities(
    X: np.ndarray, lengths: list[int], n_states: int, init: str, rng: np.random.Generator
) -> np.ndarray:
    """Hard assignments to start EM: equal time slices of each demo, or k-means on all frames."""
    N = X.shape[0]
    resp = np.zeros((N, n_states))
    if init == "time":
        start = 0
        for T in lengths:
            labels = np.minimum((np.arange(T) * n_states) // T, n_states - 1)
            resp[start + np.arange(T), labels] = 1.0
            start += T
        return resp
    if init == "kmeans":
        # imported here: scipy.cluster costs every service that loads a model ~0.3 s at start
        from scipy.cluster.vq import kmeans2

        flat = X.reshape(N, -1)
        scale = flat.std(axis=0) + 1e-12
        _, labels = kmeans2(flat / scale, n_states, minit="++", seed=rng, iter=20)
        resp[np.arange(N), labels] = 1.0
        # an empty cluster takes a random point: never a dead state
        for k in np.flatnonzero(resp.sum(axis=0) == 0):
            n = rng.integers(N)
            resp[n] = 0.0
            resp[n, k] = 1.0
        return resp
    raise ValueError(f"unknown initialisation '{init}' (expected 'time' or 'kmeans')")


def fit_em(
    X: np.ndarray,
    lengths: list[int],
    n_states: int,
    *,
    init: str = "time",
    variance_floor: float = 1e-3,
    blocks: tuple[int, ...] | None = None,
    max_iter: int = 100,
    tol: float = 1e-4,
    rng: np.random.Generator,
) -> EMResult:
    """EM for a TP-GMM. X: (N, P, D) data seen from each frame (Eq. 1); lengths: T_m per demo."""
    N, P, D = X.shape
    mask = block_mask(D, blocks)
    floor_lambda = floor_per_axis(X, variance_floor, blocks) * (N / n_states)  # (P, D)
    resp = initial_responsibilities(X, lengths, n_states, init, rng)
    outer = outer_products(X)
    priors, means, covs = _m_step(X, resp, floor_lambda, mask, outer)
    history = []
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        # E-step, Eq. 16, in the log domain
        log_dens, lam = _log_component_densities(X, means, covs, outer)
        log_rho = np.log(priors)[None, :] + log_dens
        peak = log_rho.max(axis=1, keepdims=True)
        resp = np.exp(log_rho - peak)
        total = resp.sum(axis=1, keepdims=True)
        resp /= total
        log_norm = np.log(total[:, 0]) + peak[:, 0]  # log-sum-exp over states
        objective = float(log_norm.sum()) - 0.5 * float(np.sum(_trace_weighted_inverse(lam, floor_lambda)))
        history.append(objective)
        if it > 1 and abs(history[-1] - history[-2]) <= tol * N:  # nats per sample
            converged = True
            break
        priors, means, covs = _m_step(X, resp, floor_lambda, mask, outer)
    return EMResult(priors, means, covs, np.asarray(history), resp, it, converged)
