"""The sender's choice of knots for the interpolating (``hermite``) predictor (pure).

The receiver plays the stream ``lag_s`` behind the newest knot it has, so between knots it
interpolates (a cubic Hermite segment, ``predictor.hermite_pose``) instead of extrapolating.
The sender keeps, one sample at a time, the longest segment from its last knot (the *anchor*)
to the newest sample whose curve stays within the tolerances of every true sample in between
(a streaming piecewise fit, in the manner of the swinging-door and Douglas-Peucker curve
compressors, with Hermite segments); when the newest sample breaks it, the sample before
becomes a knot. Knots are chosen as the stream goes, but sent only when the receiver needs
them: when its extrapolation past the knots it has would be off by a tolerance at the time it
is playing (``lag_s`` ago), when it would be ``wait_s`` past its newest knot (the waiting
receiver stops there), when ``keyframe_s`` passed, or when a packet's worth is pending.
A packet then carries the pending knots and the newest sample, so the receiver can interpolate
up to the send time: a smooth motion goes as a few knots a second, at the cost of the lag.

Sent just in time, each packet's knots are needed as soon as it arrives, so a lost one leaves
the receiver extrapolating for a whole packet interval more (tens of millimetres mid-reach). The
loss hedge (``hedge_factor`` > 0, after Kammerl et al., without acknowledgements): the sender
also runs the receiver that lost the last packet, and once that one would be off by
``hedge_factor`` tolerances it sends the packet again as it was (a *repeat*, which a receiver
that has it ignores), so one lost packet costs about that much and no more.
"""

from __future__ import annotations

import math
from collections import deque

from fathom.linkcode.packet import MAX_SAMPLES, Sample, quantized
from fathom.linkcode.predictor import Predictor, angular_velocity


