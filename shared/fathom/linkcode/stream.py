"""Predictive coding of a pose stream (pure, clock-injected): the sender's encoder and the
receiver's decoder around one shared :class:`Predictor`.

The encoder sees every sample of the true stream; it runs the receiver's predictor on what it
has sent and sends a sample only when the prediction is off by more than a tolerance
(position, orientation, h_t), or when ``keyframe_s`` passed since its last packet. Each packet
repeats the last ``order`` sent samples, so any packet that arrives leaves the receiver with the
predictor state the sender assumes (loss resilience without acknowledgements: a lost packet
costs accuracy until the next one, never a lasting divergence). The waiting receiver
(``wait_s``) goes further: it never guesses more than the wait past what it has, so a lost packet
costs it a wait instead (``StreamDecoder``). ``codec = raw`` is not coded here: the plain wire
message goes as before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from fathom.linkcode.packet import (
    ID_PERIOD_S,
    MAX_SAMPLES,
    OPERATOR_STREAM_TYPE,
    PacketError,
    Sample,
    as_repeat,
    decode_packet,
    encode_packet,
    quantized,
)
from fathom.linkcode.knots import KnotSelector
from fathom.linkcode.predictor import Predictor, angular_velocity

CODECS = ("raw", "deadband", "predictive")
MAX_LAG_S = 1.0  # a playout lag beyond this is no longer teleoperation
MAX_ACCELERATION = 3.0  # m/s^2 sent at most (a hand's reach peaks near 1.5): a kink is not an acceleration
PREDICTOR_OF = {"deadband": "hold", "predictive": "kinematic"}  # "linear" is kept for comparison


@dataclass(frozen=True)
class CodecConfig:
    """Tolerances and cadence of a coded stream (scenario ``link.codec`` / service settings)."""

    codec: str = "predictive"
    pos_tol_m: float = 0.002
    rot_tol_deg: float = 1.0
    h_tol: float = 0.05
    keyframe_s: float = 0.5
    predictor: str | None = None  # default: the codec's (PREDICTOR_OF); "linear" to compare
    # Loss hedge (after Kammerl et al., without acknowledgements): the sender also runs the
    # receiver that lost the last packet, and sends again once that one is off by this many
    # tolerances; 0 turns it off
    hedge_factor: float = 3.0
    hedge_depth: int = 1  # ... that lost the last this many packets (a burst; the interpolating receiver's hedge is one copy)
    # > 0: the receiver plays this far behind the newest sample it has and interpolates between
    # knots (the ``hermite`` predictor, ``linkcode.knots``): far fewer packets for this much
    # more latency; 0: it extrapolates (``predictor``), no added latency
    lag_s: float = 0.0
    # > 0 (with lag_s > 0): the receiver extrapolates at most this far past its newest knot,
    # then waits for the next packet (the sender sends before it would), and plays past what a
    # lost packet held rather than guess it; 0: it extrapolates on, whatever it lost
    wait_s: float = 0.0

    def __post_init__(self):
        if self.codec not in CODECS:
            raise ValueError(f"codec must be one of {CODECS}, got {self.codec!r}")
        for name in ("pos_tol_m", "rot_tol_deg", "h_tol", "keyframe_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"codec {name} must be a finite number > 0, got {v!r}")
        if not 1 <= self.hedge_depth <= 16:
            raise ValueError(f"codec hedge_depth must be 1 to 16, got {self.hedge_depth!r}")
        if not (math.isfinite(self.hedge_factor) and self.hedge_factor >= 0):
            raise ValueError(f"codec hedge_factor must be a finite number >= 0, got {self.hedge_factor!r}")
        if not (math.isfinite(self.lag_s) and 0.0 <= self.lag_s <= MAX_LAG_S):
            raise ValueError(f"codec lag_s must be 0 to {MAX_LAG_S:g} s, got {self.lag_s!r}")
        if self.lag_s > 0 and self.codec != "predictive":
            raise ValueError("codec lag_s > 0 (the interpolating receiver) needs codec: predictive")
        if not (math.isfinite(self.wait_s) and 0.0 <= self.wait_s <= MAX_LAG_S):
            raise ValueError(f"codec wait_s must be 0 to {MAX_LAG_S:g} s, got {self.wait_s!r}")
        if self.wait_s > 0 and not self.lag_s > 0:
            raise ValueError("codec wait_s > 0 (the waiting receiver) needs lag_s > 0 (the interpolating one)")
        if self.wait_s > 0 and self.hedge_factor > 0:
            # the waiting receiver plays past what a lost packet held; a hedge would resend it
            raise ValueError("codec wait_s > 0 and hedge_factor > 0 exclude each other: set hedge_factor: 0")

    @property
    def predictor_kind(self) -> str:
        if self.lag_s > 0:
            return "hermite"
        return self.predictor or PREDICTOR_OF[self.codec]


@dataclass
class EncoderStats:
    samples: int = 0
    packets: int = 0
    keyframes: int = 0
    hedges: int = 0  # packets sent because a receiver that lost the last one would be off
    repeats: int = 0  # of them, copies of the last packet (the interpolating receiver's hedge)
    bytes: int = 0


class StreamEncoder:
    def __init__(self, config: CodecConfig, stream_id: bytes = bytes(8), type_id: int = OPERATOR_STREAM_TYPE, weights=None):
        if config.codec == "raw":
            raise ValueError("the raw codec sends plain wire messages: no stream encoder")
        self.config = config
        self.stream_id = stream_id
        self.type_id = type_id
        self.predictor = Predictor(config.predictor_kind, weights, config.lag_s)
        # the interpolating receiver: the sender picks knots, sent when the receiver needs them
        self._knots = KnotSelector(config, self.predictor) if config.predictor_kind == "hermite" else None
        self.sent: list[Sample] = []  # the last ``order`` sent, oldest first
        self._packet_seq = 0
        self._last_packet: bytes = b""
        self._last_packet_t = -math.inf
        self._last_id_t = -math.inf
        self._recent: list[tuple[float, list[float]]] = []  # the last true samples (derivatives)
        self._unhedged: list[Predictor] = []  # the receivers that lost the last 1..depth packets, oldest first
        self.stats = EncoderStats()

    def _motion(self, t: float, pose) -> tuple[float, ...]:
        """Velocity and acceleration (finite differences of the last three true samples) and
        angular velocity (of the last two), for the kinematic predictor."""
        r = self._recent
        if not r:
            return (0.0,) * 9
        t1, x1 = r[-1]
        dt1 = t - t1
        if dt1 <= 1e-9:
            return (0.0,) * 9
        # unrolled: this runs on every sample of the stream
        vx, vy, vz = (pose[0] - x1[0]) / dt1, (pose[1] - x1[1]) / dt1, (pose[2] - x1[2]) / dt1
        w = angular_velocity(x1[3:7], pose[3:7], dt1)
        ax = ay = az = 0.0
        if len(r) > 1:
            t0, x0 = r[-2]
            d0 = t1 - t0
            if d0 > 1e-9:
                k = 0.5 * (t - t0)
                ax, ay, az = ((vx - (x1[0] - x0[0]) / d0) / k, (vy - (x1[1] - x0[1]) / d0) / k,
                              (vz - (x1[2] - x0[2]) / d0) / k)
                norm = math.sqrt(ax * ax + ay * ay + az * az)
                if norm > MAX_ACCELERATION:
                    ax, ay, az = ax * MAX_ACCELERATION / norm, ay * MAX_ACCELERATION / norm, az * MAX_ACCELERATION / norm
                h = 0.5 * dt1  # the chord's slope is at t - dt1/2
                vx, vy, vz = vx + ax * h, vy + ay * h, vz + az * h
        return (vx, vy, vz, ax, ay, az, *w)

    def _off(self, t: float, pose, h, predictor=None, factor: float = 1.0) -> bool:
        """Whether the receiver's prediction at ``t`` is off by more than the tolerances (times
        ``factor``)."""
        return (predictor or self.predictor).off(t, pose, h, self.config, factor)

    def _measured_motion(self, t: float, velocity) -> tuple[float, ...]:
        """A sender that measures its own velocity (the arm: its tool twist [v; w]): that
        velocity, and the acceleration between it and the previous sample's (capped)."""
        v = [float(x) for x in velocity]
        if len(v) != 6 or not all(math.isfinite(x) for x in v):
            raise ValueError(f"velocity must be 6 finite numbers [v; w], got {velocity!r}")
        a = (0.0, 0.0, 0.0)
        if self._recent:
            t1, v1 = self._recent[-1]
            if 1e-9 < t - t1 <= 0.1:
                a = tuple((v[i] - v1[i]) / (t - t1) for i in range(3))
                norm = math.sqrt(sum(x * x for x in a))
                if norm > MAX_ACCELERATION:
                    a = tuple(x * MAX_ACCELERATION / norm for x in a)
        self._recent = [(t, v)]
        return (*v[:3], *a, *v[3:])

    def offer(self, t: float, seq: int, pose, h=(), *, direct: bool = False, velocity=None) -> bytes | None:
        """One sample of the true stream at sender time ``t``: the packet to send, or None.
        ``velocity`` ([v; w], world-aligned): the sender's measured twist, used instead of
        finite differences of the samples by the kinematic and hermite predictors."""
        self.stats.samples += 1
        pose = [float(v) for v in pose]
        h = [float(v) for v in h]
        kinematic = self.predictor.kind in ("kinematic", "hermite")
        if kinematic and velocity is not None:
            motion = self._measured_motion(t, velocity)
        elif kinematic:
            motion = self._motion(t, pose)
            self._recent = [*self._recent[-1:], (t, pose)]
        else:
            motion = ()
        keyframe = bool(t - self._last_packet_t >= self.config.keyframe_s)
        if self._knots is not None:
            knots = self._knots.offer(t, seq, pose, h, motion, keyframe=keyframe)
            self.stats.hedges = self._knots.hedges
            if knots is None:
                return None
            if self._knots.repeat:  # the hedge: the last packet again, flagged a copy
                return self._count(as_repeat(self._last_packet), repeat=True)
            return self._packet(t, list(reversed(knots)), keyframe, direct)
        hedge = bool(self._unhedged) and self._off(t, pose, h, self._unhedged[0], self.config.hedge_factor)
        if not keyframe and not hedge and not self._off(t, pose, h):
            return None
        if hedge:
            self.stats.hedges += 1
        # the receiver that misses this packet: the predictor as it is now (once per packet)
        if self.config.hedge_factor > 0 and self.predictor.history:
            missed = Predictor(self.predictor.kind, self.predictor.weights)
            missed.history = list(self.predictor.history)
            self._unhedged = [*self._unhedged, missed][-self.config.hedge_depth:]
        sample = quantized(seq, t, pose, h, motion)  # exactly what the receiver will decode
        self.predictor.add(sample)
        self.sent = [*self.sent, sample][-min(MAX_SAMPLES, self.predictor.order):]
        return self._packet(t, list(reversed(self.sent)), keyframe, direct)

    def _packet(self, t: float, samples: list[Sample], keyframe: bool, direct: bool) -> bytes:
        """The packet of ``samples`` (newest first), counted."""
        self._packet_seq = (self._packet_seq + 1) & 0xFFFF
        self._last_packet_t = t
        # the receiver needs the id to use the stream: in the first few packets (one lost at
        # the start costs no wait), on keyframes and at least every ID_PERIOD_S
        with_id = keyframe or self.stats.packets < 3 or t - self._last_id_t >= ID_PERIOD_S
        if with_id:
            self._last_id_t = t
        data = encode_packet(self.type_id, self._packet_seq, self.stream_id if with_id else None, samples,
                             keyframe=keyframe, direct=direct, predictor=self.predictor.kind, lag_s=self.config.lag_s,
                             wait_s=self.config.wait_s if self.predictor.kind == "hermite" else 0.0)
        self._last_packet = data
        self.stats.keyframes += keyframe
        return self._count(data)

    def _count(self, data: bytes, repeat: bool = False) -> bytes:
        self.stats.packets += 1
        self.stats.repeats += repeat
        self.stats.bytes += len(data)
        return data


