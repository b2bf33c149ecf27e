"""The receiver's predictor, which the sender runs too: deterministic, from received samples only.

Both ends hold the last ``order`` samples the receiver has (the sender: the ones it sent, each
packet repeating them) and evaluate the same function of them, in the same float arithmetic:

- ``hold`` (zero-order, the perceptual deadband of Hinterseer et al.): the last sample.
- ``linear`` (first-order): position and orientation extrapolated at the velocity between the
  last two samples, for at most ``HORIZON_S`` past the last (then held).
- ``kinematic`` (second-order, velocity and acceleration sent with the sample): the sender
  measures them on its own 50 Hz stream, so the extrapolation starts from the operator's
  current motion rather than from the chord between two sent samples; one sample is enough.
- ``hermite`` (interpolating, with a playout lag): the receiver evaluates the stream ``lag_s``
  behind what it has received, so it mostly *interpolates* between kinematic samples (knots):
  a cubic Hermite curve through their positions and velocities, and through their orientations
  and turn rates (on the rotation vector from the earlier knot). Past the newest knot it
  extrapolates as ``kinematic`` does. The sender picks the knots (see ``linkcode.knots``).

h_t is held at the last received value, or, given ``weights`` (the shared TP-HSMM's Eqs. 11-12
on the operator's frames), computed from the predicted pose: the model predicts h_t from the
pose, so a sample is sent for h_t only where the operator's own h_t departs from it.

Which predicts best was measured on the scripted operator (held-out seeds): see docs/link.md.
"""

from __future__ import annotations

import math

from fathom.linkcode.packet import Sample

PREDICTORS = ("hold", "linear", "kinematic", "hermite")
MAX_KNOTS = 8  # the hermite predictor holds this many knots (seconds of stream at its 2-3 a second)
HORIZON_S = 0.3  # the linear predictor extrapolates at most this far past its last sample
MAX_GAP_S = 1.0  # two samples further apart than this give no velocity
# The kinematic predictor's acceleration term acts for at most ACC_HORIZON_S (then the
# extrapolation goes on at the sample's velocity): a finite-difference acceleration is noisy, and
# a lost packet after a sudden stop must not fling the receiver's estimate away
ACC_HORIZON_S = 0.1


def _qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def angular_velocity(q0, q1, dt):
    """Angular velocity vector (rad/s, world frame) that turns q0 into q1 in dt."""
    w, x, y, z = _qmul(q1, (q0[0], -q0[1], -q0[2], -q0[3]))
    if w < 0:
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s < 1e-12:
        return 0.0, 0.0, 0.0
    angle = 2.0 * math.atan2(s, w)
    k = angle / (s * dt)
    return x * k, y * k, z * k


def _qexp_apply(omega, dt, q):
    wx, wy, wz = omega[0] * dt, omega[1] * dt, omega[2] * dt
    angle = math.sqrt(wx * wx + wy * wy + wz * wz)
    if angle < 1e-12:
        return q
    s = math.sin(angle / 2.0) / angle
    r = _qmul((math.cos(angle / 2.0), wx * s, wy * s, wz * s), q)
    n = math.sqrt(sum(c * c for c in r))
    return r[0] / n, r[1] / n, r[2] / n, r[3] / n


def angle_deg(a, b) -> float:
    """Rotation angle between two unit quaternions (degrees; q and -q alike)."""
    d = abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])
    return math.degrees(2.0 * math.acos(min(1.0, d)))


def hermite_pose(k0: Sample, k1: Sample, t: float):
    """Position and quaternion at ``t`` on the cubic Hermite segment between two kinematic
    samples (their velocities and angular velocities are the tangents)."""
    T = k1.stamp - k0.stamp
    s = min(max((t - k0.stamp) / T, 0.0), 1.0)
    s2, s3 = s * s, s * s * s
    h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, 3 * s2 - 2 * s3, s3 - s2
    m0, m1 = k0.motion, k1.motion
    p = tuple(h00 * a + h10 * T * va + h01 * b + h11 * T * vb
              for a, b, va, vb in zip(k0.position, k1.position, m0[0:3], m1[0:3]))
    # orientation: the same curve on the rotation vector r from k0 (r(0) = 0, r(1) = the turn
    # from k0 to k1; the turn rates as tangents, exact to first order in the turn)
    r1 = angular_velocity(k0.quaternion, k1.quaternion, 1.0)
    r = tuple(h10 * T * w0 + h01 * b + h11 * T * w1 for w0, b, w1 in zip(m0[6:9], r1, m1[6:9]))
    return p, _qexp_apply(r, 1.0, k0.quaternion)


