"""A scripted, human-like valve task in the operator's local scene (pure, seeded).

Reach: minimum-jerk from the rest pose to a stand-off in front of the handle, bowed through a
via-point, with hesitations (pauses) and a physiological tremor; then straight in to the handle,
a short dwell (the grasp), and a 90-degree turn about the valve axis.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from fathom import scene
from fathom.scene import HOME_TOOL_POSE
from fathom.tphsmm import quaternion as quat


def minimum_jerk(s):
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


@dataclass(frozen=True)
class Segment:
    t0: float
    t1: float
    p0: np.ndarray
    p1: np.ndarray
    q0: np.ndarray
    q1: np.ndarray
    bulge: np.ndarray  # sideways via-point offset at mid-segment (m)
    turn_axis: np.ndarray | None = None  # for the turn: rotate q0 about this axis by ...
    turn_angle: float = 0.0


class TaskScript:
    """pose(t) of one scripted performance, t in seconds from the operator's start."""

    def __init__(self, valve_pose, *, seed: int = 0, speed: float = 1.0, hesitations: int = 1,
                 tremor_m: float = 0.002, turn_deg: float = 95.0, start_pose=HOME_TOOL_POSE):
        rng = np.random.default_rng(seed)
        valve = np.asarray(valve_pose, dtype=float)
        start = np.asarray(start_pose, dtype=float)
        standoff = rng.uniform(0.06, 0.10)
        pre = scene.pregrasp_pose(valve, standoff)
        grasp = scene.grasp_pose(valve)
        approach_s = rng.uniform(1.4, 1.9) / speed
        final_s = rng.uniform(0.8, 1.1) / speed
        dwell_s = rng.uniform(0.3, 0.5)
        turn_s = rng.uniform(2.2, 2.8) / speed
        q_start = quat.align_hemisphere(start[3:], pre[3:])
        segs: list[Segment] = []
        t = 0.0
        # the reach, cut where the operator hesitates
        cuts = np.sort(rng.uniform(0.25, 0.75, hesitations))
        bulge = rng.normal(0.0, 0.025, 3)
        fractions = np.concatenate([[0.0], cuts, [1.0]])
        path_p = lambda f: start[:3] + (pre[:3] - start[:3]) * f  # noqa: E731
        path_q = lambda f: quat.mul(quat.exp(f * quat.log(quat.mul(pre[3:], quat.conj(q_start)))), q_start)  # noqa: E731
        for a, b in zip(fractions[:-1], fractions[1:]):
            dur = approach_s * (b - a)
            segs.append(Segment(t, t + dur, path_p(a), path_p(b), path_q(a), path_q(b), bulge * np.sin(np.pi * (a + b) / 2) * (b - a) * 2))
            t += dur
            if b < 1.0:
                pause = rng.uniform(0.2, 0.5) / speed
                segs.append(Segment(t, t + pause, path_p(b), path_p(b), path_q(b), path_q(b), np.zeros(3)))
                t += pause
        segs.append(Segment(t, t + final_s, pre[:3], grasp[:3], pre[3:], quat.align_hemisphere(grasp[3:], pre[3:]), np.zeros(3)))
        t += final_s
        segs.append(Segment(t, t + dwell_s, grasp[:3], grasp[:3], segs[-1].q1, segs[-1].q1, np.zeros(3)))
        t += dwell_s
        self.reach_end_s = t
        axis = quat.to_rotation_matrix(valve[3:])[:, 2]
        segs.append(Segment(t, t + turn_s, grasp[:3], grasp[:3], segs[-1].q1, segs[-1].q1, np.zeros(3), axis, np.radians(turn_deg)))
        t += turn_s
        self.segments = segs
        # the rotation of each segment, as a rotation vector, computed once (pose() is hot)
        self._rot_log = [None if sg.turn_axis is not None else quat.log(quat.mul(sg.q1, quat.conj(sg.q0))) for sg in segs]
        self._t1 = [sg.t1 for sg in segs]
        self._pos_lists = [(sg.p0.tolist(), sg.p1.tolist(), sg.bulge.tolist()) for sg in segs]
        self.duration_s = t
        self.grasp_pose = grasp
        self.tremor_m = tremor_m
        self._tremor_f = rng.uniform(1.0, 2.2, 3)
        self._tremor_ph = rng.uniform(0, 2 * np.pi, 3)
        self._tremor = list(zip(self._tremor_f.tolist(), self._tremor_ph.tolist()))

    def pose(self, t: float) -> np.ndarray:
        i = bisect.bisect_right(self._t1, t)
        if i == len(self.segments):
            i -= 1
        seg = self.segments[i]
        s = min(max((t - seg.t0) / max(seg.t1 - seg.t0, 1e-9), 0.0), 1.0)
        u = s * s * s * (10.0 + s * (6.0 * s - 15.0))  # minimum jerk
        if seg.turn_axis is not None:
            q = quat.mul(quat.from_axis_angle(seg.turn_axis, seg.turn_angle * u), seg.q0)
        else:
            q = quat.mul(quat.exp(u * self._rot_log[i]), seg.q0)
        # tremor fades out at the handle (the hand rests on it); positions on floats (this runs
        # at the operator's rate and numpy's per-call cost dominates 3-vectors)
        fade = 1.0 if t < self.reach_end_s - 1.0 else max(0.0, self.reach_end_s - t)
        bend = math.sin(math.pi * u)
        amp = fade * self.tremor_m
        p = [a + (b - a) * u + c * bend + amp * math.sin(2.0 * math.pi * f * t + ph)
             for a, b, c, (f, ph) in zip(*self._pos_lists[i], self._tremor)]
        qw, qx, qy, qz = q.tolist()
        n = math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
        return np.array(p + [qw / n, qx / n, qy / n, qz / n])

    def poses(self, ts) -> np.ndarray:
        """pose(t) for many times at once (N, 7): the same performance, in one batch."""
        ts = np.asarray(ts, dtype=float).reshape(-1)
        segs = self.segments
        idx = np.minimum(np.searchsorted(self._t1, ts, side="right"), len(segs) - 1)
        t0 = np.array([sg.t0 for sg in segs])[idx]
        t1 = np.array(self._t1)[idx]
        s = np.clip((ts - t0) / np.maximum(t1 - t0, 1e-9), 0.0, 1.0)
        u = s * s * s * (10.0 + s * (6.0 * s - 15.0))  # minimum jerk
        p0 = np.array([sg.p0 for sg in segs])[idx]
        p1 = np.array([sg.p1 for sg in segs])[idx]
        bulge = np.array([sg.bulge for sg in segs])[idx]
        fade = np.where(ts < self.reach_end_s - 1.0, 1.0, np.maximum(0.0, self.reach_end_s - ts))
        p = (p0 + (p1 - p0) * u[:, None] + bulge * np.sin(np.pi * u)[:, None]
             + (fade * self.tremor_m)[:, None] * np.sin(2.0 * np.pi * self._tremor_f[None] * ts[:, None] + self._tremor_ph[None]))
        # each segment's rotation as exp(u r) (r: its log, or half the turn about the valve axis)
        logs = np.array([0.5 * sg.turn_angle * sg.turn_axis / np.linalg.norm(sg.turn_axis) if sg.turn_axis is not None
                         else self._rot_log[i] for i, sg in enumerate(segs)])[idx]
        q0 = np.array([sg.q0 for sg in segs])[idx]
        q = quat.normalize(quat.mul(quat.exp(u[:, None] * logs), q0))
        return np.concatenate([p, q], axis=1)