class KnotSelector:
    def __init__(self, config, receiver: Predictor):
        self.config = config
        self.receiver = receiver  # the receiver's predictor: the knots sent so far
        self.anchor: Sample | None = None  # the newest knot chosen (sent or pending)
        self.pending: list[Sample] = []  # chosen, not sent yet
        self._between: list[tuple] = []  # (t, pose, rotation vector from the anchor) of the true samples after it, before the newest
        self._candidate: Sample | None = None  # the newest sample, as a knot
        self._recent: deque = deque()  # (t, pose, h) of the last lag_s and a bit: the truth the receiver plays
        self._unhedged: Predictor | None = None  # the receiver that lost the last packet (until it is hedged)
        self._last_knots: list[Sample] = []  # that packet's new knots
        self.hedges = 0
        self.repeat = False  # the last offer's knots are the last packet's: it goes again as it was

    def _fits(self, k0: Sample, k1: Sample) -> bool:
        """Whether the segment k0 -> k1 (``predictor.hermite_pose``) stays within the
        tolerances of the samples between. This runs on every sample, so the segment goes in
        power form once (p(s) = a0 + a1 s + a2 s^2 + a3 s^3, the same for its rotation vector r
        from k0) and each sample costs a few multiplications. Orientation: the angle between
        exp(r) q0 and the true exp(r_true) q0 is |r_true - r| to first order; with the
        Baker-Campbell-Hausdorff terms it is at most |r_true - r| (1 + |r|/2 + |r|^2/6) for the
        turns between knots (well under a radian), which is what is held to the tolerance, with
        |r| bounded once for the whole segment (|a1| + |a2| + |a3| of its power form)."""
        if not self._between:
            return True
        c = self.config
        T = k1.stamp - k0.stamp
        m0, m1 = k0.motion, k1.motion
        p0, p1 = k0.position, k1.position
        v0, v1 = [T * v for v in m0[0:3]], [T * v for v in m1[0:3]]
        a2 = [3 * (b - a) - 2 * u - w for a, b, u, w in zip(p0, p1, v0, v1)]
        a3 = [2 * (a - b) + u + w for a, b, u, w in zip(p0, p1, v0, v1)]
        r1 = angular_velocity(k0.quaternion, k1.quaternion, 1.0)
        w0, w1 = [T * v for v in m0[6:9]], [T * v for v in m1[6:9]]
        b2 = [3 * r - 2 * a - b for r, a, b in zip(r1, w0, w1)]
        b3 = [a + b - 2 * r for r, a, b in zip(r1, w0, w1)]
        r_max = sum(math.sqrt(x * x + y * y + z * z) for x, y, z in (w0, b2, b3))
        grow = 1.0 + 0.5 * r_max + r_max * r_max / 6.0
        tol2, rot2 = c.pos_tol_m ** 2, (math.radians(c.rot_tol_deg) / grow) ** 2
        k0t, inv_T = k0.stamp, 1.0 / T
        x0, y0, z0 = p0
        for t, pose, rx, ry, rz in self._between:
            u = (t - k0t) * inv_T
            dx = x0 + u * (v0[0] + u * (a2[0] + u * a3[0])) - pose[0]
            dy = y0 + u * (v0[1] + u * (a2[1] + u * a3[1])) - pose[1]
            dz = z0 + u * (v0[2] + u * (a2[2] + u * a3[2])) - pose[2]
            if dx * dx + dy * dy + dz * dz > tol2:
                return False
            ex = rx - u * (w0[0] + u * (b2[0] + u * b3[0]))
            ey = ry - u * (w0[1] + u * (b2[1] + u * b3[1]))
            ez = rz - u * (w0[2] + u * (b2[2] + u * b3[2]))
            if ex * ex + ey * ey + ez * ez > rot2:
                return False
        return True

    def _waits(self, at: float) -> bool:
        """Whether the receiver would be waiting at ``at``: ``wait_s`` past its newest knot."""
        w = self.config.wait_s
        return w > 0 and bool(self.receiver.history) and at > self.receiver.history[-1].stamp + w

    def _off(self, receiver: Predictor, at: float, factor: float = 1.0) -> bool:
        """Whether ``receiver`` is off by more than the tolerances (times ``factor``) at ``at``,
        the latest it plays before the next sample's packet could reach it (only possible past
        its newest knot, where it extrapolates)."""
        newest = receiver.history[-1].stamp if receiver.history else -math.inf
        if at <= newest:
            return False  # between knots it has: fitted within tolerance when they were chosen
        ts, pose, h = self._recent[0]
        if ts > at:  # the stream is younger than the lag: the receiver holds the first knot
            return False
        return receiver.off(ts, pose, h, self.config, factor)

    def offer(self, t: float, seq: int, pose, h, motion, *, keyframe: bool) -> list[Sample] | None:
        """The newest true sample (with its derivatives): the knots to send now (quantised,
        oldest first), or None. Samples are quantised only once they become knots (that costs
        more than the fit), so a segment is fitted to within the tolerances plus the
        quantisation steps (0.1 mm, 0.01 degree, the derivatives' grid over the segment)."""
        sample = Sample(seq, t, pose[:3], pose[3:7], h, motion)  # a candidate: quantised if it becomes a knot
        # what the receiver plays until the next sample's packet could reach it (a sample
        # interval on: checking only what it plays now would let it run a tick unchecked)
        interval = t - self._recent[-1][0] if self._recent else 0.0
        at = t - self.config.lag_s + interval + 1e-6
        self._recent.append((t, pose, h))
        while len(self._recent) > 1 and self._recent[1][0] <= at:
            self._recent.popleft()  # the oldest left is the newest the receiver plays by then
        if self.anchor is None:
            return self._send(sample)
        if self._candidate is not None and not self._fits(self.anchor, sample):
            # the segment cannot reach this sample: the one before is a knot
            knot = _quantized(self._candidate)
            self.pending.append(knot)
            self.anchor, self._between = knot, []
        self._candidate = sample
        c = self.config
        self.repeat = False
        # the hedge: the receiver that lost the last packet would be far off for it
        hedge = c.hedge_factor > 0 and self._unhedged is not None and self._off(self._unhedged, at, c.hedge_factor)
        self.hedges += hedge
        if keyframe or self._waits(at) or len(self.pending) >= MAX_SAMPLES - 1 or self._off(self.receiver, at):
            # a packet goes anyway: with the lost one's knots in front if it is hedged
            return self._send(sample, repeat=self._last_knots if hedge else [])
        # the true orientation as a rotation vector from the anchor, once per sample
        self._between.append((t, pose, *angular_velocity(self.anchor.quaternion, pose[3:7], 1.0)))
        if hedge:  # the last packet again, once; the receiver that has it ignores the copy
            self._unhedged, self.repeat = None, True
            return self._last_knots
        return None

    def _send(self, sample: Sample, repeat=()) -> list[Sample]:
        knots = [*self.pending, _quantized(sample)]
        repeat = list(repeat)[max(0, len(repeat) + len(knots) - MAX_SAMPLES):]  # one packet's worth
        self.pending, self.anchor, self._between, self._candidate = [], knots[-1], [], None
        if self.config.hedge_factor > 0:  # the receiver that misses this packet (the first: one with nothing)
            self._unhedged = Predictor(self.receiver.kind, self.receiver.weights, self.receiver.lag_s)
            self._unhedged.history = list(self.receiver.history)
        self._last_knots = knots
        for k in knots:
            self.receiver.add(k)
        return [*repeat, *knots]


def _quantized(s: Sample) -> Sample:
    """The knot as the receiver decodes it."""
    return quantized(s.seq, s.stamp, (*s.position, *s.quaternion), s.h, s.motion)
