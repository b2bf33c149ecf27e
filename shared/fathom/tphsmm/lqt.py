"""Linear quadratic tracking on a double integrator (Sect. 3.3, Appendix III).

The virtual unit mass of Eq. 6, xi = [x, dx], u = ddx. Tracking a step-wise reference
N(mu_q, Sigma_q) with Q = blkdiag(Sigma_q^{-1}, 0) and R = r I. Infinite-horizon gains solve
the algebraic Riccati equation (scipy.linalg) once per state; the finite-horizon batch solution
over the whole plan is there to compare against.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.linalg import cho_factor, cho_solve, solve_continuous_are, solve_discrete_are


def double_integrator(dim: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation of Eq. 6 for ``dim`` axes: (A_d, B_d)."""
    eye = np.eye(dim)
    A = np.block([[eye, dt * eye], [np.zeros((dim, dim)), eye]])
    B = np.vstack([0.5 * dt * dt * eye, dt * eye])
    return A, B


def continuous_double_integrator(dim: int) -> tuple[np.ndarray, np.ndarray]:
    eye, zero = np.eye(dim), np.zeros((dim, dim))
    return np.block([[zero, eye], [zero, zero]]), np.vstack([zero, eye])


def tracking_cost(precision: np.ndarray, velocity_weight: float = 0.0) -> np.ndarray:
    """Q for the full state [x, dx] from the position precision Sigma^{-1}."""
    D = precision.shape[0]
    Q = np.zeros((2 * D, 2 * D))
    Q[:D, :D] = precision
    Q[D:, D:] = velocity_weight * np.eye(D)
    return Q


@dataclass(frozen=True)
class Gains:
    """u = -K (xi - [mu, 0]); K = [stiffness | damping] per unit mass."""

    K: np.ndarray  # (D, 2D)
    P: np.ndarray  # (2D, 2D) Riccati solution

    @property
    def stiffness(self) -> np.ndarray:
        D = self.K.shape[0]
        return self.K[:, :D]

    @property
    def damping(self) -> np.ndarray:
        D = self.K.shape[0]
        return self.K[:, D:]


def infinite_horizon_gains(Q: np.ndarray, R: np.ndarray, dt: float, kind: str = "discrete") -> Gains:
    """Gains from the algebraic Riccati equation (Eq. 21).

    ``discrete``: the DARE of the sampled system (what the plan's rollout integrates);
    ``continuous``: the CARE of Appendix III, K = R^{-1} B^T P.
    """
    D = R.shape[0]
    if kind == "discrete":
        A, B = double_integrator(D, dt)
        P = solve_discrete_are(A, B, Q, R)
        K = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
    elif kind == "continuous":
        A, B = continuous_double_integrator(D)
        P = solve_continuous_are(A, B, Q, R)
        K = np.linalg.solve(R, B.T @ P)
    else:
        raise ValueError(f"unknown Riccati kind '{kind}' (expected 'discrete' or 'continuous')")
    return Gains(K, 0.5 * (P + P.T))


def are_residual(Q: np.ndarray, R: np.ndarray, dt: float, gains: Gains, kind: str = "discrete") -> float:
    """Relative residual ||ARE(P)|| / ||P|| of the Riccati solution."""
    D = R.shape[0]
    P = gains.P
    if kind == "discrete":
        A, B = double_integrator(D, dt)
        BtPB = R + B.T @ P @ B
        res = A.T @ P @ A - P - A.T @ P @ B @ np.linalg.solve(BtPB, B.T @ P @ A) + Q
    else:
        A, B = continuous_double_integrator(D)
        res = A.T @ P + P @ A - P @ B @ np.linalg.solve(R, B.T @ P) + Q
    return float(np.linalg.norm(res) / max(np.linalg.norm(P), 1e-300))