class Predictor:
    def __init__(self, kind: str = "linear", weights=None, lag_s: float = 0.0):
        if kind not in PREDICTORS:
            raise ValueError(f"predictor must be one of {PREDICTORS}, got {kind!r}")
        self.kind = kind
        self.lag_s = float(lag_s)  # hermite: how far behind its newest knot the receiver plays
        self.order = {"linear": 2, "hermite": MAX_KNOTS}.get(kind, 1)
        self.history: list[Sample] = []  # oldest first, at most ``order``
        # h_t of a predicted pose from the shared model (Eqs. 11-12), the same on both ends;
        # None (or a callable that returns None: no frames yet): h_t is held at the last received
        self.weights = weights

    def reset(self) -> None:
        self.history = []

    def add(self, sample: Sample) -> bool:
        """Take a received sample; False if it is not newer than what is held."""
        if self.kind == "hermite":  # knots in time order; a late one fills its gap
            if any(s.seq == sample.seq for s in self.history) or (
                    len(self.history) == self.order and sample.seq < self.history[0].seq):
                return False
            self.history.append(sample)
            self.history.sort(key=lambda s: s.seq)
            del self.history[:-self.order]
            return True
        if self.history and sample.seq <= self.history[-1].seq:
            if any(s.seq == sample.seq for s in self.history):
                return False
            if len(self.history) < self.order:  # an older one that fills the window
                self.history.insert(0, sample)
                self.history.sort(key=lambda s: s.seq)
                return True
            if sample.seq > self.history[0].seq:
                self.history[0] = sample
                self.history.sort(key=lambda s: s.seq)
                return True
            return False
        self.history.append(sample)
        del self.history[:-self.order]
        return True

    def predict(self, t: float):
        """(position, quaternion, h) the receiver assumes at sender time ``t``; None before any."""
        if not self.history:
            return None
        p, q, h = self._pose(t)
        return p, q, self.weights_at(p, q, h)

    def off(self, t: float, pose, h, tolerances, factor: float = 1.0) -> bool:
        """Whether this receiver's prediction at ``t`` is off the true ``pose`` and ``h`` by more
        than ``tolerances`` (``pos_tol_m``, ``rot_tol_deg``, ``h_tol``) times ``factor``; True
        before any sample. The shared model's h_t, which costs most, only if the pose holds."""
        if not self.history:
            return True
        p, q, hp = self._pose(t)
        tol = tolerances.pos_tol_m * factor
        if (pose[0] - p[0]) ** 2 + (pose[1] - p[1]) ** 2 + (pose[2] - p[2]) ** 2 > tol * tol:
            return True
        if angle_deg(q, pose[3:7]) > tolerances.rot_tol_deg * factor:
            return True
        hp = self.weights_at(p, q, hp)
        h_tol = tolerances.h_tol * factor
        return len(h) != len(hp) or any(abs(a - b) > h_tol for a, b in zip(h, hp))

    def weights_at(self, p, q, h):
        """h_t of a predicted pose: the shared model's, else the one held."""
        if self.weights is not None and len(h):
            w = self.weights((*p, *q))
            if w is not None and len(w) == len(h):
                return tuple(float(v) for v in w)
        return h

    def _pose(self, t: float):
        s1 = self.history[-1]
        if self.kind == "hermite" and t < s1.stamp:
            after = next(i for i, k in enumerate(self.history) if k.stamp > t)
            if after == 0:  # before the first knot held
                k = self.history[0]
                return k.position, k.quaternion, k.h
            k0 = self.history[after - 1]
            p, q = hermite_pose(k0, self.history[after], t)
            return p, q, k0.h
        if self.kind in ("kinematic", "hermite") and s1.motion:
            dt = min(max(t - s1.stamp, 0.0), HORIZON_S)
            da = min(dt, ACC_HORIZON_S)
            m = s1.motion
            p = tuple(x + v * dt + 0.5 * a * da * da for x, v, a in zip(s1.position, m[0:3], m[3:6]))
            return p, _qexp_apply(m[6:9], dt, s1.quaternion), s1.h
        if self.kind != "linear" or len(self.history) < 2:
            return s1.position, s1.quaternion, s1.h
        s0 = self.history[-2]
        gap = s1.stamp - s0.stamp
        if not 1e-6 < gap <= MAX_GAP_S:
            return s1.position, s1.quaternion, s1.h
        dt = min(max(t - s1.stamp, 0.0), HORIZON_S)
        k = dt / gap
        p = tuple(b + (b - a) * k for a, b in zip(s0.position, s1.position))
        q = _qexp_apply(angular_velocity(s0.quaternion, s1.quaternion, gap), dt, s1.quaternion)
        return p, q, s1.h
