"""The TP-HSMM model file: versioned, self-describing msgpack, strictly validated on load.

It encodes and decodes a :class:`fathom.tphsmm.params.FittedParams` (what a fit learned); the
estimator is built from that by :meth:`fathom.tphsmm.model.TPHSMM.from_params`.

Layout (msgpack map, keys sorted so the bytes are canonical and ``model_id`` is stable):
    format   "fathom.tphsmm"
    version  FORMAT_VERSION
    metadata {task, frame_names, layout, state_layout, n_states, n_frames, dim, n_demos,
              dataset_hash, hyperparameters, library_version, blocks, d_max, n_iter, converged}
    arrays   {name: {dtype: "<f8", shape: [...], data: bytes}}
"""

from __future__ import annotations

import msgpack
import numpy as np

from fathom.tphsmm import hsmm
from fathom.tphsmm.gaussian import is_spd
from fathom.tphsmm.params import LAYOUTS, FittedParams, readonly
from fathom.wire.keys import MODEL_FILE_MAX_BYTES

FORMAT = "fathom.tphsmm"
FORMAT_VERSION = 6
# Version 5 (before the paths' spread): no 'path_spread' and no 'path_spread' hyperparameter;
# 'path_covariances' is the one covariance about each path; read, planned as before.
# Version 4 (before the states' paths): no 'path_coefficients' / 'path_covariances' and no
# 'path_degree' hyperparameter; read, planned as before (the step-wise means).
# Version 3 (before the plan's terminal cost): no 'end_means' / 'end_covariances' and no
# 'terminal_cost' hyperparameter; read, planned as before (no terminal cost).
# Version 2 (before the demonstrated timings): no 'entry_fractions'; read, planned as before,
# without Planner.expected. Version 1 (before the full EM): no 'control_weights' (the control cost was absolute) and
# hyper-parameters without 'method' / 'topology' / 'horizon' (always the paper's fit and
# per-state infinite-horizon gains). Still read, and planned as before.
READABLE_VERSIONS = (1, 2, 3, 4, 5, 6)


class ModelFileError(ValueError):
    """The bytes are not a valid fathom TP-HSMM model file (the message says why)."""


# Bounds on every field, checked before anything is allocated from them: a model file comes
# over the network, and the engine's cost grows with K * d_max (the HSMM forward pass) and
# with the array sizes. Each bound is well beyond any model this project learns (K = 5,
# P = 2, D = 7, d_max ~ 100 steps).
MAX_FILE_BYTES = MODEL_FILE_MAX_BYTES  # what the registry can carry (fathom.wire.keys)
MAX_STATES = 64
MAX_FRAMES = 8
MAX_DIM = 16
MAX_D_MAX = 2000  # steps
MAX_STATE_STEPS = 20_000  # K * d_max: the forward variable's width
MAX_ARRAY_ELEMENTS = 1_000_000
MAX_COUNT = 1e9  # transition / initial / duration counts
MAX_ABS_VALUE = 1e6  # means, covariances (SI units: m, rad)
MAX_DEMOS = 100_000
MAX_TEXT = 256
MAX_ITER = 1_000_000
MAX_PATH_DEGREE = 3  # the states' paths: polynomials of at most this degree
# hyperparameters that shape the engine's work: (low, high), inclusive
_HYPER_RANGES = {
    "n_states": (1, MAX_STATES), "variance_floor": (1e-12, 1e3), "dt": (1e-4, 10.0),
    "control_cost": (1e-12, 1e6), "d_max": (1, MAX_D_MAX), "duration_floor": (1e-6, MAX_D_MAX ** 2),
    "max_iter": (0, MAX_ITER), "tol": (0.0, 1e6), "n_init": (1, 1000), "min_segment": (1, MAX_D_MAX),
    "seed": (0, 2 ** 63 - 1), "states_range": (1, MAX_STATES), "shrinkage": (0.0, 1.0),
    "min_duration": (0.0, 1.0), "terminal_cost": (0.0, 1e6), "path_degree": (0, MAX_PATH_DEGREE),
    "path_shrinkage": (0.0, 1.0),
}
MAX_HYPER_LIST = 8  # a hyperparameter may be a short list of numbers (states_range: lowest, highest)


