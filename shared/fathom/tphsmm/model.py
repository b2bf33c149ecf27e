"""The task-parametrized hidden semi-Markov model (TP-HSMM), paper Sect. 3.

Estimator conventions: hyper-parameters in the constructor, ``fit`` returns self, learned
attributes end in ``_``. A fitted model is immutable (its arrays are read-only; ``add_demo``
returns a new model) and identified by ``model_id``, the sha256 of its canonical file bytes.
Per-run state (a forward variable, a mapper for a frame pair) lives beside it.
"""

from __future__ import annotations

import hashlib
import warnings
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from fathom import __version__
from fathom.tphsmm import hsmm, hsmm_em, lqt
from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.frames import Frame, as_frames
from fathom.tphsmm.gaussian import product, whitening
from fathom.tphsmm.mapping import FrameMapper
from fathom.tphsmm.tpgmm import fit_em, initial_responsibilities

LAYOUTS = ("euclidean", "pose")
METHODS = ("em", "paper")
TOPOLOGIES = hsmm_em.TOPOLOGIES
POSITION = slice(0, 3)
ORIENTATION = slice(3, 7)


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


def _demo_hash(demos: list[np.ndarray], frames: list[list[Frame]]) -> str:
    h = hashlib.sha256()
    for x, fs in zip(demos, frames):
        h.update(np.ascontiguousarray(x, dtype="<f8").tobytes())
        for f in fs:
            h.update(np.ascontiguousarray(f.A, dtype="<f8").tobytes())
            h.update(np.ascontiguousarray(f.b, dtype="<f8").tobytes())
    return h.hexdigest()


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float, copy=True)
    a.setflags(write=False)
    return a


