"""Cartesian impedance law of the arm (paper Sect. 3.4).

    tau = J^T f + tau_G                                   (Eq. 8)
    f_p = K_p (x_hat - x) - K_v xdot                      (Eq. 9)
    f_o = K_o 2 log(q_hat * conj(q)) - K_w omega          (Eq. 10)

generalised to full 6x6 stiffness K and damping D (the LQT gains couple position and
orientation) with a feed-forward twist: f = K e + D (twist_hat - twist), e = [e_p; e_o].
Errors and the wrench are clamped in norm so a far target or a large gain can never make the
arm jump. This runs every millisecond, so the 3- and 4-vector algebra is done on Python floats
(numpy's per-call overhead dominates at that size) and the 6x12 product [K D] [e; de] is one
numpy call.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WrenchLimits:
    max_pos_error: float  # m: a farther target is approached at this error
    max_rot_error: float  # rad
    max_force: float  # N
    max_moment: float  # N m


def pose_error(pos, quat, pos_ref, quat_ref, limits: WrenchLimits) -> list[float]:
    """e = [x_hat - x; 2 log(q_hat * conj(q))] (clamped), as 6 floats."""
    px, py, pz = pos
    rx, ry, rz = pos_ref
    ex, ey, ez = rx - px, ry - py, rz - pz
    n = math.sqrt(ex * ex + ey * ey + ez * ez)
    if n > limits.max_pos_error:
        k = limits.max_pos_error / n
        ex, ey, ez = ex * k, ey * k, ez * k
    aw, ax, ay, az = quat_ref
    bw, bx, by, bz = quat
    # q_hat * conj(q)
    w = aw * bw + ax * bx + ay * by + az * bz
    x = -aw * bx + ax * bw - ay * bz + az * by
    y = -aw * by + ax * bz + ay * bw - az * bx
    z = -aw * bz - ax * by + ay * bx + az * bw
    if w < 0.0:  # hemisphere check: q and -q are one rotation, take the short way round
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    r = 2.0 if s < 1e-12 else 2.0 * math.atan2(s, w) / s  # 2 log(.) = axis * angle
    ox, oy, oz = x * r, y * r, z * r
    n = math.sqrt(ox * ox + oy * oy + oz * oz)
    if n > limits.max_rot_error:
        k = limits.max_rot_error / n
        ox, oy, oz = ox * k, oy * k, oz * k
    return [ex, ey, ez, ox, oy, oz]


def impedance_wrench(pos, quat, twist, pos_ref, quat_ref, twist_ref, KD: np.ndarray, limits: WrenchLimits) -> np.ndarray:
    """Wrench [f_p; f_o] of Eqs. 9-10 at the tool point, world-aligned.

    ``KD`` is [K D] (6x12 array); all poses and twists are sequences of floats (lists are
    fastest)."""
    e = pose_error(pos, quat, pos_ref, quat_ref, limits)
    a0, a1, a2, a3, a4, a5 = twist_ref
    b0, b1, b2, b3, b4, b5 = twist
    e += (a0 - b0, a1 - b1, a2 - b2, a3 - b3, a4 - b4, a5 - b5)
    f = KD.dot(e)  # K e + D (twist_hat - twist); the method skips np.dot's dispatch
    fx, fy, fz, mx, my, mz = f.tolist()
    nf = math.sqrt(fx * fx + fy * fy + fz * fz)
    nm = math.sqrt(mx * mx + my * my + mz * mz)
    if nf > limits.max_force:
        f[:3] *= limits.max_force / nf
    if nm > limits.max_moment:
        f[3:] *= limits.max_moment / nm
    return f
