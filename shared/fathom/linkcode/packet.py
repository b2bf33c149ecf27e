"""The compact packet of a coded pose stream: several quantised samples, one signed message.

    [schema version 1][type id] | uint8 flags (bit 7 direct, bit 3 linear predictor, bit 2 keyframe,
    bits 0-1 P)
    | uint8 n samples | 8 B stream id (the operator's model id) | uint16 packet seq
    | uint32 seq of the newest sample | float64 stamp of the newest sample
    | n x ( uint16 seq back | uint16 ms back | 9 B position | 6 B quaternion | P B h )

Samples run newest first. The packet seq counts packets (wrapping at 2^16), so the receiver
knows how many it missed; sample seqs are the sender's tick numbers. 26 B + (19 + P) B a
sample: 47 B for one sample at P = 2 (the raw OperatorState is 59 B). Decoding checks every
length and range first and raises only :class:`PacketError`.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

from fathom.linkcode.quantize import (
    POSITION_BYTES,
    QUATERNION_BYTES,
    QuantizeError,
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
_HEAD = struct.Struct("<BBBB8sHId")
_SAMPLE_HEAD = struct.Struct("<HH")
_DIRECT, _LINEAR, _KEYFRAME = 0x80, 0x08, 0x04
MAX_PACKET_BYTES = _HEAD.size + MAX_SAMPLES * (_SAMPLE_HEAD.size + POSITION_BYTES + QUATERNION_BYTES + MAX_P)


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


@dataclass(frozen=True, slots=True)
class Packet:
    type_id: int
    packet_seq: int
    stream_id: bytes
    samples: tuple[Sample, ...]  # newest first
    keyframe: bool = False
    direct: bool = False
    predictor: str = "hold"  # the receiver's predictor the sender coded against


def is_stream_packet(payload: bytes) -> bool:
    """Whether bytes on a stream key are a coded packet (else a plain wire message)."""
    return len(payload) >= 2 and payload[0] == SCHEMA_VERSION and payload[1] in STREAM_TYPES


def quantized(seq: int, stamp: float, pose, h=(), *, newest_stamp: float | None = None) -> Sample:
    """The sample the receiver will decode: positions on the 0.1 mm grid, the quaternion as
    smallest three, h in 1/255, and the stamp to the millisecond behind ``newest_stamp``."""
    p = position_from_bytes(position_to_bytes(pose[:3]))
    q = quaternion_from_bytes(quaternion_to_bytes(pose[3:7]))
    hq = weights_from_bytes(weights_to_bytes(h)) if len(h) else ()
    if newest_stamp is not None:
        stamp = newest_stamp - round((newest_stamp - stamp) * 1000.0) / 1000.0
    return Sample(int(seq), float(stamp), p, q, hq)


def encode_packet(type_id: int, packet_seq: int, stream_id: bytes, samples, *, keyframe: bool = False,
                  direct: bool = False, predictor: str = "hold") -> bytes:
    """``samples``: newest first, (seq, stamp, pose (7), h) tuples or :class:`Sample`."""
    if type_id not in STREAM_TYPES:
        raise PacketError(f"unknown stream type id {type_id}")
    if not 1 <= len(samples) <= MAX_SAMPLES:
        raise PacketError(f"a packet holds 1 to {MAX_SAMPLES} samples, got {len(samples)}")
    if len(stream_id) != 8:
        raise PacketError("stream id must be 8 bytes")
    rows = [(s.seq, s.stamp, (*s.position, *s.quaternion), s.h) if isinstance(s, Sample) else s for s in samples]
    seq0, stamp0 = int(rows[0][0]), float(rows[0][1])
    p = len(rows[0][3])
    if p > MAX_P or not math.isfinite(stamp0) or stamp0 < 0 or not 0 <= seq0 <= 0xFFFFFFFF:
        raise PacketError("bad newest sample (P > 3, stamp not finite and >= 0, or seq out of range)")
    if predictor not in ("hold", "linear"):
        raise PacketError(f"unknown predictor {predictor!r}")
    flags = p | (_DIRECT if direct else 0) | (_KEYFRAME if keyframe else 0) | (_LINEAR if predictor == "linear" else 0)
    out = [_HEAD.pack(SCHEMA_VERSION, type_id, flags, len(rows), stream_id, packet_seq & 0xFFFF, seq0, stamp0)]
    for seq, stamp, pose, h in rows:
        back, ms = seq0 - int(seq), round((stamp0 - float(stamp)) * 1000.0)
        if len(h) != p or not 0 <= back <= 0xFFFF or not 0 <= ms <= 0xFFFF:
            raise PacketError("samples must share P and lie within 65535 ticks and 65.5 s behind the newest")
        try:
            out.append(_SAMPLE_HEAD.pack(back, ms) + position_to_bytes(pose[:3]) + quaternion_to_bytes(pose[3:7]) + weights_to_bytes(h))
        except QuantizeError as exc:
            raise PacketError(str(exc)) from None
    return b"".join(out)


def decode_packet(data) -> Packet:
    data = as_bytes(data)
    if len(data) > MAX_PACKET_BYTES:
        raise PacketError(f"stream packet of {len(data)} B is longer than the largest possible {MAX_PACKET_BYTES} B")
    if len(data) < _HEAD.size:
        raise PacketError(f"stream packet of {len(data)} B is shorter than its {_HEAD.size} B head")
    version, type_id, flags, n, stream_id, packet_seq, seq0, stamp0 = _HEAD.unpack_from(data)
    if version != SCHEMA_VERSION or type_id not in STREAM_TYPES:
        raise PacketError(f"not a stream packet (version {version}, type {type_id})")
    if flags & 0x70 or (flags & 0x03) > MAX_P:
        raise PacketError(f"stream packet: bad flags byte 0x{flags:02x}")
    p = flags & 0x03
    if not 1 <= n <= MAX_SAMPLES:
        raise PacketError(f"stream packet: {n} samples (1 to {MAX_SAMPLES})")
    if not (math.isfinite(stamp0) and stamp0 >= 0.0):
        raise PacketError("stream packet: stamp is not a finite time >= 0")
    size = _SAMPLE_HEAD.size + POSITION_BYTES + QUATERNION_BYTES + p
    if len(data) != _HEAD.size + n * size:
        raise PacketError(f"stream packet: {len(data)} B, expected {_HEAD.size + n * size} B for {n} samples at P={p}")
    samples = []
    off = _HEAD.size
    try:
        for _ in range(n):
            back, ms = _SAMPLE_HEAD.unpack_from(data, off)
            pos = position_from_bytes(data, off + 4)
            q = quaternion_from_bytes(data, off + 4 + POSITION_BYTES)
            h = weights_from_bytes(data[off + 4 + POSITION_BYTES + QUATERNION_BYTES: off + size])
            if back > seq0:
                raise PacketError("stream packet: a sample seq before 0")
            samples.append(Sample(seq0 - back, stamp0 - ms / 1000.0, pos, q, h))
            off += size
    except QuantizeError as exc:
        raise PacketError(f"stream packet: {exc}") from None
    if any(b.seq >= a.seq for a, b in zip(samples, samples[1:])):
        raise PacketError("stream packet: samples must run newest first with distinct seqs")
    return Packet(type_id, packet_seq, stream_id, tuple(samples), bool(flags & _KEYFRAME), bool(flags & _DIRECT),
                  "linear" if flags & _LINEAR else "hold")
