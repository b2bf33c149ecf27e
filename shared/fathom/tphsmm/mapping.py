"""Task-model-based discrepancy resolution (Sect. 3.5, Eqs. 11-15).

On the operator side the frame importances h_t (Eqs. 11-12) say which coordinate system
explains the current state best; on the robot side the operator state is re-expressed in each
robot frame and blended by h_t (Eqs. 13-15). Eq. 13 is written with A^T in the paper, which only
holds for orthonormal A; here it is A^{-1}, as everywhere else.

:class:`FrameMapper` precomputes everything that depends only on the model and the two frame
sets, so one step (h_t + mapped state) is a handful of small array operations.
"""

from __future__ import annotations

import numpy as np

from fathom.tphsmm.frames import Frame
from fathom.tphsmm.gaussian import whitening


class FrameMapper:
    """h_t and the mapped state for fixed operator and robot frame sets.

    ``priors`` (K,), ``means`` (K, P, D), ``covariances`` (K, P, D, D) are the model's local
    Gaussians; ``quat_slice`` is the quaternion part of the state (None for Euclidean states) and
    ``quat_refs`` (P, 4) the hemisphere each frame's local quaternions were learned on.
    """

    def __init__(
        self,
        priors: np.ndarray,
        means: np.ndarray,
        covariances: np.ndarray,
        operator_frames: list[Frame],
        robot_frames: list[Frame] | None = None,
        quat_slice: slice | None = None,
        quat_refs: np.ndarray | None = None,
    ):
        K, P, D = means.shape
        if len(operator_frames) != P:
            raise ValueError(f"the model has {P} frames, {len(operator_frames)} operator frames given")
        if robot_frames is not None and len(robot_frames) != P:
            raise ValueError(f"the model has {P} frames, {len(robot_frames)} robot frames given")
        for j, f in enumerate(list(operator_frames) + list(robot_frames or [])):
            if f.dim != D:
                raise ValueError(f"frame {j % P} has dimension {f.dim}, the model has {D}")
            if f.per_step:
                raise ValueError("FrameMapper needs constant frames: use frame.at(t)")
        self.K, self.P, self.D = K, P, D
        self._A_inv = np.stack([f.A_inv for f in operator_frames])  # (P, D, D)
        self._b = np.stack([f.b for f in operator_frames])  # (P, D)
        self._Ainv_b = np.einsum("pij,pj->pi", self._A_inv, self._b)
        L_inv, lognorm = whitening(covariances)  # (K, P, D, D), (K, P)
        # per frame, all K whitening maps stacked: z_p = W_p y_p - c_p   (P, K*D, D)
        self._W = np.ascontiguousarray(L_inv.transpose(1, 0, 2, 3).reshape(P, K * D, D))
        self._c = np.einsum("kpij,kpj->pki", L_inv, means).reshape(P, K * D)
        self._logw = (np.log(priors)[:, None] + lognorm).T.copy()  # (P, K): log pi_i + log|.|
        self._q = quat_slice
        self._refs = None if quat_refs is None else np.asarray(quat_refs, dtype=float)
        if robot_frames is not None:
            self._A_r = np.stack([f.A for f in robot_frames])
            self._b_r = np.stack([f.b for f in robot_frames])
        else:
            self._A_r = None

    def _local(self, x: np.ndarray) -> np.ndarray:
        """Eq. 13 for every frame: (N, P, D), local quaternions on the learned hemisphere."""
        y = np.einsum("pij,nj->npi", self._A_inv, x) - self._Ainv_b[None]
        if self._q is not None and self._refs is not None:
            s = np.sign(np.einsum("npi,pi->np", y[:, :, self._q], self._refs))
            s[s == 0] = 1.0
            y[:, :, self._q] *= s[:, :, None]
        return y

    def _log_frame_likelihood(self, y: np.ndarray) -> np.ndarray:
        """log P(xi, j) of Eq. 11 for each sample and frame: (N, P)."""
        N = y.shape[0]
        z = np.einsum("pkd,npd->npk", self._W, y) - self._c[None]  # (N, P, K*D)
        maha = np.einsum("npkd,npkd->npk", z.reshape(N, self.P, self.K, self.D), z.reshape(N, self.P, self.K, self.D))
        logp = self._logw[None] - 0.5 * maha  # (N, P, K)
        m = logp.max(axis=2, keepdims=True)
        return np.log(np.exp(logp - m).sum(axis=2)) + m[:, :, 0]

    def importance(self, x: np.ndarray) -> np.ndarray:
        """Eq. 12: h (P,) for x (D,), or (N, P) for x (N, D)."""
        x = np.asarray(x, dtype=float)
        single = x.ndim == 1
        y = self._local(np.atleast_2d(x))
        logp = self._log_frame_likelihood(y)
        logp -= logp.max(axis=1, keepdims=True)
        h = np.exp(logp)
        h /= h.sum(axis=1, keepdims=True)
        return h[0] if single else h

    def map(self, x: np.ndarray, h: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Eqs. 13-15: (h, robot-side state) for x (D,) or (N, D)."""
        if self._A_r is None:
            raise ValueError("this mapper has no robot frames")
        x = np.asarray(x, dtype=float)
        single = x.ndim == 1
        xs = np.atleast_2d(x)
        y = self._local(xs)
        if h is None:
            logp = self._log_frame_likelihood(y)
            logp -= logp.max(axis=1, keepdims=True)
            h = np.exp(logp)
            h /= h.sum(axis=1, keepdims=True)
        else:
            h = np.atleast_2d(np.asarray(h, dtype=float))
            if h.shape != (xs.shape[0], self.P):
                raise ValueError(f"h must have shape ({self.P},) per sample, got {h.shape}")
        per_frame = np.einsum("pij,npj->npi", self._A_r, y) + self._b_r[None]  # Eq. 14
        if self._q is not None:
            q = per_frame[:, :, self._q]
            lead = q[np.arange(len(q)), np.argmax(h, axis=1)]  # the most important frame's
            s = np.sign(np.einsum("npi,ni->np", q, lead))
            s[s == 0] = 1.0
            per_frame[:, :, self._q] = q * s[:, :, None]
        out = np.einsum("np,npi->ni", h, per_frame)  # Eq. 15
        if self._q is not None:
            qo = out[:, self._q]
            out[:, self._q] = qo / np.linalg.norm(qo, axis=1, keepdims=True)
        return (h[0], out[0]) if single else (h, out)
