"""The link's pure core: two shaped directions sharing one outage schedule, plus accounting.

``offer(now, direction, ...)`` a message, ``advance(now)`` to collect what is delivered by
then, ``next_event()`` to know when to call again. Runtime control (cut, restore, set
profile) and statistics live here too, so the Zenoh shell only moves bytes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from fathom.services.link.accounting import Accounting
from fathom.services.link.outage import OutageSchedule
from fathom.services.link.profile import Profile
from fathom.services.link.shaper import DirectionShaper, Packet

DIRECTIONS = ("uplink", "downlink")
KEY_ID_BYTES = 2  # a declared key expression on the wire: its numeric id


@dataclass(frozen=True, slots=True)
class Delivery:
    direction: str
    key: str
    item: Any
    t_arrival: float
    t_tx: float
    t_deliver: float


class LinkCore:
    def __init__(self, profile: Profile, now: float, seed: int = 0, keep_dropped: bool = False, bin_s: float = 1.0):
        self.seed = seed
        self.t_start = now
        self._now = now
        self._generation = 0
        self.accounting = Accounting(now, bin_s=bin_s)  # bin_s: the delivery timeline's bins
        self.shapers: dict[str, DirectionShaper] = {}
        self.outages: OutageSchedule | None = None
        # With keep_dropped: (direction, item, cause) of every message dropped after it was
        # accepted, for a shell that must know (a query reply that will never come out) and
        # drains this list; off by default so long simulations do not grow it.
        self.keep_dropped = keep_dropped
        self.dropped: list[tuple[str, Any, str]] = []
        self._declared: set[tuple[str, str]] = set()  # (direction, key) declared as an id (profile key_ids)
        self._apply(profile, now)

    def _apply(self, profile: Profile, now: float) -> None:
        # Each profile generation gets its own reproducible random streams.
        seq = np.random.SeedSequence(self.seed, spawn_key=(self._generation,))
        outage_seq, *dir_seqs = seq.spawn(1 + len(DIRECTIONS))
        old = self.outages
        self.outages = OutageSchedule(profile.outages, now, np.random.default_rng(outage_seq))
        if old is not None and old.is_cut(now):
            self.outages._cut_until = old._cut_until  # a manual cut survives a profile change
        for name, dseq in zip(DIRECTIONS, dir_seqs):
            rng = np.random.default_rng(dseq)
            cfg = profile.direction(name)
            if name in self.shapers:
                self.shapers[name].configure(cfg, self.outages, rng, now, profile.handover)
            else:
                self.shapers[name] = DirectionShaper(cfg, self.outages, rng, now, profile.handover)
            self.shapers[name].key_share = profile.key_queue_share
        self.profile = profile
        self._generation += 1

    def _tick(self, now: float) -> float:
        self._now = max(self._now, now)  # callers on several threads: never step back
        return self._now

    # ---------------------------------------------------------------- traffic

    def offer(self, now: float, direction: str, key: str, payload_len: int, attachment_len: int = 0,
              item: Any = None, priority: int | None = None, key_len: int | None = None) -> bool:
        """A message enters the link; False if it was dropped on arrival (queue full).

        ``key`` is what accounting files it under; ``key_len`` the key bytes actually sent
        (default: the length of ``key``).
        """
        now = self._tick(now)
        if key_len is None:
            key_len = self._key_bytes(now, direction, key)
        parts = (int(payload_len), int(attachment_len), key_len, float(self.profile.overhead_bytes))
        prio = self.profile.priority(key) if priority is None else priority
        packet = Packet(key=key, size=sum(parts), priority=prio, t_arrival=now, item=(parts, item))
        self.accounting.offered(direction, key, parts)
        drops = self.shapers[direction].offer(now, packet)
        return not any(d.packet is packet for d in drops)

    def _key_bytes(self, now: float, direction: str, key: str) -> int:
        """What the key of a message costs on the link (the profile's ``key_ids``)."""
        if not self.profile.key_ids:
            return len(key.encode())
        if self.outages.cause(now) is not None:
            self._declared.clear()  # cut or out: keys are declared anew once it is back
            return len(key.encode()) + KEY_ID_BYTES
        if (direction, key) in self._declared:
            return KEY_ID_BYTES
        self._declared.add((direction, key))
        return len(key.encode()) + KEY_ID_BYTES  # the declaration: the key and its id

    def refuse(self, now: float, direction: str, key: str, n: int, payload_bytes: int, attachment_bytes: int,
               cause: str = "overload") -> None:
        """Account ``n`` messages the shell had to drop before they reached the shaper."""
        now = self._tick(now)
        parts = (payload_bytes, attachment_bytes, n * len(key.encode()), n * float(self.profile.overhead_bytes))
        self.accounting.refused(direction, key, n, parts, cause, now)

    def advance(self, now: float) -> list[Delivery]:
        """Everything delivered by ``now`` (both directions, in delivery order)."""
        now = self._tick(now)
        out = []
        for name, shaper in self.shapers.items():
            delivered, dropped = shaper.advance(now)
            for d in dropped:
                self.accounting.dropped(name, d.packet.key, d.packet.item[0], d.cause, d.t)
                if self.keep_dropped:
                    self.dropped.append((name, d.packet.item[1], d.cause))
            for p in delivered:
                parts, item = p.item
                self.accounting.delivered(name, p.key, parts, p.t_arrival, p.t_tx, p.t_deliver)
                out.append(Delivery(name, p.key, item, p.t_arrival, p.t_tx, p.t_deliver))
        out.sort(key=lambda d: d.t_deliver)
        return out

    def next_event(self) -> float | None:
        times = [t for t in (s.next_event() for s in self.shapers.values()) if t is not None]
        return min(times) if times else None

    # ---------------------------------------------------------------- control

    def _settle(self, now: float) -> float:
        now = self._tick(now)
        for shaper in self.shapers.values():
            shaper.settle(now)
        return now

    def cut(self, now: float, duration_s: float | None = None) -> None:
        self._settle(now)  # what was sent before the cut still arrives
        self.outages.cut(now, duration_s)

    def restore(self, now: float) -> None:
        self._settle(now)
        self.outages.restore()

    def set_profile(self, now: float, profile: Profile) -> None:
        """Switch profiles; the new one's scheduled outages count from ``now``."""
        now = self._settle(now)
        self._apply(profile, now)

    def state(self, now: float) -> str:
        """"up", "cut" or "outage"."""
        return self.outages.cause(max(now, self._now)) or "up"

    def stats(self, now: float, timeline: bool = False) -> dict:
        now = max(now, self._now)
        body = dict(
            profile=self.profile.name,
            t_start=self.t_start,
            elapsed_s=now - self.t_start,
            state=self.state(now),
            directions=self.accounting.snapshot(timeline=timeline),
        )
        for name, shaper in self.shapers.items():
            body["directions"][name]["queued"] = shaper.queued
            body["directions"][name]["in_flight"] = shaper.in_flight
            body["directions"][name]["queued_bytes"] = shaper.queued_bytes
        return body


def heartbeat_carried(profile, last_delivery: float, now: float) -> bool:
    """Whether the data delivered on a direction stands in for its heartbeat at ``now``: the
    profile allows it and a message came out within the last heartbeat period."""
    return bool(profile.heartbeat_idle_only) and now - last_delivery < 1.0 / profile.heartbeat_hz


def wait_time(next_event: float | None, now: float, idle: float) -> float:
    """How long a shell may sleep before it must call :meth:`LinkCore.advance` again."""
    if next_event is None or not math.isfinite(next_event):
        return idle
    return min(idle, max(0.0, next_event - now))