@dataclass
class DecoderStats:
    packets: int = 0
    missed: int = 0  # packets the seq numbers show were lost (or still late)
    recovered: int = 0  # packets lost whose repeat (the sender's hedge) arrived
    waited_s: float = 0.0  # the waiting receiver: time its playout spent behind its nominal clock
    skipped_s: float = 0.0  # ... and stream time it played past, held by lost packets
    restarts: int = 0  # times the sender began a new stream (tick seqs from the start, stamps newer)
    rejected: int = 0
    samples: int = 0
    errors: dict = field(default_factory=dict)


class StreamDecoder:
    """Receives packets (arrival time in the receiver's clock) and reconstructs the stream with
    the predictor the packets name (no configuration to get wrong on this end).

    ``estimate(now)`` is the stream at the sender time that corresponds to ``now``: now minus
    the 90th percentile of the recent packets' delays (arrival minus stamp): late enough that
    the packets sent by then have mostly arrived, so the receiver evaluates what the sender
    assumed; a clock offset between the ends is taken out with it.

    The waiting receiver (packets with a wait, ``CodecConfig.wait_s``) has a playout clock of its
    own: it extrapolates at most the wait past its newest knot and then holds that instant; once
    a packet comes it plays on at up to ``CATCH_UP`` times real time until it is back on the
    nominal clock; it never plays before its first knot; and where packets were lost (their seqs
    show it) it plays past the stretch they held instead of guessing it. Every pose it gives is
    then one the sender checked, but for at most the wait's extrapolation; a loss costs latency."""

    DELAY_WINDOW = 32
    CATCH_UP = 1.5  # the waiting receiver's playout, behind after a wait, runs at most this fast
    DELAY_QUANTILE = 0.9  # of the recent delays: late enough that most packets are in (measured: 0.5 gave larger errors)

    def __init__(self, type_id: int = OPERATOR_STREAM_TYPE, weights=None):
        self.type_id = type_id
        self.weights = weights
        self.predictor: Predictor | None = None  # the kind the packets name
        self.last_arrival: float | None = None
        self.stream_id: bytes | None = None
        self.direct = False
        self._delays: list[float] = []
        self._last_packet_seq: int | None = None
        self._newest = (-1, -math.inf)  # (tick seq, stamp) of the newest sample received
        self.wait_s = 0.0  # the packets' wait (0: the receiver extrapolates on)
        self._played: tuple[float, float] | None = None  # the waiting receiver's (now, sender time) last played
        self._lost: list[tuple[float, float]] = []  # stretches of stream that lost packets held, not yet played
        self.stats = DecoderStats()

    def receive(self, now: float, payload) -> bool:
        """A packet arrived at ``now``; False (and counted) if it is malformed."""
        try:
            pkt = decode_packet(payload)
        except PacketError as exc:
            self.stats.rejected += 1
            self.stats.errors[str(exc)[:60]] = self.stats.errors.get(str(exc)[:60], 0) + 1
            return False
        if pkt.type_id != self.type_id:
            self.stats.rejected += 1
            return False
        self.stats.packets += 1
        newest = pkt.samples[0]
        if newest.stamp <= self._newest[1]:
            return True  # a duplicate or a late one: nothing newer in it
        if newest.seq <= self._newest[0]:
            # newer, yet its tick numbers begin again: the sender restarted; follow the new
            # stream from here (its packet seqs say nothing about the old one's)
            self.predictor, self._last_packet_seq = None, None
            self._played, self._lost = None, []
            self.stats.restarts += 1
        if self._last_packet_seq is not None:
            gap = (pkt.packet_seq - self._last_packet_seq) & 0xFFFF
            if gap == 0 or gap > 0x8000:
                return True  # late by its packet seq, newer by its stamp: an inconsistent sender
            self.stats.missed += gap - 1
            if gap > 1 and self.predictor is not None and self.predictor.history:
                # each packet's knots run on from the one before's newest: the lost ones held
                # the stream from the newest knot here to this packet's oldest
                self._lost = [*self._lost[-3:], (self.predictor.history[-1].stamp, pkt.samples[-1].stamp)]
        self._last_packet_seq = pkt.packet_seq
        self._newest = (newest.seq, newest.stamp)
        if self.predictor is None or self.predictor.kind != pkt.predictor or self.predictor.lag_s != pkt.lag_s:
            self.predictor = Predictor(pkt.predictor, self.weights, pkt.lag_s)
        self.direct = pkt.direct
        self.wait_s = pkt.wait_s
        if pkt.stream_id is not None:  # on keyframes; held in between
            self.stream_id = pkt.stream_id
        for s in reversed(pkt.samples):  # oldest first
            self.stats.samples += self.predictor.add(s)
        if pkt.repeat:  # late by design: its delay says nothing of the path's
            self.stats.recovered += 1
        else:
            self._delays.append(now - pkt.samples[0].stamp)
        del self._delays[:-self.DELAY_WINDOW]
        self.last_arrival = now
        return True

    def sender_time(self, now: float) -> float | None:
        if not self._delays:
            return None
        d = sorted(self._delays)
        # the interpolating receiver plays behind its knots anyway: wait for the slowest recent
        # packet, so a late one does not leave it extrapolating past what the sender checked
        q = 1.0 if self.predictor is not None and self.predictor.kind == "hermite" else self.DELAY_QUANTILE
        return now - d[int(q * (len(d) - 1))]

    def estimate(self, now: float):
        """(sender time, position, quaternion, h) of the reconstructed stream; None before any."""
        ts = self.sender_time(now)
        if ts is None or self.predictor is None:
            return None
        ts -= self.predictor.lag_s  # the interpolating receiver plays behind its newest knot
        if self.wait_s > 0 and self.predictor.kind == "hermite":
            ts = self._playout(now, ts)
        p, q, h = self.predictor.predict(ts)
        return ts, p, q, h

    def _playout(self, now: float, nominal: float) -> float:
        """The waiting receiver's sender time at ``now`` (its nominal one: ``nominal``)."""
        knots = self.predictor.history
        ts = min(nominal, knots[-1].stamp + self.wait_s)  # it waits rather than guess further
        if self._played is not None:
            last_now, last_ts = self._played
            dt = max(0.0, now - last_now)
            ts = max(min(ts, last_ts + self.CATCH_UP * dt), last_ts)  # catches up, never goes back
            if ts < nominal - 1e-3:
                self.stats.waited_s += dt
        ts = max(ts, knots[0].stamp)  # nothing before its first knot: it holds that until then
        if self._lost:
            for start, end in self._lost:
                if start < ts < end:
                    self.stats.skipped_s += end - ts
                    ts = end  # past what the lost packets held
            self._lost = [g for g in self._lost if g[1] > ts]
        self._played = (now, ts)
        return ts