class TPHSMM:
    """Task-parametrized HSMM.

    Parameters
    ----------
    n_states: K, the number of Gaussian states, or "auto": K from ``states_range`` chosen by
        leave-one-demo-out reproduction error (:func:`fathom.tphsmm.selection.select_n_states`);
        the fitted model's ``n_states`` is then the chosen K and ``n_states_curve_`` the curve.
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
    d_max: longest duration the forward variable represents (None: from the data).
    duration_floor: minimum duration variance (steps^2).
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
        self.n_states_param = n_states if n_states == "auto" else int(n_states)
        self.n_states = self.n_states_param  # the chosen K once fitted
        self.states_range = (lo, hi)
        self.n_states_curve_ = None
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
        self.task = task
        self.frame_names = list(frame_names) if frame_names is not None else None
        self._fitted = False

    # ------------------------------------------------------------------ hyper-parameters
    def get_params(self) -> dict:
        return {
            "n_states": self.n_states_param,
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
        }

    # ------------------------------------------------------------------ input checks
    def _check_demos(self, demos, frames) -> tuple[list[np.ndarray], list[list[Frame]]]:
        if not isinstance(demos, (list, tuple)) or len(demos) == 0:
            raise ValueError("demos must be a non-empty list of (T_m, D) arrays")
        arrays = []
        for m, x in enumerate(demos):
            x = np.asarray(x, dtype=float)
            if x.ndim != 2:
                raise ValueError(f"demo {m} must be a (T, D) array, got shape {x.shape}")
            if not np.all(np.isfinite(x)):
                raise ValueError(f"demo {m} contains NaN or infinite values")
            arrays.append(x)
        D = arrays[0].shape[1]
        for m, x in enumerate(arrays):
            if x.shape[1] != D:
                raise ValueError(f"demo {m} has dimension {x.shape[1]}, demo 0 has {D}")
        if not isinstance(frames, (list, tuple)) or len(frames) != len(arrays):
            raise ValueError(f"frames must be a list with one list of frames per demo ({len(arrays)} demos)")
        checked = []
        P = None
        for m, fs in enumerate(frames):
            fs = as_frames(fs, D)
            if P is None:
                P = len(fs)
            elif len(fs) != P:
                raise ValueError(f"demo {m} has {len(fs)} frames, demo 0 has {P}")
            for j, f in enumerate(fs):
                if f.per_step and f.A.shape[0] != len(arrays[m]):
                    raise ValueError(f"demo {m} frame {j}: per-step frame has {f.A.shape[0]} steps, the demo {len(arrays[m])}")
            checked.append(fs)
        return arrays, checked

    def _resolve_layout(self, demos: list[np.ndarray]) -> str:
        D = demos[0].shape[1]
        if self.layout == "pose" and D != 7:
            raise ValueError(f"layout 'pose' needs D = 7 ([p, q]), the demos have D = {D}")
        if self.layout != "auto":
            return self.layout
        if D == 7 and all(np.allclose(np.linalg.norm(x[:, 3:], axis=1), 1.0, atol=1e-3) for x in demos):
            return "pose"
        return "euclidean"

    # ------------------------------------------------------------------ learning
    def fit(self, demos, frames) -> "TPHSMM":
        """Learn from demos (list of (T_m, D)) seen in frames (per demo, a list of P Frames)."""
        demos, frames = self._check_demos(demos, frames)
        M = len(demos)
        if self.n_states_param == "auto":
            from fathom.tphsmm.selection import select_n_states

            params = {**self.get_params(), "task": self.task, "frame_names": self.frame_names}
            self.n_states, curve = select_n_states(demos, frames, params, self.states_range)
            self.n_states_curve_ = tuple(curve)
        K = self.n_states
        D = demos[0].shape[1]
        P = len(frames[0])
        if M < 2:
            raise ValueError(f"too few demonstrations: a task model needs at least 2, got {M}")
        N = sum(len(x) for x in demos)
        if N < K * (D + 1) or min(len(x) for x in demos) < K * self.min_segment:
            raise ValueError(
                f"too few samples for {K} states: {N} samples over {M} demos "
                f"(need at least {K * (D + 1)} in all and {K * self.min_segment} per demo)"
            )
        layout = self._resolve_layout(demos)
        if layout == "pose":
            demos = [np.concatenate([x[:, :3], quat.make_continuous(quat.normalize(x[:, 3:]))], axis=1) for x in demos]
        blocks = (3, 4) if layout == "pose" and self.block_diagonal in (None, True) else None
        if self.frame_names is not None and len(self.frame_names) != P:
            raise ValueError(f"frame_names has {len(self.frame_names)} names for {P} frames")

        # Eq. 1: every demo seen from every frame, (N, P, D)
        X = np.concatenate(
            [np.stack([f.project(x) for f in fs], axis=1) for x, fs in zip(demos, frames)], axis=0
        )
        quat_refs = None
        if layout == "pose":
            X, quat_refs = _align_local_quaternions(X)
        lengths = [len(x) for x in demos]

        if self.method == "paper":
            fitted = self._fit_paper(X, lengths, blocks, M)
        else:
            fitted = self._fit_em(X, lengths, blocks, M)
        priors, means, covs, stats, ll, n_iter, converged, labels = fitted
        covs = _shrink(covs, blocks or (D,), self.shrinkage)

        self.layout_ = layout
        self.blocks_ = blocks
        self.n_frames_ = P
        self.dim_ = D
        self.priors_ = _readonly(priors)
        self.means_ = _readonly(means)
        self.covariances_ = _readonly(covs)
        self.quat_refs_ = None if quat_refs is None else _readonly(quat_refs)
        self.control_weights_ = _readonly(_control_weights(demos, layout))
        self.temporal_stats_ = stats
        self.log_likelihood_ = _readonly(ll)
        self.n_iter_ = n_iter
        self.converged_ = converged
        self.dataset_hash_ = _demo_hash(demos, frames)
        self.n_demos_ = M
        # when each demo entered each state of the chain: the demonstrated timings that
        # Planner.expected averages over (none for an ergodic model: it has no one chain)
        self.entry_fractions_ = _readonly(_entry_fractions(labels, K)) if self.topology == "left-right" else None
        self._finish_temporal()
        self._fitted = True
        return self

    def _fit_paper(self, X, lengths, blocks, M):
        """Sect. 3.1: TP-GMM EM, then durations and transitions counted on its labels."""
        K = self.n_states
        rng = np.random.default_rng(self.seed)
        best = None
        # The configured initialisation first, then seeded k-means restarts: keep the best fit
        # whose states are all shared by several demos and last more than a step or two.
        # If every start collapses, the floor is raised tenfold (up to twice): few demos make
        # tight per-demo clusters too attractive, a broader prior removes that optimum.
        attempts = []
        plan = [(init, self.variance_floor * 10.0**esc) for esc in range(3) for init in [self.init] + ["kmeans"] * self.n_init]
        for init, floor in plan:
            if best is not None:
                break
            res = fit_em(
                X, lengths, K, init=init, variance_floor=floor, blocks=blocks,
                max_iter=self.max_iter, tol=self.tol_, rng=rng,
            )
            labels = _split(np.argmax(res.responsibilities, axis=1), lengths)
            collapsed = _collapse_reason(labels, K, M, self.min_segment)
            attempts.append(f"{init} floor {floor:g}: {collapsed}")
            if collapsed is None:
                best = (res, labels)
                self.variance_floor_used_ = floor
        if best is None:
            raise ValueError(
                f"EM collapsed for K={K} in every attempt ({'; '.join(attempts)}): "
                "use fewer states or more demonstrations"
            )
        res, labels = best
        order = _temporal_order(labels, K)
        perm = np.argsort(order)  # new index -> old index
        inv = np.empty(K, dtype=int)
        inv[perm] = np.arange(K)
        labels = [inv[lab] for lab in labels]
        lonely = _single_demo_states(labels, K, self.min_segment) if M > 1 else []
        if lonely:
            # kept (rejecting such fits made others worse), but said: such a state's Gaussian in
            # each frame comes from one sample of the frames, so it cannot tell which frame matters
            warnings.warn(
                f"TPHSMM.fit: state(s) {lonely} are visited by one demonstration only: with new frames "
                f"their products land between the frames' guesses; use fewer than {K} states or more "
                "demonstrations", FitWarning, stacklevel=3)
        stats = hsmm.TemporalStats.empty(K)
        for lab in labels:
            stats = stats.add_demo(lab, self.min_segment)
        return res.priors[perm], res.means[perm], res.covariances[perm], stats, res.log_likelihood, res.n_iter, res.converged, labels

    def _fit_em(self, X, lengths, blocks, M):
        """The full TP-HSMM EM (:mod:`fathom.tphsmm.hsmm_em`)."""
        K = self.n_states
        trans0 = init0 = None
        if self.topology == "left-right":
            # equal time slices: the chain's order is the task's, from the first pass on
            resp0 = initial_responsibilities(X, lengths, K, "time", np.random.default_rng(self.seed))
        else:
            # a cycle has no time order: start from the paper's fit (TP-GMM labels, counts)
            priors, means, covs, stats, *_ = self._fit_paper(X, lengths, blocks, M)
            from fathom.tphsmm.tpgmm import _log_component_densities

            logp = np.log(priors)[None] + _log_component_densities(X, means, covs)[0]
            resp0 = np.eye(K)[np.argmax(logp, axis=1)]
            trans0, init0 = stats.transition_counts, stats.initial_counts
        res = hsmm_em.fit_hsmm_em(
            X, lengths, K, resp0, topology=self.topology,
            transition_counts0=trans0, initial_counts0=init0,
            variance_floor=self.variance_floor, blocks=blocks, duration_floor=self.duration_floor,
            max_iter=self.max_iter, tol=self.tol_,
        )
        self.variance_floor_used_ = self.variance_floor
        count = res.duration_count
        m2 = res.duration_var * np.maximum(count - 1.0, 0.0)  # so DurationStats.variance gives it back
        stats = hsmm.TemporalStats(res.transition_counts, res.initial_counts, hsmm.DurationStats(count, res.duration_mean, m2))
        labels = _split(np.argmax(res.posteriors, axis=1), lengths)
        return res.priors, res.means, res.covariances, stats, res.log_likelihood, res.n_iter, res.converged, labels

    def _finish_temporal(self) -> None:
        stats = self.temporal_stats_
        self.transitions_ = _readonly(hsmm.transition_matrix(stats.transition_counts))
        init = stats.initial_counts
        self.initial_ = _readonly(init / init.sum())
        self.duration_mean_ = _readonly(np.where(stats.durations.count > 0, stats.durations.mean, 1.0))
        self.duration_var_ = _readonly(stats.durations.variance(self.duration_floor))
        if self.d_max is None:
            longest = float(np.max(self.duration_mean_ + 4.0 * np.sqrt(self.duration_var_)))
            self.d_max_ = int(max(8, np.ceil(longest)))
        else:
            self.d_max_ = int(self.d_max)
        self.__dict__.pop("duration_pmf_", None)
        self.__dict__.pop("model_bytes", None)
        self.__dict__.pop("model_id", None)

    def _one_demo(self, demo, frames):
        """One new demonstration, checked against the fitted model: (x with continuous
        quaternions, its frames, x seen in each frame (T, P, D) with the learned hemispheres)."""
        self._require_fitted()
        demos, fs = self._check_demos([demo], [frames])
        x = demos[0]
        if x.shape[1] != self.dim_ or len(fs[0]) != self.n_frames_:
            raise ValueError(f"the demo must be (T, {self.dim_}) with {self.n_frames_} frames")
        if self.layout_ == "pose":
            x = np.concatenate([x[:, :3], quat.make_continuous(quat.normalize(x[:, 3:]))], axis=1)
        X = np.stack([f.project(x) for f in fs[0]], axis=1)
        if self.quat_refs_ is not None:
            X, _ = _align_local_quaternions(X, self.quat_refs_)
        return x, fs, X

    def add_demo(self, demo: np.ndarray, frames: list[Frame]) -> "TPHSMM":
        """A new model whose duration and transition statistics include one more demo.

        The spatial part stays as learned; state labels come from it (Sect. 3.1, online).
        """
        x, fs, X = self._one_demo(demo, frames)
        from fathom.tphsmm.tpgmm import _log_component_densities

        logp = np.log(self.priors_)[None] + _log_component_densities(X, self.means_, self.covariances_)[0]
        labels = np.argmax(logp, axis=1)
        new = TPHSMM.__new__(TPHSMM)
        new.__dict__.update({k: v for k, v in self.__dict__.items() if k not in ("duration_pmf_", "model_bytes", "model_id", "_gain_cache")})
        new.temporal_stats_ = self.temporal_stats_.add_demo(labels, self.min_segment)
        if getattr(self, "entry_fractions_", None) is not None:
            new.entry_fractions_ = _readonly(np.vstack([self.entry_fractions_, _entry_fractions([labels], self.n_states)]))
        new.n_demos_ = self.n_demos_ + 1
        h = hashlib.sha256(self.dataset_hash_.encode())
        h.update(_demo_hash([x], fs).encode())
        new.dataset_hash_ = h.hexdigest()
        new._finish_temporal()
        return new

    def decode(self, demo, frames) -> np.ndarray:
        """The state sequence (T,) of a demonstration seen in its frames: the argmax of the
        HSMM's smoothed state posteriors (forward-backward over the whole demo)."""
        x, _, X = self._one_demo(demo, frames)
        from fathom.tphsmm.tpgmm import _log_component_densities

        obs, _ = hsmm_em._scaled_obs(_log_component_densities(X, self.means_, self.covariances_)[0])
        chain = self.method == "em" and self.topology == "left-right"
        trans = np.eye(self.n_states, k=1) if chain else self.transitions_ * (1.0 - np.eye(self.n_states))
        d_max = max(len(x), self.d_max_)
        pmf = hsmm.duration_pmf(self.duration_mean_, self.duration_var_, d_max)
        ll, gamma, *_ = hsmm_em.forward_backward(obs, trans, self.initial_, pmf, chain)
        if not np.isfinite(ll):
            raise ValueError("the demonstration cannot be segmented by this model")
        return np.argmax(gamma, axis=1)

    # ------------------------------------------------------------------ helpers
    def _require_fitted(self) -> None:
        if not getattr(self, "_fitted", False):
            raise ValueError("this TPHSMM is not fitted yet: call fit(demos, frames) or TPHSMM.load(path)")

    @property
    def quat_slice(self) -> slice | None:
        return ORIENTATION if self.layout_ == "pose" else None

    @cached_property
    def duration_pmf_(self) -> np.ndarray:
        return hsmm.duration_pmf(self.duration_mean_, self.duration_var_, self.d_max_)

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
        fs = self._frames(frames)
        A = np.stack([f.A for f in fs])  # (P, D, D)
        b = np.stack([f.b for f in fs])
        mus = np.einsum("pij,kpj->kpi", A, self.means_) + b[None]  # Eq. 4
        sigmas = A[None] @ self.covariances_ @ np.swapaxes(A, -1, -2)[None]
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
            ref0 = mus[0, 0, ORIENTATION]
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

    def reproduce(self, new_frames, x0, n_steps: int = 200, *, dx0=None, observed=None) -> Plan:
        """Generate a motion for new frames from x0 (Sect. 3.2-3.3).

        ``observed`` (T_obs, D): the trajectory so far; the forward variable is then conditioned
        on it (where in the task the robot is) and the plan continues from its last state.
        """
        return self.planner(new_frames).plan(x0, n_steps, dx0=dx0, observed=observed)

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
        self._require_fitted()
        layout = (
            ["x", "y", "z", "qw", "qx", "qy", "qz"] if self.layout_ == "pose" else [f"x{i}" for i in range(self.dim_)]
        )
        return {
            "task": self.task,
            "frame_names": self.frame_names or [f"frame{j}" for j in range(self.n_frames_)],
            "layout": self.layout_,
            "state_layout": layout,
            "n_states": self.n_states,
            "n_frames": self.n_frames_,
            "dim": self.dim_,
            "n_demos": self.n_demos_,
            "dataset_hash": self.dataset_hash_,
            "hyperparameters": self.get_params(),
            "library_version": __version__,
        }

    def to_bytes(self) -> bytes:
        return self.model_bytes

    @cached_property
    def model_bytes(self) -> bytes:
        from fathom.tphsmm.model_file import encode

        self._require_fitted()
        return encode(self)

    @cached_property
    def model_id(self) -> str:
        """sha256 (hex) of the canonical model file bytes (cached with them)."""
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
        from fathom.tphsmm.model_file import decode

        return decode(data)

    @classmethod
    def load(cls, path) -> "TPHSMM":
        path = Path(path)
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            raise FileNotFoundError(f"model file not found: {path}") from None
        return cls.from_bytes(data)

    def __eq__(self, other) -> bool:
        return isinstance(other, TPHSMM) and getattr(self, "_fitted", False) and getattr(other, "_fitted", False) and self.model_id == other.model_id

    def __hash__(self) -> int:
        return hash(self.model_id) if getattr(self, "_fitted", False) else id(self)

    def __repr__(self) -> str:
        if not getattr(self, "_fitted", False):
            return f"TPHSMM(n_states={self.n_states}, seed={self.seed}) [not fitted]"
        return f"TPHSMM(task={self.task!r}, K={self.n_states}, P={self.n_frames_}, D={self.dim_}, layout={self.layout_!r}, id={self.short_id})"


