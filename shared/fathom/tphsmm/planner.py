"""Reproduction in fixed frames: the products of Gaussians, the LQT plan and the online locator
(paper Sect. 3.2-3.4).

A :class:`Planner` is per-run state beside a fitted model (whatever has the fitted
:class:`fathom.tphsmm.model.TPHSMM`'s attributes): the states' Gaussians in the new frames and
their LQT gains, computed once. A :class:`Locator` filters where in the task a robot is.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from fathom.tphsmm import hsmm, lqt, segment_path
from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.gaussian import whitening
from fathom.tphsmm.params import ORIENTATION


class PlanWarning(UserWarning):
    """A plan that cannot reach the task's last state in the steps it was given."""


# the terminal cost's velocity weight: a velocity v at the end costs as much as a position
# error of v times this many seconds
TERMINAL_SETTLE_S = 0.1


@dataclass(frozen=True)
class Plan:
    """A reproduction: the LQT trajectory and what the arm needs to track it (Sect. 3.4)."""

    x: np.ndarray  # (T, D) planned states (unit quaternions for pose states)
    dx: np.ndarray  # (T, D) planned velocities
    states: np.ndarray  # (T,) HSMM state sequence (argmax of the forward variable)
    alpha: np.ndarray  # (T, K) forward variable
    stiffness: np.ndarray  # (T, D, D) LQT feedback on position, per unit mass
    damping: np.ndarray  # (T, D, D) LQT feedback on velocity, per unit mass
    mu: np.ndarray  # (K, D) product-of-Gaussians means in the new frames (Eq. 5)
    sigma: np.ndarray  # (K, D, D)
    dt: float


