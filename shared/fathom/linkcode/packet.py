"""The compact packet of a coded pose stream: several quantised samples, one signed message.

    [schema version 1][type id] | uint8 flags (bit 7 direct, bit 6 repeat, bit 5 stream id
    present, bits 3-4 predictor: 0 hold, 1 linear, 2 kinematic, 3 hermite, bit 2 keyframe,
    bits 0-1 P) | uint8 n
    samples | uint16 packet seq | uint32 seq of the newest sample | uint48 stamp of the newest
    sample (ms) | [uint8 playout lag, uint8 wait (10 ms each): hermite only]
    | [8 B stream id (the operator's model id): keyframes only]
    | n x ( [uint16 seq back | uint16 ms back: all but the newest] | 9 B position | 6 B quaternion
            | P B h [| 18 B velocity, acceleration, angular velocity: kinematic and hermite] )

Samples run newest first; stamps are on the millisecond grid (the newest as whole milliseconds,
the others whole milliseconds behind it), so both ends hold the same floats. The packet seq
counts packets (wrapping at 2^16), so the receiver knows how many it missed; sample seqs are the
sender's tick numbers. A *repeat* is the sender's second copy of a packet (the loss hedge:
the same packet seq and samples, sent later), so the receiver takes its samples if it lost the
first and leaves its delay out of the playout clock. The stream id rides on the first three
packets, on keyframes and at least every ``ID_PERIOD_S``; the receiver keeps the last one it
got. 16 B (18 B hermite) + (19 + P) B a sample, 4 B less for the newest (+ 18 B a sample with
the derivatives, + 8 B with the id): 33 B for one sample at P = 2 (the raw OperatorState is
59 B), 51 B with derivatives. Decoding checks every length and range first and raises only
:class:`PacketError`.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

from fathom.linkcode.quantize import (
    MOTION_BYTES,
    POSITION_BYTES,
    QUATERNION_BYTES,
    QuantizeError,
    motion_from_bytes,
    motion_to_bytes,
    position_from_bytes,
    position_to_bytes,
    quaternion_from_bytes,
    quaternion_to_bytes,
    weights_from_bytes,
    weights_to_bytes,
)
from fathom.wire.codec import SCHEMA_VERSION, WireError, as_bytes

OPERATOR_STREAM_TYPE = 12  # beside the wire message ids 1-11 (fathom.wire.messages)
ARM_STREAM_TYPE = 13
STREAM_TYPES = (OPERATOR_STREAM_TYPE, ARM_STREAM_TYPE)
MAX_SAMPLES = 8
MAX_P = 3
_HEAD = struct.Struct("<BBBBHIIH")  # ..., stamp ms as low uint32 + high uint16
STREAM_ID_BYTES = 8
ID_PERIOD_S = 2.0  # the stream id goes at least this often (a late receiver waits this long for it)
_SAMPLE_HEAD = struct.Struct("<HH")
_DIRECT, _REPEAT, _HAS_ID, _KEYFRAME = 0x80, 0x40, 0x20, 0x04
_MAX_MS = (1 << 48) - 1
PREDICTOR_CODES = {"hold": 0, "linear": 1, "kinematic": 2, "hermite": 3}
WITH_MOTION = ("kinematic", "hermite")  # predictors whose samples carry their derivatives
LAG_STEP_S = 0.01  # the hermite playout lag's and wait's unit (one byte each: up to 2.55 s)
_PREDICTOR_NAMES = {v: k for k, v in PREDICTOR_CODES.items()}
MAX_PACKET_BYTES = _HEAD.size + 2 + STREAM_ID_BYTES + MAX_SAMPLES * (_SAMPLE_HEAD.size + POSITION_BYTES + QUATERNION_BYTES + MAX_P + MOTION_BYTES)


class PacketError(WireError):
    """A stream packet that is truncated, inconsistent or out of range."""


@dataclass(frozen=True, slots=True)
class Sample:
    """One sample as both ends see it: the quantised values, dequantised."""

    seq: int
    stamp: float
    position: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]  # w, x, y, z
    h: tuple[float, ...] = ()
    motion: tuple[float, ...] = ()  # kinematic predictor: velocity (3), acceleration (3), angular velocity (3)


@dataclass(frozen=True, slots=True)
class Packet:
    type_id: int
    packet_seq: int
    stream_id: bytes | None  # None: not in this packet (it rides on keyframes)
    samples: tuple[Sample, ...]  # newest first
    keyframe: bool = False
    direct: bool = False
    predictor: str = "hold"  # the receiver's predictor the sender coded against
    lag_s: float = 0.0  # hermite: how far behind the newest sample the receiver plays
    wait_s: float = 0.0  # hermite: how far past its newest knot it extrapolates before it waits (0: no wait)
    repeat: bool = False  # the sender's copy of a packet it sent before (a loss hedge)


def is_stream_packet(payload: bytes) -> bool:
    """Whether bytes on a stream key are a coded packet (else a plain wire message)."""
    return len(payload) >= 2 and payload[0] == SCHEMA_VERSION and payload[1] in STREAM_TYPES


def quantized(seq: int, stamp: float, pose, h=(), motion=()) -> Sample:
    """The sample the receiver will decode: positions on the 0.1 mm grid, the quaternion as
    smallest three, h in 1/255, the stamp on the millisecond grid, the derivatives (if any) on
    theirs."""
    p = position_from_bytes(position_to_bytes(pose[:3]))
    q = quaternion_from_bytes(quaternion_to_bytes(pose[3:7]))
    hq = weights_from_bytes(weights_to_bytes(h)) if len(h) else ()
    stamp = round(float(stamp) * 1000.0) / 1000.0  # the millisecond grid of the packet
    mq = motion_from_bytes(motion_to_bytes(motion)) if len(motion) else ()
    return Sample(int(seq), float(stamp), p, q, hq, mq)


def encode_packet(type_id: int, packet_seq: int, stream_id: bytes | None, samples, *, keyframe: bool = False,
                  direct: bool = False, predictor: str = "hold", lag_s: float = 0.0, wait_s: float = 0.0,
                  repeat: bool = False) -> bytes:
    """``samples``: newest first, (seq, stamp, pose (7), h, motion) tuples or :class:`Sample`
    (motion: 9 derivatives with the kinematic predictor, else empty). ``stream_id``: 8 B, or
    None to leave it out."""
    if type_id not in STREAM_TYPES:
        raise PacketError(f"unknown stream type id {type_id}")
    if not 1 <= len(samples) <= MAX_SAMPLES:
        raise PacketError(f"a packet holds 1 to {MAX_SAMPLES} samples, got {len(samples)}")
    if stream_id is not None and len(stream_id) != STREAM_ID_BYTES:
        raise PacketError("stream id must be 8 bytes")
    rows = [(s.seq, s.stamp, (*s.position, *s.quaternion), s.h, s.motion) if isinstance(s, Sample) else (*s, ())[:5]
            for s in samples]
    seq0, stamp0 = int(rows[0][0]), float(rows[0][1])
    p = len(rows[0][3])
    if p > MAX_P or not math.isfinite(stamp0) or stamp0 < 0 or not 0 <= seq0 <= 0xFFFFFFFF:
        raise PacketError("bad newest sample (P > 3, stamp not finite and >= 0, or seq out of range)")
    ms0 = round(stamp0 * 1000.0)
    if ms0 > _MAX_MS:
        raise PacketError("newest stamp beyond the 48-bit millisecond range")
    if predictor not in PREDICTOR_CODES:
        raise PacketError(f"unknown predictor {predictor!r}")
    kinematic = predictor in WITH_MOTION
    lag = b""
    if predictor == "hermite":
        for name, v in (("playout lag", lag_s), ("wait", wait_s)):
            if not (math.isfinite(v) and 0.0 <= v <= 255 * LAG_STEP_S):
                raise PacketError(f"{name} {v!r} s out of range (0 to {255 * LAG_STEP_S:g} s)")
        lag = bytes([round(lag_s / LAG_STEP_S), round(wait_s / LAG_STEP_S)])
    flags = (p | (_DIRECT if direct else 0) | (_REPEAT if repeat else 0) | (_KEYFRAME if keyframe else 0) | (_HAS_ID if stream_id is not None else 0)
             | PREDICTOR_CODES[predictor] << 3)
    out = [_HEAD.pack(SCHEMA_VERSION, type_id, flags, len(rows), packet_seq & 0xFFFF, seq0, ms0 & 0xFFFFFFFF, ms0 >> 32),
           lag, stream_id or b""]
    for i, (seq, stamp, pose, h, motion) in enumerate(rows):
        back, ms = seq0 - int(seq), round((stamp0 - float(stamp)) * 1000.0)
        if len(h) != p or not 0 <= back <= 0xFFFF or not 0 <= ms <= 0xFFFF:
            raise PacketError("samples must share P and lie within 65535 ticks and 65.5 s behind the newest")
        if bool(len(motion)) != kinematic:
            raise PacketError("samples carry derivatives exactly when the predictor is kinematic or hermite")
        try:
            out.append((_SAMPLE_HEAD.pack(back, ms) if i else b"") + position_to_bytes(pose[:3]) + quaternion_to_bytes(pose[3:7])
                       + weights_to_bytes(h) + (motion_to_bytes(motion) if kinematic else b""))
        except QuantizeError as exc:
            raise PacketError(str(exc)) from None
    return b"".join(out)


def as_repeat(data: bytes) -> bytes:
    """The sender's second copy of a packet it encoded: the same bytes, flagged a repeat."""
    return data[:2] + bytes([data[2] | _REPEAT]) + data[3:]


