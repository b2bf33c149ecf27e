"""Predictive coding of a pose stream (pure, clock-injected): the sender's encoder and the
receiver's decoder around one shared :class:`Predictor`.

The encoder sees every sample of the true stream; it runs the receiver's predictor on what it
has sent and sends a sample only when the prediction is off by more than a tolerance
(position, orientation, h_t), or when ``keyframe_s`` passed since its last packet. Each packet
repeats the last ``order`` sent samples, so any packet that arrives leaves the receiver with the
predictor state the sender assumes (loss resilience without acknowledgements: a lost packet
costs accuracy until the next one, never a lasting divergence). ``codec = raw`` is not coded
here: the plain wire message goes as before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from fathom.linkcode.packet import (
    MAX_SAMPLES,
    OPERATOR_STREAM_TYPE,
    PacketError,
    Sample,
    decode_packet,
    encode_packet,
    quantized,
)
from fathom.linkcode.predictor import Predictor, angle_deg

CODECS = ("raw", "deadband", "predictive")


@dataclass(frozen=True)
class CodecConfig:
    """Tolerances and cadence of a coded stream (scenario ``link.codec`` / service settings)."""

    codec: str = "predictive"
    pos_tol_m: float = 0.002
    rot_tol_deg: float = 1.0
    h_tol: float = 0.05
    keyframe_s: float = 0.5

    def __post_init__(self):
        if self.codec not in CODECS:
            raise ValueError(f"codec must be one of {CODECS}, got {self.codec!r}")
        for name in ("pos_tol_m", "rot_tol_deg", "h_tol", "keyframe_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"codec {name} must be a finite number > 0, got {v!r}")

    @property
    def predictor_kind(self) -> str:
        return "hold" if self.codec == "deadband" else "linear"


@dataclass
class EncoderStats:
    samples: int = 0
    packets: int = 0
    keyframes: int = 0
    bytes: int = 0


class StreamEncoder:
    def __init__(self, config: CodecConfig, stream_id: bytes = bytes(8), type_id: int = OPERATOR_STREAM_TYPE, weights=None):
        if config.codec == "raw":
            raise ValueError("the raw codec sends plain wire messages: no stream encoder")
        self.config = config
        self.stream_id = stream_id
        self.type_id = type_id
        self.predictor = Predictor(config.predictor_kind, weights)
        self.sent: list[Sample] = []  # the last ``order`` sent, oldest first
        self._packet_seq = 0
        self._last_packet_t = -math.inf
        self.stats = EncoderStats()

    def _off(self, t: float, pose, h) -> bool:
        guess = self.predictor.predict(t)
        if guess is None:
            return True
        c = self.config
        p, q, hp = guess
        if (pose[0] - p[0]) ** 2 + (pose[1] - p[1]) ** 2 + (pose[2] - p[2]) ** 2 > c.pos_tol_m * c.pos_tol_m:
            return True
        if angle_deg(q, pose[3:7]) > c.rot_tol_deg:
            return True
        return len(h) != len(hp) or any(abs(a - b) > c.h_tol for a, b in zip(h, hp))

    def offer(self, t: float, seq: int, pose, h=(), *, direct: bool = False) -> bytes | None:
        """One sample of the true stream at sender time ``t``: the packet to send, or None."""
        self.stats.samples += 1
        pose = [float(v) for v in pose]
        h = [float(v) for v in h]
        keyframe = t - self._last_packet_t >= self.config.keyframe_s
        if not keyframe and not self._off(t, pose, h):
            return None
        stamp = round(t * 1000.0) / 1000.0  # on the millisecond grid both ends share
        sample = quantized(seq, stamp, pose, h)
        self.predictor.add(sample)
        self.sent = [*self.sent, sample][-min(MAX_SAMPLES, self.predictor.order):]
        self._packet_seq = (self._packet_seq + 1) & 0xFFFF
        self._last_packet_t = t
        data = encode_packet(self.type_id, self._packet_seq, self.stream_id, list(reversed(self.sent)),
                             keyframe=keyframe, direct=direct, predictor=self.predictor.kind)
        self.stats.packets += 1
        self.stats.keyframes += keyframe
        self.stats.bytes += len(data)
        return data


@dataclass
class DecoderStats:
    packets: int = 0
    missed: int = 0  # packets the seq numbers show were lost (or still late)
    rejected: int = 0
    samples: int = 0
    errors: dict = field(default_factory=dict)


class StreamDecoder:
    """Receives packets (arrival time in the receiver's clock) and reconstructs the stream with
    the predictor the packets name (no configuration to get wrong on this end).

    ``estimate(now)`` is the stream at the sender time that corresponds to ``now``: now minus
    the median delay (arrival minus stamp) of the recent packets, as late as the newest raw
    sample would be; a clock offset between the ends is taken out with it."""

    DELAY_WINDOW = 32
    DELAY_QUANTILE = 0.5  # of the recent delays: the median, as late as the raw stream's newest sample

    def __init__(self, type_id: int = OPERATOR_STREAM_TYPE, weights=None):
        self.type_id = type_id
        self.weights = weights
        self.predictor: Predictor | None = None  # the kind the packets name
        self.last_arrival: float | None = None
        self.stream_id: bytes | None = None
        self.direct = False
        self._delays: list[float] = []
        self._last_packet_seq: int | None = None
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
        if self._last_packet_seq is not None:
            gap = (pkt.packet_seq - self._last_packet_seq) & 0xFFFF
            if gap == 0 or gap > 0x8000:
                return True  # a duplicate or a late one: nothing newer in it
            self.stats.missed += gap - 1
        self._last_packet_seq = pkt.packet_seq
        if self.predictor is None or self.predictor.kind != pkt.predictor:
            self.predictor = Predictor(pkt.predictor, self.weights)
        self.stream_id, self.direct = pkt.stream_id, pkt.direct
        for s in reversed(pkt.samples):  # oldest first
            self.stats.samples += self.predictor.add(s)
        self._delays.append(now - pkt.samples[0].stamp)
        del self._delays[:-self.DELAY_WINDOW]
        self.last_arrival = now
        return True

    def sender_time(self, now: float) -> float | None:
        if not self._delays:
            return None
        d = sorted(self._delays)
        return now - d[int(self.DELAY_QUANTILE * (len(d) - 1))]

    def estimate(self, now: float):
        """(sender time, position, quaternion, h) of the reconstructed stream; None before any."""
        ts = self.sender_time(now)
        if ts is None or self.predictor is None:
            return None
        p, q, h = self.predictor.predict(ts)
        return ts, p, q, h
