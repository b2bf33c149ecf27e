"""Families of pose tasks for testing the learning core on tasks nobody tuned it for.

Each seed draws one task of the family: a start and a goal frame (nominal poses), a via point
given in one of the two frames (which one is drawn too), an end offset and end orientation in
the goal frame, and the pace of the motion's phases. Its demonstrations then see that task
through frames moved by about ``move`` (m) and turned by about ``turn`` (rad) per demo, each with a
time warp of its own, a per-demo spatial offset of a few millimetres on its via and end
points, and sensor jitter. Test frames are new draws, each with the noise-free reference
motion (no warp, offset or jitter) that a reproduction is compared with.

:data:`TUNING_SEEDS` are the seeds the defaults were chosen on; :data:`DIAGNOSTIC_SEEDS` are
more seeds for diagnosing what the tuning seeds show too rarely (a lag at large K on a few
tasks); :data:`REPORT_SEEDS` are only reported. Nothing here depends on the estimator: tests and benches import it freely.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.frames import Frame

TUNING_SEEDS = (0, 1, 2, 3, 4)
DIAGNOSTIC_SEEDS = tuple(range(5, 25))
REPORT_SEEDS = (1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007)


@dataclass(frozen=True)
class PoseTask:
    """One drawn task: its parameters, training demos and held-out test frames."""

    seed: int
    via_frame: str  # "start" | "goal": the frame the via point is fixed in
    demos: list  # [(T, 7)] training demonstrations
    frames: list  # [[start Frame, goal Frame]] per training demo
    references: list  # [(T, 7)] the noise-free motion in each training demo's frames
    test_frames: list  # [[start Frame, goal Frame]] new frames no demo had
    test_references: list  # [(T, 7)] the noise-free motion in each test pair of frames
    frame_poses: np.ndarray  # (M, 2, 7) the training frames as poses (a demonstration set's)


def _mj(s):
    """Minimum-jerk progress, 0 -> 1."""
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _turn(rng, angle: float) -> np.ndarray:
    axis = rng.normal(size=3)
    return quat.from_axis_angle(axis / np.linalg.norm(axis), rng.uniform(0.5, 1.5) * angle)


def _moved(rng, pose: np.ndarray, move: float, turn: float) -> np.ndarray:
    d = rng.normal(size=3)
    p = pose[:3] + d / np.linalg.norm(d) * rng.uniform(0.5, 1.5) * move
    return np.concatenate([p, quat.mul(_turn(rng, turn), pose[3:])])


@dataclass(frozen=True)
class _Spec:
    start: np.ndarray  # nominal start frame pose (7,)
    goal: np.ndarray  # nominal goal frame pose (7,)
    via_frame: str
    via: np.ndarray  # (3,) in via_frame
    end: np.ndarray  # (3,) in the goal frame
    end_turn: np.ndarray  # (4,) tool orientation in the goal frame
    phases: np.ndarray  # (3,) fractions of T: to the via, to the end, hold (sums to 1)


def _draw_spec(rng) -> _Spec:
    yaw = rng.uniform(-np.pi, np.pi)
    start = np.concatenate([rng.uniform([-0.2, -0.3, 0.0], [0.2, 0.3, 0.15]), quat.from_axis_angle([0, 0, 1], yaw)])
    d = rng.normal(size=2)
    d /= np.linalg.norm(d)
    gp = start[:3] + np.array([d[0], d[1], 0.0]) * rng.uniform(0.3, 0.5) + [0, 0, rng.uniform(-0.05, 0.05)]
    # the goal turned by up to about a radian from the start (a tool is not turned half a circle)
    goal = np.concatenate([gp, quat.mul(_turn(rng, 0.5), quat.from_axis_angle([0, 0, 1], yaw + rng.uniform(-1.0, 1.0)))])
    via_frame = "start" if rng.uniform() < 0.5 else "goal"
    up = rng.normal(size=3) * 0.3 + [0, 0, 1]
    via = up / np.linalg.norm(up) * rng.uniform(0.12, 0.18)  # "lift about 15 cm" in that frame
    end = rng.normal(size=3)
    end = end / np.linalg.norm(end) * rng.uniform(0.02, 0.05)
    # the motion may end with a hold at the goal or arrive at its last step
    to_via, to_end = rng.uniform(0.3, 0.5), rng.uniform(0.4, 0.6)
    scale = min(1.0, 1.0 / (to_via + to_end))
    phases = np.array([to_via * scale, to_end * scale, max(0.0, 1.0 - (to_via + to_end) * scale)])
    return _Spec(start, goal, via_frame, via, end, _turn(rng, 0.3), phases)


def _motion(spec: _Spec, start: np.ndarray, goal: np.ndarray, n_steps: int, *, warp: float = 0.0,
            offset=None, rng=None, jitter: float = 0.0) -> np.ndarray:
    """(T, 7) the task's motion between these frame poses; ``warp`` bends time (|warp| < 0.1),
    ``offset`` (3,) moves the via and end points, ``jitter`` adds sensor noise."""
    Rs, Rg = quat.to_rotation_matrix(start[3:]), quat.to_rotation_matrix(goal[3:])
    via = (start[:3] + Rs @ spec.via) if spec.via_frame == "start" else (goal[:3] + Rg @ spec.via)
    end = goal[:3] + Rg @ spec.end
    if offset is not None:
        via, end = via + offset, end + offset
    u = np.arange(n_steps) / (n_steps - 1)
    u = u + warp * np.sin(np.pi * u)  # a monotone time warp for |warp| < 1 / pi
    b1, b2 = spec.phases[0], spec.phases[0] + spec.phases[1]
    s1 = _mj(np.clip(u / b1, 0, 1))[:, None]
    s2 = _mj(np.clip((u - b1) / (b2 - b1), 0, 1))[:, None]
    p = start[:3] + (via - start[:3]) * s1 + (end - via) * s2
    q0 = start[3:]
    q1 = quat.align_hemisphere(quat.mul(goal[3:], spec.end_turn), q0)
    r = quat.log(quat.mul(q1, quat.conj(q0)))
    q = quat.mul(quat.exp(_mj(np.clip(u / b2, 0, 1))[:, None] * r), q0)
    if jitter > 0:
        p = p + rng.normal(0, jitter, p.shape)
        q = quat.normalize(q + rng.normal(0, jitter, q.shape))
    return np.concatenate([p, quat.make_continuous(q)], axis=1)


def pose_task(seed: int, n_demos: int = 6, n_steps: int = 200, n_test: int = 4, *, move: float = 0.1,
              turn: float = 0.2, warp: float = 0.06, offset: float = 0.005, jitter: float = 0.001) -> PoseTask:
    """One seeded task of the family (see the module's description)."""
    if n_demos < 1 or n_steps < 10 or n_test < 0:
        raise ValueError(f"need n_demos >= 1, n_steps >= 10, n_test >= 0, got {n_demos}, {n_steps}, {n_test}")
    rng = np.random.default_rng(seed)
    spec = _draw_spec(rng)

    def frames_pair():
        s, g = _moved(rng, spec.start, move, turn), _moved(rng, spec.goal, move, turn)
        return s, g, [Frame.from_pose(s), Frame.from_pose(g)]

    demos, frames, refs, poses = [], [], [], []
    for _ in range(n_demos):
        s, g, fs = frames_pair()
        poses.append([s, g])
        d = rng.normal(size=3)
        demos.append(_motion(spec, s, g, n_steps, warp=rng.uniform(-warp, warp),
                             offset=d / np.linalg.norm(d) * offset, rng=rng, jitter=jitter))
        refs.append(_motion(spec, s, g, n_steps))
        frames.append(fs)
    tests, test_refs = [], []
    for _ in range(n_test):
        s, g, fs = frames_pair()
        tests.append(fs)
        test_refs.append(_motion(spec, s, g, n_steps))
    return PoseTask(seed, spec.via_frame, demos, frames, refs, tests, test_refs, np.array(poses))
