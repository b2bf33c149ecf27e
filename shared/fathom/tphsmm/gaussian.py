"""Gaussian utilities: batched log-densities and the product of Gaussians (Eq. 5)."""

from __future__ import annotations

import numpy as np

LOG_2PI = np.log(2.0 * np.pi)


def whitening(sigma: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For covariances (..., D, D): inverse Cholesky factors L^{-1} and log-normalisers.

    log N(x|mu, S) = lognorm - 0.5 |L^{-1}(x - mu)|^2.
    """
    L = np.linalg.cholesky(sigma)
    D = sigma.shape[-1]
    eye = np.broadcast_to(np.eye(D), sigma.shape)
    L_inv = np.linalg.solve(L, eye)
    logdet = 2.0 * np.sum(np.log(np.diagonal(L, axis1=-2, axis2=-1)), axis=-1)
    lognorm = -0.5 * (D * LOG_2PI + logdet)
    return L_inv, lognorm


def log_pdf(x: np.ndarray, mu: np.ndarray, sigma: np.ndarray) -> np.ndarray:
    """log N(x | mu, sigma) for x (N, D), one Gaussian mu (D,), sigma (D, D) -> (N,)."""
    L_inv, lognorm = whitening(sigma)
    z = (np.atleast_2d(x) - mu) @ L_inv.T
    return lognorm - 0.5 * np.sum(z * z, axis=-1)


def product(mus: np.ndarray, sigmas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Product of P Gaussians (Eq. 5): mus (..., P, D), sigmas (..., P, D, D) -> (mu, sigma).

    Sigma = (sum_j Sigma_j^{-1})^{-1}, mu = Sigma sum_j Sigma_j^{-1} mu_j.
    """
    lam = np.linalg.inv(sigmas)
    lam_sum = lam.sum(axis=-3)
    sigma = np.linalg.inv(lam_sum)
    sigma = 0.5 * (sigma + np.swapaxes(sigma, -1, -2))
    eta = np.einsum("...pij,...pj->...i", lam, mus)
    mu = np.einsum("...ij,...j->...i", sigma, eta)
    return mu, sigma


def is_spd(sigma: np.ndarray) -> bool:
    try:
        np.linalg.cholesky(sigma)
    except np.linalg.LinAlgError:
        return False
    return bool(np.allclose(sigma, np.swapaxes(sigma, -1, -2), rtol=1e-8, atol=1e-12))
