"""Quantisation of a pose sample for the coded link: 0.1 mm positions, smallest-three
quaternions, 8-bit importance weights. Pure functions on Python floats (they run per sample).

- position: three signed 24-bit integers of 0.1 mm (a range of +-838 m), 9 B.
- orientation: "smallest three" (as in networked games and Kammerl-style haptic codecs): the
  largest-magnitude component is dropped (made positive: q and -q are the same rotation) and
  the other three, each within +-1/sqrt(2), are 15-bit integers; 2 bits name the dropped one.
  48 bits, 6 B; the angle error is below 0.01 degree.
- h_t: one byte per frame (k / 255); the decoder renormalises to a sum of 1.
"""

from __future__ import annotations

import math

POS_STEP_M = 1e-4
_POS_MAX = (1 << 23) - 1
_Q_BITS = 15
_Q_MAX = (1 << _Q_BITS) - 1
_Q_RANGE = 1.0 / math.sqrt(2.0)
POSITION_BYTES = 9
QUATERNION_BYTES = 6


class QuantizeError(ValueError):
    """A value that cannot be coded (out of range, not finite)."""


def position_to_bytes(p) -> bytes:
    out = bytearray()
    for v in p:
        if not math.isfinite(v):
            raise QuantizeError(f"position {v!r} is not finite")
        k = int(round(v / POS_STEP_M))
        if not -_POS_MAX <= k <= _POS_MAX:
            raise QuantizeError(f"position {v:.3f} m is beyond the coded range of +-{_POS_MAX * POS_STEP_M:.0f} m")
        out += (k & 0xFFFFFF).to_bytes(3, "little")
    return bytes(out)


def position_from_bytes(b: bytes, offset: int = 0) -> tuple[float, float, float]:
    vals = []
    for i in range(3):
        k = int.from_bytes(b[offset + 3 * i: offset + 3 * i + 3], "little")
        if k & 0x800000:
            k -= 1 << 24
        vals.append(k * POS_STEP_M)
    return vals[0], vals[1], vals[2]


def quaternion_to_bytes(q) -> bytes:
    """``q`` = (w, x, y, z), any norm > 0 (normalised here)."""
    n = math.sqrt(sum(c * c for c in q))
    if not (n > 1e-9 and math.isfinite(n)):
        raise QuantizeError(f"quaternion {tuple(q)!r} has no direction")
    q = [c / n for c in q]
    i = max(range(4), key=lambda j: abs(q[j]))
    if q[i] < 0:
        q = [-c for c in q]
    word = i
    for j in range(4):
        if j == i:
            continue
        u = (q[j] + _Q_RANGE) / (2 * _Q_RANGE)
        k = min(_Q_MAX, max(0, int(round(u * _Q_MAX))))
        word = (word << _Q_BITS) | k
    return word.to_bytes(QUATERNION_BYTES, "little")


def quaternion_from_bytes(b: bytes, offset: int = 0) -> tuple[float, float, float, float]:
    word = int.from_bytes(b[offset: offset + QUATERNION_BYTES], "little")
    if word >> (3 * _Q_BITS + 2):
        raise QuantizeError("smallest-three quaternion: unused high bits set")
    rest = []
    for _ in range(3):
        rest.append((word & _Q_MAX) / _Q_MAX * 2 * _Q_RANGE - _Q_RANGE)
        word >>= _Q_BITS
    i = word & 0x3
    rest.reverse()
    s = 1.0 - sum(c * c for c in rest)
    q = rest[:i] + [math.sqrt(max(0.0, s))] + rest[i:]
    n = math.sqrt(sum(c * c for c in q))
    return q[0] / n, q[1] / n, q[2] / n, q[3] / n


def weights_to_bytes(h) -> bytes:
    out = bytearray()
    for v in h:
        if not math.isfinite(v) or not -1e-6 <= v <= 1.0 + 1e-6:
            raise QuantizeError(f"importance weight {v!r} is not within [0, 1]")
        out.append(min(255, max(0, int(round(v * 255)))))
    return bytes(out)


def weights_from_bytes(b: bytes) -> tuple[float, ...]:
    """Dequantised and renormalised (sum 1) unless all are zero."""
    vals = [k / 255.0 for k in b]
    s = sum(vals)
    return tuple(v / s for v in vals) if s > 0 else tuple(vals)


# The kinematic predictor's derivatives: velocity in 0.1 mm/s, acceleration in 1 mm/s^2,
# angular velocity in 1 mrad/s, each a signed 16-bit integer (18 B); clamped to the range
# (+-3.3 m/s, +-33 m/s^2, +-33 rad/s), which both ends then use alike.
MOTION_STEPS = (1e-4,) * 3 + (1e-3,) * 3 + (1e-3,) * 3
MOTION_BYTES = 18


def motion_to_bytes(m) -> bytes:
    if len(m) != 9:
        raise QuantizeError(f"motion is 9 values (velocity, acceleration, angular velocity), got {len(m)}")
    out = bytearray()
    for v, step in zip(m, MOTION_STEPS):
        if not math.isfinite(v):
            raise QuantizeError(f"motion value {v!r} is not finite")
        out += min(32767, max(-32767, int(round(v / step)))).to_bytes(2, "little", signed=True)
    return bytes(out)


def motion_from_bytes(b: bytes, offset: int = 0) -> tuple[float, ...]:
    return tuple(int.from_bytes(b[offset + 2 * i: offset + 2 * i + 2], "little", signed=True) * step
                 for i, step in enumerate(MOTION_STEPS))