def _check_hyperparameters(hyper: dict) -> None:
    if len(hyper) > 32:
        raise ModelFileError(f"hyperparameters: {len(hyper)} entries, at most 32")
    for name, value in hyper.items():
        if not isinstance(name, str) or len(name) > 64:
            raise ModelFileError("hyperparameters: names must be short strings")
        if value is None:
            continue
        if isinstance(value, str):
            if len(value) > MAX_TEXT:
                raise ModelFileError(f"hyperparameter '{name}' is a string over {MAX_TEXT} characters")
            continue
        if isinstance(value, bool):
            continue
        values = value if isinstance(value, (list, tuple)) else [value]
        if isinstance(value, (list, tuple)) and len(value) > MAX_HYPER_LIST:
            raise ModelFileError(f"hyperparameter '{name}' is a list of {len(value)} entries, at most {MAX_HYPER_LIST}")
        for v in values:
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ModelFileError(f"hyperparameter '{name}' has the wrong type ({type(v).__name__})")
            if name in _HYPER_RANGES:
                lo, hi = _HYPER_RANGES[name]
                if not (lo <= v <= hi):  # also refuses NaN
                    raise ModelFileError(f"hyperparameter '{name}' = {value!r} is outside [{lo:g}, {hi:g}]")
            elif not (abs(v) <= MAX_ABS_VALUE):
                raise ModelFileError(f"hyperparameter '{name}' = {value!r} is out of range")


def _check_durations(got: dict, d_max: int) -> None:
    """Durations in steps: means within [0, d_max], spreads within d_max (a x10^4 duration
    would make the engine's duration tables its own size)."""
    count, mean, m2 = got["duration_count"], got["duration_mean"], got["duration_m2"]
    if np.any(mean < 0) or np.any(mean > MAX_D_MAX):
        raise ModelFileError(f"duration_mean must lie in [0, {MAX_D_MAX}] steps")
    if np.any(count > MAX_COUNT):
        raise ModelFileError(f"duration_count over {MAX_COUNT:g}")
    var = np.where(count > 1, m2 / np.maximum(count - 1, 1), 0.0)
    if np.any(var > float(MAX_D_MAX) ** 2):
        raise ModelFileError(f"duration spread (m2 / (count - 1)) over {MAX_D_MAX} steps squared")


def _is_psd(a: np.ndarray) -> bool:
    """Symmetric, no eigenvalue below -1e-10 of the largest (a spread over a few demos is
    singular, so not positive definite)."""
    if not np.allclose(a, a.T, rtol=1e-8, atol=1e-12):
        return False
    w = np.linalg.eigvalsh(a)
    return bool(w[0] >= -1e-10 * max(w[-1], 0.0))


def _pack_array(a: np.ndarray) -> dict:
    a = np.ascontiguousarray(a, dtype="<f8")
    return {"dtype": "<f8", "shape": list(a.shape), "data": a.tobytes()}


def _unpack_array(name: str, spec) -> np.ndarray:
    if not isinstance(spec, dict) or set(spec) != {"dtype", "shape", "data"}:
        raise ModelFileError(f"array '{name}' must be a map with dtype, shape and data")
    if spec["dtype"] != "<f8":
        raise ModelFileError(f"array '{name}' has dtype {spec['dtype']!r}, expected '<f8'")
    shape = spec["shape"]
    if (not isinstance(shape, list) or len(shape) > 5
            or not all(isinstance(s, int) and not isinstance(s, bool) and 0 <= s <= MAX_ARRAY_ELEMENTS for s in shape)):
        raise ModelFileError(f"array '{name}' has an invalid shape {shape!r}")
    n = 1
    for s in shape:  # Python ints: no overflow
        n *= s
    if n > MAX_ARRAY_ELEMENTS:
        raise ModelFileError(f"array '{name}' has {n} elements, at most {MAX_ARRAY_ELEMENTS}")
    data = spec["data"]
    if not isinstance(data, bytes) or len(data) != 8 * n:
        raise ModelFileError(f"array '{name}' holds {len(data) if isinstance(data, bytes) else '?'} bytes, its shape {shape} needs {8 * n}")
    a = np.frombuffer(data, dtype="<f8").reshape(shape).astype(float)
    if not np.all(np.isfinite(a)):
        raise ModelFileError(f"array '{name}' contains NaN or infinite values")
    return a


