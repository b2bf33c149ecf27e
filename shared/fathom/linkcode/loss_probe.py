"""What one lost packet costs a coded stream (pure): the stream is coded once, then received
over a fixed delay with no packet lost and with each packet lost in turn, and the receiver's
reconstruction is held against the true stream at the same sender time at every sample.

A simulated lossy link shows the packets its seed happens to drop; this shows every packet a run
could lose, so its worst case is the coder's, not the draw's. ``fathom eval`` (section 8) and the
tests use it on held-out seeds of the scripted operator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fathom.linkcode.errors import stream_errors
from fathom.linkcode.stream import CodecConfig, StreamDecoder, StreamEncoder


@dataclass(frozen=True)
class LossProbe:
    duration_s: float
    packets: int  # sent, the hedge's repeats among them
    repeats: int
    payload_bytes: int
    lossless_pos_rms_m: float
    lossless_pos_max_m: float
    lost_at_s: tuple[float, ...]  # each packet's send time (from the first sample)
    lost_pos_max_m: tuple[float, ...]  # the largest position error with that packet lost
    lost_rot_max_deg: tuple[float, ...]

    @property
    def worst_pos_m(self) -> float:
        """The largest error any one lost packet causes."""
        return max(self.lost_pos_max_m, default=self.lossless_pos_max_m)

    def summary(self, per_packet_bytes: int = 0) -> dict:
        """Figures in mm, degrees and kbit/s (``per_packet_bytes``: the envelope, key and modem
        overhead each packet costs on the link)."""
        lost = np.asarray(self.lost_pos_max_m) if self.lost_pos_max_m else np.zeros(1)
        kbit = 8.0 * (self.payload_bytes + per_packet_bytes * self.packets) / self.duration_s / 1000.0
        return {"packets_s": self.packets / self.duration_s, "repeats": self.repeats, "kbit_s": kbit,
                "lossless_pos_rms_mm": 1e3 * self.lossless_pos_rms_m, "lossless_pos_max_mm": 1e3 * self.lossless_pos_max_m,
                "one_lost_pos_max_mm": 1e3 * float(lost.max()), "one_lost_pos_median_mm": 1e3 * float(np.median(lost)),
                "one_lost_rot_max_deg": max(self.lost_rot_max_deg, default=0.0)}


def probe_single_losses(config: CodecConfig, stamps, poses, h=None, *, weights=None, delay_s: float = 0.3) -> LossProbe:
    """``stamps`` (n), ``poses`` (n x 7: position, quaternion w x y z) and ``h`` (n x P, or
    None) of the true stream, coded with ``config`` and received ``delay_s`` after each packet
    is sent (a constant delay: what loss does, not jitter)."""
    stamps = np.asarray(stamps, dtype=float)
    poses = np.asarray(poses, dtype=float).reshape(-1, 7)
    h = np.zeros((len(stamps), 0)) if h is None else np.asarray(h, dtype=float).reshape(len(stamps), -1)
    if len(stamps) < 2 or len(poses) != len(stamps) or not np.all(np.diff(stamps) > 0):
        raise ValueError("the true stream needs two or more samples with increasing stamps and one pose each")
    if not (math.isfinite(delay_s) and delay_s >= 0):
        raise ValueError(f"delay_s must be a finite number >= 0, got {delay_s!r}")
    encoder = StreamEncoder(config, bytes(8), weights=weights)
    sent = []
    for k, (t, x, w) in enumerate(zip(stamps, poses, h)):
        data = encoder.offer(float(t), k + 1, x.tolist(), w.tolist())
        if data is not None:
            sent.append((float(t), data))
    truth = np.column_stack([stamps, poses])

    def errors(lost: int | None) -> np.ndarray:
        decoder, j, shown = StreamDecoder(weights=weights), 0, []
        for t in stamps:
            now = float(t) + delay_s
            while j < len(sent) and sent[j][0] + delay_s <= now + 1e-9:
                if j != lost:
                    decoder.receive(sent[j][0] + delay_s, sent[j][1])
                j += 1
            est = decoder.estimate(now)
            if est is not None:
                shown.append([est[0], *est[1], *est[2]])
        return np.asarray(stream_errors(truth, shown), dtype=float).reshape(-1, 2)

    clean = errors(None)
    lost = [errors(i) for i in range(len(sent))]
    return LossProbe(
        duration_s=float(stamps[-1] - stamps[0]), packets=encoder.stats.packets, repeats=encoder.stats.repeats,
        payload_bytes=encoder.stats.bytes,
        lossless_pos_rms_m=float(np.sqrt(np.mean(clean[:, 0] ** 2))) if len(clean) else 0.0,
        lossless_pos_max_m=float(clean[:, 0].max()) if len(clean) else 0.0,
        lost_at_s=tuple(t - float(stamps[0]) for t, _ in sent),
        lost_pos_max_m=tuple(float(e[:, 0].max()) if len(e) else 0.0 for e in lost),
        lost_rot_max_deg=tuple(float(e[:, 1].max()) if len(e) else 0.0 for e in lost))
