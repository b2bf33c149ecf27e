"""When the link is down: scheduled windows, random on/off periods, a trace file, manual cuts.

Times are seconds relative to the schedule's origin ``t0`` (the link start, or the moment a
new profile was set). Random periods are drawn lazily but in time order from their own seeded
generator, so the schedule does not depend on how often it is asked.
"""

from __future__ import annotations

import bisect
import csv
import math
from pathlib import Path

import numpy as np

from fathom.services.link.profile import Outages, ProfileError


def read_trace(path: Path) -> list[tuple[float, float]]:
    """Down windows from a CSV file: ``start_s,end_s`` per line, ``#`` comments, optional header."""
    windows: list[tuple[float, float]] = []
    first_row = True
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as exc:
        raise ProfileError(f"outage trace {path}: {exc.strerror or exc}") from None
    for lineno, row in enumerate(csv.reader(lines), 1):
        if not row or row[0].strip().startswith("#"):
            continue
        is_first, first_row = first_row, False
        try:
            start, end = (float(v) for v in row[:2])
        except ValueError:
            if is_first:
                continue  # a header row
            raise ProfileError(f"outage trace {path}:{lineno}: expected start_s,end_s") from None
        if not (math.isfinite(start) and math.isfinite(end) and 0 <= start < end):
            raise ProfileError(f"outage trace {path}:{lineno}: need 0 <= start_s < end_s")
        windows.append((start, end))
    return windows


class OutageSchedule:
    def __init__(self, cfg: Outages, t0: float, rng: np.random.Generator):
        self.t0 = t0
        windows = [(w.start_s, w.start_s + w.duration_s) for w in cfg.scheduled]
        if cfg.trace is not None:
            windows += read_trace(cfg.trace)
        self._windows = _merge(windows)
        self._starts = [w[0] for w in self._windows]
        self._random = cfg.random
        self._rng = rng
        self._rand_windows: list[tuple[float, float]] = []
        self._rand_horizon = 0.0  # random periods are drawn up to here
        self._cut_until: float | None = None  # manual cut: absolute time, inf = until restore

    # -- manual control
    def cut(self, now: float, duration_s: float | None = None) -> None:
        self._cut_until = math.inf if duration_s is None else now + duration_s

    def restore(self) -> None:
        self._cut_until = None

    def is_cut(self, now: float) -> bool:
        return self._cut_until is not None and now < self._cut_until

    # -- queries
    def cause(self, now: float) -> str | None:
        """``"cut"``, ``"outage"`` or ``None`` (link up) at absolute time ``now``."""
        if self.is_cut(now):
            return "cut"
        t = now - self.t0
        i = bisect.bisect_right(self._starts, t) - 1
        if i >= 0 and t < self._windows[i][1]:
            return "outage"
        if self._random is not None and self._in_random(t):
            return "outage"
        return None

    def _in_random(self, t: float) -> bool:
        while self._rand_horizon <= t:
            up = self._rng.exponential(self._random.mean_up_s)
            down = self._rng.exponential(self._random.mean_down_s)
            if self._random.max_down_s is not None:
                down = min(down, self._random.max_down_s)
            start = self._rand_horizon + up
            self._rand_windows.append((start, start + down))
            self._rand_horizon = start + down
        # Periods are appended in time order; only the last few can contain t.
        for start, end in reversed(self._rand_windows[-4:]):
            if start <= t < end:
                return True
        return False

    def windows(self) -> list[tuple[float, float]]:
        """The deterministic (scheduled + trace) down windows, relative to t0."""
        return list(self._windows)


def _merge(windows: list[tuple[float, float]]) -> list[tuple[float, float]]:
    merged: list[tuple[float, float]] = []
    for start, end in sorted(windows):
        if merged and start <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], end))
        else:
            merged.append((start, end))
    return merged