class Planner:
    """Replanning state for one model in fixed frames: products, gains and closed loops per state."""

    def __init__(self, model: TPHSMM, frames: list[Frame]):
        self.model = model
        self.frames = frames
        self.mu, self.sigma = model.gaussians_in(frames)
        self.gains = model.lqt_gains(self.sigma)
        D = model.dim_
        F, g = zip(*(lqt.closed_loop(gn, m, model.dt) for gn, m in zip(self.gains, self.mu)))
        self.F = np.stack(F)
        self.g = np.stack(g)
        self.stiffness = np.stack([gn.stiffness for gn in self.gains])  # (K, D, D)
        self.damping = np.stack([gn.damping for gn in self.gains])
        L_inv, lognorm = whitening(self.sigma)
        self._L_inv, self._lognorm = L_inv, lognorm
        self._D = D
        self._order = hsmm.topological_order(model.transitions_)
        self._powers = lqt.ClosedLoopPowers(self.F, self.g)
        lam = np.linalg.inv(self.sigma)
        self._precision = 0.5 * (lam + np.swapaxes(lam, -1, -2))
        self._R = model.control_cost * np.diag(model.control_weights_)

    def _align(self, x: np.ndarray) -> np.ndarray:
        """Observed quaternions onto the hemisphere the states' means live on."""
        if self.model.layout_ != "pose":
            return x
        x = np.array(x, dtype=float, copy=True)
        x[..., ORIENTATION] = quat.align_hemisphere(quat.normalize(x[..., ORIENTATION]), self.mu[0, ORIENTATION])
        return x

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

    def plan(self, x0, n_steps: int = 200, *, dx0=None, observed=None, located=None, time_scale: float = 1.0) -> Plan:
        """``time_scale`` stretches every state's duration (2.0: the task at half the pace);
        ``located``: a :meth:`locate` result to continue from (instead of ``observed``)."""
        m = self.model
        _check_steps(n_steps)
        x0, dx0 = _check_start(m, x0, dx0)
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
        if located is not None:
            fw = hsmm.generative(m.transitions_, pmf, n_steps, joint0=located.joint, order=self._order)
        else:
            fw = hsmm.generative(m.transitions_, pmf, n_steps, initial=m.initial_, order=self._order)
        states = np.argmax(fw.alpha, axis=1)
        xi0 = np.concatenate([self._align(x0[None])[0], dx0])
        if m.horizon == "finite":
            xi, stiffness, damping = lqt.finite_horizon_rollout(states, self.mu, None, xi0, m.dt, self._R, self._precision)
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
        _check_steps(n_steps)
        x0, dx0 = _check_start(m, x0, dx0)
        xi0 = np.concatenate([self._align(x0[None])[0], dx0])
        steps = np.arange(n_steps)
        total = np.zeros((n_steps, 2 * m.dim_))
        for row in fractions:
            entries = np.round(row * n_steps)
            states = np.clip(np.searchsorted(entries, steps, side="right") - 1, 0, m.n_states - 1)
            if m.horizon == "finite":
                xi = lqt.finite_horizon_rollout(states, self.mu, None, xi0, m.dt, self._R, self._precision)[0]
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
        _check_steps(n_steps)
        if source == "durations":
            return hsmm.generative(m.transitions_, m.duration_pmf_, n_steps, initial=m.initial_, order=self._order).alpha
        if source != "timings":
            raise ValueError(f"source must be 'timings' or 'durations', got {source!r}")
        fractions = getattr(m, "entry_fractions_", None)
        if fractions is None:
            raise ValueError("activations over the demonstrated timings need a left-right model fitted by this library")
        steps = np.arange(n_steps)
        h = np.zeros((n_steps, m.n_states))
        for row in fractions:
            states = np.clip(np.searchsorted(np.round(row * n_steps), steps, side="right") - 1, 0, m.n_states - 1)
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
            x0, dx0 = _check_start(m, x0, dx0)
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


