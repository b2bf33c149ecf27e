import numpy as np

from fathom.tphsmm import lqt
from fathom.tphsmm.gaussian import log_pdf, product


def test_product_of_two_1d_gaussians_matches_closed_form():
    mus = np.array([[1.0], [3.0]])
    sig = np.array([[[4.0]], [[1.0]]])
    mu, s = product(mus, sig)
    # 1/s = 1/4 + 1 ; mu = s (1/4 + 3)
    np.testing.assert_allclose(s[0, 0], 0.8, atol=1e-14)
    np.testing.assert_allclose(mu[0], 0.8 * (1.0 / 4.0 + 3.0), atol=1e-14)


def test_product_matches_pointwise_density_product():
    rng = np.random.default_rng(0)
    D, P = 3, 3
    mus = rng.normal(size=(P, D))
    M = rng.normal(size=(P, D, D))
    sigmas = M @ np.swapaxes(M, 1, 2) + 0.5 * np.eye(D)
    mu, s = product(mus, sigmas)
    # log of the product of densities differs from log N(x|mu, s) by a constant
    xs = rng.normal(size=(20, D))
    lhs = sum(log_pdf(xs, mus[j], sigmas[j]) for j in range(P))
    rhs = log_pdf(xs, mu, s)
    diff = lhs - rhs
    np.testing.assert_allclose(diff, diff[0], atol=1e-10)


def test_are_residuals_are_tiny():
    rng = np.random.default_rng(1)
    for kind in ("discrete", "continuous"):
        for _ in range(5):
            M = rng.normal(size=(7, 7))
            sigma = M @ M.T * 1e-3 + 1e-4 * np.eye(7)
            Q = lqt.tracking_cost(np.linalg.inv(sigma))
            R = 1e-2 * np.eye(7)
            gains = lqt.infinite_horizon_gains(Q, R, 0.01, kind)
            assert lqt.are_residual(Q, R, 0.01, gains, kind) < 1e-8
            # stabilising: closed-loop eigenvalues inside the unit circle / left half-plane
            if kind == "discrete":
                A, B = lqt.double_integrator(7, 0.01)
                assert np.max(np.abs(np.linalg.eigvals(A - B @ gains.K))) < 1.0
            else:
                A, B = lqt.continuous_double_integrator(7)
                assert np.max(np.linalg.eigvals(A - B @ gains.K).real) < 0.0


def test_batch_lqt_is_no_worse_than_the_infinite_horizon_policy():
    """On a finite horizon, the batch optimum's cost is <= that of the stationary gains."""
    D, T, dt, r = 2, 120, 0.01, 1e-2
    mus = np.vstack([np.repeat([[0.2, 0.1]], 60, axis=0), np.repeat([[0.5, -0.2]], 60, axis=0)])
    prec = np.repeat((np.eye(D) / 1e-3)[None], T, axis=0)
    xi0 = np.zeros(2 * D)
    batch = lqt.batch_lqt(mus, prec, xi0, dt, r)

    gains = [lqt.infinite_horizon_gains(lqt.tracking_cost(prec[0]), r * np.eye(D), dt) for _ in range(2)]
    F, g = zip(*(lqt.closed_loop(gn, m, dt) for gn, m in zip(gains, [mus[0], mus[-1]])))
    states = np.array([0] * 60 + [1] * 60)
    inf = lqt.rollout(np.stack(F), np.stack(g), states, xi0)

    A, B = lqt.double_integrator(D, dt)

    def cost(xi):
        u = np.linalg.lstsq(B, (xi[1:] - xi[:-1] @ A.T).T, rcond=None)[0].T
        e = xi[:, :D] - mus
        return float(np.einsum("ti,tij,tj->", e, prec, e) + r * np.sum(u * u))

    c_batch, c_inf = cost(batch), cost(inf)
    assert c_batch <= c_inf * (1 + 1e-9)
    # both end on the last target; the batch solution is cheaper because it sees the switch coming
    np.testing.assert_allclose(batch[-1, :D], mus[-1], atol=0.02)
    np.testing.assert_allclose(inf[-1, :D], mus[-1], atol=0.02)


def test_finite_horizon_rollout_equals_the_batch_solution():
    """The backward Riccati pass along a state sequence against the one-shot least-squares
    LQT over the same horizon, in 2-D and 7-D, from a moving start."""
    from fathom.tphsmm import lqt

    rng = np.random.default_rng(0)
    for D in (2, 7):
        K, T = 3, 60
        mu = rng.normal(size=(K, D))
        L = rng.normal(size=(K, D, D))
        sigma = L @ np.swapaxes(L, -1, -2) + 0.1 * np.eye(D)
        states = np.repeat(np.arange(K), T // K)
        xi0 = rng.normal(size=2 * D)
        xi, stiffness, damping = lqt.finite_horizon_rollout(states, mu, sigma, xi0, 0.01, 1e-3 * np.eye(D))
        ref = lqt.batch_lqt(mu[states], np.linalg.inv(sigma)[states], xi0, 0.01, 1e-3)
        np.testing.assert_allclose(xi, ref, atol=1e-9)
        assert stiffness.shape == (T, D, D) and damping.shape == (T, D, D)
        # one state held long: far from the horizon's end the gains are the infinite-horizon ones
        _, k_long, d_long = lqt.finite_horizon_rollout(np.zeros(400, dtype=int), mu, sigma, xi0, 0.01, 1e-3 * np.eye(D))
        inf = lqt.infinite_horizon_gains(lqt.tracking_cost(np.linalg.inv(sigma[0])), 1e-3 * np.eye(D), 0.01)
        np.testing.assert_allclose(k_long[0], inf.stiffness, rtol=1e-4, atol=1e-5 * np.abs(inf.stiffness).max())
        np.testing.assert_allclose(d_long[0], inf.damping, rtol=1e-4, atol=1e-5 * np.abs(inf.damping).max())