def metadata(params: FittedParams) -> dict:
    """The file's description of a model: what it is for and how it was learned."""
    layout = ["x", "y", "z", "qw", "qx", "qy", "qz"] if params.layout == "pose" else [f"x{i}" for i in range(params.dim)]
    return {
        "task": params.task,
        "frame_names": list(params.frame_names),
        "layout": params.layout,
        "state_layout": layout,
        "n_states": params.n_states,
        "n_frames": params.n_frames,
        "dim": params.dim,
        "n_demos": params.n_demos,
        "dataset_hash": params.dataset_hash,
        "hyperparameters": dict(params.hyperparameters),
        "library_version": params.library_version,
    }


def encode(params: FittedParams) -> bytes:
    """FittedParams -> the canonical model file bytes (this library's FORMAT_VERSION)."""
    meta = metadata(params)
    meta["blocks"] = list(params.blocks) if params.blocks else None
    meta["d_max"] = int(params.d_max)
    meta["n_iter"] = int(params.n_iter)
    meta["converged"] = bool(params.converged)
    if params.n_states_curve is not None:
        meta["n_states_curve"] = [[int(k), float(e)] for k, e in params.n_states_curve]
    st = params.temporal
    arrays = {
        "priors": params.priors,
        "means": params.means,
        "covariances": params.covariances,
        "transition_counts": st.transition_counts,
        "initial_counts": st.initial_counts,
        "duration_count": st.durations.count,
        "duration_mean": st.durations.mean,
        "duration_m2": st.durations.m2,
        "log_likelihood": params.log_likelihood,
        "control_weights": params.control_weights,
    }
    if params.quat_refs is not None:
        arrays["quat_refs"] = params.quat_refs
    if params.entry_fractions is not None:
        arrays["entry_fractions"] = params.entry_fractions
    if params.end_means is not None:
        arrays["end_means"] = params.end_means
        arrays["end_covariances"] = params.end_covariances
    if params.path_coefficients is not None:
        arrays["path_coefficients"] = params.path_coefficients
        arrays["path_covariances"] = params.path_covariances
    if params.path_spread is not None:
        arrays["path_spread"] = params.path_spread
    doc = {
        "format": FORMAT,
        "version": FORMAT_VERSION,
        "metadata": meta,
        "arrays": {k: _pack_array(v) for k, v in arrays.items()},
    }
    return msgpack.packb(_sorted(doc), use_bin_type=True)


def _sorted(obj):
    if isinstance(obj, dict):
        return {k: _sorted(obj[k]) for k in sorted(obj)}
    if isinstance(obj, (list, tuple)):
        return [_sorted(v) for v in obj]
    return obj


def _require(meta: dict, key: str, kind, check=None):
    if key not in meta:
        raise ModelFileError(f"metadata is missing '{key}'")
    value = meta[key]
    if not isinstance(value, kind) or isinstance(value, bool) and kind is int:
        raise ModelFileError(f"metadata '{key}' has the wrong type ({type(value).__name__})")
    if check is not None and not check(value):
        raise ModelFileError(f"metadata '{key}' has an invalid value {value!r}")
    return value


def decode(data: bytes) -> FittedParams:
    """Bytes -> the fitted parameters, or ModelFileError naming what is wrong (and nothing else)."""
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise ModelFileError(f"model data must be bytes, got {type(data).__name__}")
    if len(data) > MAX_FILE_BYTES:
        raise ModelFileError(f"model file of {len(data)} B is over the {MAX_FILE_BYTES} B bound")
    try:
        return _decode(data)
    except ModelFileError:
        raise
    except (TypeError, ValueError, OverflowError, KeyError, AttributeError, IndexError, ZeroDivisionError,
            FloatingPointError, MemoryError, RecursionError) as exc:
        # a field of a type or size no check above names: still the one error type, saying where
        raise ModelFileError(f"malformed model file ({type(exc).__name__}: {exc})") from None