def closed_loop(gains: Gains, mu: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-state closed loop xi_{t+1} = F xi_t + g of the sampled system under the gains."""
    D = mu.shape[0]
    A, B = double_integrator(D, dt)
    F = A - B @ gains.K
    target = np.concatenate([mu, np.zeros(D)])
    g = B @ (gains.K @ target)
    return F, g


def rollout(F: np.ndarray, g: np.ndarray, states: np.ndarray, xi0: np.ndarray) -> np.ndarray:
    """Integrate xi_{t+1} = F_q xi_t + g_q along a state sequence. F (K, 2D, 2D), g (K, 2D)."""
    T = len(states)
    out = np.empty((T, xi0.shape[0]))
    xi = xi0
    for t in range(T):
        out[t] = xi
        q = states[t]
        xi = F[q] @ xi + g[q]
    return out


class ClosedLoopPowers:
    """Segment-wise rollout: within a run of one state, xi_k = F^k xi_0 + (sum_{m<k} F^m) g.

    Powers are grown on demand and kept, so a plan costs one small batched product per state
    segment instead of one per step. Equal to :func:`rollout` to rounding.
    """

    def __init__(self, F: np.ndarray, g: np.ndarray):
        self.F, self.g = F, g
        K, n, _ = F.shape
        self._pow = np.broadcast_to(np.eye(n), (K, 1, n, n)).copy()  # F^0
        self._acc = np.zeros((K, 1, n))  # sum_{m<0} F^m g = 0

    def _grow(self, length: int) -> None:
        have = self._pow.shape[1]
        if length <= have:
            return
        K, _, n, _ = self._pow.shape
        pw = np.empty((K, length, n, n))
        acc = np.empty((K, length, n))
        pw[:, :have], acc[:, :have] = self._pow, self._acc
        for k in range(have, length):
            pw[:, k] = self.F @ pw[:, k - 1]
            acc[:, k] = acc[:, k - 1] + np.einsum("kij,kj->ki", pw[:, k - 1], self.g)
        self._pow, self._acc = pw, acc

    def rollout(self, states: np.ndarray, xi0: np.ndarray) -> np.ndarray:
        T = len(states)
        bounds = np.concatenate([[0], np.flatnonzero(np.diff(states)) + 1, [T]])
        self._grow(int(np.max(np.diff(bounds))) + 1)
        out = np.empty((T, xi0.shape[0]))
        xi = xi0
        for a, b in zip(bounds[:-1], bounds[1:]):
            q, L = states[a], b - a
            seg = self._pow[q, : L + 1] @ xi + self._acc[q, : L + 1]
            out[a:b] = seg[:L]
            xi = seg[L]
        return out


def batch_lqt(
    mus: np.ndarray, precisions: np.ndarray, xi0: np.ndarray, dt: float, r: float
) -> np.ndarray:
    """Finite-horizon LQT over the whole horizon in one least-squares solve.

    mus (T, D), precisions (T, D, D) the step-wise reference; returns xi (T, 2D).
    x = Sx xi0 + Su u,  u* = (Su^T Q Su + R)^{-1} Su^T Q (mu - Sx xi0).
    """
    T, D = mus.shape
    A, B = double_integrator(D, dt)
    n = 2 * D
    Sx = np.empty((T * n, n))
    Su = np.zeros((T * n, (T - 1) * D))
    Ak = np.eye(n)
    powers = [np.eye(n)]
    for _ in range(T):
        Ak = A @ Ak
        powers.append(Ak)
    for t in range(T):
        Sx[t * n : (t + 1) * n] = powers[t]
        for s in range(t):
            Su[t * n : (t + 1) * n, s * D : (s + 1) * D] = powers[t - 1 - s] @ B
    Q = np.zeros((T * n, T * n))
    target = np.zeros(T * n)
    for t in range(T):
        Q[t * n : t * n + D, t * n : t * n + D] = precisions[t]
        target[t * n : t * n + D] = mus[t]
    lhs = Su.T @ Q @ Su + r * np.eye((T - 1) * D)
    rhs = Su.T @ Q @ (target - Sx @ xi0)
    u = cho_solve(cho_factor(lhs), rhs)
    return (Sx @ xi0 + Su @ u).reshape(T, n)


@njit(cache=True)
def cholesky_into(A, L):
    """L (lower, its upper part zeroed) with L L^T = A, for a symmetric positive definite A
    (D x D): small blocks, where a LAPACK call per matrix costs more than the arithmetic."""
    D = A.shape[0]
    for i in range(D):
        for j in range(i + 1):
            acc = A[i, j]
            for k in range(j):
                acc -= L[i, k] * L[j, k]
            if i == j:
                L[i, i] = np.sqrt(acc)
            else:
                L[i, j] = acc / L[j, j]
        for j in range(i + 1, D):
            L[i, j] = 0.0


@njit(cache=True)
def _finite_horizon(h, R, lam, mu, states, xi0, term_x, term_v, term_mu):
    """Backward Riccati recursion over the state sequence, then the forward rollout, in the
    double integrator's D x D blocks (xi = [x, dx], A = [[I, hI], [0, I]], B = [a I; h I]).

    Reference r_t = [mu_q, 0], Q_t = blkdiag(Lambda_q, 0), q = states[t]:
        S = R + B'P B,  [Kx Kv] = S^-1 B'P A,  P <- Q + A'P A - (B'P A)' S^-1 (B'P A)
        v <- (A - B K)' v + Q r,  u_t = -[Kx Kv] xi_t + S^-1 B' v_{t+1}
    The last step adds a terminal cost: position precision ``term_x`` about ``term_mu`` and
    velocity precision ``term_v`` about 0 (zeros: none).
    Returns xi (T, 2D), stiffness Kx (T, D, D), damping Kv (T, D, D)."""
    T = states.shape[0]
    D = mu.shape[1]
    K = mu.shape[0]
    a = 0.5 * h * h
    lm = np.zeros((K, D))  # Lambda_q mu_q
    for k in range(K):
        for i in range(D):
            for j in range(D):
                lm[k, i] += lam[k, i, j] * mu[k, j]
    last = states[T - 1]
    P11 = lam[last] + term_x
    P12 = np.zeros((D, D))
    P22 = term_v.copy()
    v1 = lm[last] + term_x @ term_mu
    v2 = np.zeros(D)
    Kx = np.zeros((T, D, D))
    Kv = np.zeros((T, D, D))
    ff = np.zeros((T, D))
    M1 = np.empty((D, D))
    M2 = np.empty((D, D))
    S = np.empty((D, D))
    G2 = np.empty((D, D))
    w = np.empty(D)
    n11 = np.empty((D, D))
    n12 = np.empty((D, D))
    n22 = np.empty((D, D))
    nv1 = np.empty(D)
    nv2 = np.empty(D)
    L = np.empty((D, D))
    y = np.empty(D)
    for t in range(T - 2, -1, -1):
        for i in range(D):
            w[i] = a * v1[i] + h * v2[i]  # B' v
            for j in range(D):
                M1[i, j] = a * P11[i, j] + h * P12[i, j]  # the rows of P B
                M2[i, j] = a * P12[j, i] + h * P22[i, j]
        for i in range(D):
            for j in range(D):
                S[i, j] = R[i, j] + a * M1[i, j] + h * M2[i, j]
                G2[i, j] = h * M1[j, i] + M2[j, i]  # G1 = M1^T
        # Cholesky S = L L^T, then S^-1 [G1 G2 w] by two triangular solves per column
        cholesky_into(S, L)
        kx = Kx[t]
        kv = Kv[t]
        f = ff[t]
        for c in range(2 * D + 1):
            for i in range(D):
                if c < D:
                    acc = M1[c, i]
                elif c < 2 * D:
                    acc = G2[i, c - D]
                else:
                    acc = w[i]
                for k in range(i):
                    acc -= L[i, k] * y[k]
                y[i] = acc / L[i, i]
            for i in range(D - 1, -1, -1):
                acc = y[i]
                for k in range(i + 1, D):
                    acc -= L[k, i] * y[k]
                y[i] = acc / L[i, i]
            for i in range(D):
                if c < D:
                    kx[i, c] = y[i]
                elif c < 2 * D:
                    kv[i, c - D] = y[i]
                else:
                    f[i] = y[i]
        q = states[t]
        # P <- Q + A'P A - G' S^-1 G, G = [G1 G2] = B'P A; v <- (A - B K)' v + Q r
        for i in range(D):
            for j in range(D):
                g1k = 0.0
                g1v = 0.0
                g2v = 0.0
                for k in range(D):
                    g1k += M1[i, k] * kx[k, j]  # G1 = M1^T
                    g1v += M1[i, k] * kv[k, j]
                    g2v += G2[k, i] * kv[k, j]
                n11[i, j] = P11[i, j] - g1k + lam[q, i, j]
                n12[i, j] = h * P11[i, j] + P12[i, j] - g1v
                n22[i, j] = h * h * P11[i, j] + h * (P12[i, j] + P12[j, i]) + P22[i, j] - g2v
            s1 = 0.0
            s2 = 0.0
            for k in range(D):
                s1 += kx[k, i] * w[k]
                s2 += kv[k, i] * w[k]
            nv1[i] = v1[i] - s1 + lm[q, i]
            nv2[i] = h * v1[i] + v2[i] - s2
        for i in range(D):
            v1[i] = nv1[i]
            v2[i] = nv2[i]
            for j in range(D):
                P11[i, j] = 0.5 * (n11[i, j] + n11[j, i])
                P12[i, j] = n12[i, j]
                P22[i, j] = 0.5 * (n22[i, j] + n22[j, i])
    xi = np.empty((T, 2 * D))
    x = xi0[:D].copy()
    dx = xi0[D:].copy()
    for t in range(T):
        xi[t, :D] = x
        xi[t, D:] = dx
        if t < T - 1:
            u = ff[t] - Kx[t] @ x - Kv[t] @ dx
            x = x + h * dx + a * u
            dx = dx + h * u
    if T > 1:
        Kx[T - 1] = Kx[T - 2]
        Kv[T - 1] = Kv[T - 2]
    return xi, Kx, Kv


def finite_horizon_rollout(states, mu, sigma, xi0, dt: float, R: np.ndarray, precision=None, terminal=None):
    """The plan of a finite-horizon LQT over the whole state sequence (Sect. 3.3 with the
    plan's horizon, Eq. 7 summed to T): it anticipates each next state instead of lagging
    behind it. states (T,), mu (K, D), sigma (K, D, D) (or its inverse as ``precision``),
    R (D, D) -> (xi (T, 2D), stiffness (T, D, D), damping (T, D, D)), the time-varying
    feedback per unit mass. Equal to :func:`batch_lqt` to rounding, in O(T D^3).

    ``terminal``: (goal (D,), position precision (D, D), velocity precision (D, D)), a cost on
    the last step's state beside the tracking cost: the plan ends at the goal, at rest."""
    if precision is None:
        precision = np.linalg.inv(sigma)
        precision = 0.5 * (precision + np.swapaxes(precision, -1, -2))
    c = lambda x: np.ascontiguousarray(x, dtype=float)  # noqa: E731
    D = mu.shape[1]
    goal, term_x, term_v = terminal if terminal is not None else (np.zeros(D), np.zeros((D, D)), np.zeros((D, D)))
    return _finite_horizon(float(dt), c(R), c(precision), c(mu), np.ascontiguousarray(states, dtype=np.int64), c(xi0),
                           c(term_x), c(term_v), c(goal))
