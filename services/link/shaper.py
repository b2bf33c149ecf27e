"""One direction of the link: a clock-injected queue that decides when, and whether, each
message leaves.

A message's path: it arrives (``offer``) and waits in a bounded queue for bandwidth; it is
transmitted when the token bucket holds enough bytes; at that moment the link may be down
(outage or cut: dropped) or the channel may lose it (loss model, handover loss); otherwise it
is delivered after the propagation latency plus jitter (plus a handover spike). Delivery is
FIFO unless the profile allows reordering. Nothing here reads a clock or sleeps: every call
takes ``now`` and the computed transmit/delivery times are exact, not quantized by polling.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np

from fathom.services.link.loss import make_loss
from fathom.services.link.outage import OutageSchedule
from fathom.services.link.profile import Direction, Handover


@dataclass(slots=True)
class Packet:
    key: str
    size: float  # bytes charged to the link: payload + attachment + key + overhead
    priority: int  # 0 is dropped last
    t_arrival: float
    item: Any = None  # whatever the shell needs to put the message out on the far side
    t_tx: float = math.nan
    t_deliver: float = math.nan
    order: int = 0


@dataclass(slots=True)
class Drop:
    packet: Packet
    cause: str  # "queue_full", "key_budget", "outage", "cut", "loss", "handover"
    t: float


@dataclass(slots=True)
class _Bucket:
    rate: float  # bytes/s; inf = unlimited
    depth: float
    tokens: float
    t: float

    def level(self, t: float) -> float:
        return min(self.depth, self.tokens + self.rate * (t - self.t))

    def ready_at(self, need: float) -> float:
        """Earliest time the bucket holds ``need`` bytes (never before its last update)."""
        if self.tokens >= need:
            return self.t
        return self.t + (need - self.tokens) / self.rate


class DirectionShaper:
    def __init__(
        self,
        cfg: Direction,
        outages: OutageSchedule,
        rng: np.random.Generator,
        t0: float,
        handover: Handover | None = None,
    ):
        self._order = itertools.count()
        self.queue: deque[Packet] = deque()
        self.queued_bytes = 0.0
        self._bytes_by_priority: dict[int, float] = {}  # what is queued, per priority
        self._bytes_by_key: dict[str, float] = {}  # and per key (the per-key budget)
        self.key_share = 1.0  # set by LinkCore from the profile's key_queue_share
        self._in_flight: list[tuple[float, int, Packet]] = []  # heap by delivery time
        self._last_deliver = -math.inf
        self._drops: list[Drop] = []
        self._now = -math.inf
        self.configure(cfg, outages, rng, t0, handover)

    def configure(self, cfg: Direction, outages: OutageSchedule, rng: np.random.Generator, t0: float,
                  handover: Handover | None = None) -> None:
        """(Re)configure; queued and in-flight messages keep their place."""
        self.cfg = cfg
        self.outages = outages
        self.t0 = t0
        self.handover = handover
        jitter_rng, loss_rng, handover_rng = rng.spawn(3)
        self._jitter_rng, self._handover_rng = jitter_rng, handover_rng
        self.loss = make_loss(cfg.loss, loss_rng)
        rate = cfg.bandwidth_kbps * 1000.0 / 8.0 if cfg.bandwidth_kbps else math.inf
        depth = cfg.bucket()
        old = getattr(self, "bucket", None)
        start = depth if old is None else min(depth, old.level(max(t0, old.t)))
        self.bucket = _Bucket(rate, depth, start, t0 if old is None else max(t0, old.t))

    # ---------------------------------------------------------------- input

    def offer(self, now: float, packet: Packet) -> list[Drop]:
        """Queue ``packet`` arriving at ``now``; returns the drops this causes (itself or
        less important queued messages). The drops are also reported by :meth:`advance`."""
        self._transmit_until(now)
        packet.t_arrival = now
        packet.order = next(self._order)
        drops: list[Drop] = []
        held = self._bytes_by_key.get(packet.key, 0.0)
        # a key's budget bounds its backlog: one message larger than the share (a model file in
        # a registry reply) still goes when its key has nothing queued, if the queue can take it
        if held > 0.0 and held + packet.size > self.key_share * self.cfg.queue():
            drops = [Drop(packet, "key_budget", now)]
        elif self.queued_bytes + packet.size > self.cfg.queue():
            drops = self._make_room(now, packet)
        if not drops or drops[-1].packet is not packet:
            self.queue.append(packet)
            self._count(packet, +1)
        self._drops.extend(drops)
        self._transmit_until(now)
        return drops

    def _make_room(self, now: float, packet: Packet) -> list[Drop]:
        # Evict the least important queued messages (oldest first among equals), but only
        # those strictly less important than the newcomer; otherwise the newcomer is dropped.
        need = self.queued_bytes + packet.size - self.cfg.queue()
        evictable = sum(b for prio, b in self._bytes_by_priority.items() if prio > packet.priority)
        if evictable < need:  # the common case under saturation: decided without a scan
            return [Drop(packet, "queue_full", now)]
        victims = sorted((p for p in self.queue if p.priority > packet.priority),
                         key=lambda p: (-p.priority, p.order))
        chosen, freed = [], 0.0
        for victim in victims:
            if freed >= need:
                break
            chosen.append(victim)
            freed += victim.size
        if freed < need:
            return [Drop(packet, "queue_full", now)]
        gone = {id(p) for p in chosen}
        self.queue = deque(p for p in self.queue if id(p) not in gone)
        for victim in chosen:
            self._count(victim, -1)
        return [Drop(p, "queue_full", now) for p in chosen]

    # ---------------------------------------------------------------- time

    def _count(self, packet: Packet, sign: int) -> None:
        self.queued_bytes += sign * packet.size
        self._bytes_by_priority[packet.priority] = self._bytes_by_priority.get(packet.priority, 0.0) + sign * packet.size
        left = self._bytes_by_key.get(packet.key, 0.0) + sign * packet.size
        if left > 1e-9:
            self._bytes_by_key[packet.key] = left
        else:
            self._bytes_by_key.pop(packet.key, None)  # keys come and go (query keys): keep only queued ones

    def _tx_time(self, head: Packet) -> float:
        if math.isinf(self.bucket.rate):
            return head.t_arrival
        need = min(head.size, self.bucket.depth)  # a message larger than the bucket waits for a full one
        return max(head.t_arrival, self.bucket.ready_at(need))

    def _in_handover(self, t: float) -> bool:
        h = self.handover
        return h is not None and (t - self.t0 - h.offset_s) % h.period_s < h.duration_s

    def settle(self, now: float) -> None:
        """Decide every transmission due by ``now`` under the current state (before a change)."""
        self._transmit_until(now)

    def _transmit_until(self, now: float) -> None:
        self._now = max(self._now, now)
        while self.queue:
            head = self.queue[0]
            t_tx = self._tx_time(head)
            if t_tx > self._now:
                return
            self.queue.popleft()
            self._count(head, -1)
            head.t_tx = t_tx
            down = self.outages.cause(t_tx)
            if down is not None:
                self._drops.append(Drop(head, down, t_tx))
                continue
            if not math.isinf(self.bucket.rate):
                self.bucket.tokens = self.bucket.level(t_tx) - head.size
                self.bucket.t = t_tx
            handover = self._in_handover(t_tx)
            if handover and self._handover_rng.random() < self.handover.loss:
                self._drops.append(Drop(head, "handover", t_tx))
                continue
            if self.loss.lose():
                self._drops.append(Drop(head, "loss", t_tx))
                continue
            delay = self.cfg.latency_ms * 1e-3 + self._jitter()
            if handover:
                delay += self.handover.extra_latency_ms * 1e-3
            t_deliver = t_tx + max(0.0, delay)
            if not self.cfg.reorder:
                t_deliver = max(t_deliver, self._last_deliver)
                self._last_deliver = t_deliver
            head.t_deliver = t_deliver
            heapq.heappush(self._in_flight, (t_deliver, head.order, head))

    def _jitter(self) -> float:
        j = self.cfg.jitter
        if j.distribution == "none" or j.ms == 0.0:
            return 0.0
        s = j.ms * 1e-3
        if j.distribution == "normal":
            return float(self._jitter_rng.normal(0.0, s))
        if j.distribution == "uniform":
            return float(self._jitter_rng.uniform(-s, s))
        return float(self._jitter_rng.exponential(s))

    def advance(self, now: float) -> tuple[list[Packet], list[Drop]]:
        """Messages delivered by ``now`` (in delivery order) and drops decided since last call."""
        self._transmit_until(now)
        out = []
        while self._in_flight and self._in_flight[0][0] <= self._now:
            out.append(heapq.heappop(self._in_flight)[2])
        drops, self._drops = self._drops, []
        return out, drops

    def next_event(self) -> float | None:
        """When something next happens (a transmission or a delivery), if anything is pending."""
        times = []
        if self.queue:
            times.append(self._tx_time(self.queue[0]))
        if self._in_flight:
            times.append(self._in_flight[0][0])
        if self._drops:
            times.append(self._now)
        return min(times) if times else None

    @property
    def in_flight(self) -> int:
        return len(self._in_flight)

    @property
    def queued(self) -> int:
        return len(self.queue)
