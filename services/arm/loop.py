"""Loop timing for the arm shell: a 1 kHz wall-clock schedule (sleep-until on an absolute
timeline, so sleep jitter never accumulates into drift) or a virtual clock for headless runs.
Both keep the loop's timing figures (:class:`LoopStats`).

A step is *late* when it ends after its deadline, the next tick (tick + period); a tick the
loop skipped because it fell too far behind is late too. ``max_late_ms`` is the most any step
ended after its deadline. Step compute times go into a fixed histogram (5 us bins up to
20 ms), so the run's median and p99 cost O(1) per step and a few microseconds to read.
"""

from __future__ import annotations

import time

import numpy as np

BIN_S = 5e-6
N_BINS = 4000  # 20 ms; longer steps land in the last bin (step_us_max keeps the true maximum)


class LoopStats:
    """Step compute times (whole-run histogram) and schedule misses."""

    def __init__(self):
        self.hist = np.zeros(N_BINS, dtype=np.int64)
        self.steps = 0
        self.overruns = 0  # steps that ended after their deadline (the next tick)
        self.skipped = 0  # ticks dropped when the loop fell too far behind
        self.max_late_s = 0.0  # the most a step ended after its deadline
        self.max_step_s = 0.0

    def add_step(self, step_s: float, late_s: float) -> None:
        i = int(step_s / BIN_S)
        self.hist[i if i < N_BINS else N_BINS - 1] += 1
        self.steps += 1
        if step_s > self.max_step_s:
            self.max_step_s = step_s
        if late_s > 0.0:
            self.overruns += 1
            if late_s > self.max_late_s:
                self.max_late_s = late_s

    @property
    def late_steps(self) -> int:
        return self.overruns + self.skipped

    def quantile_us(self, q: float) -> float:
        if self.steps == 0:
            return 0.0
        i = int(np.searchsorted(np.cumsum(self.hist), q * self.steps))
        return (min(i, N_BINS - 1) + 0.5) * BIN_S * 1e6

    def summary(self) -> dict:
        ticks = self.steps + self.skipped
        return {
            "steps": self.steps,
            "overruns": self.overruns,
            "skipped": self.skipped,
            "late_steps": self.late_steps,
            "late_fraction": self.late_steps / ticks if ticks else 0.0,
            "max_late_ms": 1e3 * self.max_late_s,
            "step_us_median": self.quantile_us(0.5),
            "step_us_p99": self.quantile_us(0.99),
            "step_us_max": 1e6 * self.max_step_s,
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
            if late > self.max_catchup * self.period:
                # too far behind to catch up without a burst of steps: drop the missed ticks
                missed = int(late / self.period)
                self.stats.skipped += missed
                self.t_next += missed * self.period
        return self.t_next

    def done(self, t_started: float) -> None:
        end = time.monotonic()
        self.t_next += self.period  # this step's deadline: the next tick
        self.stats.add_step(end - t_started, end - self.t_next)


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
        self.stats.add_step(time.monotonic() - t_started, 0.0)  # no deadline on a virtual clock
        self.k += 1
