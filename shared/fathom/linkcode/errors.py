"""A reconstructed pose stream against the sender's true one (pure): the receivers' accuracy
figures (``fathom sim``, ``fathom up``, the loss probe) all come from here."""

from __future__ import annotations

import numpy as np

from fathom.linkcode.predictor import angle_deg


def stream_errors(true_stream, reconstructed) -> list[tuple[float, float]]:
    """(position error m, orientation error deg) of each reconstructed (sender time, pose)
    against the true stream (rows of stamp and pose, in time order) at the same time, between
    its two samples (position linear, quaternion normalised-linear)."""
    truth = np.asarray(true_stream, dtype=float).reshape(-1, 8)
    out = []
    for row in reconstructed:
        ts, pose = float(row[0]), np.asarray(row[1:8], dtype=float)
        j = int(np.searchsorted(truth[:, 0], ts, side="right")) - 1
        if j < 0:
            continue
        if j + 1 >= len(truth):  # at the newest true sample (no latency): that sample itself
            if ts - truth[j, 0] > 1e-6:
                continue
            j -= 1
            ts = truth[j + 1, 0]
        (t0, *x0), (t1, *x1) = truth[j], truth[j + 1]
        x0, x1 = np.asarray(x0), np.asarray(x1)
        if np.dot(x0[3:], x1[3:]) < 0:
            x1[3:] = -x1[3:]
        s = (ts - t0) / (t1 - t0) if t1 > t0 else 0.0
        x = (1 - s) * x0 + s * x1
        out.append((float(np.linalg.norm(pose[:3] - x[:3])), angle_deg(pose[3:], x[3:] / np.linalg.norm(x[3:]))))
    return out
