"""The TP-HSMM model file: versioned, self-describing msgpack, strictly validated on load.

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

FORMAT = "fathom.tphsmm"
FORMAT_VERSION = 2
# Version 1 (before the full EM): no 'control_weights' (the control cost was absolute) and
# hyper-parameters without 'method' / 'topology' / 'horizon' (always the paper's fit and
# per-state infinite-horizon gains). Still read, and planned as before.
READABLE_VERSIONS = (1, 2)


class ModelFileError(ValueError):
    """The bytes are not a valid fathom TP-HSMM model file (the message says why)."""


def _pack_array(a: np.ndarray) -> dict:
    a = np.ascontiguousarray(a, dtype="<f8")
    return {"dtype": "<f8", "shape": list(a.shape), "data": a.tobytes()}


def _unpack_array(name: str, spec) -> np.ndarray:
    if not isinstance(spec, dict) or set(spec) != {"dtype", "shape", "data"}:
        raise ModelFileError(f"array '{name}' must be a map with dtype, shape and data")
    if spec["dtype"] != "<f8":
        raise ModelFileError(f"array '{name}' has dtype {spec['dtype']!r}, expected '<f8'")
    shape = spec["shape"]
    if not isinstance(shape, list) or not all(isinstance(s, int) and s >= 0 for s in shape):
        raise ModelFileError(f"array '{name}' has an invalid shape {shape!r}")
    data = spec["data"]
    if not isinstance(data, bytes) or len(data) != 8 * int(np.prod(shape, dtype=np.int64)):
        raise ModelFileError(f"array '{name}' holds {len(data) if isinstance(data, bytes) else '?'} bytes, its shape {shape} needs {8 * int(np.prod(shape))}")
    a = np.frombuffer(data, dtype="<f8").reshape(shape).astype(float)
    if not np.all(np.isfinite(a)):
        raise ModelFileError(f"array '{name}' contains NaN or infinite values")
    return a


def encode(model) -> bytes:
    meta = dict(model.metadata)
    meta["blocks"] = list(model.blocks_) if model.blocks_ else None
    meta["d_max"] = model.d_max_
    meta["n_iter"] = int(model.n_iter_)
    meta["converged"] = bool(model.converged_)
    if model.n_states_curve_ is not None:
        meta["n_states_curve"] = [[int(k), float(e)] for k, e in model.n_states_curve_]
    st = model.temporal_stats_
    arrays = {
        "priors": model.priors_,
        "means": model.means_,
        "covariances": model.covariances_,
        "transition_counts": st.transition_counts,
        "initial_counts": st.initial_counts,
        "duration_count": st.durations.count,
        "duration_mean": st.durations.mean,
        "duration_m2": st.durations.m2,
        "log_likelihood": model.log_likelihood_,
        "control_weights": model.control_weights_,
    }
    if model.quat_refs_ is not None:
        arrays["quat_refs"] = model.quat_refs_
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


def decode(data: bytes):
    """Bytes -> fitted TPHSMM, or ModelFileError naming what is wrong."""
    from fathom.tphsmm.model import LAYOUTS, TPHSMM, _readonly

    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise ModelFileError(f"model data must be bytes, got {type(data).__name__}")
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

    K = _require(meta, "n_states", int, lambda v: v >= 1)
    P = _require(meta, "n_frames", int, lambda v: v >= 1)
    D = _require(meta, "dim", int, lambda v: v >= 1)
    layout = _require(meta, "layout", str, lambda v: v in LAYOUTS)
    names = _require(meta, "frame_names", list, lambda v: len(v) == P and all(isinstance(n, str) for n in v))
    task = _require(meta, "task", str)
    hyper = _require(meta, "hyperparameters", dict)
    d_max = _require(meta, "d_max", int, lambda v: v >= 1)
    n_demos = _require(meta, "n_demos", int, lambda v: v >= 1)
    dataset_hash = _require(meta, "dataset_hash", str)
    blocks = meta.get("blocks")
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

    model = TPHSMM.__new__(TPHSMM)
    params = dict(hyper)
    if version == 1:
        params.setdefault("method", "paper")
        params.setdefault("horizon", "infinite")
        params.setdefault("shrinkage", 0.0)
    try:
        TPHSMM.__init__(model, **params, task=task, frame_names=names)
    except TypeError as exc:
        raise ModelFileError(f"hyperparameters are not understood: {exc}") from None
    except ValueError as exc:
        raise ModelFileError(f"hyperparameters are invalid: {exc}") from None
    model.layout_ = layout
    model.blocks_ = tuple(blocks) if blocks else None
    model.n_frames_ = P
    model.dim_ = D
    model.priors_ = _readonly(priors)
    model.means_ = _readonly(got["means"])
    model.covariances_ = _readonly(got["covariances"])
    model.quat_refs_ = None if quat_refs is None else _readonly(quat_refs)
    model.temporal_stats_ = hsmm.TemporalStats(
        got["transition_counts"], got["initial_counts"],
        hsmm.DurationStats(got["duration_count"], got["duration_mean"], got["duration_m2"]),
    )
    model.log_likelihood_ = _readonly(ll)
    model.control_weights_ = _readonly(control_weights)
    model.n_states = K
    curve = meta.get("n_states_curve")
    if curve is not None:
        if not isinstance(curve, list) or not all(isinstance(c, list) and len(c) == 2 for c in curve):
            raise ModelFileError("metadata 'n_states_curve' must be a list of [K, error] pairs")
        model.n_states_curve_ = tuple((int(k), float(e)) for k, e in curve)
    model.n_iter_ = int(meta.get("n_iter", 0))
    model.converged_ = bool(meta.get("converged", False))
    model.dataset_hash_ = dataset_hash
    model.n_demos_ = n_demos
    model.d_max = hyper.get("d_max")
    model._finish_temporal()
    model.d_max_ = d_max
    model._fitted = True
    if version == 1:
        # an old file keeps its bytes, so its model_id (the file's hash) is unchanged
        model.__dict__["model_bytes"] = bytes(data)
    elif bytes(data) != model.model_bytes:
        # Re-encoding must give the same bytes, else model_id would not be the file's hash.
        raise ModelFileError("model file is not in canonical form (re-encoding differs)")
    return model
