"""Task-model-based discrepancy resolution (Sect. 3.5, Eqs. 11-15).

On the operator side the frame importances h_t (Eqs. 11-12) say which coordinate system
explains the current state best; on the robot side the operator state is re-expressed in each
robot frame and blended by h_t (Eqs. 13-15). Eq. 13 is written with A^T in the paper, which only
holds for orthonormal A; here it is A^{-1}, as everywhere else.

:class:`FrameMapper` precomputes everything that depends only on the model and the two frame
sets, so one step (h_t + mapped state) is a handful of small array operations.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from fathom.tphsmm.frames import Frame
from fathom.tphsmm.gaussian import whitening


@njit(cache=True)
def _fused_step(M, c, x, logw, K, P, D, robot, q0, q1, given, h, out):
    """The mapper's common case in one compiled call; False: take the explicit path.

    u = M x - c is affine in x (Eqs. 13-14 and the whitening, every frame at once, then the
    hemisphere tests of each frame's local quaternion, rows after the P*K*D + P*D of the first
    two parts); then h (Eqs. 11-12, unless ``given``) and the blend (Eq. 15) into ``out``."""
    nz = P * K * D
    nr = P * D if robot else 0
    n = M.shape[0]
    u = np.empty(n)
    for flip in range(2):
        for i in range(n):
            s = -c[i]
            for j in range(D):
                s += M[i, j] * x[j]
            u[i] = s
        if q1 == q0:
            break
        hi, lo = -np.inf, np.inf
        for i in range(nz + nr, n):
            hi, lo = max(hi, u[i]), min(lo, u[i])
        if flip == 0 and hi < 0.0:
            # every local quaternion on the far side: x's quaternion is the other sign of the
            # same rotation (e.g. w ~ 0); -q flips them all back, the result is the same
            for j in range(q0, q1):
                x[j] = -x[j]
            continue
        if lo < 0.0:
            return False
        break
    if not given:
        logp = np.empty(P * K)  # log pi_i N(.) per (frame, state)
        for b in range(P * K):
            s = 0.0
            for d in range(b * D, (b + 1) * D):
                s += u[d] * u[d]
            logp[b] = logw[b] - 0.5 * s
        top = logp.max()
        total = 0.0
        for p in range(P):
            w = 0.0
            for k in range(K):
                w += math.exp(logp[p * K + k] - top)
            h[p] = w  # Eq. 11, up to a common factor
            total += w
        for p in range(P):
            h[p] /= total  # Eq. 12
    if not robot:
        return True
    for d in range(D):
        s = 0.0
        for p in range(P):
            s += h[p] * u[nz + p * D + d]
        out[d] = s  # Eq. 15
    if q1 > q0:
        nq = 0.0
        for d in range(q0, q1):
            nq += out[d] * out[d]
        for p in range(P):
            dot = 0.0
            for d in range(q0, q1):
                dot += u[nz + p * D + d] * out[d]
            if dot < 0.0:  # robot-side quaternions disagree in sign
                return False
        nq = 1.0 / math.sqrt(nq)
        for d in range(q0, q1):
            out[d] *= nq
    return True


def compile_kernels() -> None:
    """Compile (or load from Numba's disk cache) the one-sample step now: the first call in a
    process costs ~0.5 s, which a service must not pay inside a control tick."""
    z2, z1 = np.zeros((3, 1)), np.zeros(1)
    _fused_step(z2, np.zeros(3), z1, z1, 1, 1, 1, True, 0, 0, False, np.empty(1), np.empty(1))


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
        self._prepare_single()
        compile_kernels()  # microseconds after the first time in a process

    def _prepare_single(self) -> None:
        """Flat block matrices for one sample at a time: a few dense products in all."""
        from scipy.linalg import block_diag

        K, P, D = self.K, self.P, self.D
        self._s_Ainv = self._A_inv.reshape(P * D, D)  # y = A^-1 x - A^-1 b, all frames stacked
        self._s_Ainv_b = self._Ainv_b.reshape(P * D)
        self._s_W = block_diag(*self._W)  # (P*K*D, P*D)
        self._s_c = self._c.reshape(P * K * D)
        self._s_sum = np.kron(np.eye(P * K), np.ones(D))  # (P*K, P*K*D): sums each state's axes
        self._s_frame = np.kron(np.eye(P), np.ones(K))  # (P, P*K): sums each frame's states
        self._s_logw = self._logw.reshape(P * K)
        if self._A_r is not None:
            self._s_Ar = block_diag(*self._A_r)
            self._s_br = self._b_r.reshape(P * D)
        self._s_quat = self._q is not None and self._refs is not None
        if self._s_quat:
            sel = np.zeros((P, P * D))  # picks each frame's quaternion ...
            for p in range(P):
                sel[p, p * D + self._q.start : p * D + self._q.stop] = 1.0
            self._s_qsel = sel
            self._s_ref = sel * np.concatenate([np.pad(r, (self._q.start, D - self._q.stop)) for r in self._refs])
        # Everything before the nonlinearity is affine in x: one product gives the whitened
        # residuals, the per-frame robot states and the hemisphere tests at once. Valid while the
        # local quaternions sit on their learned hemispheres (always, but near a half turn).
        blocks = [self._s_W @ self._s_Ainv]
        offsets = [self._s_W @ self._s_Ainv_b + self._s_c]
        if self._A_r is not None:
            blocks.append(self._s_Ar @ self._s_Ainv)
            offsets.append(self._s_Ar @ self._s_Ainv_b - self._s_br)
        if self._s_quat:
            blocks.append(self._s_ref @ self._s_Ainv)
            offsets.append(self._s_ref @ self._s_Ainv_b)
        self._f_M = np.ascontiguousarray(np.vstack(blocks))
        self._f_c = np.concatenate(offsets)
        self._f_nz = P * K * D
        self._f_nr = P * D if self._A_r is not None else 0

    def step(self, x: np.ndarray, h: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        """(h, mapped state) for one state x (D,): the hot path of mixed teleoperation.

        With ``h`` given (the operator's, from the wire) only Eqs. 13-15 are computed. One
        compiled call (:func:`_fused_step`) does the common case; a local quaternion off its
        learned hemisphere takes the explicit path."""
        x = np.array(x, dtype=float)  # a copy: the compiled step may flip its quaternion
        h_out = np.empty(self.P)
        out = np.empty(self.D)
        given = h is not None
        if given:
            h_out[:] = h
        q0, q1 = (self._q.start, self._q.stop) if self._s_quat else (0, 0)
        if not _fused_step(self._f_M, self._f_c, x, self._s_logw, self.K, self.P, self.D, self._f_nr > 0,
                           q0, q1, given, h_out, out):
            return self._step_general(x, h_out if given else None)
        return h_out, (out if self._f_nr else None)

    def _step_general(self, x: np.ndarray, h: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
        """The same with explicit hemisphere flips (a local quaternion off its learned side)."""
        y = self._s_Ainv @ x - self._s_Ainv_b  # Eq. 13, every frame
        if self._s_quat:
            dots = self._s_ref @ y  # local quaternion . the frame's learned hemisphere
            if dots.min() < 0.0:
                y = y * (1.0 - self._s_qsel.T @ (2.0 * (dots < 0.0)))
        if h is None:
            z = self._s_W @ y - self._s_c
            logp = self._s_logw - 0.5 * (self._s_sum @ (z * z))  # log pi_i N(.) per (frame, state)
            w = self._s_frame @ np.exp(logp - logp.max())  # Eq. 11, up to a common factor
            h = w / w.sum()  # Eq. 12
        if self._A_r is None:
            return h, None
        per = (self._s_Ar @ y + self._s_br).reshape(self.P, self.D)  # Eq. 14
        if self._s_quat:
            q = per[:, self._q]
            dots = q @ q[h.argmax()]
            if dots.min() < 0.0:
                per[:, self._q] = q * np.where(dots < 0.0, -1.0, 1.0)[:, None]
        out = h @ per  # Eq. 15
        if self._s_quat:
            qo = out[self._q]
            out[self._q] = qo / np.sqrt(qo @ qo)
        return h, out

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
        if single:
            return self.step(x)[0]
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
        if single:
            if h is not None:
                h = np.asarray(h, dtype=float)
                if h.shape != (self.P,):
                    raise ValueError(f"h must have shape ({self.P},), got {h.shape}")
            return self.step(x, h)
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