class Planner:
    """Replanning state for one model in fixed frames: products, gains and closed loops per state."""

    def __init__(self, model, frames: list):
        self.model = model
        self.frames = frames
        self.mu, self.sigma = model.gaussians_in(frames)
        end = getattr(model, "end_gaussian_in", None)
        self.end = end(frames) if end is not None else None  # where the demos ended, or None
        L_inv, lognorm = whitening(self.sigma)
        self._L_inv, self._lognorm = L_inv, lognorm
        self._D = model.dim_
        self._order = hsmm.topological_order(model.transitions_)
        lam = np.linalg.inv(self.sigma)
        self._precision = 0.5 * (lam + np.swapaxes(lam, -1, -2))
        self._R = model.control_cost * np.diag(model.control_weights_)
        # each state's path through its segment (the finite-horizon plan's reference), or None
        paths = getattr(model, "paths_in", None)
        self.paths = paths(frames, self.mu) if paths is not None else None
        if self.paths is not None:
            lam = np.linalg.inv(self.paths[1])
            self._path_precision = 0.5 * (lam + np.swapaxes(lam, -1, -2))
        # and, for a model with the paths' spread, each frame's path (multiplied step by step)
        frames_in = getattr(model, "path_frames_in", None)
        self._path_frames = frames_in(frames, self.mu) if frames_in is not None and self.paths is not None else None

    # the per-state infinite-horizon gains (Appendix III): computed when first asked for (an
    # infinite-horizon plan, or a caller that reads them), not for every finite-horizon planner
    @cached_property
    def gains(self) -> list[lqt.Gains]:
        return self.model.lqt_gains(self.sigma)

    @cached_property
    def _closed_loops(self) -> tuple[np.ndarray, np.ndarray]:
        F, g = zip(*(lqt.closed_loop(gn, m, self.model.dt) for gn, m in zip(self.gains, self.mu)))
        return np.stack(F), np.stack(g)

    @property
    def F(self) -> np.ndarray:
        return self._closed_loops[0]

    @property
    def g(self) -> np.ndarray:
        return self._closed_loops[1]

    @cached_property
    def stiffness(self) -> np.ndarray:
        """(K, D, D) per-state infinite-horizon feedback on position, per unit mass."""
        return np.stack([gn.stiffness for gn in self.gains])

    @cached_property
    def damping(self) -> np.ndarray:
        return np.stack([gn.damping for gn in self.gains])

    @cached_property
    def _powers(self) -> lqt.ClosedLoopPowers:
        return lqt.ClosedLoopPowers(self.F, self.g)

    def _align(self, x: np.ndarray) -> np.ndarray:
        """Observed quaternions onto the hemisphere the states' means live on."""
        if self.model.layout_ != "pose":
            return x
        x = np.array(x, dtype=float, copy=True)
        x[..., ORIENTATION] = quat.align_hemisphere(quat.normalize(x[..., ORIENTATION]), self.mu[0, ORIENTATION])
        return x

    def _terminal(self):
        """The finite-horizon LQT's terminal cost, or None: the last state's Gaussian centred
        where the demos ended (:meth:`TPHSMM.end_gaussian_in`; the last state's own for a file
        without it), its precision weighted by the model's ``terminal_cost_``, and rest."""
        w = float(getattr(self.model, "terminal_cost_", 0.0) or 0.0)
        last = self.last_state
        if w <= 0.0 or last is None:
            return None
        if self.end is None:
            lam = w * self._precision[last]
            return self.mu[last], lam, lam * TERMINAL_SETTLE_S**2
        mu, sigma = self.end
        lam = np.linalg.inv(sigma)
        lam = w * 0.5 * (lam + lam.T)
        return mu, lam, lam * TERMINAL_SETTLE_S**2

    def log_observation(self, x: np.ndarray) -> np.ndarray:
        """log N(x_s | mu_i, Sigma_i) for each sample and state, (T, K)."""
        z = np.einsum("kij,tkj->tki", self._L_inv, x[:, None, :] - self.mu[None])
        return self._lognorm[None] - 0.5 * np.einsum("tki,tki->tk", z, z)

    def locator(self, observed=None) -> "Locator":
        """An online :class:`Locator` for this planner, started on ``observed`` (or nothing)."""
        return Locator(self, observed)

    def locate(self, observed) -> hsmm.ForwardResult:
        m = self.model
        x = self._align(m._check_state(observed, "observed"))
        x = np.atleast_2d(x)
        return hsmm.forward(m.transitions_, m.duration_pmf_, len(x), initial=m.initial_, log_obs=self.log_observation(x))

    @property
    def last_state(self) -> int | None:
        """The state the task ends in (the chain's last), or None when it has no one end."""
        order = self._order
        if order is None:
            return None
        last = int(order[-1])
        return last if self.model.transitions_[last, last] >= 1.0 - 1e-12 else None

    def steps_to_end(self, located=None, time_scale: float = 1.0) -> int:
        """How many steps the learned mean durations take from the start (or from the state
        ``located`` ends in) to the end of the task's last state."""
        m = self.model
        order = self._order if self._order is not None else list(range(m.n_states_))
        k = 0 if located is None else order.index(int(np.argmax(located.alpha[-1])))
        return max(1, int(np.ceil(time_scale * float(np.sum(m.duration_mean_[list(order[k:])])))))

    def plan(self, x0, n_steps: int | None = None, *, dx0=None, observed=None, located=None, time_scale: float = 1.0,
             warn: bool = True) -> Plan:
        """The plan from x0 (Sect. 3.2-3.3). ``n_steps``: its length (None: what the learned
        durations take to the task's end, :meth:`steps_to_end`); ``time_scale`` stretches every
        state's duration (2.0: the task at half the pace); ``located``: a :meth:`locate` result
        to continue from (instead of ``observed``). A plan whose state sequence does not reach
        the task's last state in ``n_steps`` raises a :class:`PlanWarning` with the numbers
        (``warn=False``: not)."""
        m = self.model
        if n_steps is not None:
            check_steps(n_steps)
        x0, dx0 = check_start(m, x0, dx0)
        if not (np.isfinite(time_scale) and time_scale > 0):
            raise ValueError(f"time_scale must be a positive number, got {time_scale!r}")
        pmf = m.duration_pmf_
        if time_scale != 1.0:
            if observed is not None or located is not None:
                raise ValueError("time_scale applies to a plan from the start, not to a continuation")
            d_max = int(np.ceil(m.d_max_ * time_scale)) + 1
            pmf = hsmm.duration_pmf(m.duration_mean_ * time_scale, m.duration_var_ * time_scale**2, d_max)
        if observed is not None and located is None:
            located = self.locate(observed)
        if n_steps is None:
            n_steps = self.steps_to_end(located, time_scale)
        if located is not None:
            fw = hsmm.generative(m.transitions_, pmf, n_steps, joint0=located.joint, order=self._order)
        else:
            fw = hsmm.generative(m.transitions_, pmf, n_steps, initial=m.initial_, order=self._order)
        last = self.last_state
        if getattr(m, "timing_", "forward") == "durations" and last is not None:
            states = self._chain_states(n_steps, located, time_scale)
        else:
            states = np.argmax(fw.alpha, axis=1)
        if warn and last is not None and states[-1] != last:
            need = self.steps_to_end(located, time_scale)
            warnings.warn(
                f"the plan of {n_steps} steps ends in state {int(states[-1])}, not in the task's last state {last}: "
                f"the learned durations take about {need} steps to the end ({need * m.dt:.2f} s); "
                f"give n_steps >= {need} or leave it out", PlanWarning, stacklevel=2)
        xi0 = np.concatenate([self._align(x0[None])[0], dx0])
        if m.horizon == "finite":
            xi, stiffness, damping = self._track(states, xi0, self._phases(states, located, time_scale))
        else:
            xi = self._powers.rollout(states, xi0)
            stiffness, damping = self.stiffness[states], self.damping[states]
        D = m.dim_
        x = xi[:, :D]
        if m.layout_ == "pose":
            x = x.copy()
            x[:, ORIENTATION] /= np.linalg.norm(x[:, ORIENTATION], axis=1, keepdims=True)
        return Plan(
            x=x, dx=xi[:, D:], states=states, alpha=fw.alpha,
            stiffness=stiffness, damping=damping,
            mu=self.mu, sigma=self.sigma, dt=m.dt,
        )


    def _chain_states(self, n_steps: int, located, time_scale: float) -> np.ndarray:
        """(n_steps,) the chain at its learned mean durations (times ``time_scale``), from its
        first state or, continuing, from the state ``located`` is most likely in, for the steps
        it has left there (their expectation under the located joint), ending in the last state.

        The forward variable's most likely state lags behind this where a state's durations
        spread wide: its Gaussian, cut at one step, then has a mean longer than the learned one."""
        m = self.model
        order = list(self._order)
        k = 0 if located is None else order.index(int(np.argmax(located.alpha[-1])))
        lengths = m.duration_mean_[order[k:]] * time_scale
        if located is not None:
            joint = located.joint[order[k]]
            total = joint.sum()
            # joint[r]: r more steps in the state after the last observed one
            lengths[0] = float(joint @ np.arange(len(joint)) / total) if total > 0 else 0.0
        ends = np.cumsum(lengths)
        idx = np.searchsorted(ends, np.arange(n_steps) + 0.5, side="right")
        return np.asarray(order[k:])[np.minimum(idx, len(order) - k - 1)]

    def _phases(self, states: np.ndarray, located, time_scale: float) -> np.ndarray | None:
        """Each step's phase in its state's segment (:func:`segment_path.run_phases`), None for
        a model without paths. A run the plan ends in lasts the state's mean duration (so the
        path holds its end when the plan is longer, and is not rushed when it is shorter); a
        continuation's first run starts as far into its segment as the mean duration less what
        the located state has left."""
        if self.paths is None:
            return None
        m = self.model
        bounds = np.concatenate([[0], np.flatnonzero(np.diff(states)) + 1, [len(states)]])
        runs = np.diff(bounds).astype(float)
        q = states[bounds[:-1]]
        mean = m.duration_mean_[q] * time_scale
        lengths, offsets = runs.copy(), np.zeros(len(runs))
        lengths[-1] = max(mean[-1], 1.0)
        if located is not None and q[0] == int(np.argmax(located.alpha[-1])):
            joint = located.joint[q[0]]
            left = float(joint @ np.arange(len(joint)) / joint.sum()) if joint.sum() > 0 else 0.0
            offsets[0] = max(0.0, mean[0] - left)
            lengths[0] = offsets[0] + (max(left, 1.0) if len(runs) == 1 else runs[0])
        return segment_path.run_phases(states, lengths, offsets)

    def _track(self, states: np.ndarray, xi0: np.ndarray, phases: np.ndarray | None, terminal: bool = True):
        """The finite-horizon LQT along a state sequence: each step's point on its state's path
        at its phase with the path's precision, or (no paths) the state's mean, Eq. 7."""
        m = self.model
        end = self._terminal() if terminal else None
        if phases is None:
            return lqt.finite_horizon_rollout(states, self.mu, None, xi0, m.dt, self._R, self._precision, terminal=end)
        ref, precision = self.path_reference(states, phases)
        return lqt.finite_horizon_rollout(np.arange(len(states)), ref, None, xi0, m.dt, self._R, precision, terminal=end)

    def path_reference(self, states: np.ndarray, phases: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """What the finite-horizon LQT tracks along a state sequence at these phases: each
        step's point on its state's path and the precision it is tracked with, ((T, D),
        (T, D, D)). With the paths' spread the covariance about each frame's path is that
        phase's (:func:`segment_path.covariances_at`) and the frames' paths multiply at each
        step (Eq. 5); without, the states' multiplied paths with their one precision each."""
        states = np.asarray(states)
        if self._path_frames is None:
            return segment_path.reference(self.paths[0], states, phases), self._path_precision[states]
        coefs, W, V, G = self._path_frames
        points = np.einsum("tc,tcpd->tpd", segment_path.basis(phases, coefs.shape[1] - 1), coefs[states])
        return segment_path.products(points, segment_path.covariances_at(V, G, W, states, phases))

    def expected(self, x0, n_steps: int = 200, *, dx0=None) -> tuple[np.ndarray, np.ndarray]:
        """The model's expected motion over the demonstrated timings: (x (T, D), dx (T, D)).

        :meth:`plan` follows the chain at the mean durations, one sharp motion at one pace. A
        new demonstration has a pace of its own, which the frames do not tell; the motion that
        is closest to it on average (in squared error at each step) is the mean over the paces
        the demonstrations had. This is that mean: the LQT plan (same gains and states) along
        each training demo's own state timing (``entry_fractions_``, stretched to ``n_steps``),
        averaged. It is what a time-indexed error compares with time-driven GMR's regression
        (which averages over the paces too); the arm executes :meth:`plan`.
        """
        m = self.model
        fractions = getattr(m, "entry_fractions_", None)
        if fractions is None:
            raise ValueError("expected motion needs a left-right model fitted by this library (its demos' state timings)")
        check_steps(n_steps)
        x0, dx0 = check_start(m, x0, dx0)
        xi0 = np.concatenate([self._align(x0[None])[0], dx0])
        steps = np.arange(n_steps)
        total = np.zeros((n_steps, 2 * m.dim_))
        for row in fractions:
            entries = np.round(row * n_steps)
            states = np.clip(np.searchsorted(entries, steps, side="right") - 1, 0, m.n_states_ - 1)
            if m.horizon == "finite":
                phases = None if self.paths is None else segment_path.run_phases(states)
                xi = self._track(states, xi0, phases, terminal=False)[0]
            else:
                xi = self._powers.rollout(states, xi0)
            total += xi
        xi = total / len(fractions)
        D = m.dim_
        x = xi[:, :D].copy()
        if m.layout_ == "pose":
            x[:, ORIENTATION] /= np.linalg.norm(x[:, ORIENTATION], axis=1, keepdims=True)
        return x, xi[:, D:]


    def activations(self, n_steps: int = 200, *, source: str = "timings") -> np.ndarray:
        """h (T, K): how likely each state is at each step of a new reproduction, from nothing
        but the start.

        ``source="durations"``: the HSMM's own generative forward variable from the initial
        state with the learned duration Gaussians (Eq. 20 without observations).
        ``source="timings"``: the fraction of the training demos that were in each state at
        that step (their ``entry_fractions_`` stretched to ``n_steps``), which keeps how a
        demo's pace carries through the whole task (a slow start, a slow end) where
        independent duration Gaussians spread each later state's timing further.
        """
        m = self.model
        check_steps(n_steps)
        if source == "durations":
            return hsmm.generative(m.transitions_, m.duration_pmf_, n_steps, initial=m.initial_, order=self._order).alpha
        if source != "timings":
            raise ValueError(f"source must be 'timings' or 'durations', got {source!r}")
        fractions = getattr(m, "entry_fractions_", None)
        if fractions is None:
            raise ValueError("activations over the demonstrated timings need a left-right model fitted by this library")
        steps = np.arange(n_steps)
        h = np.zeros((n_steps, m.n_states_))
        for row in fractions:
            states = np.clip(np.searchsorted(np.round(row * n_steps), steps, side="right") - 1, 0, m.n_states_ - 1)
            h[steps, states] += 1.0
        return h / len(fractions)

    def retrieve(self, n_steps: int = 200, *, source: str = "timings", x0=None, dx0=None) -> tuple[np.ndarray, np.ndarray]:
        """The model's prediction of a new reproduction at each step: (x (T, D), sigma (T, D, D)).

        Per step, the mixture of the states' Gaussians in these frames weighted by
        :meth:`activations` (its mean and covariance: the states' spread plus the spread of
        their means). It is the time-indexed prediction for evaluation, what time-driven GMR's
        regression is; the arm executes :meth:`plan`. With ``x0`` the mean is tracked by the
        finite-horizon LQT from x0 (precision: the mixture's inverse covariance) instead of
        returned as it is.
        """
        m = self.model
        h = self.activations(n_steps, source=source)
        mean = h @ self.mu
        dev = self.mu[None] - mean[:, None]
        sigma = np.einsum("tk,kij->tij", h, self.sigma) + np.einsum("tk,tki,tkj->tij", h, dev, dev)
        D = m.dim_
        if x0 is not None:
            x0, dx0 = check_start(m, x0, dx0)
            lam = np.linalg.inv(sigma)
            lam = 0.5 * (lam + np.swapaxes(lam, -1, -2))
            xi0 = np.concatenate([self._align(x0[None])[0], dx0])
            mean = lqt.finite_horizon_rollout(np.arange(n_steps), mean, None, xi0, m.dt, self._R, lam)[0][:, :D].copy()
        if m.layout_ == "pose":
            mean[:, ORIENTATION] /= np.linalg.norm(mean[:, ORIENTATION], axis=1, keepdims=True)
        return mean, sigma


class Locator:
    """Where in the task a robot is, filtered online from its observed states.

    Per-run state beside a :class:`Planner` (whose frames fix the state Gaussians): the forward
    variable (Eq. 20) over everything observed since it was started, continued with the new
    samples instead of refiltering a whole history at each replan.
    """

    def __init__(self, planner: Planner, observed=None):
        self.planner = planner
        m = planner.model
        start = None
        n = 0
        if observed is not None:
            observed = np.atleast_2d(m._check_state(observed, "observed"))
            if len(observed):
                start, n = planner.locate(observed), len(observed)
        self._filter = hsmm.ForwardFilter(m.transitions_, m.duration_pmf_, m.initial_, start=start, n_start=n)

    @property
    def n_observed(self) -> int:
        return self._filter.n

    def update(self, x) -> np.ndarray:
        """One more observed state (D,); returns P(state | everything observed) (K,)."""
        m = self.planner.model
        v = np.asarray(x, dtype=float)
        if v.shape != (m.dim_,) or not np.isfinite(v).all():
            raise ValueError(f"observed state must be {m.dim_} finite numbers, got {x!r}")
        if m.layout_ == "pose" and np.linalg.norm(v[ORIENTATION]) < 1e-12:
            raise ValueError(f"observed state has a zero quaternion: {x!r}")
        self.extend(v[None])
        return self._filter.alpha

    def extend(self, observed) -> None:
        """Several more observed states (T, D) at once (cheaper per sample than :meth:`update`)."""
        pl = self.planner
        x = np.atleast_2d(pl._align(pl.model._check_state(observed, "observed")))
        self._filter.extend(pl.log_observation(x))

    @property
    def located(self) -> hsmm.ForwardResult | None:
        """What :meth:`Planner.plan` continues from (None before any observation)."""
        return None if self._filter.joint is None else self._filter.result()


def check_steps(n_steps) -> None:
    if not isinstance(n_steps, (int, np.integer)) or n_steps < 1:
        raise ValueError(f"n_steps must be a positive integer, got {n_steps!r}")


def check_start(model, x0, dx0) -> tuple[np.ndarray, np.ndarray]:
    """The start state and velocity of a plan or a tracked retrieval, checked (dx0: 0 if None)."""
    x0 = model._check_state(x0, "x0")
    if x0.ndim != 1:
        raise ValueError(f"x0 must be one state ({model.dim_},), got shape {x0.shape}")
    return x0, (np.zeros(model.dim_) if dx0 is None else model._check_state(dx0, "dx0"))
