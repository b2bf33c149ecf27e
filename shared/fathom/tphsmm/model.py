"""The task-parametrized hidden semi-Markov model (TP-HSMM) estimator, paper Sect. 3.

Estimator conventions: hyper-parameters in the constructor, ``fit`` returns self, learned
attributes end in ``_``. What a fit learned is one frozen :class:`fathom.tphsmm.params.FittedParams`
(``params_``; its arrays are read-only, ``add_demo`` returns a new model), identified by
``model_id``, the sha256 of its canonical file bytes. The fit itself is
:mod:`fathom.tphsmm.fitting`; reproduction in given frames is :mod:`fathom.tphsmm.planner`.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from fathom.tphsmm import hsmm, hsmm_em, lqt, model_file, segment_path
from fathom.tphsmm.fitting import (
    FitWarning,
    align_local_quaternions,
    check_demos,
    continuous,
    demo_hash,
    entry_fractions,
    fit_params,
    min_duration_steps,
)
from fathom.tphsmm.diagnostic import diagnose
from fathom.tphsmm.frames import Frame, as_frames
from fathom.tphsmm.gaussian import product
from fathom.tphsmm.mapping import FrameMapper
from fathom.tphsmm.params import (
    LAYOUTS,
    ORIENTATION,
    FitDiagnostic,
    FittedParams,
    default_d_max,
    estimator_hyperparameters,
    readonly,
    temporal_model,
)
from fathom.tphsmm.planner import Locator, Plan, Planner, PlanWarning
from fathom.tphsmm.selection import StateCountSearch
from fathom.tphsmm.tpgmm import _log_component_densities

METHODS = ("em", "paper")
TERMINAL_COST = 10.0
TIMINGS = ("forward", "durations")
TOPOLOGIES = hsmm_em.TOPOLOGIES
__all__ = ["TPHSMM", "FitWarning", "Locator", "Plan", "Planner", "PlanWarning", "LAYOUTS", "METHODS", "TOPOLOGIES"]


def _learned(name: str, doc: str):
    def get(self):
        return getattr(self._fitted_params(), name)

    return property(get, doc=doc)


def _derived(name: str, doc: str):
    def get(self):
        self._fitted_params()
        return getattr(self._temporal, name)

    return property(get, doc=doc)


class TPHSMM:
    """Task-parametrized HSMM.

    Parameters
    ----------
    n_states: K, the number of Gaussian states, or "auto": K from ``states_range`` chosen by
        leave-one-demo-out reproduction error (:class:`fathom.tphsmm.selection.StateCountSearch`);
        the chosen K is then ``n_states_`` and the curve ``n_states_curve_`` (``n_states``
        stays "auto").
    states_range: (lowest, highest) K tried by "auto".
    seed: seeds every random choice (k-means initialisation, restarts).
    layout: "euclidean", "pose" ([p (3), q (4, w x y z)]) or "auto" (pose when D == 7 and the
        last four columns are unit quaternions).
    method: "em" (the full TP-HSMM EM: forward-backward over the explicit-duration model,
        spatial, duration and transition parameters re-estimated together) or "paper" (the
        paper's Sect. 3.1: TP-GMM EM, then transitions and durations counted on its labels).
    topology: for method "em": "left-right" (one task sequence 0 -> 1 -> ... -> K-1 that
        every demo traverses) or "ergodic" (learned transitions, for cyclic data).
    init: "time" (equal time slices, the robust default) or "kmeans" (for "paper" and
        "ergodic": the TP-GMM start; a left-right fit always starts from time slices).
    variance_floor: covariance regularisation, a fraction of the data variance per frame and
        block (see :mod:`fathom.tphsmm.tpgmm`).
    shrinkage: beta in [0, 1): each learned covariance block becomes (1 - beta) Sigma + beta
        (tr Sigma / n) I once EM is done. A frame that does not matter at some phase is seen
        through a few demos' frames only; its covariance is then thin along some direction and
        wins the product there. Shrinking toward its own isotropic part (relative, units-free)
        keeps its spread in every direction.
    block_diagonal: keep only the (position | orientation) blocks of each covariance
        (None = True for pose states). Full 7x7 covariances over few demos go rank-deficient in
        the frame that does not matter, which then wins the product.
    dt: sampling period of the demonstrations and plans (s).
    control_cost: r in R = r W (Eq. 7), W = 1 / (the demos' variance) per block (position,
        orientation or all axes), so the same r gives the same plan in metres or millimetres.
        None: 3e-3 for the finite horizon, 1e-4 for the infinite one (chosen on the tuning sets
        of ``fathom bench generalize``: synthetic seeds 0-2 and the letter C).
    horizon: "finite" (the LQT over the whole plan: a backward Riccati pass along the state
        sequence, which anticipates the next state) or "infinite" (per-state gains from the
        algebraic Riccati equation, Appendix III, which lag behind each switch).
    terminal_cost: the finite-horizon plan's cost on its last step: the last state's precision
        times this (with rest), so the plan ends at the goal (None: TERMINAL_COST; files
        written before it existed plan without one, as they did).
    d_max: longest duration the forward variable represents (None: from the data).
    min_duration: for method "em", the shortest segment the forward-backward allows, as a
        fraction of the shortest demo's length per state (T / K): 0.25 at T = 200, K = 5 means no
        state lasts under 10 steps in any demo, so none can be entered and left in one step.
    duration_floor: minimum duration variance (steps^2).
    path_degree: the degree of each state's path through its segment, the finite-horizon
        plan's reference (:mod:`fathom.tphsmm.segment_path`): 0 is the paper's step-wise mean,
        1 adds the mean velocity, 2 the bend (None: 2 for method "em", 0 for "paper").
    path_shrinkage: as ``shrinkage``, for the covariances about the paths. With the travel
        taken out they are thin, and their shape from six demos is mostly noise: shrunk 0.8 of
        the way to their own isotropic part (chosen on the pose-task families' tuning seeds).
    path_spread: whether the covariance about each path changes along its phase (how far the
        demos' own paths through the segment spread there, plus the spread about them,
        :func:`fathom.tphsmm.segment_path.spread`), so that the frame the demos agree in at each
        phase leads the plan there; False: one covariance per state (files before version 6).
    timing: how a plan's state sequence is timed: "forward" (the paper's Sect. 3.2: the most
        likely state at each step of the forward variable) or "durations" (a left-right chain
        at its learned mean durations, the state a continuation is located in for what it has
        left; a model without one end falls back to "forward"). None: "durations" for method
        "em" with topology "left-right", "forward" otherwise.
    """

    def __init__(
        self,
        n_states: int | str = 5,
        *,
        states_range: tuple[int, int] = (2, 8),
        method: str = "em",
        topology: str = "left-right",
        seed: int = 0,
        layout: str = "auto",
        init: str = "time",
        variance_floor: float = 1e-3,
        shrinkage: float = 0.3,
        block_diagonal: bool | None = None,
        dt: float = 0.01,
        control_cost: float | None = None,
        horizon: str = "finite",
        d_max: int | None = None,
        duration_floor: float = 1.0,
        max_iter: int = 100,
        tol: float | None = None,
        n_init: int = 3,
        min_segment: int = hsmm.MIN_SEGMENT,
        min_duration: float = 0.25,
        terminal_cost: float | None = None,
        path_degree: int | None = None,
        path_shrinkage: float = 0.8,
        path_spread: bool = True,
        timing: str | None = None,
        task: str = "task",
        frame_names: list[str] | None = None,
    ):
        if n_states != "auto" and (not isinstance(n_states, (int, np.integer)) or isinstance(n_states, bool) or n_states < 1):
            raise ValueError(f"n_states must be a positive integer or 'auto', got {n_states!r}")
        lo, hi = (int(v) for v in states_range)
        if not 1 <= lo <= hi:
            raise ValueError(f"states_range must be (lowest, highest) with 1 <= lowest <= highest, got {states_range!r}")
        if layout not in LAYOUTS + ("auto",):
            raise ValueError(f"layout must be one of {LAYOUTS + ('auto',)}, got {layout!r}")
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if topology not in TOPOLOGIES:
            raise ValueError(f"topology must be one of {TOPOLOGIES}, got {topology!r}")
        if init not in ("time", "kmeans"):
            raise ValueError(f"init must be 'time' or 'kmeans', got {init!r}")
        if horizon not in ("finite", "infinite"):
            raise ValueError(f"horizon must be 'finite' or 'infinite', got {horizon!r}")
        if control_cost is not None and not (np.isfinite(control_cost) and control_cost > 0):
            raise ValueError(f"control_cost must be a positive number, got {control_cost!r}")
        for name, value in (("variance_floor", variance_floor), ("dt", dt), ("duration_floor", duration_floor)):
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a positive number, got {value!r}")
        self.n_states = n_states if n_states == "auto" else int(n_states)
        self.states_range = (lo, hi)
        self.method = method
        self.topology = topology
        self.seed = int(seed)
        self.layout = layout
        self.init = init
        if not (np.isfinite(shrinkage) and 0.0 <= shrinkage < 1.0):
            raise ValueError(f"shrinkage must be in [0, 1), got {shrinkage!r}")
        self.shrinkage = float(shrinkage)
        self.variance_floor = float(variance_floor)
        self.block_diagonal = block_diagonal
        self.dt = float(dt)
        self.control_cost_param = None if control_cost is None else float(control_cost)
        self.horizon = horizon
        self.control_cost = self.control_cost_param if control_cost is not None else (3e-3 if horizon == "finite" else 1e-4)
        self.d_max = d_max
        self.duration_floor = float(duration_floor)
        self.max_iter = int(max_iter)
        # EM stops when an iteration gains less than tol nats per sample: 1e-4 for the paper's
        # TP-GMM; 1e-3 for the full EM, whose later iterations were seen to trade the tight end
        # state for a longer one on tuning sets (pose_reach seeds 1-4, not the benchmark's)
        if tol is not None and not (np.isfinite(tol) and tol > 0):
            raise ValueError(f"tol must be a positive number, got {tol!r}")
        self.tol = tol
        self.tol_ = float(tol) if tol is not None else (1e-4 if method == "paper" else 1e-3)
        self.n_init = int(n_init)
        self.min_segment = int(min_segment)
        if not (np.isfinite(min_duration) and 0.0 <= min_duration < 1.0):
            raise ValueError(f"min_duration must be in [0, 1), got {min_duration!r}")
        self.min_duration = float(min_duration)
        if terminal_cost is not None and not (np.isfinite(terminal_cost) and terminal_cost >= 0):
            raise ValueError(f"terminal_cost must be a non-negative number, got {terminal_cost!r}")
        self.terminal_cost = None if terminal_cost is None else float(terminal_cost)
        # a finite-horizon plan's cost on ending away from the last state's Gaussian, relative
        # to that state's own tracking weight
        self.terminal_cost_ = TERMINAL_COST if terminal_cost is None else float(terminal_cost)
        if path_degree is not None and (isinstance(path_degree, bool) or not isinstance(path_degree, (int, np.integer))
                                        or not 0 <= path_degree <= segment_path.MAX_DEGREE):
            raise ValueError(f"path_degree must be an integer in 0..{segment_path.MAX_DEGREE} or None, got {path_degree!r}")
        self.path_degree = None if path_degree is None else int(path_degree)
        self.path_degree_ = self.path_degree if path_degree is not None else (segment_path.DEGREE if method == "em" else 0)
        if not (np.isfinite(path_shrinkage) and 0.0 <= path_shrinkage < 1.0):
            raise ValueError(f"path_shrinkage must be in [0, 1), got {path_shrinkage!r}")
        self.path_shrinkage = float(path_shrinkage)
        if not isinstance(path_spread, (bool, np.bool_)):
            raise ValueError(f"path_spread must be True or False, got {path_spread!r}")
        self.path_spread = bool(path_spread)
        if timing not in TIMINGS + (None,):
            raise ValueError(f"timing must be one of {TIMINGS} or None, got {timing!r}")
        self.timing = timing
        self.timing_ = timing if timing is not None else (
            "durations" if method == "em" and topology == "left-right" else "forward")
        self.task = task
        self.frame_names = list(frame_names) if frame_names is not None else None
        self._params: FittedParams | None = None
        self._bytes: bytes | None = None
        self._check_inputs = None
        self._diagnostic: FitDiagnostic | None = None

    # ------------------------------------------------------------------ hyper-parameters
    def get_params(self) -> dict:
        return {
            "n_states": self.n_states,
            "states_range": list(self.states_range),
            "method": self.method,
            "topology": self.topology,
            "seed": self.seed,
            "layout": self.layout,
            "init": self.init,
            "variance_floor": self.variance_floor,
            "shrinkage": self.shrinkage,
            "block_diagonal": self.block_diagonal,
            "dt": self.dt,
            "control_cost": self.control_cost_param,
            "horizon": self.horizon,
            "d_max": self.d_max,
            "duration_floor": self.duration_floor,
            "max_iter": self.max_iter,
            "tol": self.tol,
            "n_init": self.n_init,
            "min_segment": self.min_segment,
            "min_duration": self.min_duration,
            "terminal_cost": self.terminal_cost,
            "path_degree": self.path_degree,
            "path_shrinkage": self.path_shrinkage,
            "path_spread": self.path_spread,
            "timing": self.timing,
        }


    def clone(self, **changes) -> "TPHSMM":
        """An unfitted estimator with the same hyper-parameters (some changed)."""
        params = {**self.get_params(), "task": self.task, "frame_names": self.frame_names, **changes}
        return type(self)(**params)

    # ------------------------------------------------------------------ learning
    def fit(self, demos, frames) -> "TPHSMM":
        """Learn from demos (list of (T_m, D)) seen in frames (per demo, a list of P Frames)."""
        demos, frames = check_demos(demos, frames)
        if self.n_states == "auto":
            search = StateCountSearch(self, states_range=self.states_range).fit(demos, frames)
            best = search.best_estimator_
            self._set_params(best.params_.replace(hyperparameters=self.get_params(), n_states_curve=search.curve_))
            self._check_inputs = best._check_inputs
            return self
        params, labels = fit_params(self, demos, frames, self.n_states)
        self._set_params(params)
        floor = min_duration_steps(self, [len(x) for x in demos], self.n_states) if self.method == "em" else self.min_segment
        # what the fit check (diagnostic_) needs: it replays every demo, so it runs when asked for
        self._check_inputs = (continuous(demos, params.layout), frames, labels, max(2, floor))
        return self

    def _set_params(self, params: FittedParams) -> "TPHSMM":
        self._params = params
        self._temporal = temporal_model(params.temporal, self.duration_floor, params.d_max)
        self._bytes = params.source
        self._check_inputs = None
        self._diagnostic = None
        return self

    @property
    def diagnostic_(self) -> FitDiagnostic | None:
        """The fit's own check on its training demos (:class:`fathom.tphsmm.params.FitDiagnostic`),
        computed when first asked for; None for a model loaded from a file or grown by add_demo."""
        self._fitted_params()
        if self._diagnostic is None and self._check_inputs is not None:
            self._diagnostic = diagnose(self, *self._check_inputs)
            self._check_inputs = None
        return self._diagnostic

    @classmethod
    def from_params(cls, params: FittedParams) -> "TPHSMM":
        """The fitted estimator for decoded parameters (its hyper-parameters from them)."""
        model = cls(**estimator_hyperparameters(params), task=params.task, frame_names=list(params.frame_names))
        return model._set_params(params)

    def _fitted_params(self) -> FittedParams:
        if self._params is None:
            raise ValueError("this TPHSMM is not fitted yet: call fit(demos, frames) or TPHSMM.load(path)")
        return self._params

    @property
    def params_(self) -> FittedParams:
        """Everything the fit learned (what the model file holds)."""
        return self._fitted_params()

    n_states_ = _learned("n_states", "K, the number of states learned (the chosen one for 'auto')")
    layout_ = _learned("layout", "'euclidean' or 'pose'")
    blocks_ = _learned("blocks", "diagonal covariance blocks, or None")
    n_frames_ = _learned("n_frames", "P")
    dim_ = _learned("dim", "D")
    priors_ = _learned("priors", "(K,)")
    means_ = _learned("means", "(K, P, D) per-frame means")
    covariances_ = _learned("covariances", "(K, P, D, D) per-frame covariances")
    quat_refs_ = _learned("quat_refs", "(P, 4) hemisphere of each frame's local quaternions")
    control_weights_ = _learned("control_weights", "(D,) W in R = r W")
    temporal_stats_ = _learned("temporal", "transition, initial and duration statistics")
    log_likelihood_ = _learned("log_likelihood", "per EM iteration")
    n_iter_ = _learned("n_iter", "EM iterations")
    converged_ = _learned("converged", "whether EM met its tolerance")
    dataset_hash_ = _learned("dataset_hash", "sha256 of the training demos and frames")
    n_demos_ = _learned("n_demos", "how many demos the statistics count")
    entry_fractions_ = _learned("entry_fractions", "(M, K) where each demo entered each state")
    n_states_curve_ = _learned("n_states_curve", "(K, error) pairs of an 'auto' search")
    variance_floor_used_ = _learned("variance_floor_used", "the covariance floor the fit used")
    d_max_ = _learned("d_max", "longest duration the forward variable represents (steps)")
    path_coefficients_ = _learned("path_coefficients", "(K, degree + 1, P, D) each state's path per frame, or None")
    path_covariances_ = _learned("path_covariances", "(K, P, D, D) the covariances about the paths (W), or None")
    path_spread_ = _learned("path_spread", "(K, P, blocks, C, C) the spread of the demos' own paths along the phase (V), or None")
    transitions_ = _derived("transitions", "(K, K) transition matrix")
    initial_ = _derived("initial", "(K,) initial state distribution")
    duration_mean_ = _derived("duration_mean", "(K,) steps")
    duration_var_ = _derived("duration_var", "(K,) steps^2")
    duration_pmf_ = _derived("duration_pmf", "(K, d_max) duration distributions")

    def _one_demo(self, demo, frames):
        """One new demonstration, checked against the fitted model: (x with continuous
        quaternions, its frames, x seen in each frame (T, P, D) with the learned hemispheres)."""
        self._fitted_params()
        demos, fs = check_demos([demo], [frames])
        x = demos[0]
        if x.shape[1] != self.dim_ or len(fs[0]) != self.n_frames_:
            raise ValueError(f"the demo must be (T, {self.dim_}) with {self.n_frames_} frames")
        x = continuous([x], self.layout_)[0]
        X = np.stack([f.project(x) for f in fs[0]], axis=1)
        if self.quat_refs_ is not None:
            X, _ = align_local_quaternions(X, self.quat_refs_)
        return x, fs, X

    def add_demo(self, demo: np.ndarray, frames: list[Frame]) -> "TPHSMM":
        """A new model whose duration and transition statistics include one more demo.

        The spatial part stays as learned; state labels come from it (Sect. 3.1, online).
        """
        x, fs, X = self._one_demo(demo, frames)
        logp = np.log(self.priors_)[None] + _log_component_densities(X, self.means_, self.covariances_)[0]
        labels = np.argmax(logp, axis=1)
        p = self.params_
        stats = p.temporal.add_demo(labels, self.min_segment)
        fractions = p.entry_fractions
        if fractions is not None:
            fractions = readonly(np.vstack([fractions, entry_fractions([labels], p.n_states)]))
        h = hashlib.sha256(p.dataset_hash.encode())
        h.update(demo_hash([x], fs).encode())
        d_max = default_d_max(stats, self.duration_floor) if self.d_max is None else int(self.d_max)
        new = p.replace(temporal=stats, entry_fractions=fractions, n_demos=p.n_demos + 1, dataset_hash=h.hexdigest(),
                        d_max=d_max, hyperparameters=self.get_params())
        return self.clone()._set_params(new)

    def decode(self, demo, frames) -> np.ndarray:
        """The state sequence (T,) of a demonstration seen in its frames: the argmax of the
        HSMM's smoothed state posteriors (forward-backward over the whole demo, with the fit's
        minimum duration relative to this demo's length)."""
        x, _, X = self._one_demo(demo, frames)
        obs, _ = hsmm_em._scaled_obs(_log_component_densities(X, self.means_, self.covariances_)[0])
        chain = self.method == "em" and self.topology == "left-right"
        trans = np.eye(self.n_states_, k=1) if chain else self.transitions_ * (1.0 - np.eye(self.n_states_))
        d_max = max(len(x), self.d_max_)
        pmf = hsmm.duration_pmf(self.duration_mean_, self.duration_var_, d_max)
        if self.method == "em":
            pmf = hsmm_em._at_least(pmf, min_duration_steps(self, [len(x)], self.n_states_))
        ll, gamma, *_ = hsmm_em.forward_backward(obs, trans, self.initial_, pmf, chain)
        if not np.isfinite(ll):
            raise ValueError("the demonstration cannot be segmented by this model")
        return np.argmax(gamma, axis=1)

    # ------------------------------------------------------------------ helpers
    def _require_fitted(self) -> None:
        self._fitted_params()

    @property
    def quat_slice(self) -> slice | None:
        return ORIENTATION if self.layout_ == "pose" else None

    def _frames(self, frames) -> list[Frame]:
        self._require_fitted()
        fs = as_frames(frames, self.dim_)
        if len(fs) != self.n_frames_:
            raise ValueError(f"the model has {self.n_frames_} frames, {len(fs)} given")
        for f in fs:
            if f.per_step:
                raise ValueError("reproduction needs constant frames: pass frame.at(t)")
        return fs

    def _check_state(self, x, name="x") -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if x.shape[-1] != self.dim_ or x.ndim not in (1, 2):
            raise ValueError(f"{name} must be ({self.dim_},) or (N, {self.dim_}), got shape {x.shape}")
        if not np.all(np.isfinite(x)):
            raise ValueError(f"{name} contains NaN or infinite values")
        return x

    # ------------------------------------------------------------------ reproduction
    def gaussians_in(self, frames) -> tuple[np.ndarray, np.ndarray]:
        """Eqs. 4-5: each state's product of Gaussians in the given frames, (K, D), (K, D, D)."""
        return self._products(self.means_, self.covariances_, self._frames(frames))

    def end_gaussian_in(self, frames) -> tuple[np.ndarray, np.ndarray] | None:
        """Where the demonstrations ended, as a product of Gaussians in the given frames
        ((D,), (D, D)), on the states' hemisphere; None for a file that does not hold it."""
        p = self.params_
        if p.end_means is None:
            return None
        fs = self._frames(frames)
        ref = self._products(self.means_[:1], self.covariances_[:1], fs)[0][0]
        mu, sigma = self._products(p.end_means[None], p.end_covariances[None], fs, ref)
        return mu[0], sigma[0]

    def paths_in(self, frames, mu: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray] | None:
        """Each state's path through its segment in the given frames (coefficients (K,
        degree + 1, D) of 1, s, s^2 in the phase s, and the covariance about it (K, D, D)), the
        frames' paths multiplied (Eqs. 4-5); None for a model without paths. ``mu``: the
        states' products in these frames (:meth:`gaussians_in`), when already at hand. A model
        with the paths' spread is planned step by step instead (:meth:`path_frames_in`); here
        its paths are multiplied with the W part of their covariances."""
        p = self.params_
        if p.path_coefficients is None:
            return None
        fs = self._frames(frames)
        coefs, sigmas, _ = self._path_frames(fs)
        out, sigma = _path_product(coefs, sigmas)
        if self.layout_ == "pose":
            # and each state's path on the hemisphere of its Gaussian's product
            sign = self._product_signs(out, fs, mu)
            out[..., ORIENTATION] *= sign[:, None, None]
            sigma = sigma * self._flips(sign[:, None])[:, 0]
        return out, sigma

    def path_frames_in(self, frames, mu: np.ndarray | None = None) -> tuple[np.ndarray, ...] | None:
        """Each state's path per frame in the given frames, not yet multiplied: coefficients
        (K, degree + 1, P, D), W (K, P, D, D), the spread V (K, P, B, C, C) and each block's
        identity in these frames' axes (K, P, B, D, D), on the hemispheres :meth:`paths_in`
        puts them on; None for a model without the paths' spread
        (:func:`fathom.tphsmm.segment_path.spread`: at phase s the covariance about a path
        is W + sum_b phi(s)^T V_b phi(s) I_b, so the frames' paths multiply step by step)."""
        p = self.params_
        if p.path_coefficients is None or p.path_spread is None:
            return None
        fs = self._frames(frames)
        coefs, W, flips = self._path_frames(fs)
        G = segment_path.spread_axes(np.stack([f.A for f in fs]), p.blocks)  # (P, B, D, D)
        G = np.broadcast_to(G, (coefs.shape[0],) + G.shape) * flips[:, :, None]
        if self.layout_ == "pose":
            sign = self._product_signs(_path_product(coefs, W)[0], fs, mu)
            coefs[..., ORIENTATION] *= sign[:, None, None, None]
            f = self._flips(sign[:, None])  # (K, 1, D, D)
            W, G = W * f, G * f[:, :, None]
        return coefs, W, p.path_spread, G

    def _path_frames(self, fs):
        """The states' paths per frame mapped into the frames ``fs`` (Eq. 4): coefficients
        (K, C, P, D) and covariances W (K, P, D, D), each frame's orientation on the hemisphere
        of frame 0's path, and the sign factors that put it there (K, P, D, D)."""
        p = self.params_
        A = np.stack([f.A for f in fs])  # (P, D, D)
        b = np.stack([f.b for f in fs])
        coefs = np.einsum("pij,kcpj->kcpi", A, p.path_coefficients)  # (K, C, P, D)
        coefs[:, 0] += b[None]  # Eq. 4: the offset moves the path's middle only
        sigmas = A[None] @ p.path_covariances @ np.swapaxes(A, -1, -2)[None]
        flips = np.ones(sigmas.shape)
        if self.layout_ == "pose":
            # each frame's path on the hemisphere of frame 0's (as the states' means)
            mid = coefs[:, 0, :, ORIENTATION]  # (K, P, 4)
            sign = np.sign(np.einsum("kpi,ki->kp", mid, mid[:, 0]))
            sign[sign == 0] = 1.0
            coefs[..., ORIENTATION] *= sign[:, None, :, None]
            flips = self._flips(sign)
            sigmas = sigmas * flips
        return coefs, sigmas, flips

    def _product_signs(self, out: np.ndarray, fs, mu: np.ndarray | None) -> np.ndarray:
        """(K,) the sign that puts each state's multiplied path (coefficients ``out``) on the
        hemisphere of its Gaussian's product."""
        mu = self.gaussians_in(fs)[0] if mu is None else mu
        sign = np.sign(np.einsum("ki,ki->k", out[:, 0, ORIENTATION], mu[:, ORIENTATION]))
        sign[sign == 0] = 1.0
        return sign

    def _flips(self, sign: np.ndarray) -> np.ndarray:
        """(..., D, D) the factors that flip the orientation rows and columns of covariances
        where ``sign`` (...,) is -1."""
        f = np.ones(sign.shape + (self.dim_,))
        f[..., ORIENTATION] = sign[..., None]
        return f[..., :, None] * f[..., None, :]

    def _products(self, means, covs, fs, ref_state=None) -> tuple[np.ndarray, np.ndarray]:
        A = np.stack([f.A for f in fs])  # (P, D, D)
        b = np.stack([f.b for f in fs])
        mus = np.einsum("pij,kpj->kpi", A, means) + b[None]  # Eq. 4
        sigmas = A[None] @ covs @ np.swapaxes(A, -1, -2)[None]
        if self.layout_ == "pose":
            # the same rotation seen through different frames may come back as q or -q
            ref = mus[:, 0, ORIENTATION]
            s = np.sign(np.einsum("kpi,ki->kp", mus[:, :, ORIENTATION], ref))
            s[s == 0] = 1.0
            flip = np.ones(mus.shape)
            flip[:, :, ORIENTATION] = s[:, :, None]
            mus = mus * flip
            sigmas = sigmas * flip[..., :, None] * flip[..., None, :]
            # keep all states on one hemisphere so the LQT never swings through q -> -q
            ref0 = mus[0, 0, ORIENTATION] if ref_state is None else ref_state[ORIENTATION]
            s = np.sign(mus[:, 0, ORIENTATION] @ ref0)
            s[s == 0] = 1.0
            flip = np.ones(mus.shape)
            flip[:, :, ORIENTATION] = s[:, None, None]
            mus = mus * flip
            sigmas = sigmas * flip[..., :, None] * flip[..., None, :]
        mu, sigma = product(mus, sigmas)  # Eq. 5
        if self.layout_ == "pose":
            mu[:, ORIENTATION] /= np.linalg.norm(mu[:, ORIENTATION], axis=1, keepdims=True)
        return mu, sigma

    def lqt_gains(self, sigma: np.ndarray, kind: str = "discrete") -> list[lqt.Gains]:
        """Infinite-horizon gains per state for the product covariances (Appendix III)."""
        R = self.control_cost * np.diag(self.control_weights_)
        return [lqt.infinite_horizon_gains(lqt.tracking_cost(np.linalg.inv(s)), R, self.dt, kind) for s in sigma]

    def planner(self, frames) -> "Planner":
        """Everything for replanning in fixed frames, computed once (gains per state)."""
        return Planner(self, self._frames(frames))

    def reproduce(self, new_frames, x0, n_steps: int | None = None, *, dx0=None, observed=None, warn: bool = True) -> Plan:
        """Generate a motion for new frames from x0 (Sect. 3.2-3.3), :meth:`Planner.plan`.

        ``n_steps``: None for what the learned durations take to the task's end. ``observed``
        (T_obs, D): the trajectory so far; the forward variable is then conditioned on it
        (where in the task the robot is) and the plan continues from its last state.
        """
        return self.planner(new_frames).plan(x0, n_steps, dx0=dx0, observed=observed, warn=warn)

    def expected(self, new_frames, x0, n_steps: int = 200, *, dx0=None) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`Planner.expected`: the mean motion over the demonstrated timings."""
        return self.planner(new_frames).expected(x0, n_steps, dx0=dx0)

    def retrieve(self, new_frames, n_steps: int = 200, *, source: str = "timings", x0=None, dx0=None):
        """:meth:`Planner.retrieve`: the per-step mixture of the states over their activations."""
        return self.planner(new_frames).retrieve(n_steps, source=source, x0=x0, dx0=dx0)

    def locate(self, observed, frames) -> hsmm.ForwardResult:
        """Forward variable conditioned on an observed (partial) trajectory in the given frames."""
        return self.planner(frames).locate(observed)

    # ------------------------------------------------------------------ discrepancy resolution
    def mapper(self, operator_frames, robot_frames=None) -> FrameMapper:
        self._require_fitted()
        op = self._frames(operator_frames)
        rb = self._frames(robot_frames) if robot_frames is not None else None
        return FrameMapper(self.priors_, self.means_, self.covariances_, op, rb, self.quat_slice, self.quat_refs_)

    def frame_importance(self, x, frames) -> np.ndarray:
        """h (P,) for x (D,), or (N, P) for x (N, D): Eqs. 11-12 in the log domain."""
        x = self._check_state(x)
        return self.mapper(frames).importance(x)

    def map_state(self, x, operator_frames, robot_frames, h=None) -> np.ndarray:
        """The operator state re-expressed in the robot's frames, Eqs. 13-15."""
        x = self._check_state(x)
        return self.mapper(operator_frames, robot_frames).map(x, h)[1]

    # ------------------------------------------------------------------ files
    @property
    def metadata(self) -> dict:
        """The file's description of this model (task, frames, layout, K, hyper-parameters...)."""
        return model_file.metadata(self.params_)

    def to_bytes(self) -> bytes:
        return self.model_bytes

    @property
    def model_bytes(self) -> bytes:
        """The canonical model file bytes (an old-version file keeps its own)."""
        if self._bytes is None:
            self._bytes = model_file.encode(self.params_)
        return self._bytes

    @property
    def model_id(self) -> str:
        """sha256 (hex) of the canonical model file bytes."""
        return hashlib.sha256(self.model_bytes).hexdigest()

    @property
    def short_id(self) -> str:
        """First 8 bytes of model_id (16 hex chars): what the operator state carries."""
        return self.model_id[:16]

    def save(self, path) -> Path:
        path = Path(path)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_bytes(self.model_bytes)
        tmp.replace(path)
        return path

    @classmethod
    def from_bytes(cls, data: bytes) -> "TPHSMM":
        """A fitted model from model file bytes, or ModelFileError saying what is wrong."""
        params = model_file.decode(data)
        try:
            return cls.from_params(params)
        except TypeError as exc:
            raise model_file.ModelFileError(f"hyperparameters are not understood: {exc}") from None
        except ValueError as exc:
            raise model_file.ModelFileError(f"hyperparameters are invalid: {exc}") from None

    @classmethod
    def load(cls, path) -> "TPHSMM":
        path = Path(path)
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            raise FileNotFoundError(f"model file not found: {path}") from None
        return cls.from_bytes(data)

    def __eq__(self, other) -> bool:
        return isinstance(other, TPHSMM) and self._params is not None and other._params is not None and self.model_id == other.model_id

    def __hash__(self) -> int:
        return hash(self.model_id) if self._params is not None else id(self)

    def __repr__(self) -> str:
        if self._params is None:
            return f"TPHSMM(n_states={self.n_states!r}, seed={self.seed}) [not fitted]"
        return f"TPHSMM(task={self.task!r}, K={self.n_states_}, P={self.n_frames_}, D={self.dim_}, layout={self.layout_!r}, id={self.short_id})"


def _path_product(coefs: np.ndarray, sigmas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The frames' paths multiplied (Eq. 5): coefficients (K, C, P, D) with covariances
    (K, P, D, D) -> (K, C, D), (K, D, D) (for fixed covariances the product is linear in the
    means, so the product of paths is a path)."""
    lam = np.linalg.inv(sigmas)
    lam = 0.5 * (lam + np.swapaxes(lam, -1, -2))
    sigma = np.linalg.inv(lam.sum(axis=1))  # Eq. 5, (K, D, D)
    sigma = 0.5 * (sigma + np.swapaxes(sigma, -1, -2))
    return np.einsum("kij,kpjl,kcpl->kci", sigma, lam, coefs), sigma