def _decode(data: bytes) -> FittedParams:
    try:
        doc = msgpack.unpackb(bytes(data), raw=False, strict_map_key=True)
    except Exception as exc:  # msgpack raises several types for malformed input
        raise ModelFileError(f"not a msgpack document ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ModelFileError("not a fathom TP-HSMM model file (format marker missing)")
    version = doc.get("version")
    if version not in READABLE_VERSIONS:
        raise ModelFileError(f"unknown model file version {version!r} (this library reads {list(READABLE_VERSIONS)})")
    meta = doc.get("metadata")
    arrays = doc.get("arrays")
    if not isinstance(meta, dict) or not isinstance(arrays, dict):
        raise ModelFileError("model file needs 'metadata' and 'arrays' maps")

    K = _require(meta, "n_states", int, lambda v: 1 <= v <= MAX_STATES)
    P = _require(meta, "n_frames", int, lambda v: 1 <= v <= MAX_FRAMES)
    D = _require(meta, "dim", int, lambda v: 1 <= v <= MAX_DIM)
    layout = _require(meta, "layout", str, lambda v: v in LAYOUTS)
    names = _require(meta, "frame_names", list,
                     lambda v: len(v) == P and all(isinstance(n, str) and 0 < len(n) <= 64 for n in v))
    task = _require(meta, "task", str, lambda v: len(v) <= MAX_TEXT)
    hyper = _require(meta, "hyperparameters", dict)
    _check_hyperparameters(hyper)
    d_max = _require(meta, "d_max", int, lambda v: 1 <= v <= MAX_D_MAX)
    if K * d_max > MAX_STATE_STEPS:
        raise ModelFileError(f"n_states x d_max = {K * d_max} is over {MAX_STATE_STEPS} (the forward pass's width)")
    n_demos = _require(meta, "n_demos", int, lambda v: 1 <= v <= MAX_DEMOS)
    dataset_hash = _require(meta, "dataset_hash", str, lambda v: len(v) <= MAX_TEXT)
    blocks = meta.get("blocks")
    if blocks is not None and not (isinstance(blocks, list) and 0 < len(blocks) <= D
                                   and all(isinstance(b, int) and not isinstance(b, bool) and b >= 1 for b in blocks)
                                   and sum(blocks) == D):
        raise ModelFileError(f"metadata 'blocks' must be positive block sizes summing to dim {D}, got {blocks!r}")
    for name, kind in (("n_iter", int), ("converged", bool)):
        value = meta.get(name, kind())
        if not isinstance(value, kind) or kind is int and (isinstance(value, bool) or not 0 <= value <= MAX_ITER):
            raise ModelFileError(f"metadata '{name}' has an invalid value {value!r}")
    if layout == "pose" and D != 7:
        raise ModelFileError(f"layout 'pose' needs dim 7, the file says {D}")

    expected = {
        "priors": (K,),
        "means": (K, P, D),
        "covariances": (K, P, D, D),
        "transition_counts": (K, K),
        "initial_counts": (K,),
        "duration_count": (K,),
        "duration_mean": (K,),
        "duration_m2": (K,),
    }
    got = {}
    for name, shape in expected.items():
        if name not in arrays:
            raise ModelFileError(f"array '{name}' is missing")
        a = _unpack_array(name, arrays[name])
        if a.shape != shape:
            raise ModelFileError(f"array '{name}' has shape {a.shape}, expected {shape} for K={K}, P={P}, D={D}")
        got[name] = a
    ll = _unpack_array("log_likelihood", arrays["log_likelihood"]) if "log_likelihood" in arrays else np.zeros(0)
    quat_refs = None
    if layout == "pose":
        if "quat_refs" not in arrays:
            raise ModelFileError("pose model needs the 'quat_refs' array")
        quat_refs = _unpack_array("quat_refs", arrays["quat_refs"])
        if quat_refs.shape != (P, 4):
            raise ModelFileError(f"array 'quat_refs' has shape {quat_refs.shape}, expected {(P, 4)}")

    if ll.ndim != 1 or len(ll) > MAX_ITER:
        raise ModelFileError(f"array 'log_likelihood' must be one value per EM iteration, got shape {ll.shape}")
    for name in ("means", "covariances"):
        if np.any(np.abs(got[name]) > MAX_ABS_VALUE):
            raise ModelFileError(f"array '{name}' has values beyond {MAX_ABS_VALUE:g}")
    for name in ("transition_counts", "initial_counts"):
        if np.any(got[name] > MAX_COUNT):
            raise ModelFileError(f"array '{name}' has counts over {MAX_COUNT:g}")
    _check_durations(got, d_max)
    if quat_refs is not None and np.any(np.abs(np.linalg.norm(quat_refs, axis=1) - 1.0) > 1e-6):
        raise ModelFileError("array 'quat_refs' must hold unit quaternions")

    priors = got["priors"]
    if np.any(priors < 0) or abs(priors.sum() - 1.0) > 1e-6:
        raise ModelFileError("priors must be non-negative and sum to 1")
    for k in range(K):
        for j in range(P):
            if not is_spd(got["covariances"][k, j]):
                raise ModelFileError(f"covariance of state {k} in frame {j} is not symmetric positive definite")
    for name in ("transition_counts", "initial_counts", "duration_count", "duration_m2"):
        if np.any(got[name] < 0):
            raise ModelFileError(f"array '{name}' has negative entries")
    if got["initial_counts"].sum() <= 0:
        raise ModelFileError("initial_counts are all zero: no demonstration was counted")
    if np.any(np.diag(got["transition_counts"]) != 0):
        raise ModelFileError("transition_counts has self-transitions (the HSMM counts i != j only)")

    if version >= 2:
        if "control_weights" not in arrays:
            raise ModelFileError("array 'control_weights' is missing")
        control_weights = _unpack_array("control_weights", arrays["control_weights"])
        if control_weights.shape != (D,) or np.any(control_weights <= 0):
            raise ModelFileError(f"array 'control_weights' must be {D} positive numbers")
    else:
        control_weights = np.ones(D)

    end_means = end_covs = None
    if version >= 4 and ("end_means" in arrays or "end_covariances" in arrays):
        end_means = _unpack_array("end_means", arrays.get("end_means"))
        end_covs = _unpack_array("end_covariances", arrays.get("end_covariances"))
        if end_means.shape != (P, D) or end_covs.shape != (P, D, D):
            raise ModelFileError(f"arrays 'end_means' / 'end_covariances' must be {(P, D)} / {(P, D, D)}")
        if np.any(np.abs(end_means) > MAX_ABS_VALUE) or np.any(np.abs(end_covs) > MAX_ABS_VALUE):
            raise ModelFileError(f"arrays 'end_means' / 'end_covariances' have values beyond {MAX_ABS_VALUE:g}")
        for j in range(P):
            if not is_spd(end_covs[j]):
                raise ModelFileError(f"end covariance in frame {j} is not symmetric positive definite")
    path_coefs = path_covs = None
    if version >= 5 and ("path_coefficients" in arrays or "path_covariances" in arrays):
        path_coefs = _unpack_array("path_coefficients", arrays.get("path_coefficients"))
        path_covs = _unpack_array("path_covariances", arrays.get("path_covariances"))
        if (path_coefs.ndim != 4 or path_coefs.shape[0] != K or not 2 <= path_coefs.shape[1] <= MAX_PATH_DEGREE + 1
                or path_coefs.shape[2:] != (P, D) or path_covs.shape != (K, P, D, D)):
            raise ModelFileError(f"arrays 'path_coefficients' / 'path_covariances' must be (K, 2..{MAX_PATH_DEGREE + 1}, "
                                 f"{P}, {D}) / {(K, P, D, D)}")
        if np.any(np.abs(path_coefs) > MAX_ABS_VALUE) or np.any(np.abs(path_covs) > MAX_ABS_VALUE):
            raise ModelFileError(f"arrays 'path_coefficients' / 'path_covariances' have values beyond {MAX_ABS_VALUE:g}")
        for k in range(K):
            for j in range(P):
                if not is_spd(path_covs[k, j]):
                    raise ModelFileError(f"path covariance of state {k} in frame {j} is not symmetric positive definite")
    path_spread = None
    if version >= 6 and "path_spread" in arrays:
        if path_coefs is None:
            raise ModelFileError("array 'path_spread' without 'path_coefficients'")
        path_spread = _unpack_array("path_spread", arrays["path_spread"])
        C = path_coefs.shape[1]
        shape = (K, P, len(blocks) if blocks else 1, C, C)
        if path_spread.shape != shape:
            raise ModelFileError(f"array 'path_spread' must be {shape}")
        if np.any(np.abs(path_spread) > MAX_ABS_VALUE):
            raise ModelFileError(f"array 'path_spread' has values beyond {MAX_ABS_VALUE:g}")
        for index in np.ndindex(*shape[:3]):
            if not _is_psd(path_spread[index]):
                raise ModelFileError(f"path spread of state {index[0]} in frame {index[1]} (block {index[2]}) "
                                     "is not symmetric positive semi-definite")
    entry_fractions = None
    if version >= 3 and "entry_fractions" in arrays:
        entry_fractions = _unpack_array("entry_fractions", arrays["entry_fractions"])
        if (entry_fractions.ndim != 2 or entry_fractions.shape[1] != K or not 1 <= len(entry_fractions) <= MAX_DEMOS
                or np.any(entry_fractions < 0) or np.any(entry_fractions > 1) or np.any(np.diff(entry_fractions, axis=1) < 0)):
            raise ModelFileError(f"array 'entry_fractions' must be (demos, {K}) non-decreasing fractions in [0, 1]")

    curve = meta.get("n_states_curve")
    if curve is not None:
        if not isinstance(curve, list) or not all(isinstance(c, list) and len(c) == 2 for c in curve):
            raise ModelFileError("metadata 'n_states_curve' must be a list of [K, error] pairs")
        curve = tuple((int(k), float(e)) for k, e in curve)
    library_version = meta.get("library_version", "")
    if not isinstance(library_version, str) or len(library_version) > MAX_TEXT:
        raise ModelFileError("metadata 'library_version' must be a short string")
    fitted = FittedParams(
        task=task,
        frame_names=tuple(names),
        layout=layout,
        blocks=tuple(blocks) if blocks else None,
        n_states=K,
        n_frames=P,
        dim=D,
        n_demos=n_demos,
        dataset_hash=dataset_hash,
        hyperparameters=hyper,
        library_version=library_version,
        priors=readonly(priors),
        means=readonly(got["means"]),
        covariances=readonly(got["covariances"]),
        temporal=hsmm.TemporalStats(
            got["transition_counts"], got["initial_counts"],
            hsmm.DurationStats(got["duration_count"], got["duration_mean"], got["duration_m2"]),
        ),
        log_likelihood=readonly(ll),
        control_weights=readonly(control_weights),
        d_max=d_max,
        n_iter=int(meta.get("n_iter", 0)),
        converged=bool(meta.get("converged", False)),
        quat_refs=None if quat_refs is None else readonly(quat_refs),
        entry_fractions=None if entry_fractions is None else readonly(entry_fractions),
        n_states_curve=curve,
        end_means=None if end_means is None else readonly(end_means),
        end_covariances=None if end_covs is None else readonly(end_covs),
        path_coefficients=None if path_coefs is None else readonly(path_coefs),
        path_covariances=None if path_covs is None else readonly(path_covs),
        path_spread=None if path_spread is None else readonly(path_spread),
        version=version,
        # an old file keeps its bytes, so its model_id (the file's hash) is unchanged
        source=bytes(data) if version < FORMAT_VERSION else None,
    )
    if version == FORMAT_VERSION and bytes(data) != encode(fitted):
        # Re-encoding must give the same bytes, else model_id would not be the file's hash.
        raise ModelFileError("model file is not in canonical form (re-encoding differs)")
    return fitted
