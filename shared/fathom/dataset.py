"""A demonstration set file as the learner reads it (``fathom learn``, ``fathom eval``, the
generalization benchmark): x (M, T, D), frame_poses (M, P, 7), frame_names, dt.

The recorder's own reader (:func:`fathom.services.demos.recorder.load_dataset`) checks the
recorder's full format; this one asks only what fitting a model needs.
"""

from __future__ import annotations

from pathlib import Path


def load_dataset(path: str | Path):
    """(demos, frames, frame_names, dt) from a demonstration file, with clear errors."""
    import numpy as np

    from fathom.tphsmm import Frame

    try:
        d = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise FileNotFoundError(f"demonstration set not found: {path}") from None
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path} is not a demonstration set (.npz): {exc}") from None
    for key in ("x", "frame_poses", "frame_names", "dt"):
        if key not in d.files:
            raise ValueError(f"{path}: demonstration set lacks '{key}'")
    x, fp = d["x"], d["frame_poses"]
    if x.ndim != 3 or fp.ndim != 3 or fp.shape[0] != x.shape[0] or fp.shape[2] != 7:
        raise ValueError(f"{path}: x must be (M, T, D) and frame_poses (M, P, 7), got {x.shape} and {fp.shape}")
    demos = [x[m] for m in range(x.shape[0])]
    frames = [[Frame.from_pose(p) for p in fp[m]] for m in range(len(demos))]
    return demos, frames, [str(n) for n in d["frame_names"]], float(d["dt"])
