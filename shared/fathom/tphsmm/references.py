"""Two references the generalization benchmark runs beside the TP-HSMM (not methods for the arm).

``per_step_product``: the time-aligned oracle. For each step t, each frame's Gaussian of the
training demos at step t (Eq. 1 data at that step), mapped to the new frames (Eq. 4) and
multiplied (Eq. 5). It knows the time index, which a reproduction from the frames alone does
not, so it bounds what the data allow.

``TimeGMR``: time-driven task-parametrized GMR (Calinon's TP-GMM on [t, x], then Gaussian
mixture regression of x on t in each frame and the product across frames), the usual
trajectory model in the TP-GMM literature.

Both treat pose states like the TP-HSMM does: local quaternions on one hemisphere per frame,
block-diagonal (position | orientation) covariances in the products, renormalised quaternions
out.
"""

from __future__ import annotations

import numpy as np

from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.frames import Frame
from fathom.tphsmm.gaussian import product
from fathom.tphsmm.fitting import align_local_quaternions as _align_local_quaternions
from fathom.tphsmm.tpgmm import _log_component_densities, _m_step, floor_per_axis, initial_responsibilities, outer_products


def _local(demos, frames, pose: bool):
    """(M, T, P, D) demos seen from each frame (equal lengths), quaternions aligned."""
    X = np.stack([np.stack([f.project(x) for f in fs], axis=1) for x, fs in zip(demos, frames)])
    if pose:
        M, T, P, D = X.shape
        flat, _ = _align_local_quaternions(X.reshape(M * T, P, D))
        X = flat.reshape(M, T, P, D)
    return X


def _to_global(mu_local: np.ndarray, sigma_local: np.ndarray, frames: list[Frame], pose: bool) -> np.ndarray:
    """(..., P, D) local Gaussians -> the product's mean in the new frames (..., D)."""
    A = np.stack([f.A for f in frames])
    b = np.stack([f.b for f in frames])
    mus = np.einsum("pij,...pj->...pi", A, mu_local) + b
    sigmas = A @ sigma_local @ np.swapaxes(A, -1, -2)
    if pose:
        ref = mus[..., 0, 3:]
        s = np.sign(np.einsum("...pi,...i->...p", mus[..., 3:], ref))
        s[s == 0] = 1.0
        flip = np.ones(mus.shape)
        flip[..., 3:] = s[..., None]
        mus = mus * flip
        sigmas = sigmas * flip[..., :, None] * flip[..., None, :]
    mu, _ = product(mus, sigmas)
    if pose:
        mu[..., 3:] = quat.make_continuous(quat.normalize(mu[..., 3:]))
    return mu


def _mask(D: int, pose: bool) -> np.ndarray:
    blocks = [3, 4] if pose else [D]
    m = np.zeros((D, D), dtype=bool)
    start = 0
    for size in blocks:
        m[start : start + size, start : start + size] = True
        start += size
    return m


def per_step_product(demos, frames, new_frames, variance_floor: float = 1e-3) -> np.ndarray:
    """The oracle's trajectory (T, D) in ``new_frames`` (demos of equal length T)."""
    pose = demos[0].shape[1] == 7
    X = _local(demos, frames, pose)  # (M, T, P, D)
    M, T, P, D = X.shape
    mu = X.mean(axis=0)  # (T, P, D)
    dev = X - mu[None]
    sigma = np.einsum("mtpi,mtpj->tpij", dev, dev) / M
    floor = floor_per_axis(X.reshape(M * T, P, D), variance_floor, (3, 4) if pose else None)  # (P, D)
    sigma = sigma * _mask(D, pose) + floor[None, :, :, None] * np.eye(D)
    return _to_global(mu, sigma, new_frames, pose)


class TimeGMR:
    """TP-GMM on [t, x] (K components, time-sliced start), GMR of x on t, product over frames."""

    def __init__(self, n_states: int = 5, variance_floor: float = 1e-3, max_iter: int = 100, tol: float = 1e-4):
        self.n_states = n_states
        self.variance_floor = variance_floor
        self.max_iter = max_iter
        self.tol = tol

    def fit(self, demos, frames) -> "TimeGMR":
        self.pose_ = demos[0].shape[1] == 7
        X = _local(demos, frames, self.pose_)
        M, T, P, D = X.shape
        t = np.broadcast_to(np.linspace(0.0, 1.0, T)[None, :, None, None], (M, T, P, 1))
        Z = np.concatenate([t, X], axis=-1).reshape(M * T, P, D + 1)
        K = self.n_states
        mask = None  # full [t, x] covariances: masking the position-orientation block while
        # keeping time's couplings need not stay positive definite
        floor_lambda = floor_per_axis(Z, self.variance_floor, (1, 3, 4) if self.pose_ else (1, D)) * (M * T / K)
        outer = outer_products(Z)
        resp = initial_responsibilities(Z, [T] * M, K, "time", np.random.default_rng(0))
        last = -np.inf
        for _ in range(self.max_iter):
            priors, means, covs = _m_step(Z, resp, floor_lambda, mask, outer)
            log_rho = np.log(priors)[None] + _log_component_densities(Z, means, covs, outer)[0]
            peak = log_rho.max(axis=1, keepdims=True)
            resp = np.exp(log_rho - peak)
            total = resp.sum(axis=1, keepdims=True)
            resp /= total
            ll = float((np.log(total[:, 0]) + peak[:, 0]).sum())
            if ll - last <= self.tol * len(Z):
                break
            last = ll
        self.priors_, self.means_, self.covariances_ = priors, means, covs
        self.n_steps_ = T
        return self

    def predict(self, new_frames, n_steps: int | None = None) -> np.ndarray:
        """GMR of x on t in each frame (Sect. 2 of Calinon 2016), then the product: (T, D)."""
        T = n_steps or self.n_steps_
        t = np.linspace(0.0, 1.0, T)
        mu_t = self.means_[:, :, 0]  # (K, P)
        s_tt = self.covariances_[:, :, 0, 0]  # (K, P)
        s_xt = self.covariances_[:, :, 1:, 0]  # (K, P, D)
        s_xx = self.covariances_[:, :, 1:, 1:]
        # responsibilities of each component for time t (the same in every frame: t is shared)
        logh = np.log(self.priors_)[None] - 0.5 * (t[:, None] - mu_t[None, :, 0]) ** 2 / s_tt[None, :, 0] - 0.5 * np.log(s_tt[None, :, 0])
        h = np.exp(logh - logh.max(axis=1, keepdims=True))
        h /= h.sum(axis=1, keepdims=True)  # (T, K)
        cond_mu = self.means_[None, :, :, 1:] + s_xt[None] * ((t[:, None, None] - mu_t[None]) / s_tt[None])[..., None]  # (T, K, P, D)
        cond_sigma = s_xx - np.einsum("kpi,kpj->kpij", s_xt, s_xt) / s_tt[..., None, None]  # (K, P, D, D)
        mu = np.einsum("tk,tkpd->tpd", h, cond_mu)
        dev = cond_mu - mu[:, None]
        sigma = np.einsum("tk,kpij->tpij", h, cond_sigma) + np.einsum("tk,tkpi,tkpj->tpij", h, dev, dev)
        D = mu.shape[-1]
        sigma = sigma * _mask(D, self.pose_)[None, None] + 1e-12 * np.eye(D)
        return _to_global(mu, sigma, new_frames, self.pose_)
