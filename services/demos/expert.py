"""A scripted expert that reaches for the valve handle the way a person guiding the arm would.

The motion has three parts, each with its own randomly drawn timing:
1. approach: from the start pose along a curved path (a quadratic Bezier through a random
   via-point beside the straight line) to a pre-grasp pose in front of the valve, with a
   skewed minimum-jerk speed profile; the orientation turns to the grasp orientation on its own
   schedule (early or late), and a smooth hand tremor is added in the middle of the path;
2. a short pause at the pre-grasp pose;
3. the final straight-in approach along the valve axis to the handle;
4. optionally (``turn_s > 0``): a short dwell on the handle while the grasp closes, then the
   quarter turn about the valve axis with a minimum-jerk profile.
The result is a reference pose trajectory sampled at the control rate; the arm tracks it
through the impedance controller, and what the arm actually does is the demonstration.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from fathom import scene
from fathom.tphsmm import quaternion as Q


@dataclass(frozen=True)
class ExpertStyle:
    """One demonstrator's choices for one demonstration (all drawn from the rng)."""

    onset_s: float  # still before moving
    approach_s: float  # start -> pre-grasp
    pause_s: float  # at the pre-grasp pose
    final_s: float  # pre-grasp -> handle
    standoff_m: float  # pre-grasp distance in front of the handle
    via_fraction: float  # where along the approach the via-point sits (0..1)
    via_offset: tuple[float, float, float]  # via-point offset from the straight line (m)
    speed_skew: float  # exponent on the phase: < 1 fast start, > 1 slow start
    turn_exponent: float  # orientation schedule: < 1 turns early, > 1 late
    tremor_pos_m: float  # amplitude of the hand tremor (m)
    tremor_rot_rad: float
    tremor_freqs_hz: tuple[float, ...]
    tremor_phases: tuple[float, ...]
    dwell_s: float = 0.0  # on the handle before turning
    turn_s: float = 0.0  # the turn (0: reach only)
    turn_rad: float = 0.0

    @property
    def reach_s(self) -> float:
        return self.onset_s + self.approach_s + self.pause_s + self.final_s

    @property
    def motion_s(self) -> float:
        return self.reach_s + self.dwell_s + self.turn_s

    def to_dict(self) -> dict:
        return asdict(self)


def draw_style(rng: np.random.Generator, start: np.ndarray, pregrasp: np.ndarray, max_motion_s: float,
               turn_rad: float = 0.0) -> ExpertStyle:
    """Draw a demonstration style that finishes moving within ``max_motion_s``."""
    line = pregrasp[:3] - start[:3]
    # a via-point offset perpendicular to the straight line, in a random direction
    d = rng.normal(size=3)
    d -= line * (d @ line) / max(line @ line, 1e-12)
    d /= max(np.linalg.norm(d), 1e-12)
    offset = d * rng.uniform(0.02, 0.07)
    onset, approach = rng.uniform(0.05, 0.3), rng.uniform(1.3, 1.9)
    pause, final = rng.uniform(0.0, 0.25), rng.uniform(0.8, 1.1)
    dwell, turn = (rng.uniform(0.6, 0.9), rng.uniform(2.0, 2.6)) if turn_rad > 0 else (0.0, 0.0)
    scale = min(1.0, max_motion_s / (onset + approach + pause + final + dwell + turn))
    return ExpertStyle(
        onset_s=onset * scale,
        approach_s=approach * scale,
        pause_s=pause * scale,
        final_s=final * scale,
        standoff_m=rng.uniform(0.08, 0.14),
        via_fraction=rng.uniform(0.35, 0.65),
        via_offset=tuple(offset.tolist()),
        speed_skew=rng.uniform(0.8, 1.25),
        turn_exponent=rng.uniform(0.6, 1.5),
        tremor_pos_m=rng.uniform(0.001, 0.004),
        tremor_rot_rad=rng.uniform(0.005, 0.02),
        tremor_freqs_hz=tuple(rng.uniform(0.4, 2.0, size=6).tolist()),
        tremor_phases=tuple(rng.uniform(0.0, 2 * math.pi, size=6).tolist()),
        dwell_s=dwell * scale,
        turn_s=turn * scale,
        turn_rad=float(turn_rad),
    )