def _entry_fractions(labels: list[np.ndarray], K: int) -> np.ndarray:
    """(M, K): for each demo, the fraction of its length at which it reached each state of the
    chain (the first step labelled k or later; 0 for the first state, 1 for a state it skipped
    at its end)."""
    out = np.empty((len(labels), K))
    for m, lab in enumerate(labels):
        lab = np.maximum.accumulate(np.asarray(lab))  # a left-right chain only moves on
        out[m] = np.searchsorted(lab, np.arange(K), side="left") / len(lab)
    out[:, 0] = 0.0
    return out


def _shrink(covs: np.ndarray, blocks: tuple[int, ...], beta: float) -> np.ndarray:
    """(1 - beta) Sigma + beta (tr Sigma / n) I per diagonal block of each covariance."""
    if beta == 0.0:
        return covs
    out = covs * (1.0 - beta)
    start = 0
    for n in blocks:
        blk = slice(start, start + n)
        iso = np.trace(covs[..., blk, blk], axis1=-2, axis2=-1) / n
        out[..., blk, blk] += beta * iso[..., None, None] * np.eye(n)
        start += n
    return out


def _control_weights(demos: list[np.ndarray], layout: str) -> np.ndarray:
    """W (D,) in R = r W: 1 / the demos' mean variance per block (position | orientation for
    poses, all axes otherwise), so r is relative to the data's spread, not to its units."""
    X = np.concatenate(demos, axis=0)
    var = X.var(axis=0)
    blocks = [POSITION, ORIENTATION] if layout == "pose" else [slice(0, X.shape[1])]
    w = np.empty(X.shape[1])
    for blk in blocks:
        spread = float(var[blk].mean())
        # a block that never moves (a constant orientation) has no spread to be relative to
        w[blk] = 1.0 / spread if spread > 1e-12 else 1.0
    return w


