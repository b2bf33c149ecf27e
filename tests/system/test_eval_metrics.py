"""The eval's time-aligned RMSE: zero for one path at another pace, the offset for a shifted one."""

import numpy as np

from fathom.runner.evaluate import time_aligned_rmse


def test_time_aligned_rmse_ignores_pace_but_not_shape():
    s = np.linspace(0.0, 1.0, 200)
    path = np.stack([np.cos(3 * s), np.sin(2 * s), s], axis=1)
    # the same path with a pause in the middle and a faster end: the time-indexed error is large
    u = np.concatenate([np.linspace(0, 0.5, 80), np.full(40, 0.5), np.linspace(0.5, 1.0, 80)])
    paced = np.stack([np.cos(3 * u), np.sin(2 * u), u], axis=1)
    assert np.sqrt(np.mean(np.sum((paced - path) ** 2, axis=1))) > 0.05
    assert time_aligned_rmse(paced, path) < 0.008  # left: the two samplings (points ~0.023 apart)
    assert time_aligned_rmse(path, path) == 0.0
    shifted = path + np.array([0.0, 0.01, 0.0])
    # never above the time-indexed 1 cm; sliding along the path hides only a little of it
    assert 0.009 < time_aligned_rmse(shifted, path) <= 0.01 + 1e-12