def decode_packet(data) -> Packet:
    data = as_bytes(data)
    if len(data) > MAX_PACKET_BYTES:
        raise PacketError(f"stream packet of {len(data)} B is longer than the largest possible {MAX_PACKET_BYTES} B")
    if len(data) < _HEAD.size:
        raise PacketError(f"stream packet of {len(data)} B is shorter than its {_HEAD.size} B head")
    version, type_id, flags, n, packet_seq, seq0, ms_lo, ms_hi = _HEAD.unpack_from(data)
    if version != SCHEMA_VERSION or type_id not in STREAM_TYPES:
        raise PacketError(f"not a stream packet (version {version}, type {type_id})")
    p = flags & 0x03
    predictor = _PREDICTOR_NAMES[flags >> 3 & 0x03]
    n_motion = MOTION_BYTES if predictor in WITH_MOTION else 0
    n_lag = 2 if predictor == "hermite" else 0
    if not 1 <= n <= MAX_SAMPLES:
        raise PacketError(f"stream packet: {n} samples (1 to {MAX_SAMPLES})")
    ms0 = ms_lo | ms_hi << 32  # stamps live on the millisecond grid: exact on both ends
    head = _HEAD.size + n_lag + (STREAM_ID_BYTES if flags & _HAS_ID else 0)
    body = POSITION_BYTES + QUATERNION_BYTES + p + n_motion
    size = _SAMPLE_HEAD.size + body  # the newest sample goes without its (zero) offsets
    if len(data) != head + n * size - _SAMPLE_HEAD.size:
        raise PacketError(f"stream packet: {len(data)} B, expected {head + n * size - _SAMPLE_HEAD.size} B for {n} samples at P={p}")
    stream_id = data[_HEAD.size + n_lag:head] if flags & _HAS_ID else None
    lag_s, wait_s = (data[_HEAD.size] * LAG_STEP_S, data[_HEAD.size + 1] * LAG_STEP_S) if n_lag else (0.0, 0.0)
    samples = []
    off = head
    try:
        for i in range(n):
            if i:
                back, ms = _SAMPLE_HEAD.unpack_from(data, off)
                off += _SAMPLE_HEAD.size
            else:
                back = ms = 0
            pos = position_from_bytes(data, off)
            q = quaternion_from_bytes(data, off + POSITION_BYTES)
            h_at = off + POSITION_BYTES + QUATERNION_BYTES
            h = weights_from_bytes(data[h_at: h_at + p])
            motion = motion_from_bytes(data, h_at + p) if n_motion else ()
            if back > seq0:
                raise PacketError("stream packet: a sample seq before 0")
            samples.append(Sample(seq0 - back, (ms0 - ms) / 1000.0, pos, q, h, motion))
            off += body
    except QuantizeError as exc:
        raise PacketError(f"stream packet: {exc}") from None
    if any(b.seq >= a.seq for a, b in zip(samples, samples[1:])):
        raise PacketError("stream packet: samples must run newest first with distinct seqs")
    return Packet(type_id, packet_seq, stream_id, tuple(samples), bool(flags & _KEYFRAME), bool(flags & _DIRECT), predictor, lag_s,
                  wait_s, bool(flags & _REPEAT))
