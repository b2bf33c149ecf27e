"""Accounting per direction and key: messages and bytes offered, delivered and dropped (by
cause), queueing delay and one-way delay, plus a per-second timeline for the bandwidth report.

Invariant (checked by the tests): offered = delivered + dropped + still queued or in flight,
for messages and for every byte component, exactly.
"""

from __future__ import annotations

import math
from collections import defaultdict, deque
from dataclasses import dataclass, field

import numpy as np

PARTS = ("payload", "attachment", "key", "overhead")
_SAMPLES = 4096  # recent delay samples kept per key for quantiles (~80 s of the 50 Hz stream: a long run's memory stays flat)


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
    queue_delay: deque = field(default_factory=lambda: deque(maxlen=_SAMPLES))
    latency: deque = field(default_factory=lambda: deque(maxlen=_SAMPLES))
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
    if not samples:
        return dict(n=0)
    a = np.asarray(samples) * 1e3
    out = dict(n=len(a), mean=float(a.mean()), p50=float(np.percentile(a, 50)),
               p99=float(np.percentile(a, 99)), max=float(a.max()))
    if peak is not None and n:
        out.update(max=peak * 1e3, mean=total * 1e3 / n)  # exact over the whole run
    return out


class Accounting:
    def __init__(self, t0: float, directions=("uplink", "downlink"), bin_s: float = 1.0):
        self.t0 = t0
        self.bin_s = bin_s
        self.keys: dict[str, dict[str, _KeyStats]] = {d: defaultdict(_KeyStats) for d in directions}
        # timeline[direction][bin] = [delivered bytes, delivered messages, dropped messages]
        self.timeline: dict[str, dict[int, list[float]]] = {d: defaultdict(lambda: [0.0, 0, 0]) for d in directions}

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
        row = self.timeline[direction][self._bin(t_deliver)]
        row[0] += sum(parts)
        row[1] += 1

    def refused(self, direction: str, key: str, n: int, parts, cause: str, t: float) -> None:
        """``n`` messages offered and dropped at once (``parts``: their summed bytes)."""
        ks = self.keys[direction][key]
        ks.offered.add(parts, n)
        ks.dropped[cause].add(parts, n)
        self.timeline[direction][self._bin(t)][2] += n

    def dropped(self, direction: str, key: str, parts, cause: str, t: float) -> None:
        self.keys[direction][key].dropped[cause].add(parts)
        self.timeline[direction][self._bin(t)][2] += 1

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
                rows = self.timeline[direction]
                d["timeline"] = dict(
                    bin_s=self.bin_s,
                    rows=[[i * self.bin_s, *rows[i]] for i in sorted(rows)],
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
