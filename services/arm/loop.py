"""Loop timing for the arm shell: a 1 kHz wall-clock schedule (sleep-until on an absolute
timeline, so sleep jitter never accumulates into drift) or a virtual clock for headless runs.
Both count overruns and keep step-time statistics.
"""

from __future__ import annotations

import time
from collections import deque

import numpy as np


class LoopStats:
    """Step compute times (rolling window) and schedule misses."""

    def __init__(self, window: int = 10_000):
        self.step_s: deque[float] = deque(maxlen=window)
        self.steps = 0
        self.overruns = 0  # steps that finished after the next tick was due
        self.skipped = 0  # ticks dropped when the loop fell too far behind
        self.max_late_s = 0.0

    def summary(self) -> dict:
        us = np.asarray(self.step_s) * 1e6 if self.step_s else np.zeros(1)
        return {
            "steps": self.steps,
            "overruns": self.overruns,
            "skipped": self.skipped,
            "max_late_ms": 1e3 * self.max_late_s,
            "step_us_median": float(np.median(us)),
            "step_us_p99": float(np.percentile(us, 99)),
            "step_us_max": float(us.max()),
        }


class RealtimeSchedule:
    """Ticks every ``period`` seconds of ``time.monotonic()``."""

    def __init__(self, period: float, max_catchup_steps: int, stats: LoopStats, spin_s: float = 0.0):
        self.period = period
        self.spin_s = spin_s  # sleep to this much before the tick, then spin (sharper, costs CPU)
        self.max_catchup = max_catchup_steps
        self.stats = stats
        self.t_next = time.monotonic()

    def wait(self) -> float:
        """Sleep until the next tick; returns the tick time (the step's ``now``)."""
        now = time.monotonic()
        if now < self.t_next:
            if self.t_next - now > self.spin_s:
                time.sleep(self.t_next - now - self.spin_s)
            while self.spin_s and time.monotonic() < self.t_next:
                pass
        else:
            late = now - self.t_next
            self.stats.max_late_s = max(self.stats.max_late_s, late)
            if late > self.max_catchup * self.period:
                # too far behind to catch up without a burst of steps: drop the missed ticks
                missed = int(late / self.period)
                self.stats.skipped += missed
                self.t_next += missed * self.period
        return self.t_next

    def done(self, t_started: float) -> None:
        end = time.monotonic()
        self.stats.step_s.append(end - t_started)
        self.stats.steps += 1
        self.t_next += self.period
        if end > self.t_next:
            self.stats.overruns += 1


class VirtualSchedule:
    """Headless: tick k is at t0 + k * period; optionally paced at ``time_scale`` x real time."""

    def __init__(self, period: float, stats: LoopStats, time_scale: float = 0.0, t0: float = 0.0):
        self.period = period
        self.stats = stats
        self.scale = time_scale
        self.t0 = t0
        self.k = 0
        self.wall0 = time.monotonic()

    def wait(self) -> float:
        t = self.t0 + self.k * self.period
        if self.scale > 0.0:
            due = self.wall0 + (self.k * self.period) / self.scale
            now = time.monotonic()
            if now < due:
                time.sleep(due - now)
        return t

    def done(self, t_started: float) -> None:
        self.stats.step_s.append(time.monotonic() - t_started)
        self.stats.steps += 1
        self.k += 1
