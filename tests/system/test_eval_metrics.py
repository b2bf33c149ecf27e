"""The eval's time-aligned RMSE: zero for one path at another pace, the offset for a shifted one."""

import numpy as np
import pytest

from fathom.orchestration.runner.evaluate import time_aligned_rmse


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


def test_bandwidth_by_mode_splits_the_link_timeline_at_the_mode_changes():
    from fathom.orchestration.runner.result import bandwidth_by_mode

    # 0.1 s bins: 1 kB per bin up for 2 s, then 0.1 kB; 10 kB in one bin down at 2.55 s
    up = [[round(0.1 * i, 10), 1000.0 if i < 20 else 100.0, 1, 0] for i in range(40)]
    stats = {"t_start": 10.0, "elapsed_s": 4.0, "directions": {
        "uplink": {"timeline": {"bin_s": 0.1, "rows": up}},
        "downlink": {"timeline": {"bin_s": 0.1, "rows": [[2.5, 10_000.0, 1, 0]]}},
    }}
    out = bandwidth_by_mode(stats, [(10.0, "hold"), (10.5, "mixed"), (12.0, "autonomous")])
    assert out["hold"]["seconds"] == pytest.approx(0.5)
    assert out["mixed"]["seconds"] == pytest.approx(1.5)
    assert out["autonomous"]["seconds"] == pytest.approx(2.0)
    assert out["hold"]["uplink_kbit_s"] == pytest.approx(8 * 5 * 1000 / 0.5 / 1000)  # 80 kbit/s
    assert out["mixed"]["uplink_kbit_s"] == pytest.approx(80.0)
    assert out["autonomous"]["uplink_kbit_s"] == pytest.approx(8 * 20 * 100 / 2.0 / 1000)  # 8 kbit/s
    assert out["autonomous"]["downlink_kbit_s"] == pytest.approx(8 * 10_000 / 2.0 / 1000)
    assert out["mixed"]["downlink_kbit_s"] == 0.0
    assert bandwidth_by_mode(stats, []) == {}