def _min_jerk(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return s**3 * (10.0 - 15.0 * s + 6.0 * s * s)


def _slerp(q0: np.ndarray, q1: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Slerp from q0 to q1 for phases s (N,), via the log map (short way)."""
    rel = Q.mul(q1, Q.conj(q0))
    if rel[0] < 0:
        rel = -rel
    u = Q.log(rel)  # u * theta/2
    return Q.mul(Q.exp(s[:, None] * u[None, :]), np.broadcast_to(q0, (len(s), 4)))


def reference(style: ExpertStyle, start: np.ndarray, valve_pose: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Reference tool poses (N, 7) at times t (s from the start of the demonstration)."""
    grasp = scene.grasp_pose(valve_pose)
    pre = scene.pregrasp_pose(valve_pose, style.standoff_m)
    p0, p1, p2 = start[:3], pre[:3], grasp[:3]
    via = p0 + style.via_fraction * (p1 - p0) + np.asarray(style.via_offset)
    # quadratic Bezier through `via` at the curve's midpoint
    ctrl = 2.0 * via - 0.5 * (p0 + p1)

    t_a0 = style.onset_s
    t_a1 = t_a0 + style.approach_s
    t_f0 = t_a1 + style.pause_s
    tau_a = np.clip((t - t_a0) / style.approach_s, 0.0, 1.0)
    s_a = _min_jerk(tau_a**style.speed_skew)
    s_f = _min_jerk((t - t_f0) / style.final_s)

    pos = ((1 - s_a) ** 2)[:, None] * p0 + (2 * (1 - s_a) * s_a)[:, None] * ctrl + (s_a**2)[:, None] * p1
    pos = pos + s_f[:, None] * (p2 - p1)
    quat = _slerp(start[3:], grasp[3:], _min_jerk(tau_a**style.turn_exponent))

    # tremor: a few incommensurate sines, faded in and out over the approach only, so the
    # final straight-in part is clean
    window = np.sin(np.pi * tau_a) ** 2
    f, ph = np.asarray(style.tremor_freqs_hz), np.asarray(style.tremor_phases)
    waves = np.sin(2 * np.pi * t[:, None] * f[None, :] + ph[None, :])  # (N, 6)
    pos = pos + style.tremor_pos_m * window[:, None] * waves[:, :3]
    wobble = 0.5 * style.tremor_rot_rad * window[:, None] * waves[:, 3:]  # log-map (half-angle) units
    quat = Q.mul(Q.exp(wobble), quat)
    if style.turn_s > 0:
        # the turn: the grasp rotates about the valve axis (world), the tool point stays put
        t_t0 = style.reach_s + style.dwell_s
        s_t = _min_jerk((t - t_t0) / style.turn_s)
        axis = Q.to_rotation_matrix(valve_pose[3:])[:, 2]
        quat = Q.mul(Q.exp((0.5 * style.turn_rad * s_t)[:, None] * axis[None, :]), quat)
    quat = Q.make_continuous(Q.align_hemisphere(quat, grasp[3:]))
    return np.concatenate([pos, quat], axis=1)


def reference_twist(ref: np.ndarray, dt: float) -> np.ndarray:
    """Feed-forward twist [v; w] (N, 6) of a reference pose trajectory, by central differences."""
    v = np.gradient(ref[:, :3], dt, axis=0)
    q = ref[:, 3:]
    dq = np.gradient(q, dt, axis=0)
    # w = 2 * dq * conj(q) (vector part), world frame
    w = 2.0 * Q.mul(dq, Q.conj(q))[:, 1:]
    return np.concatenate([v, w], axis=1)
