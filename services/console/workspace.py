"""The tool workspace of the console: where the person may put the tool (pure).

A box in the ROV frame intersected with the arm's reach (a ball about the shoulder). A pose
outside is clamped onto the nearest point of the box, then pulled inside the ball; a pose that
is not 7 finite numbers with a usable quaternion is refused.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: the shoulder pitch axis (arm base + link1 offset, models/rov_arm.xml), centre of the reach ball
SHOULDER = (0.73, 0.0, -0.2)


class PoseRefused(ValueError):
    """A pose from the page that cannot be used at all (the reason says why)."""


@dataclass(frozen=True)
class Workspace:
    lo: tuple[float, float, float] = (0.80, -0.60, -0.75)
    hi: tuple[float, float, float] = (1.75, 0.60, 0.35)
    centre: tuple[float, float, float] = SHOULDER
    reach_m: float = 0.98  # the tool reaches 1.03 m from the shoulder stretched out

    def contains(self, p, tol: float = 1e-9) -> bool:
        p = np.asarray(p, dtype=float)[:3]
        inside_box = bool(np.all(p >= np.asarray(self.lo) - tol) and np.all(p <= np.asarray(self.hi) + tol))
        return inside_box and float(np.linalg.norm(p - np.asarray(self.centre))) <= self.reach_m + tol

    def clamp(self, p) -> np.ndarray:
        q = np.clip(np.asarray(p, dtype=float)[:3], self.lo, self.hi)
        d = q - np.asarray(self.centre)
        r = float(np.linalg.norm(d))
        if r > self.reach_m:
            q = np.asarray(self.centre) + d * (self.reach_m / r)
        return q


def validate_pose(value) -> np.ndarray:
    """7 finite numbers [x y z qw qx qy qz] with a non-degenerate quaternion, normalized;
    :class:`PoseRefused` naming what is wrong otherwise."""
    if not isinstance(value, (list, tuple)) or len(value) != 7:
        raise PoseRefused(f"pose must be a list of 7 numbers [x y z qw qx qy qz], got {str(value)[:60]}")
    out = []
    for i, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise PoseRefused(f"pose[{i}] is not a number: {str(v)[:20]}")
        if not math.isfinite(v):
            raise PoseRefused(f"pose[{i}] is {v}: a non-finite pose is refused, the last valid pose is kept")
        out.append(float(v))
    a = np.array(out)
    n = float(np.linalg.norm(a[3:]))
    if n < 1e-6:
        raise PoseRefused("pose quaternion is zero: refused, the last valid pose is kept")
    a[3:] /= n
    return a
