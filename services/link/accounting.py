"""Accounting per direction and key: messages and bytes offered, delivered and dropped (by
cause), queueing delay and one-way delay, plus a per-second timeline for the bandwidth report.

Invariant (checked by the tests): offered = delivered + dropped + still queued or in flight,
for messages and for every byte component, exactly.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np

PARTS = ("payload", "attachment", "key", "overhead")
_SAMPLES = 4096  # recent delay samples kept per key for quantiles (~80 s of the 50 Hz stream, ~7 min of a 10 Hz key)


class _Recent:
    """The last ``_SAMPLES`` values of one figure, in one array allocated (and written) at the
    first value: a ring, so a long run's memory is the same after its first sample as after a
    day. (A ``deque(maxlen=_SAMPLES)`` of Python floats grew by 32 B a sample until it was full:
    ~2.6 MB over the link's ten keys, still growing after 10 minutes on its 2-10 Hz keys.)"""

    __slots__ = ("_a", "_n", "_i")

    def __init__(self):
        self._a: np.ndarray | None = None  # allocated at the first value: a key never delivered costs nothing
        self._n = 0
        self._i = 0

    def append(self, x: float) -> None:
        if self._a is None:
            self._a = np.empty(_SAMPLES)
            self._a.fill(0.0)  # every page written now: resident from the start, not as it fills
        self._a[self._i] = x
        self._i = (self._i + 1) % _SAMPLES
        if self._n < _SAMPLES:
            self._n += 1

    def __len__(self) -> int:
        return self._n

    def values(self) -> np.ndarray:
        """The samples held (at most ``_SAMPLES``; in ring order, not time order)."""
        return np.zeros(0) if self._a is None else self._a[: self._n]


@dataclass
class _Tally:
    messages: int = 0
    payload: int = 0
    attachment: int = 0
    key: int = 0
    overhead: float = 0.0

    def add(self, parts: tuple[int, int, int, float], n: int = 1) -> None:
        """Count ``n`` messages whose byte parts sum to ``parts``."""
        self.messages += n
        self.payload += parts[0]
        self.attachment += parts[1]
        self.key += parts[2]
        self.overhead += parts[3]

    def as_dict(self) -> dict:
        total = self.payload + self.attachment + self.key + self.overhead
        return dict(messages=self.messages, payload=self.payload, attachment=self.attachment,
                    key=self.key, overhead=self.overhead, bytes=total)


@dataclass
class _KeyStats:
    offered: _Tally = field(default_factory=_Tally)
    delivered: _Tally = field(default_factory=_Tally)
    dropped: dict[str, _Tally] = field(default_factory=lambda: defaultdict(_Tally))
    queue_delay: _Recent = field(default_factory=_Recent)
    latency: _Recent = field(default_factory=_Recent)
    queue_delay_max: float = 0.0
    queue_delay_sum: float = 0.0

    def as_dict(self) -> dict:
        return dict(
            offered=self.offered.as_dict(),
            delivered=self.delivered.as_dict(),
            dropped={cause: t.as_dict() for cause, t in sorted(self.dropped.items())},
            queue_delay_ms=_summary(self.queue_delay, self.queue_delay_max, self.queue_delay_sum,
                                    self.delivered.messages),
            latency_ms=_summary(self.latency),
        )


def _summary(samples, peak: float | None = None, total: float | None = None, n: int | None = None) -> dict:
    if not len(samples):
        return dict(n=0)
    a = np.asarray(samples.values() if isinstance(samples, _Recent) else samples) * 1e3
    out = dict(n=len(a), mean=float(a.mean()), p50=float(np.percentile(a, 50)),
               p99=float(np.percentile(a, 99)), max=float(a.max()))
    if peak is not None and n:
        out.update(max=peak * 1e3, mean=total * 1e3 / n)  # exact over the whole run
    return out


class _Timeline:
    """Per-bin [delivered bytes, delivered messages, dropped messages] of one direction for the
    whole run (the bandwidth report's), as one dense array of bins from the first touched: 25 B
    a bin (15 kB per 10 minutes of 1 s bins) where a dict of lists took ~250 B. It grows with
    the run's length by design (the report is the whole run's), by doubling."""

    __slots__ = ("first", "n", "_v", "_touched", "_far")

    # A bin this far outside the dense range (a time off the link's clock) goes to a sparse
    # dict instead of stretching the array across the gap (an epoch-sized gap: gigabytes).
    MAX_GAP_BINS = 3600

    def __init__(self):
        self.first: int | None = None  # bin index of row 0
        self.n = 0  # rows in use
        self._v = np.zeros((0, 3))
        self._touched = np.zeros(0, dtype=bool)  # bins something was counted in (rows of the report)
        self._far: dict[int, list[float]] = {}

    def _row(self, b: int) -> int:
        if self.first is None:
            self.first = b
        if b < self.first:  # a bin before the first (rare: a late drop): shift the rows up
            k = self.first - b
            self._grow(self.n + k)
            self._v[k:self.n + k], self._touched[k:self.n + k] = self._v[:self.n].copy(), self._touched[:self.n].copy()
            self._v[:k], self._touched[:k] = 0.0, False
            self.first, self.n = b, self.n + k
        i = b - self.first
        if i >= self.n:
            self._grow(i + 1)
            self.n = i + 1
        self._touched[i] = True
        return i

    def _grow(self, rows: int) -> None:
        if rows <= len(self._v):
            return
        cap = max(rows, 2 * len(self._v), 64)
        v, t = np.zeros((cap, 3)), np.zeros(cap, dtype=bool)
        v[:self.n], t[:self.n] = self._v[:self.n], self._touched[:self.n]
        self._v, self._touched = v, t

    def add(self, b: int, column: int, x: float) -> None:
        if self.first is not None and not (self.first - self.MAX_GAP_BINS <= b < self.first + self.n + self.MAX_GAP_BINS):
            self._far.setdefault(b, [0.0, 0, 0])[column] += x
            return
        i = self._row(b)  # first: it may replace the array
        self._v[i, column] += x

    def rows(self, bin_s: float) -> list[list[float]]:
        """``[t_s, bytes, messages, drops]`` of each touched bin, in time order."""
        out = []
        for i in np.flatnonzero(self._touched[:self.n]):
            byte, msgs, drops = self._v[i]
            out.append([(self.first + int(i)) * bin_s, float(byte), int(msgs), int(drops)])
        if self._far:
            out += [[b * bin_s, float(r[0]), int(r[1]), int(r[2])] for b, r in self._far.items()]
            out.sort(key=lambda r: r[0])
        return out


class Accounting:
    def __init__(self, t0: float, directions=("uplink", "downlink"), bin_s: float = 1.0):
        self.t0 = t0
        self.bin_s = bin_s
        self.keys: dict[str, dict[str, _KeyStats]] = {d: defaultdict(_KeyStats) for d in directions}
        # timeline[direction]: per bin [delivered bytes, delivered messages, dropped messages]
        self.timeline: dict[str, _Timeline] = {d: _Timeline() for d in directions}

    def _bin(self, t: float) -> int:
        return int(math.floor((t - self.t0) / self.bin_s))

    def offered(self, direction: str, key: str, parts) -> None:
        self.keys[direction][key].offered.add(parts)

    def delivered(self, direction: str, key: str, parts, t_arrival: float, t_tx: float, t_deliver: float) -> None:
        ks = self.keys[direction][key]
        ks.delivered.add(parts)
        qd = t_tx - t_arrival
        ks.queue_delay.append(qd)
        ks.queue_delay_sum += qd
        ks.queue_delay_max = max(ks.queue_delay_max, qd)
        ks.latency.append(t_deliver - t_arrival)
        tl, b = self.timeline[direction], self._bin(t_deliver)
        tl.add(b, 0, sum(parts))
        tl.add(b, 1, 1)

    def refused(self, direction: str, key: str, n: int, parts, cause: str, t: float) -> None:
        """``n`` messages offered and dropped at once (``parts``: their summed bytes)."""
        ks = self.keys[direction][key]
        ks.offered.add(parts, n)
        ks.dropped[cause].add(parts, n)
        self.timeline[direction].add(self._bin(t), 2, n)

    def dropped(self, direction: str, key: str, parts, cause: str, t: float) -> None:
        self.keys[direction][key].dropped[cause].add(parts)
        self.timeline[direction].add(self._bin(t), 2, 1)

    def totals(self, direction: str) -> dict:
        offered, delivered, dropped = _Tally(), _Tally(), defaultdict(_Tally)
        for ks in self.keys[direction].values():
            _merge(offered, ks.offered)
            _merge(delivered, ks.delivered)
            for cause, t in ks.dropped.items():
                _merge(dropped[cause], t)
        return dict(offered=offered.as_dict(), delivered=delivered.as_dict(),
                    dropped={c: t.as_dict() for c, t in sorted(dropped.items())})

    def snapshot(self, timeline: bool = False) -> dict:
        out = {}
        for direction, keys in self.keys.items():
            d = dict(totals=self.totals(direction), keys={k: ks.as_dict() for k, ks in sorted(keys.items())})
            if timeline:
                d["timeline"] = dict(
                    bin_s=self.bin_s,
                    rows=self.timeline[direction].rows(self.bin_s),
                    columns=["t_s", "bytes", "messages", "drops"],
                )
            out[direction] = d
        return out


def _merge(into: _Tally, other: _Tally) -> None:
    into.messages += other.messages
    into.payload += other.payload
    into.attachment += other.attachment
    into.key += other.key
    into.overhead += other.overhead
