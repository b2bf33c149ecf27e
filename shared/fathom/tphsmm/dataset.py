"""Demonstration sets on disk: the .npz that ``fathom demos record`` writes and ``fathom learn`` reads.

Keys: ``x`` (M, T, D) states (pose tasks: [p, q] with q = w x y z), ``frame_poses`` (M, P, 7)
each demo's frames as poses, ``frame_names`` (P,) and ``dt`` (s).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fathom.tphsmm.frames import Frame


def load_dataset(path: Path):
    """(demos, frames, frame_names, dt) from a demonstration file, with clear errors."""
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