def _align_local_quaternions(X: np.ndarray, refs: np.ndarray | None = None):
    """Put each frame's local quaternions on one hemisphere (that of their average rotation)."""
    X = X.copy()
    P = X.shape[1]
    out_refs = np.empty((P, 4))
    for j in range(P):
        q = X[:, j, ORIENTATION]
        if refs is None:
            # principal eigenvector of sum q q^T: the sign-free average rotation
            w, v = np.linalg.eigh(q.T @ q)
            ref = v[:, -1]
            ref = ref if ref[0] >= 0 else -ref
        else:
            ref = refs[j]
        s = np.sign(q @ ref)
        s[s == 0] = 1.0
        X[:, j, ORIENTATION] = q * s[:, None]
        out_refs[j] = ref
    return X, out_refs


def _split(labels: np.ndarray, lengths: list[int]) -> list[np.ndarray]:
    return np.split(labels, np.cumsum(lengths)[:-1])


def _collapse_reason(labels: list[np.ndarray], K: int, M: int, min_segment: int) -> str | None:
    """Why a fit is degenerate: one state swallowing a whole demo (states per demo instead of
    per task phase), a state that never lasts ``min_segment`` steps, or a dead state."""
    longest = np.zeros(K, dtype=int)
    for m, lab in enumerate(labels):
        counts = np.bincount(lab, minlength=K)
        if K > 1 and counts.max() >= 0.9 * len(lab):
            return f"state {int(np.argmax(counts))} takes {counts.max()} of the {len(lab)} steps of demo {m}"
        for state, dur in hsmm.segments(lab, min_segment):
            longest[state] = max(longest[state], dur)
    for k in range(K):
        if longest[k] == 0:
            return f"state {k} explains no step of any demo"
        if longest[k] < min_segment:
            return f"state {k} never lasts {min_segment} steps"
    return None


