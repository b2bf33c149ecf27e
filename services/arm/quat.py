"""Unit-quaternion helpers for the arm (w first, [qw, qx, qy, qz]), scalar-speed numpy.

Small and allocation-light because the 1 kHz torque loop calls them every step. The log map
follows the paper's convention: log(q) = u * theta / 2 for q = [cos(theta/2), u sin(theta/2)],
so 2 log(q) is the rotation vector (Eq. 10).
"""

from __future__ import annotations

import math

import numpy as np


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a * b."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def quat_conj(q: np.ndarray) -> np.ndarray:
    return np.array([q[0], -q[1], -q[2], -q[3]])


def quat_normalize(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    n = math.sqrt(float(q @ q))
    if not math.isfinite(n) or n < 1e-9:
        raise ValueError(f"quaternion {q.tolist()} has no direction (norm {n})")
    return q / n


def quat_log(q: np.ndarray) -> np.ndarray:
    """log map of a unit quaternion onto R^3, taken on the q[0] >= 0 hemisphere (shortest way)."""
    w, x, y, z = q
    if w < 0.0:  # q and -q are one rotation: take the short way round
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    if s < 1e-12:
        return np.array([x, y, z])  # first order: log(q) ~ v
    half = math.atan2(s, w)
    k = half / s
    return np.array([x * k, y * k, z * k])


def quat_exp(u: np.ndarray) -> np.ndarray:
    """exp map R^3 -> unit quaternion, inverse of quat_log."""
    n = math.sqrt(float(u @ u))
    if n < 1e-12:
        return quat_normalize(np.array([1.0, u[0], u[1], u[2]]))
    s = math.sin(n) / n
    return np.array([math.cos(n), u[0] * s, u[1] * s, u[2] * s])


def rotvec_error(q_target: np.ndarray, q: np.ndarray) -> np.ndarray:
    """World-frame rotation vector taking q to q_target: 2 log(q_target * conj(q)) (Eq. 10).

    Written out on Python floats: this runs every control step, where numpy's per-call
    overhead on 4-vectors would dominate."""
    aw, ax, ay, az = q_target.tolist()
    bw, bx, by, bz = q.tolist()
    # a * conj(b)
    w = aw * bw + ax * bx + ay * by + az * bz
    x = -aw * bx + ax * bw - ay * bz + az * by
    y = -aw * by + ax * bz + ay * bw - az * bx
    z = -aw * bz - ax * by + ay * bx + az * bw
    if w < 0.0:  # hemisphere check: q and -q are one rotation, take the short way
        w, x, y, z = -w, -x, -y, -z
    s = math.sqrt(x * x + y * y + z * z)
    k = 2.0 if s < 1e-12 else 2.0 * math.atan2(s, w) / s
    return np.array([x * k, y * k, z * k])


def quat_angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle (rad, 0..pi) of the rotation between two orientations, sign-blind."""
    aw, ax, ay, az = a.tolist() if isinstance(a, np.ndarray) else a
    bw, bx, by, bz = b.tolist() if isinstance(b, np.ndarray) else b
    d = abs(aw * bw + ax * bx + ay * by + az * bz)
    return 2.0 * math.acos(min(1.0, d))


def quat_from_matrix(R: np.ndarray) -> np.ndarray:
    """Rotation matrix -> unit quaternion with qw >= 0 (Shepperd's method)."""
    m = np.asarray(R, dtype=float)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = np.array([0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s])
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = np.array([(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s])
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = np.array([(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s])
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = np.array([(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s])
    if q[0] < 0.0:
        q = -q
    return q / np.linalg.norm(q)


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Unit quaternion -> 3x3 rotation matrix."""
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def quat_about_axis(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    return np.concatenate([[math.cos(angle / 2.0)], a * math.sin(angle / 2.0)])


def pose_compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a ∘ b for 7-vector poses: b expressed in a's frame, result in a's parent frame."""
    pa, qa = np.asarray(a[:3], float), np.asarray(a[3:], float)
    pb, qb = np.asarray(b[:3], float), np.asarray(b[3:], float)
    return np.concatenate([pa + quat_to_matrix(qa) @ pb, quat_normalize(quat_mul(qa, qb))])


def pose_inverse(a: np.ndarray) -> np.ndarray:
    qc = quat_conj(np.asarray(a[3:], float))
    return np.concatenate([-(quat_to_matrix(qc) @ np.asarray(a[:3], float)), qc])
