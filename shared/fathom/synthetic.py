"""Seeded synthetic demonstration sets for tests and benchmarks (no simulator needed).

``pose_reach``: 7-D pose demos [p, q] of reaching a handle whose pose varies, seen from two
frames (arm base, valve), with human-like variability (speed, via-point, noise).
"""

from __future__ import annotations

import numpy as np

from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.frames import Frame


def minimum_jerk(s: np.ndarray) -> np.ndarray:
    """Minimum-jerk time scaling 10 s^3 - 15 s^4 + 6 s^5 on s in [0, 1]."""
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def random_valve_pose(rng: np.random.Generator, spread: float = 1.0) -> np.ndarray:
    """A valve in front of the arm: ~0.6 m ahead, +-0.15 m across, yawed +-30 degrees."""
    p = np.array([0.6, 0.0, 0.0]) + spread * rng.uniform([-0.1, -0.15, -0.15], [0.1, 0.15, 0.15])
    yaw = spread * rng.uniform(-np.pi / 6, np.pi / 6)
    pitch = spread * rng.uniform(-np.pi / 12, np.pi / 12)
    q = quat.mul(quat.from_axis_angle([0, 0, 1], yaw), quat.from_axis_angle([0, 1, 0], pitch))
    return np.concatenate([p, q])


# The grasp: tool 5 cm in front of the valve's handle along the valve's -x axis... then on it.
APPROACH = np.array([-0.12, 0.0, 0.0])


def pose_reach_demo(valve_pose: np.ndarray, T: int, rng: np.random.Generator, start=None, noise=0.002) -> np.ndarray:
    """One reach: start pose -> approach point in front of the handle -> the handle."""
    valve_pose = np.asarray(valve_pose, dtype=float)
    R = quat.to_rotation_matrix(valve_pose[3:])
    handle = valve_pose[:3]
    approach = handle + R @ (APPROACH * rng.uniform(0.8, 1.2))
    if start is None:
        start = np.concatenate([[0.25, 0.0, 0.15] + rng.normal(0, 0.01, 3), quat.from_axis_angle([0, 1, 0], 0.3)])
    # time warp: the approach takes 50-60 % of the motion, the insertion 25-30 %, then the
    # operator holds on the handle (the grasp) for the rest
    split = rng.uniform(0.5, 0.6)
    n1 = int(T * split)
    n2 = int(T * rng.uniform(0.25, 0.3))
    s1 = minimum_jerk(np.linspace(0, 1, n1))
    s2 = minimum_jerk(np.linspace(0, 1, n2 + 1))[1:]
    bulge = rng.normal(0, 0.03, 3)  # path shape: a sideways via-point
    p1 = start[:3] + (approach - start[:3]) * s1[:, None] + np.sin(np.pi * s1)[:, None] * bulge
    p2 = approach + (handle - approach) * s2[:, None]
    p3 = np.repeat(handle[None], T - n1 - n2, axis=0)
    p = np.vstack([p1, p2, p3]) + rng.normal(0, noise, (T, 3))
    q_goal = valve_pose[3:]
    q_start = quat.align_hemisphere(start[3:], q_goal)
    r = quat.log(quat.mul(q_goal, quat.conj(q_start)))
    s_rot = minimum_jerk(np.clip(np.linspace(0, 1, T) / split, 0, 1))
    q = quat.mul(quat.exp(s_rot[:, None] * r), q_start)
    q = quat.normalize(q + rng.normal(0, noise, (T, 4)))
    return np.concatenate([p, quat.make_continuous(q)], axis=1)


def pose_reach(n_demos: int = 6, T: int = 200, seed: int = 0):
    """(demos, frames, valve poses): frames per demo are [base (identity), valve]."""
    rng = np.random.default_rng(seed)
    base = Frame.from_pose(np.array([0, 0, 0, 1.0, 0, 0, 0]))
    demos, frames, valves = [], [], []
    for _ in range(n_demos):
        v = random_valve_pose(rng)
        demos.append(pose_reach_demo(v, T, rng))
        frames.append([base, Frame.from_pose(v)])
        valves.append(v)
    return demos, frames, np.array(valves)
