"""Planar tasks of Sect. 4, generated reproducibly.

Each frame is a "U" shape with a position and an orientation: the motion leaves the start U
(frame 1) through its opening and enters the target U (frame 2) through its opening. In the
3-frame task it also passes between two lines (frame 3, a cross-section of a cylinder), along
that frame's axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fathom.tphsmm.frames import Frame

GAP = 0.12  # distance between the two lines of frame 3 (m)


@dataclass(frozen=True)
class PlanarScene:
    """Frame poses (x, y, angle) of one configuration."""

    poses: np.ndarray  # (P, 3)

    @property
    def frames(self) -> list[Frame]:
        return [Frame.planar(p[:2], p[2]) for p in self.poses]


def _bezier(p0, p1, p2, p3, s):
    s = s[:, None]
    return (1 - s) ** 3 * p0 + 3 * (1 - s) ** 2 * s * p1 + 3 * (1 - s) * s**2 * p2 + s**3 * p3


def _warp(T: int, rng: np.random.Generator) -> np.ndarray:
    """Monotone time warp: operators speed up and slow down."""
    rates = np.exp(rng.normal(0, 0.25, 4))
    knots = np.concatenate([[0], np.cumsum(rates)])
    knots /= knots[-1]
    u = np.linspace(0, 1, T)
    s = np.interp(u, np.linspace(0, 1, len(knots)), knots)
    return 3 * s**2 - 2 * s**3  # start and end at rest


def _direction(angle: float) -> np.ndarray:
    return np.array([np.cos(angle), np.sin(angle)])


def demo_path(scene: PlanarScene, T: int, rng: np.random.Generator, noise: float = 0.003) -> np.ndarray:
    """A demonstration through the scene's frames with human-like variability.

    The operator moves for about 75 % of the time and then rests in the target U.
    """
    hold = int(T * rng.uniform(0.2, 0.3))
    x = _moving_path(scene, T - hold, rng, noise)
    return np.vstack([x, np.repeat(x[-1:], hold, axis=0)])


def _moving_path(scene: PlanarScene, T: int, rng: np.random.Generator, noise: float) -> np.ndarray:
    poses = scene.poses
    start, goal = poses[0], poses[1]
    reach = rng.uniform(0.15, 0.25)
    if len(poses) == 2:
        s = _warp(T, rng)
        x = _bezier(start[:2], start[:2] + reach * _direction(start[2]), goal[:2] + reach * _direction(goal[2]), goal[:2], s)
    else:
        mid = poses[2]
        n1 = T // 2
        s1 = np.linspace(0, 1, n1)
        s2 = np.linspace(0, 1, T - n1 + 1)[1:]
        axis = _direction(mid[2])
        through = rng.uniform(0.1, 0.18)
        first = _bezier(start[:2], start[:2] + reach * _direction(start[2]), mid[:2] - through * axis, mid[:2], s1)
        second = _bezier(mid[:2], mid[:2] + through * axis, goal[:2] + reach * _direction(goal[2]), goal[:2], s2)
        x = np.vstack([first, second])
        # re-time the whole path with one warp (the pass through the cylinder is not a stop)
        arc = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(x, axis=0), axis=1))])
        x = np.stack([np.interp(_warp(T, rng) * arc[-1], arc, x[:, d]) for d in range(2)], axis=1)
    x = x + rng.normal(0, noise, x.shape) * np.sin(np.linspace(0, np.pi, T))[:, None]
    return x


def random_scene(n_frames: int, rng: np.random.Generator) -> PlanarScene:
    """Start on the left, target on the right, cylinder in between; all poses vary."""
    start = [rng.uniform(-0.55, -0.45), rng.uniform(-0.1, 0.1), rng.uniform(-0.4, 0.4)]
    goal = [rng.uniform(0.45, 0.55), rng.uniform(-0.15, 0.15), np.pi + rng.uniform(-0.5, 0.5)]
    poses = [start, goal]
    if n_frames == 3:
        poses.append([rng.uniform(-0.08, 0.08), rng.uniform(-0.12, 0.12), rng.uniform(-0.4, 0.4)])
    elif n_frames != 2:
        raise ValueError(f"the planar tasks have 2 or 3 frames, not {n_frames}")
    return PlanarScene(np.array(poses))


def make_task(n_frames: int, n_demos: int, T: int = 200, seed: int = 0):
    """(demos, frames, scenes) for the 2- or 3-frame task."""
    rng = np.random.default_rng(seed)
    scenes = [random_scene(n_frames, rng) for _ in range(n_demos)]
    demos = [demo_path(sc, T, rng) for sc in scenes]
    return demos, [sc.frames for sc in scenes], scenes


def passes_between_lines(path: np.ndarray, mid_pose: np.ndarray, gap: float = GAP) -> bool:
    """Does the path cross frame 3's line through the cylinder, between its two walls?"""
    f = Frame.planar(mid_pose[:2], mid_pose[2])
    local = f.project(path)
    crossings = np.flatnonzero(np.sign(local[:-1, 0]) != np.sign(local[1:, 0]))
    if len(crossings) == 0:
        return False
    # where each step meets the line (not the sample before it: a shallow crossing moves far
    # sideways in one step)
    x0, x1 = local[crossings, 0], local[crossings + 1, 0]
    s = np.divide(x0, x0 - x1, out=np.zeros_like(x0), where=x0 != x1)
    y = local[crossings, 1] + s * (local[crossings + 1, 1] - local[crossings, 1])
    return bool(np.all(np.abs(y) < gap / 2))


def reached(path: np.ndarray, goal_pose: np.ndarray, tol: float = 0.02) -> bool:
    return bool(np.linalg.norm(path[-1] - goal_pose[:2]) < tol)