class FitWarning(UserWarning):
    """A fit that succeeded but will generalise poorly."""


def _single_demo_states(labels: list[np.ndarray], K: int, min_segment: int) -> list[int]:
    """States that only one demo visits for at least ``min_segment`` steps."""
    visitors = np.zeros(K, dtype=int)
    for lab in labels:
        seen = {state for state, dur in hsmm.segments(lab, min_segment) if dur >= min_segment}
        visitors[sorted(seen)] += 1
    return [int(k) for k in np.flatnonzero(visitors < 2)]


def _temporal_order(labels: list[np.ndarray], K: int) -> np.ndarray:
    """Mean normalised time of each state: states are renumbered in the order the task visits them."""
    total = np.zeros(K)
    count = np.zeros(K)
    for lab in labels:
        t = np.linspace(0.0, 1.0, len(lab))
        np.add.at(total, lab, t)
        np.add.at(count, lab, 1)
    return np.where(count > 0, total / np.maximum(count, 1), 2.0)


def _check_steps(n_steps) -> None:
    if not isinstance(n_steps, (int, np.integer)) or n_steps < 1:
        raise ValueError(f"n_steps must be a positive integer, got {n_steps!r}")


def _check_start(model, x0, dx0) -> tuple[np.ndarray, np.ndarray]:
    """The start state and velocity of a plan or a tracked retrieval, checked (dx0: 0 if None)."""
    x0 = model._check_state(x0, "x0")
    if x0.ndim != 1:
        raise ValueError(f"x0 must be one state ({model.dim_},), got shape {x0.shape}")
    return x0, (np.zeros(model.dim_) if dx0 is None else model._check_state(dx0, "dx0"))
