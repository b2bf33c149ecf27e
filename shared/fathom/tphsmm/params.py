"""What a TP-HSMM fit learned, as a plain frozen value: what the model file encodes and decodes.

:class:`FittedParams` holds the learned arrays (read-only numpy arrays) and the metadata that
describe them. The estimator (:class:`fathom.tphsmm.model.TPHSMM`) wraps one; the model file
(:mod:`fathom.tphsmm.model_file`) turns one into bytes and back. Neither needs the other's
internals: a new field is added here, in the file's encoder and decoder, and read by the
estimator's properties.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from fathom.tphsmm import hsmm

LAYOUTS = ("euclidean", "pose")
POSITION = slice(0, 3)
ORIENTATION = slice(3, 7)


def readonly(a) -> np.ndarray:
    """A read-only float copy."""
    a = np.array(a, dtype=float, copy=True)
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class FitDiagnostic:
    """How well a fit explains its own demonstrations (what ``fathom learn`` prints).

    Per state: the mean duration (steps) and the fewest steps any demo spent in it. Per demo:
    the RMS position error of the model's plan in that demo's own frames from its first state
    over its length, and the distance between the plan's end and the demo's end (m, or data
    units for Euclidean models).
    """

    duration_mean: np.ndarray  # (K,) steps
    min_occupancy: np.ndarray  # (K,) fewest steps of any demo in each state
    own_rmse: np.ndarray  # (M,)
    own_final_error: np.ndarray  # (M,)
    floor: int  # the fewest steps a state must hold in every demo to count as not collapsed

    def collapsed_states(self) -> list[int]:
        return [int(k) for k in np.flatnonzero(self.min_occupancy < self.floor)]


@dataclass(frozen=True)
class FittedParams:
    """The learned parameters of a TP-HSMM and what they mean (immutable)."""

    task: str
    frame_names: tuple[str, ...]
    layout: str  # "euclidean" | "pose"
    blocks: tuple[int, ...] | None  # diagonal blocks of each covariance, None = full
    n_states: int  # K (the chosen K when the estimator's n_states is "auto")
    n_frames: int  # P
    dim: int  # D
    n_demos: int
    dataset_hash: str
    hyperparameters: MappingProxyType  # the estimator's get_params() (file "hyperparameters")
    library_version: str
    priors: np.ndarray  # (K,)
    means: np.ndarray  # (K, P, D)
    covariances: np.ndarray  # (K, P, D, D)
    temporal: hsmm.TemporalStats  # transition, initial and duration statistics
    log_likelihood: np.ndarray  # per EM iteration
    control_weights: np.ndarray  # (D,) W in R = r W
    d_max: int  # longest duration the forward variable represents (steps)
    n_iter: int
    converged: bool
    quat_refs: np.ndarray | None = None  # (P, 4) hemisphere of each frame's local quaternions
    entry_fractions: np.ndarray | None = None  # (M, K) where each demo entered each state
    n_states_curve: tuple[tuple[int, float], ...] | None = None  # (K, error) of a K search
    variance_floor_used: float | None = None
    # where the demos ended, per frame: the plan's terminal cost (none in files before it)
    end_means: np.ndarray | None = None  # (P, D)
    end_covariances: np.ndarray | None = None  # (P, D, D)
    # each state's path through its segment, per frame (fathom.tphsmm.segment_path): the plan's
    # reference (none in files before it: the step-wise means)
    path_coefficients: np.ndarray | None = None  # (K, degree + 1, P, D)
    path_covariances: np.ndarray | None = None  # (K, P, D, D) W, about the path
    # how the covariance about each path grows and shrinks along its phase, per covariance
    # block (segment_path.spread): W + phi(s)^T V_b phi(s) I_b (none in files before it: W
    # alone, the same all along)
    path_spread: np.ndarray | None = None  # (K, P, blocks, degree + 1, degree + 1) V
    # the file version these were read from, and for an older version its bytes (so that its
    # model_id, the hash of the file, stays what it was)
    version: int | None = field(default=None, compare=False)
    source: bytes | None = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.hyperparameters, MappingProxyType):
            object.__setattr__(self, "hyperparameters", MappingProxyType(dict(self.hyperparameters)))

    def replace(self, **changes) -> "FittedParams":
        """A copy with some fields changed (a new fit's values: no source bytes, no version)."""
        changes.setdefault("source", None)
        changes.setdefault("version", None)
        return dataclasses.replace(self, **changes)


def estimator_hyperparameters(params: FittedParams) -> dict:
    """The estimator's hyper-parameters for these parameters: what the file says, with what
    older files meant without saying it."""
    hyper = dict(params.hyperparameters)
    if params.version == 1:
        # version 1: the paper's fit and per-state infinite-horizon gains
        hyper.setdefault("method", "paper")
        hyper.setdefault("horizon", "infinite")
        hyper.setdefault("shrinkage", 0.0)
    # files written before the terminal cost plan without one, as they did
    hyper.setdefault("terminal_cost", 0.0)
    # and before the states' paths, with the step-wise means
    hyper.setdefault("path_degree", 0)
    # and timed their plans by the forward variable's most likely states
    hyper.setdefault("timing", "forward")
    # and kept one covariance about each path, the same all along it
    hyper.setdefault("path_spread", False)
    return hyper


@dataclass(frozen=True)
class TemporalModel:
    """The HSMM's temporal parameters derived from the counted statistics (Sect. 3.1)."""

    transitions: np.ndarray  # (K, K)
    initial: np.ndarray  # (K,)
    duration_mean: np.ndarray  # (K,) steps
    duration_var: np.ndarray  # (K,) steps^2
    duration_pmf: np.ndarray  # (K, d_max)


def temporal_model(stats: hsmm.TemporalStats, duration_floor: float, d_max: int) -> TemporalModel:
    init = stats.initial_counts
    mean = readonly(np.where(stats.durations.count > 0, stats.durations.mean, 1.0))
    var = readonly(stats.durations.variance(duration_floor))
    return TemporalModel(
        transitions=readonly(hsmm.transition_matrix(stats.transition_counts)),
        initial=readonly(init / init.sum()),
        duration_mean=mean,
        duration_var=var,
        duration_pmf=readonly(hsmm.duration_pmf(mean, var, d_max)),
    )


def default_d_max(stats: hsmm.TemporalStats, duration_floor: float) -> int:
    """Mean + 4 sd of the longest state, at least 8 steps."""
    mean = np.where(stats.durations.count > 0, stats.durations.mean, 1.0)
    var = stats.durations.variance(duration_floor)
    return int(max(8, np.ceil(float(np.max(mean + 4.0 * np.sqrt(var))))))
